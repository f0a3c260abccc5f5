//! What is computed from a modal basis and its response, for any model.
//!
//! - `fields.rs`: displacements, strains and stresses on a polar grid of the true eye shape.
//! - `release_rate/`: the energy release rate G(t) at the detachment points (point and domain probes).
//! - `traction.rs`: the normal and shear traction the gel applies to the retina along the wall.
//! - `disc.rs`: the validation disc's torsional modes and wall shear (against a closed form).

pub mod disc;
pub mod fields;
pub mod release_rate;
pub mod traction;
