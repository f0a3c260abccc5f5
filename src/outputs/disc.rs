//! The validation disc (docs/VALIDATION.md, "Against measurements and exact solutions"): the
//! finite-element code of the eye on [`Mesh::disc`], a homogeneous Kelvin–Voigt disc held on its
//! whole wall and turned by the saccade (the rotation load), whose answers have a closed form
//! (tests/fixtures/disc/gen_disc.py): torsional modes v = J₁(j_n ρ) about the eye centre C with
//! ω_n = j_n √(G/ρ) (J₁(j_n) = 0), participations 2√π/(j_n d0), and the wall shear
//! σ_nt(t) = 2G (1 + μ ∂t) Σ Q_n(t), Q̈_n + μ j_n² Q̇_n + j_n² Q_n = ψ̈ (G = ρ = 1).

use crate::error::{Result, VitreousError};
use crate::fe::mesh::Mesh;
use crate::fe::model::fe_basis_on;
use crate::modal::{Displacement, Location, ModalBasis, ModalResponse, Mode, total_stress};
use crate::params::{DetachedLaw, LoadField, ModelKind, Problem};
use crate::physics::geometry::{Eye, Region};

/// The disc's modal basis.
#[derive(Debug)]
pub struct ValidationDisc {
    pub basis: ModalBasis,
}

impl ValidationDisc {
    /// The disc for `problem`'s material (S1's), mesh size and mode count; `problem` must be the
    /// `fe` model under the rotation load (the disc is defined by them).
    pub fn new(problem: &Problem) -> Result<Self> {
        if problem.model != ModelKind::Fe {
            return Err(VitreousError::invalid("model", "the validation disc is solved with the fe model (--model fe): both displacement components about the eye centre"));
        }
        if problem.load != LoadField::Rotation {
            return Err(VitreousError::invalid("load", "the validation disc is turned by the rigid rotation of its wall (--load rotation)"));
        }
        // No detached cells: the law of S2 acts on none; `incompressible` keeps the shear-only
        // kernel (a property of S2) out of the eigensolver.
        let mut problem = problem.clone();
        problem.material.detached_law = DetachedLaw::Incompressible;
        let eye = Eye::new(problem.lens_distance, problem.detachment, problem.metric)?.with_load(LoadField::Rotation);
        Ok(Self { basis: fe_basis_on(&problem, Mesh::disc(&eye, problem.fe.mesh_size)?)? })
    }

    /// The torsional participation |P| of the mode at ω: with j = ω √(ρ/G) and the unit-mass shape
    /// J₁(jρ)/(√(πρ) |J₀(j)|), under the load direction g = ẑ × (P − C)/d0,
    /// ∫∫ ρ g·φ dA = 2πρ J₂(j)/(j d0) / (√(πρ) |J₀(j)|) = 2√(πρ)/(j d0) (J₂(j) = −J₀(j) at J₁(j) = 0).
    pub fn torsional_participation(&self, omega: f64) -> f64 {
        let (g, rho) = (self.basis.material.g1, self.basis.material.rho1);
        2.0 * (std::f64::consts::PI * rho).sqrt() / (omega * (rho / g).sqrt() * self.basis.eye.lens_distance)
    }

    /// The modes the rotation drives, ascending, without the static correction: the torsional
    /// ones, told from the others (whose participation is the mesh's asymmetry only, ≲ 1e-3 of
    /// it) by a participation of at least half the torsional one at their frequency.
    pub fn torsional_modes(&self) -> Vec<&Mode> {
        self.basis.modes.iter().filter(|m| !m.static_correction && m.participation.abs() > 0.5 * self.torsional_participation(m.omega)).collect()
    }

    /// σ_nt = t·σn on the wall at angle `psi` about C from the posterior pole (n = P − C,
    /// t = ẑ × n), at nondimensional time `t` of `response`.
    pub fn wall_shear(&self, response: &ModalResponse, psi: f64, t: f64) -> Result<f64> {
        let basis = &self.basis;
        let d0 = basis.eye.lens_distance;
        let (x, y) = (d0 + psi.cos(), psi.sin());
        // a hair inside the P2 wall
        let (r, phi) = (x.hypot(y) * (1.0 - 1e-12), y.atan2(x));
        let at = Location { r, mapped_angle: phi * basis.eye.angle_scale(r).s, region: Region::Attached };
        let shapes = basis.evaluate_modes(&[at])?.remove(0);
        let (mut d, mut rate) = (Displacement::default(), Displacement::default());
        for (shape, state) in shapes.iter().zip(response.states(t)) {
            d.add_scaled(shape, state.displacement);
            rate.add_scaled(shape, state.velocity);
        }
        let [srr, spp, srp] = total_stress(&basis.material, Region::Attached, r, &d, &rate);
        // n = (cos ψ, sin ψ) in the polar frame about O at P (angle φ)
        let (n_r, n_phi) = ((psi - phi).cos(), (psi - phi).sin());
        let traction = [srr * n_r + srp * n_phi, srp * n_r + spp * n_phi];
        let shear = -traction[0] * n_phi + traction[1] * n_r;
        crate::error::ensure_finite("the disc's wall shear", [shear])?;
        Ok(shear)
    }

    /// The largest |σ_nt| at the pole over [0, `window`] (signed) and its time: 800 samples, then
    /// golden-section search between the neighbours of the largest.
    pub fn peak_shear(&self, response: &ModalResponse, window: f64) -> Result<(f64, f64)> {
        const SAMPLES: usize = 800;
        let step = window / SAMPLES as f64;
        let values: Vec<f64> = (0..=SAMPLES).map(|k| self.wall_shear(response, 0.0, k as f64 * step)).collect::<Result<_>>()?;
        let k = (0..=SAMPLES).max_by(|&i, &j| values[i].abs().total_cmp(&values[j].abs())).unwrap_or(0);
        let sign = values[k].signum();
        let (mut lo, mut hi) = (k.saturating_sub(1) as f64 * step, (k + 1).min(SAMPLES) as f64 * step);
        let golden = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..60 {
            let (a, b) = (hi - golden * (hi - lo), lo + golden * (hi - lo));
            if sign * self.wall_shear(response, 0.0, a)? > sign * self.wall_shear(response, 0.0, b)? { hi = b } else { lo = a }
        }
        let time = 0.5 * (lo + hi);
        Ok((self.wall_shear(response, 0.0, time)?, time))
    }
}
