//! The finite-element model on the eye's true section (`--model fe`, `fe-vonly`): a third
//! producer of [`ModalBasis`](crate::modal::ModalBasis).
//!
//! - `element.rs`: the isoparametric P2 triangle, its quadrature and the polar kinematics of a dof.
//! - `mesh.rs`: the structured half-section mesh (conforming to C1, the wall, C4, O and a; graded
//!   towards O and a; Alfeld-split), point location, and θ = ∂X/∂Rd.
pub mod element;
pub mod mesh;
