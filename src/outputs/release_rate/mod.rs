//! Detachment (§2.5, §3.3.6, §4.2.5): the energy release rate G(t) at the detachment points and
//! its maximum over a saccade, by either probe.
//!
//! - `point.rs`: the seed's formula (2.38) from values at a and b (does not converge: the
//!   stresses at a are singular).
//! - `domain.rs`: −dΠ/da as a domain integral over a virtual extension θ (converges).

use serde::Serialize;

use crate::error::{Result, VitreousError};
use crate::modal::{ModalBasis, ModeState, Rescaling};
use crate::params::{DomainSupport, ReleaseRate};
use crate::physics::saccade::FrameMotion;

pub mod domain;
pub mod point;

pub use domain::DomainProbe;
pub use point::{EnergyRelease, EnergyReleaseProbe};

/// How G(t) is evaluated for a basis (the input `release_rate`).
#[derive(Debug, Clone)]
pub enum ReleaseRateProbe {
    Point(EnergyReleaseProbe),
    Domain(DomainProbe),
}

impl ReleaseRateProbe {
    /// `support` is read by the domain probe only.
    pub fn new(basis: &ModalBasis, kind: ReleaseRate, support: DomainSupport) -> Result<Self> {
        Ok(match kind {
            ReleaseRate::Point => Self::Point(EnergyReleaseProbe::new(basis)?),
            ReleaseRate::Domain => Self::Domain(DomainProbe::new(basis, support)?),
        })
    }

    /// The probe of this basis rescaled ([`crate::modal::ModalBasis::rescaled`]).
    pub fn rescaled(&self, by: Rescaling) -> Self {
        match self {
            Self::Point(p) => Self::Point(p.rescaled(by)),
            Self::Domain(p) => Self::Domain(p.rescaled(by)),
        }
    }

    /// G at time t.
    pub fn evaluate(&self, basis: &ModalBasis, states: &[ModeState], frame: &FrameMotion, t: f64) -> f64 {
        match self {
            Self::Point(p) => p.evaluate(basis, states, frame, t).total,
            Self::Domain(p) => p.evaluate(basis, states, frame, t),
        }
    }
}

/// A sampled curve G(t) and its refined maximum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnergyReleaseCurve {
    /// Nondimensional times.
    pub time: Vec<f64>,
    /// Nondimensional G.
    pub g: Vec<f64>,
    pub g_max: f64,
    pub time_of_max: f64,
}

/// Samples G on [0, t_end] and refines the maximum by golden-section search around the best sample.
pub fn energy_release_curve(
    basis: &ModalBasis,
    probe: &ReleaseRateProbe,
    response: &crate::modal::ModalResponse,
    samples: usize,
) -> Result<EnergyReleaseCurve> {
    let g_at = |t: f64| probe.evaluate(basis, &response.states(t), &response.frame, t);
    let samples = samples.max(16);
    let along = response.along_window(samples);
    let time = along.time.clone();
    let t_end = time[samples - 1];
    let g: Vec<f64> = time.iter().zip(&along.states).map(|(&t, states)| probe.evaluate(basis, states, &response.frame, t)).collect();
    if g.iter().any(|v| !v.is_finite()) {
        return Err(VitreousError::NonConvergence("the energy release rate is not finite".into()));
    }
    // To 1e-9 of the window in t: G_max, flat at its maximum, is then exact to rounding.
    let (time_of_max, g_max) = crate::numerics::roots::refined_maximum(g_at, &time, &g, 1e-9 * t_end);
    crate::error::ensure_finite("the energy release rate G(t)", g.iter().copied().chain([g_max]))?;
    Ok(EnergyReleaseCurve { time, g, g_max, time_of_max })
}
