//! The modal basis both models produce, and the modal response to a saccade (Eqs. 3.22–3.28, 4.28–4.35).

use serde::Serialize;

use crate::error::Result;
use crate::geometry::{Eye, Region};
use crate::oscillator::{CubicPulse, Oscillator, State, Transition};
use crate::params::{Material, ModelKind};
use crate::saccade::FrameMotion;
use crate::trial::{Angular, Component, Trial, TrialValue, damping, elastic_stress, strains};

/// The trial function that dominates a mode.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Dominant {
    pub field: Component,
    pub n: usize,
    pub j: usize,
}

/// One mode: unit modal mass m̃ = 1, so k̃ = ω² and ζ = c̃/(2ω).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// ω, nondimensional.
    pub omega: f64,
    /// ζ = c̃/(2ω m̃), c̃ = μ1 k̃1 + μ2 k̃2 (Eqs. 3.24c, 3.27a).
    pub zeta: f64,
    /// P = ∫ρ f·U dA; the modal force is −P ü_o (Eqs. 3.24d, 4.30d).
    pub participation: f64,
    /// k̃1, the attached region's share of k̃ = ω².
    pub stiffness_attached: f64,
    /// k̃2.
    pub stiffness_detached: f64,
    /// Rayleigh quotient (U + U)/(T at unit ω) of the shape on the true domain. Equals ω² for Ritz
    /// modes; exceeds it for the separable constrained modes, which are exact only on the mapped domain.
    pub rayleigh_quotient: f64,
    /// Whether the mode belongs to the family the saccade excites (v even in φ).
    pub symmetric: bool,
    pub dominant: Dominant,
    /// Coefficients over the basis's trial functions (normalised trials).
    pub coefficients: Vec<f64>,
}

/// Modes and the trial functions their shapes are built from. Downstream code cannot tell which
/// model made it.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalBasis {
    pub model: ModelKind,
    pub eye: Eye,
    pub material: Material,
    pub trials: Vec<Trial>,
    /// Ascending in ω.
    pub modes: Vec<Mode>,
}

/// Displacement (u, v) of a shape and its derivatives at one point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Displacement {
    pub u: TrialValue,
    pub v: TrialValue,
}

impl Displacement {
    /// self + factor·other.
    pub fn add_scaled(&mut self, other: &Self, factor: f64) {
        self.u.add_scaled(&other.u, factor);
        self.v.add_scaled(&other.v, factor);
    }

    /// Adds factor × a trial function of `component` to u or v.
    pub fn add_trial(&mut self, component: Component, value: &TrialValue, factor: f64) {
        match component {
            Component::Radial => self.u.add_scaled(value, factor),
            Component::Circumferential => self.v.add_scaled(value, factor),
        }
    }

    /// Strains (ε_rr, ε_φφ, γ) at radius r (Eq. 2.2).
    pub fn strains(&self, r: f64) -> [f64; 3] {
        strains(r, &self.u, &self.v)
    }
}

/// Total stress of displacement `d` moving at `rate`: the elastic law of ε + μ ε̇ in `region`
/// (Eqs. 2.3–2.6 with c = μE, Eq. 2.29; IOP excluded).
pub fn total_stress(material: &Material, region: Region, r: f64, d: &Displacement, rate: &Displacement) -> [f64; 3] {
    let (strain, strain_rate) = (d.strains(r), rate.strains(r));
    let mu = damping(material, region);
    elastic_stress(material, region, [0, 1, 2].map(|i| strain[i] + mu * strain_rate[i]))
}

impl ModalBasis {
    /// Every mode's displacement at (r, φ*) on side `region`.
    pub fn mode_displacements(&self, r: f64, mapped_angle: f64, region: Region) -> Result<Vec<Displacement>> {
        Ok(self.ring_displacements(r, &[mapped_angle], region)?.remove(0))
    }

    /// Every mode's displacement at radius r for each mapped angle (radial parts evaluated once):
    /// result[angle][mode].
    pub fn ring_displacements(&self, r: f64, mapped_angles: &[f64], region: Region) -> Result<Vec<Vec<Displacement>>> {
        let scale = self.eye.angle_scale(r);
        let radial: Vec<_> = self.trials.iter().map(|t| t.radial.eval(&self.eye, r, region)).collect::<Result<_>>()?;
        Ok(mapped_angles
            .iter()
            .map(|&angle| {
                let values: Vec<TrialValue> = self
                    .trials
                    .iter()
                    .zip(&radial)
                    .map(|(t, &rv)| TrialValue::combine(rv, Angular { n: t.n }.eval(angle), scale, angle).scaled(t.scale))
                    .collect();
                self.modes
                    .iter()
                    .map(|mode| {
                        let mut d = Displacement::default();
                        for ((trial, value), &c) in self.trials.iter().zip(&values).zip(&mode.coefficients) {
                            if c != 0.0 {
                                d.add_trial(trial.component, value, c);
                            }
                        }
                        d
                    })
                    .collect()
            })
            .collect())
    }

    /// The oscillator of each mode.
    pub fn oscillators(&self) -> Vec<Oscillator> {
        self.modes.iter().map(|m| Oscillator { omega: m.omega, zeta: m.zeta }).collect()
    }
}

/// The modal response η(t) of a basis to one saccade.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalResponse {
    pub frame: FrameMotion,
    oscillators: Vec<Oscillator>,
    pulses: Vec<CubicPulse>,
    /// Each mode's state at the end of the saccade, from which it decays freely (cached: most
    /// samples of a response lie after the saccade).
    end_states: Vec<State>,
}

impl ModalResponse {
    /// η̈ + 2ζω η̇ + ω² η = −P ü_o(t) for every mode (Eq. 3.23 with m̃ = 1).
    pub fn new(basis: &ModalBasis, frame: FrameMotion) -> Self {
        // Modes without participation (the antisymmetric family: zero by the load's mirror symmetry,
        // see assembly.rs) or with rounding noise only are left at rest, so downstream sums can skip them.
        let largest = basis.modes.iter().fold(0.0_f64, |m, mode| m.max(mode.participation.abs()));
        let pulses = basis
            .modes
            .iter()
            .map(|m| {
                let p = if m.participation.abs() > 1e-12 * largest { m.participation } else { 0.0 };
                CubicPulse { coefficients: frame.acceleration.map(|q| -p * q), duration: frame.duration }
            })
            .collect();
        let oscillators = basis.oscillators();
        let end_states = oscillators.iter().zip(&pulses).map(|(o, p)| o.response(p, frame.duration)).collect();
        Self { frame, oscillators, pulses, end_states }
    }

    /// (η, η̇) of every mode at nondimensional time t.
    pub fn states(&self, t: f64) -> Vec<State> {
        let after = t - self.frame.duration;
        self.oscillators
            .iter()
            .zip(&self.pulses)
            .zip(&self.end_states)
            .map(|((o, p), &end)| {
                if p.is_zero() {
                    State::default()
                } else if after > 0.0 {
                    o.free(end, after)
                } else {
                    o.response(p, t)
                }
            })
            .collect()
    }

    /// (η, η̇) of every mode at each of `times`: result[k][mode]. After the saccade, steps equal to
    /// the previous one reuse its transition matrix (the free response is a semigroup,
    /// Φ(τ + h) = Φ(h) Φ(τ)), so a uniform grid costs a 2 × 2 product per mode and sample instead of
    /// exponentials; tests/energy.rs checks it against [`Self::states`] at every sample.
    pub fn states_along(&self, times: &[f64]) -> Vec<Vec<State>> {
        let mut out: Vec<Vec<State>> = times.iter().map(|_| Vec::with_capacity(self.oscillators.len())).collect();
        let duration = self.frame.duration;
        for ((o, p), &end) in self.oscillators.iter().zip(&self.pulses).zip(&self.end_states) {
            let at_rest = p.is_zero();
            let mut previous: Option<(f64, State)> = None;
            let mut step: Option<(f64, Transition)> = None;
            for (k, &t) in times.iter().enumerate() {
                let state = match previous {
                    _ if at_rest => State::default(),
                    Some((t0, s0)) if t0 > duration && t > t0 => {
                        let h = t - t0;
                        let transition = match step {
                            Some((h0, phi)) if (h - h0).abs() <= 1e-12 * h0 => phi,
                            _ => {
                                let phi = o.transition(h);
                                step = Some((h, phi));
                                phi
                            }
                        };
                        transition.apply(s0)
                    }
                    _ if t > duration => o.free(end, t - duration),
                    _ => o.response(p, t),
                };
                out[k].push(state);
                previous = Some((t, state));
            }
        }
        out
    }

    /// Time after which every excited mode has decayed by e^{−decades·ln 10} from its state at ts.
    pub fn settling_time(&self, decades: f64) -> f64 {
        let slowest = self
            .oscillators
            .iter()
            .zip(&self.pulses)
            .filter(|(_, p)| !p.is_zero())
            .map(|(o, _)| o.slowest_decay_rate())
            .fold(f64::INFINITY, f64::min);
        let decay = if slowest.is_finite() && slowest > 0.0 { decades * std::f64::consts::LN_10 / slowest } else { 0.0 };
        // An undamped or very lightly damped response never settles; cap the window at 20 durations.
        self.frame.duration + decay.min(20.0 * self.frame.duration)
    }
}
