//! The modal basis both models produce, and the modal response to a saccade (Eqs. 3.22–3.28, 4.28–4.35).

use std::sync::{Arc, OnceLock};

use nalgebra::DMatrix;
use serde::Serialize;

use crate::error::{Result, VitreousError};
use crate::physics::geometry::{Eye, Region};
use crate::numerics::oscillator::{Oscillator, PULSE_TERMS, PolynomialPulse, RelaxingOscillator, RelaxingState, State};
use crate::numerics::pulsed::{CoupledOscillators, Sampler};
use crate::params::{DomainSupport, Material, ModelKind};
use crate::physics::saccade::FrameMotion;
use crate::physics::continuum::{Component, Strain, TrialValue, strains, stress, viscous_factor};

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
    /// C = ∫ρ g_c·U dA of the centripetal load (`Eye::centripetal_at`); its modal force is
    /// +C d0ψ̇². Zero unless the load keeps the centripetal term.
    #[serde(skip_serializing_if = "is_zero")]
    pub centripetal_participation: f64,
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
    /// Not an eigenmode but the static correction of the modes a finite-element basis leaves
    /// out (fe/eigen.rs): one more Ritz vector, orthogonal to the modes.
    pub static_correction: bool,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

/// Where a shape is evaluated: radius, mapped angle φ* and the side of C4 (both matter only on it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Location {
    pub r: f64,
    pub mapped_angle: f64,
    pub region: Region,
}

/// A quadrature point of the virtual detachment extension (the domain form of the energy
/// release rate, outputs/release_rate/domain.rs): position, weight (area element included), the extension field θ
/// = ∂X/∂Rd (Cartesian) and its gradient ∇θ[i][j] = ∂θ_i/∂x_j, and the frame turn α with its
/// Cartesian gradient: how much faster than the polar frame about O the carried displacement
/// turns per unit extension (zero but near a slipping wall, where it turns with the wall's
/// normal; docs/MODEL.md, "The slip wall").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtensionPoint {
    pub at: Location,
    pub weight: f64,
    pub theta: [f64; 2],
    pub grad_theta: [[f64; 2]; 2],
    pub frame_turn: f64,
    pub grad_frame_turn: [f64; 2],
}

/// Which part of the section the points of a virtual extension ([`ShapeSpace::extension`]) cover.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coverage {
    /// The whole section.
    Whole,
    /// Only the half section φ ≥ 0 (the finite elements' half mesh). The other half is their
    /// mirror image, where the product of two fields of one symmetry family (v even, or v odd,
    /// in φ) takes the same value and of two families the opposite: a form's integral over the
    /// section is twice the half's for a pair of one family and zero otherwise.
    Half,
}

/// A fixed set of locations prepared for repeated evaluation (a field grid): each call combines
/// the shapes with new coefficients.
pub trait EvaluationPlan: std::fmt::Debug + Send + Sync {
    /// Calls `visit(k, displacement, viscous)` for every location k in order, with the fields whose
    /// coefficients over the basis's shape functions are `displacement` and `viscous`.
    fn for_each(&self, displacement: &[f64], viscous: &[f64], visit: &mut dyn FnMut(usize, &Displacement, &Displacement));
}

/// The functions mode shapes are built from: separable trials (the seed's models) or finite
/// elements. A mode's `coefficients` are over these functions.
pub trait ShapeSpace: std::fmt::Debug + Send + Sync {
    /// Number of coefficients a shape has.
    fn dimension(&self) -> usize;
    /// Whether shapes have a radial component u.
    fn has_radial(&self) -> bool;
    /// Whether shapes have second derivatives (the constraint force λ needs w_rφ).
    fn has_second_derivatives(&self) -> bool;
    /// The displacement of each coefficient vector of `vectors` at each location: result[location][vector].
    fn evaluate(&self, locations: &[Location], vectors: &[&[f64]]) -> Result<Vec<Vec<Displacement>>>;
    /// `locations` prepared for repeated evaluation.
    fn plan(&self, locations: &[Location]) -> Result<Box<dyn EvaluationPlan>>;
    /// The quadrature of the virtual detachment extension θ over its `support`: calls
    /// `visit(point, displacements)` with the displacement of each coefficient vector of
    /// `vectors` at each of its points, one point at a time (a fine mesh has 10⁵ points: kept
    /// together, their displacements were the peak memory of a basis).
    fn extension(&self, vectors: &[&[f64]], support: DomainSupport, visit: &mut dyn FnMut(&ExtensionPoint, &[Displacement])) -> Result<Coverage>;
    /// The separable trials' labels, in order (empty for finite elements).
    fn trial_labels(&self) -> Vec<TrialLabel>;
    /// The coefficients a mode of one symmetry family (`symmetric`: v even in φ) can have other
    /// than zero: its family's block where the space holds several (finite elements, both
    /// families), else all.
    fn family_block(&self, _symmetric: bool) -> std::ops::Range<usize> {
        0..self.dimension()
    }
}

/// Which trial function a coefficient multiplies: its component and orders (n, j).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TrialLabel {
    pub component: Component,
    pub n: usize,
    pub j: usize,
}

/// A mode's damping ratio ζ = (μ1 k̃1 + μ2 k̃2)/(2ω) from its stiffness shares in S1 and S2 (the
/// viscous stress μ × the elastic law of the strain rate, Eq. 2.29).
pub fn damping_ratio(material: &Material, stiffness_attached: f64, stiffness_detached: f64, omega: f64) -> f64 {
    (material.mu1 * stiffness_attached + material.mu2 * stiffness_detached) / (2.0 * omega)
}

/// Decades of decay after the saccade that a response is followed for ([`ModalResponse::window`]).
pub const SETTLING_DECADES: f64 = 6.0;

/// Modes and the shape functions they are built from. Downstream code cannot tell which model
/// made it.
#[derive(Debug, Clone)]
pub struct ModalBasis {
    pub model: ModelKind,
    pub eye: Eye,
    pub material: Material,
    pub shapes: Arc<dyn ShapeSpace>,
    /// Ascending in ω.
    pub modes: Vec<Mode>,
    /// Dimension of the zero-energy kernel removed from the modes (finite elements with a
    /// shear-only detached region; 0 otherwise).
    pub kernel_dimension: usize,
    /// k̃2 between modes, ΦᵀK2Φ (its diagonal the modes' `stiffness_detached`), where the basis
    /// has it: a damping of S2 other than S1's couples the modes through it ([`ModalResponse`]).
    /// The constrained model's separable modes have none (its matrices are diagonal by construction).
    pub detached_coupling: Option<DMatrix<f64>>,
}

impl ModalBasis {
    /// The basis's self-check: every mode has a finite ω > 0, a finite ζ ≥ 0 and finite
    /// participation, stiffness shares and coefficients. A mode that fails makes the basis an
    /// error (a NaN mode would otherwise silently zero the whole response).
    pub fn checked(self) -> Result<Self> {
        for (k, m) in self.modes.iter().enumerate() {
            let numbers = [m.omega, m.zeta, m.participation, m.centripetal_participation, m.stiffness_attached, m.stiffness_detached, m.rayleigh_quotient];
            if !(m.omega > 0.0 && m.zeta >= 0.0 && numbers.iter().chain(&m.coefficients).all(|x| x.is_finite())) {
                return Err(VitreousError::NonConvergence(format!(
                    "the {} basis fails its self-check: mode {} (n = {}, j = {}) has ω = {:e}, ζ = {:e}, participation {:e}; try fewer basis functions or a ν further from 0.5",
                    self.model.name(),
                    k + 1,
                    m.dominant.n,
                    m.dominant.j,
                    m.omega,
                    m.zeta,
                    m.participation
                )));
            }
        }
        Ok(self)
    }
}

/// A uniform change of the material that keeps every mode shape: both regions' moduli by `moduli`
/// a and their density by `density` b. The stiffness is aK and the mass bM, so a mode keeps its
/// direction, with ω² × a/b and, at unit modal mass, its coefficients × 1/√b.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rescaling {
    pub moduli: f64,
    pub density: f64,
}

impl Rescaling {
    /// No change.
    pub const NONE: Self = Self { moduli: 1.0, density: 1.0 };

    /// The factor of ω², of a mode's stiffness and of every form quadratic in the modes and
    /// linear in the moduli (a/b).
    pub fn stiffness(&self) -> f64 {
        self.moduli / self.density
    }

    /// The factor of a mode's coefficients (1/√b).
    pub fn amplitude(&self) -> f64 {
        1.0 / self.density.sqrt()
    }

    /// The factor of a mode's participation and of every form linear in the modes and the density (√b).
    pub fn load(&self) -> f64 {
        self.density.sqrt()
    }
}

impl ModalBasis {
    /// This basis under `by` (`material` the new one): shapes kept; ω, stiffness shares, Rayleigh
    /// quotient, coefficients and participations rescaled ([`Rescaling`]); ζ from the new material's
    /// damping. Exact for shape spaces that do not depend on the material (finite elements:
    /// [`crate::app::inputs::Inputs::basis_inputs`]), the static correction included (its load and
    /// the modes it is made orthogonal to scale alike).
    pub fn rescaled(&self, by: Rescaling, material: Material) -> Self {
        let mut basis = Self { material, ..self.clone() };
        if let Some(k2) = &mut basis.detached_coupling {
            *k2 *= by.stiffness();
        }
        for mode in &mut basis.modes {
            mode.omega *= by.stiffness().sqrt();
            mode.stiffness_attached *= by.stiffness();
            mode.stiffness_detached *= by.stiffness();
            mode.rayleigh_quotient *= by.stiffness();
            mode.participation *= by.load();
            mode.centripetal_participation *= by.load();
            mode.coefficients.iter_mut().for_each(|c| *c *= by.amplitude());
            mode.zeta = damping_ratio(&material, mode.stiffness_attached, mode.stiffness_detached, mode.omega);
        }
        basis
    }
}

/// Displacement (u, v) of a shape and its derivatives at one point, with the corrections that
/// turn its trace and shear strain into the measures its law reads (zero for separable trials;
/// the projections onto discontinuous P1 for finite elements).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Displacement {
    pub u: TrialValue,
    pub v: TrialValue,
    /// [Π tr ε − tr ε, Π γ − γ].
    pub projection: [f64; 2],
}

impl Displacement {
    /// self + factor·other.
    pub fn add_scaled(&mut self, other: &Self, factor: f64) {
        self.u.add_scaled(&other.u, factor);
        self.v.add_scaled(&other.v, factor);
        self.projection[0] += factor * other.projection[0];
        self.projection[1] += factor * other.projection[1];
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

    /// The strain measures its law reads at radius r.
    pub fn strain(&self, r: f64) -> Strain {
        let plain = Strain::plain(self.strains(r));
        Strain { trace: plain.trace + self.projection[0], shear: plain.shear + self.projection[1], ..plain }
    }
}

/// Total stress of displacement `d` with viscous field `viscous` (the modes' viscous coordinates,
/// [`ModeState`]): the elastic law of ε(d) + κ ε(viscous) in `region` (Kelvin–Voigt: ε + μ ε̇, Eqs.
/// 2.3–2.6 with c = μE, Eq. 2.29; IOP excluded).
pub fn total_stress(material: &Material, region: Region, r: f64, d: &Displacement, viscous: &Displacement) -> [f64; 3] {
    stress(material, region, &d.strain(r).add_scaled(&viscous.strain(r), viscous_factor(material, region)))
}

impl ModalBasis {
    /// Every mode's displacement at (r, φ*) on side `region`.
    pub fn mode_displacements(&self, r: f64, mapped_angle: f64, region: Region) -> Result<Vec<Displacement>> {
        Ok(self.evaluate_modes(&[Location { r, mapped_angle, region }])?.remove(0))
    }

    /// Every mode's displacement at each location: result[location][mode].
    pub fn evaluate_modes(&self, locations: &[Location]) -> Result<Vec<Vec<Displacement>>> {
        let vectors: Vec<&[f64]> = self.modes.iter().map(|m| m.coefficients.as_slice()).collect();
        self.shapes.evaluate(locations, &vectors)
    }
}

/// Each mode's (P, C), with the participations that are rounding noise only (below 1e-12 of the
/// largest of their kind: the family a load cannot move, zero by its mirror symmetry) set to 0,
/// so that downstream sums skip the modes at rest.
pub fn driven_modes(basis: &ModalBasis) -> Vec<(f64, f64)> {
    let largest = |of: fn(&Mode) -> f64| basis.modes.iter().fold(0.0_f64, |m, mode| m.max(of(mode).abs()));
    let (p_max, c_max) = (largest(|m| m.participation), largest(|m| m.centripetal_participation));
    let kept = |x: f64, max: f64| if x.abs() > 1e-12 * max { x } else { 0.0 };
    basis.modes.iter().map(|m| (kept(m.participation, p_max), kept(m.centripetal_participation, c_max))).collect()
}

/// A mode's state in a response: η, η̇ and the coordinate w of its viscous stress. The mode's
/// total stress is the elastic law of (η + κw) q, κ the region's [`viscous_factor`]: Kelvin–Voigt
/// w = η̇ (κ = μ); a standard linear solid w = h − η (κ = g1), so η + κw = g∞η + g1h.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ModeState {
    pub displacement: f64,
    pub velocity: f64,
    pub viscous: f64,
}

impl From<State> for ModeState {
    fn from(s: State) -> Self {
        Self { displacement: s.displacement, velocity: s.velocity, viscous: s.velocity }
    }
}

impl From<RelaxingState> for ModeState {
    fn from(s: RelaxingState) -> Self {
        Self { displacement: s.displacement, velocity: s.velocity, viscous: s.relaxation - s.displacement }
    }
}

/// How one mode moves: the Kelvin–Voigt oscillator (the seed's) or a standard linear solid's,
/// with its pulsed system prepared for single instants (a maximum's refinement asks for dozens).
#[derive(Debug, Clone, PartialEq)]
enum Dynamics {
    KelvinVoigt(Oscillator, State),
    Relaxing(RelaxingOscillator, RelaxingState, Box<Sampler>),
}

/// The free response's transition over one step of either law.
enum Step {
    KelvinVoigt(crate::numerics::oscillator::Transition),
    Relaxing(crate::numerics::oscillator::RelaxingTransition),
}

impl Dynamics {
    /// The mode's law with its state at the end of the saccade (cached: most samples of a
    /// response lie after it).
    fn new(basis: &ModalBasis, mode: &Mode, pulse: &PolynomialPulse) -> Self {
        match basis.material.relaxation {
            None => {
                let o = Oscillator { omega: mode.omega, zeta: mode.zeta };
                Self::KelvinVoigt(o, o.response(pulse, pulse.duration))
            }
            Some(law) => {
                let o = RelaxingOscillator { omega: mode.omega, long_term_ratio: law.long_term_ratio, relaxation_time: law.time };
                let sampler = Sampler::new(o.driven(pulse));
                let end = RelaxingOscillator::state(&sampler.at(pulse.duration));
                Self::Relaxing(o, end, Box::new(sampler))
            }
        }
    }

    fn forced(&self, pulse: &PolynomialPulse, t: f64) -> Full {
        match self {
            Self::KelvinVoigt(o, _) => Full::KelvinVoigt(o.response(pulse, t)),
            Self::Relaxing(_, _, sampler) => Full::Relaxing(RelaxingOscillator::state(&sampler.at(t))),
        }
    }

    /// The states at `times` inside the saccade (stepped where the law has no closed form).
    fn forced_along(&self, pulse: &PolynomialPulse, times: &[f64]) -> Vec<Full> {
        match self {
            Self::KelvinVoigt(o, _) => times.iter().map(|&t| Full::KelvinVoigt(o.response(pulse, t))).collect(),
            Self::Relaxing(_, _, sampler) => sampler.along(times).iter().map(|y| Full::Relaxing(RelaxingOscillator::state(y))).collect(),
        }
    }

    /// The state a time `after` ≥ 0 past the end of the saccade.
    fn decayed(&self, after: f64) -> Full {
        match self {
            Self::KelvinVoigt(o, end) => Full::KelvinVoigt(o.free(*end, after)),
            Self::Relaxing(o, end, _) => Full::Relaxing(o.free(*end, after)),
        }
    }

    fn step(&self, h: f64) -> Step {
        match self {
            Self::KelvinVoigt(o, _) => Step::KelvinVoigt(o.transition(h)),
            Self::Relaxing(o, ..) => Step::Relaxing(o.transition(h)),
        }
    }

    fn slowest_decay_rate(&self) -> f64 {
        match self {
            Self::KelvinVoigt(o, _) => o.slowest_decay_rate(),
            Self::Relaxing(o, ..) => o.slowest_decay_rate(),
        }
    }
}

impl Step {
    /// The state one step on from `from`, which must be of the same law.
    fn apply(&self, from: &Full) -> Full {
        match (self, from) {
            (Self::KelvinVoigt(phi), Full::KelvinVoigt(s)) => Full::KelvinVoigt(phi.apply(*s)),
            (Self::Relaxing(phi), Full::Relaxing(s)) => Full::Relaxing(phi.apply(*s)),
            _ => unreachable!("a step applies to a state of its own law"),
        }
    }
}

/// A state of either law as its oscillator keeps it (a grid is stepped on these).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Full {
    KelvinVoigt(State),
    Relaxing(RelaxingState),
}

impl From<Full> for ModeState {
    fn from(s: Full) -> Self {
        match s {
            Full::KelvinVoigt(s) => s.into(),
            Full::Relaxing(s) => s.into(),
        }
    }
}

/// How the modes move: each on its own (the seed's diagonal damping ζ of Eq. 3.27a, exact when
/// the damping is proportional to the stiffness — both regions one μ — and for the standard linear
/// solid, which relaxes the whole law alike), or together when S2 is damped otherwise than S1.
#[derive(Debug, Clone, PartialEq)]
enum Motion {
    Uncoupled(Vec<Dynamics>),
    /// One coupled system per symmetry family the saccade drives (the families do not couple:
    /// their fields are of opposite parity in φ); the modes of the others stay at rest.
    Coupled(Vec<CoupledFamily>),
}

/// The modes `members` of one family as one system, its states (η, η̇) of the members in order.
#[derive(Debug, Clone, PartialEq)]
struct CoupledFamily {
    sampler: Sampler,
    members: Vec<usize>,
    slowest_decay_rate: f64,
}

impl Motion {
    /// Each driven family's coupled system: η̈ + D η̇ + Ω² η = g, D = μ1 K̃1 + μ2 K̃2 with
    /// K̃1 = Ω² − K̃2 (Eq. 2.29 in the modes: μ × each region's stiffness between two modes).
    fn coupled(basis: &ModalBasis, detached: &DMatrix<f64>, pulses: &[PolynomialPulse]) -> Self {
        let (mu1, mu2) = (basis.material.mu1, basis.material.mu2);
        let families = [true, false].into_iter().filter(|&family| basis.modes.iter().zip(pulses).any(|(m, p)| m.symmetric == family && !p.is_zero()));
        Self::Coupled(
            families
                .map(|family| {
                    let members: Vec<usize> = (0..basis.modes.len()).filter(|&k| basis.modes[k].symmetric == family).collect();
                    let omega: Vec<f64> = members.iter().map(|&k| basis.modes[k].omega).collect();
                    let damping = DMatrix::from_fn(members.len(), members.len(), |a, b| {
                        let proportional = if a == b { mu1 * omega[a] * omega[a] } else { 0.0 };
                        proportional + (mu2 - mu1) * detached[(members[a], members[b])]
                    });
                    let oscillators = CoupledOscillators { omega, damping };
                    let member_pulses: Vec<PolynomialPulse> = members.iter().map(|&k| pulses[k]).collect();
                    CoupledFamily { sampler: Sampler::new(oscillators.driven(&member_pulses)), slowest_decay_rate: oscillators.slowest_decay_rate(), members }
                })
                .collect(),
        )
    }
}

/// Instants of a response's shared window grid ([`ModalResponse::along_window`]): G(t) samples
/// it, the response's report too, and the page's traction profile every third instant of it.
pub const WINDOW_SAMPLES: usize = 400;

/// The modal response η(t) of a basis to one saccade.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalResponse {
    pub frame: FrameMotion,
    motion: Motion,
    pulses: Vec<PolynomialPulse>,
    /// The states on `window(WINDOW_SAMPLES)`, computed at the first ask.
    shared: OnceLock<Arc<WindowStates>>,
}

/// Instants and every mode's state at each (`states[k][mode]`).
#[derive(Debug, Clone, PartialEq)]
pub struct WindowStates {
    pub time: Vec<f64>,
    pub states: Vec<Vec<ModeState>>,
}

impl ModalResponse {
    /// η̈ + 2ζω η̇ + ω² η = −P ü_o(t) + C d0ψ̇²(t) for every mode (Eq. 3.23 with m̃ = 1; C ≠ 0
    /// only under the centripetal load), or the standard linear solid's modal law
    /// ([`RelaxingOscillator`]) with the same load when the material has one; with S2 damped
    /// otherwise than S1 (μ2 ≠ μ1) the modes' damping couples them, η̈ + D η̇ + Ω² η = the same
    /// loads ([`Motion::coupled`]), where the basis has the modes' stiffness between them.
    pub fn new(basis: &ModalBasis, frame: FrameMotion) -> Self {
        let pulses: Vec<PolynomialPulse> = driven_modes(basis)
            .into_iter()
            .map(|(p, c)| {
                let mut q = [0.0; PULSE_TERMS];
                for (k, a) in frame.acceleration.iter().enumerate() {
                    q[k] -= p * a;
                }
                for (k, w) in frame.centripetal.iter().enumerate() {
                    q[k] += c * w;
                }
                PolynomialPulse::new(&q, frame.duration)
            })
            .collect();
        let m = &basis.material;
        let motion = match &basis.detached_coupling {
            Some(detached) if m.relaxation.is_none() && m.mu1 != m.mu2 => Motion::coupled(basis, detached, &pulses),
            _ => Motion::Uncoupled(basis.modes.iter().zip(&pulses).map(|(mode, pulse)| Dynamics::new(basis, mode, pulse)).collect()),
        };
        Self { frame, motion, pulses, shared: OnceLock::new() }
    }

    /// Every mode's state from each coupled family's (η, η̇) of its members (Kelvin–Voigt: w = η̇).
    fn family_states<'a>(&self, families: impl Iterator<Item = (&'a CoupledFamily, Vec<f64>)>) -> Vec<ModeState> {
        let mut out = vec![ModeState::default(); self.pulses.len()];
        for (family, y) in families {
            let count = family.members.len();
            for (a, &k) in family.members.iter().enumerate() {
                out[k] = ModeState { displacement: y[a], velocity: y[count + a], viscous: y[count + a] };
            }
        }
        out
    }

    /// The state of every mode at nondimensional time t.
    pub fn states(&self, t: f64) -> Vec<ModeState> {
        let after = t - self.frame.duration;
        match &self.motion {
            Motion::Coupled(families) => self.family_states(families.iter().map(|f| (f, f.sampler.at(t)))),
            Motion::Uncoupled(dynamics) => dynamics
                .iter()
                .zip(&self.pulses)
                .map(|(d, p)| {
                    if p.is_zero() {
                        ModeState::default()
                    } else if after > 0.0 {
                        d.decayed(after).into()
                    } else {
                        d.forced(p, t).into()
                    }
                })
                .collect(),
        }
    }

    /// The state of every mode at each of `times`: result[k][mode]. After the saccade, steps equal
    /// to the previous one reuse its transition matrix (the free response is a semigroup,
    /// Φ(τ + h) = Φ(h) Φ(τ)), so a uniform grid costs a matrix product per mode and sample instead
    /// of exponentials; inside it the standard linear solid's forced system (and the coupled modes')
    /// is stepped alike. tests/energy.rs and tests/relaxation.rs check it against [`Self::states`]
    /// at every sample.
    pub fn states_along(&self, times: &[f64]) -> Vec<Vec<ModeState>> {
        let dynamics = match &self.motion {
            Motion::Coupled(families) => {
                let along: Vec<Vec<Vec<f64>>> = families.iter().map(|f| f.sampler.along(times)).collect();
                return (0..times.len()).map(|k| self.family_states(families.iter().zip(&along).map(|(f, a)| (f, a[k].clone())))).collect();
            }
            Motion::Uncoupled(dynamics) => dynamics,
        };
        let mut out: Vec<Vec<ModeState>> = times.iter().map(|_| Vec::with_capacity(dynamics.len())).collect();
        let duration = self.frame.duration;
        for (d, p) in dynamics.iter().zip(&self.pulses) {
            if p.is_zero() {
                out.iter_mut().for_each(|row| row.push(ModeState::default()));
                continue;
            }
            let inside: Vec<f64> = times.iter().copied().filter(|&t| t <= duration).collect();
            let mut forced = d.forced_along(p, &inside).into_iter();
            let mut previous: Option<(f64, Full)> = None;
            let mut step: Option<(f64, Step)> = None;
            for (k, &t) in times.iter().enumerate() {
                let state = match previous {
                    Some((t0, s0)) if t0 > duration && t > t0 => {
                        let h = t - t0;
                        if !matches!(step, Some((h0, _)) if (h - h0).abs() <= 1e-12 * h0) {
                            step = Some((h, d.step(h)));
                        }
                        step.as_ref().expect("set above").1.apply(&s0)
                    }
                    _ if t > duration => d.decayed(t - duration),
                    _ => forced.next().expect("one forced state per instant inside the saccade"),
                };
                out[k].push(state.into());
                previous = Some((t, state));
            }
        }
        out
    }

    /// `samples` evenly spaced instants over the window ([`Self::window`]) and the states at each.
    /// G(t), the response's report and a traction profile follow one response over the same
    /// window: where `samples` − 1 divides `WINDOW_SAMPLES` − 1 the instants are every k-th of
    /// one shared grid, computed once (the same instants to rounding; each grid of its own
    /// would march the coupled modes' systems again).
    pub fn along_window(&self, samples: usize) -> Arc<WindowStates> {
        let samples = samples.max(2);
        let shared = || {
            self.shared
                .get_or_init(|| {
                    let time = self.window(WINDOW_SAMPLES);
                    Arc::new(WindowStates { states: self.states_along(&time), time })
                })
                .clone()
        };
        if samples == WINDOW_SAMPLES {
            return shared();
        }
        if (WINDOW_SAMPLES - 1).is_multiple_of(samples - 1) {
            let (grid, every) = (shared(), (WINDOW_SAMPLES - 1) / (samples - 1));
            let pick = |k: usize| k * every;
            return Arc::new(WindowStates { time: (0..samples).map(|k| grid.time[pick(k)]).collect(), states: (0..samples).map(|k| grid.states[pick(k)].clone()).collect() });
        }
        let time = self.window(samples);
        Arc::new(WindowStates { states: self.states_along(&time), time })
    }

    /// `samples` evenly spaced instants (at least 2) over the saccade and the decay after it, up to
    /// the settling time of [`SETTLING_DECADES`]: the window that G(t), the response and the
    /// tractions are followed over.
    pub fn window(&self, samples: usize) -> Vec<f64> {
        let end = self.settling_time(SETTLING_DECADES);
        let samples = samples.max(2);
        (0..samples).map(|k| end * k as f64 / (samples - 1) as f64).collect()
    }

    /// Time after which every excited mode has decayed by e^{−decades·ln 10} from its state at ts.
    pub fn settling_time(&self, decades: f64) -> f64 {
        let slowest = match &self.motion {
            Motion::Coupled(families) => families.iter().map(|f| f.slowest_decay_rate).fold(f64::INFINITY, f64::min),
            Motion::Uncoupled(dynamics) => dynamics.iter().zip(&self.pulses).filter(|(_, p)| !p.is_zero()).map(|(d, _)| d.slowest_decay_rate()).fold(f64::INFINITY, f64::min),
        };
        let decay = if slowest.is_finite() && slowest > 0.0 { decades * std::f64::consts::LN_10 / slowest } else { 0.0 };
        // An undamped or very lightly damped response never settles; cap the window at 20 durations.
        self.frame.duration + decay.min(20.0 * self.frame.duration)
    }
}
