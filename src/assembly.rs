//! Mass, stiffness and load of a set of trial functions on the true domain (Eqs. 2.13–2.15,
//! 4.22–4.23, 4.30d), by tensor Gauss–Legendre quadrature in (r, φ*) over each region.
//!
//! Strain energy (twice U): ∫ eᵀ D e dA with e = (ε_rr, ε_φφ, γ) and D the plane-strain law in S1,
//! the shear-only law (2.5) in S2. Kinetic energy (twice T at unit ω): ∫ ρ (u_a u_b + v_a v_b) dA.
//! Load: ∫ ρ f·w dA, so that the modal force is −P ü_o (Eq. 3.24d, 4.30d).

use nalgebra::{DMatrix, DVector};

use crate::error::Result;
use crate::geometry::{Eye, QuadratureOrder, Region, angular_rule, radial_rule};
use crate::params::Material;
use crate::trial::{Angular, Component, Trial, TrialValue, density, elastic_stress, strains};

/// Assembled matrices of a trial set.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrices {
    /// Strain-energy matrix of S1 (K1), so K = K1 + K2.
    pub stiffness_attached: DMatrix<f64>,
    /// Strain-energy matrix of S2 (K2).
    pub stiffness_detached: DMatrix<f64>,
    /// Mass matrix M.
    pub mass: DMatrix<f64>,
    /// Load vector P_a = ∫ρ f·w_a dA.
    pub load: DVector<f64>,
}

impl Matrices {
    /// K = K1 + K2.
    pub fn stiffness(&self) -> DMatrix<f64> {
        &self.stiffness_attached + &self.stiffness_detached
    }
}

/// Strain vector (ε_rr, ε_φφ, γ) of one trial at radius r.
fn trial_strain(component: Component, r: f64, w: &TrialValue) -> [f64; 3] {
    let zero = TrialValue::default();
    match component {
        Component::Radial => strains(r, w, &zero),
        Component::Circumferential => strains(r, &zero, w),
    }
}

/// Assembles K1, K2, M and P for `trials` (scaled by their `scale`) with quadrature `order`.
pub fn assemble(eye: &Eye, material: &Material, trials: &[Trial], order: QuadratureOrder) -> Result<Matrices> {
    let count = trials.len();
    let mut stiffness = [DMatrix::<f64>::zeros(count, count), DMatrix::<f64>::zeros(count, count)];
    let mut mass = DMatrix::<f64>::zeros(count, count);
    let mut load = DVector::<f64>::zeros(count);
    let angular = angular_rule(order.angular);
    let mut values = vec![TrialValue::default(); count];
    let mut strain = vec![[0.0; 3]; count];
    let mut stress = vec![[0.0; 3]; count];
    for (slot, region) in [Region::Attached, Region::Detached].into_iter().enumerate() {
        let rho = density(material, region);
        for (r, wr) in radial_rule(eye, region, order.radial) {
            let scale = eye.angle_scale(r);
            let radial: Vec<_> = trials.iter().map(|t| t.radial.eval(eye, r, region)).collect::<Result<_>>()?;
            for &(mapped_angle, wa) in &angular {
                let weight = wr * wa * r / scale.s;
                let phi = mapped_angle / scale.s;
                let (f_r, f_phi) = eye.loading_direction(r, phi);
                for (k, trial) in trials.iter().enumerate() {
                    let w = TrialValue::combine(radial[k], Angular { n: trial.n }.eval(mapped_angle), scale, mapped_angle)
                        .scaled(trial.scale);
                    values[k] = w;
                    strain[k] = trial_strain(trial.component, r, &w);
                    stress[k] = elastic_stress(material, region, strain[k]);
                    let f = match trial.component {
                        Component::Radial => f_r,
                        Component::Circumferential => f_phi,
                    };
                    load[k] += weight * rho * f * w.value;
                }
                let k_region = &mut stiffness[slot];
                for a in 0..count {
                    for b in a..count {
                        let e = strain[a][0] * stress[b][0] + strain[a][1] * stress[b][1] + strain[a][2] * stress[b][2];
                        k_region[(a, b)] += weight * e;
                        if trials[a].component == trials[b].component {
                            mass[(a, b)] += weight * rho * values[a].value * values[b].value;
                        }
                    }
                }
            }
        }
    }
    for matrix in stiffness.iter_mut().chain(std::iter::once(&mut mass)) {
        matrix.fill_lower_triangle_with_upper_triangle();
    }
    let [stiffness_attached, stiffness_detached] = stiffness;
    Ok(Matrices { stiffness_attached, stiffness_detached, mass, load })
}

/// Rescales every trial to unit mass (M_aa = 1) and the matrices with it.
pub fn normalise(trials: &mut [Trial], matrices: &mut Matrices) {
    let factors: Vec<f64> = (0..trials.len()).map(|a| 1.0 / matrices.mass[(a, a)].sqrt()).collect();
    for (trial, f) in trials.iter_mut().zip(&factors) {
        trial.scale *= f;
    }
    for matrix in [&mut matrices.stiffness_attached, &mut matrices.stiffness_detached, &mut matrices.mass] {
        for a in 0..factors.len() {
            for b in 0..factors.len() {
                matrix[(a, b)] *= factors[a] * factors[b];
            }
        }
    }
    for (a, f) in factors.iter().enumerate() {
        matrices.load[a] *= f;
    }
}
