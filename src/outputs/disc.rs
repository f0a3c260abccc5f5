//! The validation disc (docs/VALIDATION.md, "Against measurements and exact solutions"): the
//! finite-element code of the eye on [`Mesh::disc`], a homogeneous Kelvin–Voigt disc held on its
//! whole wall and turned by the saccade (the rotation load), whose answers have a closed form
//! (tests/fixtures/disc/gen_disc.py): torsional modes v = J₁(j_n ρ) about the eye centre C with
//! ω_n = j_n √(G/ρ) (J₁(j_n) = 0), participations 2√π/(j_n d0), and the wall shear
//! σ_nt(t) = 2G (1 + μ ∂t) Σ Q_n(t), Q̈_n + μ j_n² Q̇_n + j_n² Q_n = ψ̈ (G = ρ = 1).

use crate::error::{Result, VitreousError};
use crate::fe::mesh::Mesh;
use crate::fe::model::fe_basis_on;
use crate::modal::{ModalBasis, ModalResponse, Mode};
use crate::numerics::roots::refined_maximum;
use crate::outputs::traction::WallTraction;
use crate::params::{DetachedLaw, LoadField, ModelKind, Problem};
use crate::physics::geometry::{Eye, Region};

/// The disc's modal basis and its two wall points, sited once: the posterior pole and 90° from it.
#[derive(Debug)]
pub struct ValidationDisc {
    pub basis: ModalBasis,
    wall: WallTraction,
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
        let basis = fe_basis_on(&problem, Mesh::disc(&eye, problem.fe.mesh_size)?)?;
        // one region: the disc has no detached cells
        let wall = WallTraction::at(&basis, vec![0.0, std::f64::consts::FRAC_PI_2], |_| Region::Attached)?;
        Ok(Self { basis, wall })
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

    /// σ_nt = t·σn at the posterior pole and 90° from it about C (n = P − C, t = ẑ × n), at each
    /// nondimensional time of `times`: `[pole, side]`.
    pub fn wall_shear(&self, response: &ModalResponse, times: &[f64]) -> Result<[Vec<f64>; 2]> {
        let instants = self.wall.evaluate(&self.basis, &response.states_along(times))?;
        Ok([0, 1].map(|k| instants.iter().map(|w| w.shear[k]).collect()))
    }

    /// The largest |σ_nt| at the pole over [0, `window`] (signed) and its time: 801 samples, then
    /// the sampled maximum refined ([`refined_maximum`], to 1e-9 of the window).
    pub fn peak_shear(&self, response: &ModalResponse, window: f64) -> Result<(f64, f64)> {
        const SAMPLES: usize = 800;
        let times: Vec<f64> = (0..=SAMPLES).map(|k| window * k as f64 / SAMPLES as f64).collect();
        let [pole, _] = self.wall_shear(response, &times)?;
        let k = (0..=SAMPLES).max_by(|&i, &j| pole[i].abs().total_cmp(&pole[j].abs())).unwrap_or(0);
        let sign = pole[k].signum();
        // (a failed evaluation inside the search reads as NaN, which never wins; the final value is checked)
        let signed = |t: f64| self.wall_shear(response, &[t]).map_or(f64::NAN, |[p, _]| sign * p[0]);
        let values: Vec<f64> = pole.iter().map(|x| sign * x).collect();
        let (time, _) = refined_maximum(signed, &times, &values, 1e-9 * window);
        let [peak, _] = self.wall_shear(response, &[time])?;
        Ok((peak[0], time))
    }
}
