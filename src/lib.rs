//! # vitreous — vitreous motion and detachment during a saccade
//!
//! The two models of the dissertation (`reference/dissertation.md`): the constrained model of
//! Chapter 3 (circumferential motion only, closed-form modes) and the full model of Chapter 4
//! (radial and circumferential motion, Rayleigh–Ritz). Both produce a [`modal::ModalBasis`]; the
//! modal response, the fields, the energy release rate and the threshold path are written once
//! against that basis.
//!
//! ## Conventions
//! - **Units.** The solver is nondimensional (§2.2): lengths by the eye radius R̄ (R = 1), moduli by
//!   the reference shear modulus Ḡ_ref (the attached gel's), densities by ρ̄_ref, time by
//!   T0 = R̄·sqrt(ρ̄_ref/Ḡ_ref) (Eq. 2.1), energy release rate by Ḡ_ref·R̄. Dimensional values
//!   appear only in [`params`] (inputs) and in the unit conversions of [`params::Scales`].
//! - **Coordinates.** Polar (r, φ) about O, the posterior lens point; the eye centre lies at
//!   distance d0 on φ = 0; φ > 0 is the direction of the saccade's rotation (e_φ). The mapped
//!   angle is φ* = (π/2)·φ/φw(r) ∈ [−π/2, π/2] (Eq. 3.13).
//! - **Modes.** Every mode is normalised to unit modal mass (∫ρ(U² + V²) dA = 1); its sign is
//!   chosen so that its largest trial coefficient is positive.
//! - **Saccade angles** are in degrees at the edges and in radians inside the solver.
//! - **Errors.** Every public entry point validates its inputs and returns
//!   [`error::VitreousError`]; nothing panics on user input.

pub mod assembly;
pub mod catalog;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod constrained;
pub mod detachment;
pub mod error;
pub mod fe;
pub mod fields;
pub mod full;
pub mod geometry;
pub mod modal;
pub mod oscillator;
pub mod params;
pub mod report;
pub mod roots;
pub mod saccade;
pub mod separable;
pub mod solver;
pub mod special;
pub mod trial;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::VitreousError;
