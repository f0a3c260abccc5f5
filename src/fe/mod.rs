//! The finite-element model on the eye's true section (`--model fe`, `fe-vonly`): a third
//! producer of [`ModalBasis`](crate::modal::ModalBasis).
//!
//! - `element.rs`: the isoparametric P2 triangle, its quadrature and the polar kinematics of a dof.
//! - `mesh.rs`: the structured half-section mesh (conforming to C1, the wall, C4, O and a; graded
//!   towards O and a; Alfeld-split), point location, and θ = ∂X/∂Rd.
//! - `assembly.rs`: dofs and boundary conditions per symmetry family; sparse K1, K2, M and the
//!   load in the mixed Scott–Vogelius form.
//! - `cholesky.rs`: the sparse Cholesky factor (factored supernodally, solved column by column).
//! - `eigen.rs`: shift-invert Lanczos over a sparse Cholesky factor, skipping a null space.
//! - `space.rs`: the finite-element shapes as a `ShapeSpace` (evaluation, plans, the extension).
//! - `model.rs`: the basis: mesh → matrices → modes (and the shear-only law's kernel count).

pub mod assembly;
pub mod bisection;
pub mod cholesky;
pub mod eigen;
pub mod element;
pub mod mesh;
pub mod model;
pub mod space;
