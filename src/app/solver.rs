//! One façade for the CLI and the wasm API: a validated problem with its cached modal basis, and
//! the sweeps over detachment size (threshold path, progression).

use std::sync::{Arc, Mutex};

use serde::Serialize;

use crate::seed::constrained::constrained_basis;
use crate::fe::assembly::Family;
use crate::outputs::release_rate::domain::DomainProbe;
use crate::outputs::release_rate::{EnergyReleaseCurve, ReleaseRateProbe, energy_release_curve};
use crate::outputs::traction::{WallTraction, WallTractions};
use crate::error::{Result, VitreousError};
use crate::seed::ritz::ritz_basis;
use crate::physics::geometry::{Eye, QuadratureOrder};
use crate::modal::{ModalBasis, ModalResponse, Rescaling};
use crate::params::{DetachedWall, InterfaceRadial, LoadField, Metric, ModelKind, Problem, detachment_range};
use crate::app::inputs::Inputs;
use crate::numerics::roots::{Tolerance, brent};
use crate::physics::saccade::Saccade;

/// Samples of G(t) per curve (the maximum is refined beyond the samples): the response's shared
/// window grid.
pub const CURVE_SAMPLES: usize = crate::modal::WINDOW_SAMPLES;
/// Amplitude window in which critical amplitudes are sought: the saccade law's range (§2.4).
pub const CRITICAL_AMPLITUDE_RANGE_DEG: (f64, f64) = (10.0, 50.0);
/// Most instants one traction history takes (each evaluates every wall point).
pub const MAX_TRACTION_SAMPLES: usize = 2000;
/// Most amplitudes (or detachment sizes) one threshold call takes: each costs a G(t) curve.
pub const MAX_LIST_LENGTH: usize = 400;
/// Step sizes of the progression: below 0.001 the path would take over 500 bases per call.
pub const PROGRESSION_STEP_RANGE: (f64, f64) = (1e-3, 0.2);
/// The progression step the page uses.
pub const DEFAULT_PROGRESSION_STEP: f64 = 0.01;

/// `values` if it has 1..=[`MAX_LIST_LENGTH`] entries, else an error naming `field`.
pub fn check_list_length(field: &'static str, values: &[f64]) -> Result<()> {
    check_list_count(field, values.len(), MAX_LIST_LENGTH)
}

/// Ok if a list of `length` entries has from 1 to `most`, else an error naming `field` (the wasm
/// boundary checks a JS list's length with it before copying the list).
pub fn check_list_count(field: &'static str, length: usize, most: usize) -> Result<()> {
    if length == 0 || length > most {
        let split = if most < MAX_LIST_LENGTH { "; split a longer list over several calls" } else { "" };
        return Err(VitreousError::invalid(field, format!("give from 1 to {most} values (got {length}){split}")));
    }
    Ok(())
}

/// A problem and its modal basis (which depends only on the inputs other than the amplitude).
#[derive(Debug, Clone)]
pub struct Solver {
    pub inputs: Inputs,
    pub problem: Problem,
    pub basis: ModalBasis,
    probe: ReleaseRateProbe,
    /// The last wall of [`Solver::traction`] with its point count: siting the wall points in the
    /// mesh is most of a traction profile's cost (≈ 14 ms of 15 on the fe basis), and it depends
    /// on the basis's shapes only.
    wall: Arc<Mutex<Option<Arc<WallTraction>>>>,
    last_response: LastResponse,
}

/// The last modal response with its amplitude: the page asks for G(t), a field and the tractions of
/// one amplitude in turn, and a response whose modes are coupled (a detached viscosity of its own)
/// costs exponentials. A clone starts empty (its basis may be changed).
#[derive(Debug, Default)]
struct LastResponse(Mutex<Option<(f64, Arc<ModalResponse>)>>);

impl Clone for LastResponse {
    fn clone(&self) -> Self {
        Self::default()
    }
}

/// Checks every input and every rule that ties inputs to a model (e.g. the constrained model's
/// closed-form modes need the shear-only law), and returns the nondimensional problem.
pub fn check(inputs: &Inputs) -> Result<Problem> {
    let problem = inputs.problem()?;
    // The peak velocity's admissible range depends on the amplitude: the saccade must exist.
    inputs.saccade(inputs.amplitude_deg)?;
    let law = problem.material.detached_law;
    let caps = problem.model.caps();
    if !caps.laws.contains(&law) {
        let can = ModelKind::those(|c| c.laws.contains(&law));
        return Err(VitreousError::invalid(
            "detached_law",
            format!("the {} model cannot represent the '{}' law of the detached region ({}); models that can: {}", problem.model, law, caps.law_limitation, can.join(", ")),
        ));
    }
    let wall = problem.detached_wall;
    if !caps.walls.contains(&wall) {
        let can = ModelKind::those(|c| c.walls.contains(&wall));
        let (what, why) = match wall {
            DetachedWall::Free => ("leave the detached wall free", "its trial functions vanish on the whole retina"),
            DetachedWall::Slip if caps.uses_mesh && !caps.radial_motion => ("let the detached region slip along the retina", "with u ≡ 0 a displacement tangent to the retina is not circumferential, so slip would hold it still"),
            _ => ("let the detached region slip along the retina", "its trial functions vanish on the whole retina"),
        };
        return Err(VitreousError::invalid("detached_wall", format!("the {} model cannot {what}: {why}; models that can: {}", problem.model, can.join(", "))));
    }
    if problem.interface_radial == InterfaceRadial::Free && !caps.free_interface {
        let can = ModelKind::those(|c| c.free_interface);
        return Err(VitreousError::invalid(
            "interface_radial",
            format!(
                "the {} model satisfies u = 0 on C4 (Eq. 2.33d) by construction ({}); leave it 'fixed', or use the model that can free it: {}",
                problem.model,
                if caps.radial_motion { "its radial trials vanish on C4" } else { "it has no radial motion" },
                can.join(", ")
            ),
        ));
    }
    if problem.load == LoadField::RotationCentripetal && !caps.centripetal_load {
        let can = ModelKind::those(|c| c.centripetal_load);
        return Err(VitreousError::invalid(
            "load",
            format!(
                "the {} model does not carry the centripetal load (it moves the other symmetry family, whose load only the finite-element models assemble); use 'rotation' (the Euler load alone), or one of the models that can: {}",
                problem.model,
                can.join(", ")
            ),
        ));
    }
    if inputs.detached_viscosity_pa_s.is_some() && problem.material.relaxation.is_none() && !caps.coupled_damping {
        let can = ModelKind::those(|c| c.coupled_damping);
        return Err(VitreousError::invalid(
            "detached_viscosity_pa_s",
            format!("the {} model's separable modes keep the seed's uncoupled damping (Eq. 3.27a), exact only when both regions share μ; leave the detached viscosity out, or use one of the models whose modes it can couple: {}", problem.model, can.join(", ")),
        ));
    }
    if problem.metric != Metric::True && !caps.uses_metric {
        let can = ModelKind::those(|c| c.uses_metric);
        return Err(VitreousError::invalid(
            "metric",
            format!("the {} model has no trial functions for the '{}' metric to measure (it solves on the eye's true shape); leave the metric at 'true', or use one of the models it applies to: {}", problem.model, problem.metric, can.join(", ")),
        ));
    }
    let (least, most) = crate::fe::mesh::LENS_DISTANCE_RANGE;
    // (with a rounding margin, so that the ends the message names in mm are accepted)
    if caps.uses_mesh && !(least - 1e-9..=most + 1e-9).contains(&problem.lens_distance) {
        let mm = |x: f64| crate::choice::number_text(x * inputs.eye_radius_mm);
        return Err(VitreousError::invalid(
            "lens_distance_mm",
            format!(
                "the {} model needs a lens distance from {} to {} mm here ({} % to {} % of the eye radius; got {} mm): its mesh of rings about the lens degenerates outside; use a lens distance in that range or a model without a mesh",
                problem.model,
                mm(least),
                mm(most),
                least * 100.0,
                most * 100.0,
                mm(problem.lens_distance)
            ),
        ));
    }
    Ok(problem)
}

/// How many symmetry families the inputs' basis solves (two for the physical configuration,
/// whose centripetal load moves the second; one for every model without a mesh): where there are
/// two, a browser can solve the second in another worker ([`SolverBuild`], [`other_family`]).
pub fn family_count(inputs: &Inputs) -> Result<usize> {
    let problem = check(inputs)?;
    Ok(if problem.model.caps().uses_mesh { crate::fe::model::needed_families(&problem, &eye_of(&problem)?).len() } else { 1 })
}

/// The key a handed-over family is checked against: every input (ζ depends on the damping, ω on
/// the moduli), so a family is taken only by a build of the very inputs it was solved for.
fn family_key(inputs: &Inputs) -> Result<String> {
    serde_json::to_string(inputs).map_err(|e| VitreousError::NonConvergence(format!("the inputs could not be written as a key: {e}")))
}

/// The second symmetry family of a finite-element basis (the one the saccade does not excite),
/// with its block of the domain probe where the inputs' release rate is the domain one: the
/// numbers [`SolverBuild::finish`] takes (their count, [`crate::fe::model::FamilyModes::encode`]'s,
/// then [`DomainProbe::encode`]'s).
pub fn other_family(inputs: &Inputs) -> Result<Vec<f64>> {
    let problem = check(inputs)?;
    if !problem.model.caps().uses_mesh {
        return Err(VitreousError::invalid("model", format!("the {} model has no symmetry families to solve apart", problem.model)));
    }
    let mesh = crate::fe::mesh::Mesh::for_size(&eye_of(&problem)?, problem.fe.mesh_size)?;
    let build = crate::fe::model::FeBuild::start(&problem, mesh, Some(Family::Other))?;
    let family = build.family(Family::Other).expect("the family solved").encode(&family_key(inputs)?);
    let mut out = vec![family.len() as f64];
    out.extend(family);
    if let Some(probe) = family_probe(&problem, &build, Family::Other)? {
        out.extend(probe.encode());
    }
    Ok(out)
}

/// The domain probe of one solved family's block (none with the point release rate, whose
/// probe is built on the whole basis).
fn family_probe(problem: &Problem, build: &crate::fe::model::FeBuild, family: Family) -> Result<Option<DomainProbe>> {
    if problem.release_rate != crate::params::ReleaseRate::Domain {
        return Ok(None);
    }
    let basis = build.family_basis(family).expect("a solved family");
    DomainProbe::new(&basis, problem.domain_support).map(Some)
}

/// A finite-element solver under way: the families solved so far, each with its block of the
/// domain probe when the basis has two (the blocks are cheaper than the probe of the whole basis:
/// half the modes' pairs, and each mode evaluated on its own family's dofs), and the others still
/// to come — from another worker ([`other_family`]) or solved here at the end. [`Solver::new`] of
/// a finite-element model is this with every family solved at once.
pub struct SolverBuild {
    inputs: Inputs,
    problem: Problem,
    build: crate::fe::model::FeBuild,
    /// Each solved family's probe block (none for a basis of one family, or the point release rate).
    probes: Vec<(Family, DomainProbe)>,
}

impl SolverBuild {
    /// Validates `inputs` (a finite-element model) and solves its basis's excited family.
    pub fn start(inputs: &Inputs) -> Result<Self> {
        Self::solving(inputs, check(inputs)?, Some(Family::Excited))
    }

    /// Solves `here` of the basis's families (all when None: natively each on a thread).
    fn solving(inputs: &Inputs, problem: Problem, here: Option<Family>) -> Result<Self> {
        if !problem.model.caps().uses_mesh {
            return Err(VitreousError::invalid("model", format!("the {} model has no symmetry families to solve apart: build its Solver at once", problem.model)));
        }
        let eye = eye_of(&problem)?;
        let build = crate::fe::model::FeBuild::start(&problem, crate::fe::mesh::Mesh::for_size(&eye, problem.fe.mesh_size)?, here)?;
        let mut probes = Vec::new();
        let families = crate::fe::model::needed_families(&problem, &eye);
        if families.len() > 1 {
            for &family in families.iter().filter(|f| build.family(**f).is_some()) {
                if let Some(probe) = family_probe(&problem, &build, family)? {
                    probes.push((family, probe));
                }
            }
        }
        Ok(Self { inputs: inputs.clone(), problem, build, probes })
    }

    /// The solver, with `other` (numbers of [`other_family`] for the same inputs) or, without
    /// it, the missing family solved here.
    pub fn finish(self, other: Option<&[f64]>) -> Result<Solver> {
        let refuse = crate::fe::model::refused_family;
        let (given, other_probe) = match other {
            Some(numbers) => {
                let length = numbers.first().copied().filter(|&n| n >= 0.0 && n.fract() == 0.0 && n < numbers.len() as f64).ok_or_else(|| refuse("its length does not match its counts"))? as usize;
                let family = crate::fe::model::FamilyModes::decode(&numbers[1..=length], &family_key(&self.inputs)?)?;
                let probe_numbers = &numbers[1 + length..];
                let probe = match (self.probes.is_empty(), probe_numbers.is_empty()) {
                    (false, false) => Some((family.family, DomainProbe::decode(probe_numbers, family.mode_count()).ok_or_else(|| refuse("its release-rate probe is damaged"))?)),
                    (true, true) => None,
                    _ => return Err(refuse("its release-rate probe does not match the inputs' release rate")),
                };
                (vec![family], probe)
            }
            None => (Vec::new(), None),
        };
        let mut probes = self.probes;
        probes.extend(other_probe);
        let (basis, placed) = self.build.finish_placed(given)?;
        let basis = basis.checked()?;
        // the blocks when every family has one (a family solved here at the end has none)
        let blocks: Option<Vec<(&DomainProbe, &[usize])>> =
            placed.iter().map(|(family, at)| probes.iter().find(|(f, _)| f == family).map(|(_, p)| (p, at.as_slice()))).collect();
        let probe = match blocks {
            Some(blocks) if probes.len() > 1 => ReleaseRateProbe::Domain(DomainProbe::merged(&blocks)),
            _ => ReleaseRateProbe::new(&basis, self.problem.release_rate, self.problem.domain_support)?,
        };
        Ok(Solver::with_probe(&self.inputs, self.problem, basis, probe))
    }
}

/// The eye of a checked problem, with its load.
fn eye_of(problem: &Problem) -> Result<Eye> {
    Ok(Eye::new(problem.lens_distance, problem.detachment, problem.metric)?.with_load(problem.load))
}

/// The modal basis of a checked problem, by model.
pub fn modal_basis(problem: &Problem) -> Result<ModalBasis> {
    let eye = eye_of(problem)?;
    let order = QuadratureOrder::default();
    let basis = match problem.model {
        ModelKind::Constrained => constrained_basis(&eye, &problem.material, problem.basis.v_n, problem.basis.v_j, order),
        ModelKind::Full | ModelKind::Vonly => ritz_basis(&eye, &problem.material, problem.basis, problem.model, order),
        ModelKind::Fe | ModelKind::FeVonly => crate::fe::model::fe_basis(problem, &eye),
    }?;
    basis.checked()
}

/// What a user should know about an answer that computes but is not to be trusted as it stands:
/// an amplitude outside the range the saccade law is fitted on, or the seed's point release rate
/// on a finite-element mesh (where it does not converge). The CLI prints these to stderr, the wasm
/// API to the browser console; an empty list when there is nothing to say.
pub fn caveats(inputs: &Inputs, amplitude_deg: f64) -> Vec<String> {
    let mut out = saccade_caveats(&Inputs { amplitude_deg, ..inputs.clone() });
    out.extend(release_rate_caveats(inputs));
    out
}

/// The caveats of the saccade (every answer): an amplitude outside the range the law is fitted on,
/// and — with the law's own minimum-jerk profile — an amplitude where its peak velocity falls as the
/// amplitude grows (beyond its maximum, 523.8 °/s at 46.3°: 478 °/s at 55°), where measured main sequences rise and
/// saturate (Irving, Steinbach, Lillakas, Babu & Hutchings 2006, Invest Ophthalmol Vis Sci 47:2478;
/// docs/VALIDATION.md §18).
pub fn saccade_caveats(inputs: &Inputs) -> Vec<String> {
    let amplitude_deg = inputs.amplitude_deg;
    let mut out = Vec::new();
    if let Some([low, high]) = crate::app::catalog::input("amplitude_deg").fitted
        && (amplitude_deg < low || amplitude_deg > high)
    {
        out.push(format!(
            "A = {}° lies outside the {low}°–{high}° the saccade law (2.7)–(2.8) is fitted on: the result extrapolates the law",
            crate::choice::number_text(amplitude_deg)
        ));
    }
    if inputs.peak_velocity_deg_s.is_none()
        && inputs.saccade_onset == crate::params::SaccadeOnset::Law
        && let Some(falls) = law_peak_velocity_falls(amplitude_deg)
    {
        out.push(falls);
    }
    out
}

/// Where the law's minimum-jerk peak velocity falls with the amplitude at `amplitude_deg` (its
/// slope over the next half degree is negative; over the last half degree at the largest accepted
/// amplitude), the caveat saying so.
fn law_peak_velocity_falls(amplitude_deg: f64) -> Option<String> {
    let step = 0.5;
    let at = |a: f64| Saccade::new(a, None).ok().map(|s| s.peak_velocity_deg_s());
    let largest = crate::physics::saccade::LARGEST_AMPLITUDE_DEG;
    let (lo, hi) = if amplitude_deg + step <= largest { (amplitude_deg, amplitude_deg + step) } else { (amplitude_deg - step, amplitude_deg) };
    let here = at(amplitude_deg)?;
    (at(hi)? < at(lo)?).then(|| {
        format!(
            "at A = {}° the law's peak velocity ({here:.0} °/s) falls as the amplitude grows, where measured saccades get faster and saturate (Irving et al. 2006): a larger saccade's load is underestimated; set the peak velocity (--peak-velocity) to choose it",
            crate::choice::number_text(amplitude_deg)
        )
    })
}

/// The caveats of the release rate chosen (answers that report G).
pub fn release_rate_caveats(inputs: &Inputs) -> Vec<String> {
    let mut out = Vec::new();
    if inputs.model.caps().warn_point_release && inputs.release_rate == crate::params::ReleaseRate::Point {
        out.push(format!(
            "the point release rate (the seed's formula) does not converge on the {} model's mesh (it grows as the mesh is refined; docs/VALIDATION.md §12): use the domain release rate",
            inputs.model
        ));
    }
    let lightly_damped = match inputs.damping_law {
        crate::params::DampingLaw::KelvinVoigt => (inputs.damping < LIGHT_DAMPING).then(|| {
            format!("with damping μ = {} the finite-element domain release rate converges slowly with the number of modes (the undamped high modes keep ringing: at μ = 0, δ = 0.236 and 20°, G_max moves by −11 % from 12 to 24 modes and +17 % from 24 to 96, docs/MODEL.md)", crate::choice::number_text(inputs.damping))
        }),
        crate::params::DampingLaw::StandardLinearSolid => Some(
            "with the standard linear solid the modes are lightly damped (its loss ratio at the driven modes' 3–7 Hz is 0.02–0.05 at the default τ and g∞) and ring for seconds after the saccade, so the finite-element domain G_max, the largest value of that ringing, converges slowly with the number of modes (δ = 0.236, 20°: 3.65 / 3.39 / 3.52 mJ/m² with 12 / 24 / 48 modes; δ = 0.436: 7.5 / 10.2 / 5.9, docs/MODEL.md)".to_string(),
        ),
    };
    let soft_liquid = (inputs.detached_law == crate::params::DetachedLaw::Incompressible && inputs.detached_shear_modulus_pa <= SOFT_LIQUID * inputs.shear_modulus_pa).then(|| {
        format!(
            "the incompressible detached region is {} times softer than the gel: its slow modes crowd the lowest ones and the modal sum converges slowly (δ = 0.236, 20°, physical configuration, water's viscosity: at 1/10 of the gel's modulus 12 / 40 / 96 modes give 5.67 / 5.70 / 5.79 mJ/m²; at 1/100 12 / 40 / 96 / 160 modes give 7.83 / 6.72 / 7.22 / 7.41, not converged; docs/MODEL.md)",
            crate::choice::number_text((inputs.shear_modulus_pa / inputs.detached_shear_modulus_pa).round())
        )
    });
    let mesh_domain = inputs.model.caps().uses_mesh && inputs.release_rate == crate::params::ReleaseRate::Domain;
    for why in [lightly_damped, soft_liquid].into_iter().flatten().filter(|_| mesh_domain) {
        out.push(format!("{why}: compare a larger --fe-modes"));
    }
    out
}

/// Ratio Ḡ2/Ḡ1 at or below which an incompressible detached region's modes crowd the modal sum
/// (`caveats`): 1/10 is within 2 % with 12 modes, 1/100 is not converged with 160.
const SOFT_LIQUID: f64 = 0.05;

/// Damping below which the finite-element domain G's modal sum is slow to converge (`caveats`).
const LIGHT_DAMPING: f64 = 0.05;

impl Solver {
    /// Validates `inputs` and computes the modal basis.
    pub fn new(inputs: &Inputs) -> Result<Self> {
        let problem = check(inputs)?;
        if problem.model.caps().uses_mesh {
            return SolverBuild::solving(inputs, problem, None)?.finish(None);
        }
        let basis = modal_basis(&problem)?;
        Self::on(inputs, problem, basis)
    }

    /// The solver of checked `inputs` on their basis.
    fn on(inputs: &Inputs, problem: Problem, basis: ModalBasis) -> Result<Self> {
        let probe = ReleaseRateProbe::new(&basis, problem.release_rate, problem.domain_support)?;
        Ok(Self::with_probe(inputs, problem, basis, probe))
    }

    /// … with the basis's release-rate probe already built.
    fn with_probe(inputs: &Inputs, problem: Problem, basis: ModalBasis, probe: ReleaseRateProbe) -> Self {
        Self { inputs: inputs.clone(), problem, basis, probe, wall: Arc::default(), last_response: LastResponse::default() }
    }

    /// A solver for `inputs` that reuses this one's basis, where the physics allows it exactly:
    /// `inputs` may differ only in what never enters a mode shape or a frequency
    /// ([`Inputs::basis_inputs`]: the saccade, the bond energy — only the level 4γ moves — and the
    /// damping: ζ_m = (μ1 k̃1 + μ2 k̃2)/(2ω_m) from the mode's stored stiffness shares; the
    /// release-rate probes read μ when they evaluate), or, for finite elements, in a uniform
    /// scaling of the moduli or the density ([`Rescaling`]). None when anything else differs (a new
    /// basis is needed).
    pub fn reusing(&self, inputs: &Inputs) -> Option<Result<Self>> {
        if inputs.basis_inputs() != self.inputs.basis_inputs() {
            return None;
        }
        Some(check(inputs).map(|problem| {
            // none unless a finite-element basis's moduli or density were scaled (basis_inputs)
            let (old, new) = (&self.problem.material, &problem.material);
            let by = Rescaling { moduli: new.g1 / old.g1, density: new.rho1 / old.rho1 };
            let basis = self.basis.rescaled(by, problem.material);
            let probe = if by == Rescaling::NONE { self.probe.clone() } else { self.probe.rescaled(by) };
            // the wall's sited points stay valid; its mode values too unless the coefficients moved
            let wall = if by.density == 1.0 { self.wall.clone() } else { Arc::default() };
            Self { inputs: inputs.clone(), problem, basis, probe, wall, last_response: LastResponse::default() }
        }))
    }

    /// The saccade of amplitude `amplitude_deg` (with the inputs' peak velocity, if any).
    pub fn saccade(&self, amplitude_deg: f64) -> Result<Saccade> {
        self.inputs.saccade(amplitude_deg)
    }

    /// Modal response to the saccade of amplitude `amplitude_deg` (the last one kept).
    pub fn response(&self, amplitude_deg: f64) -> Result<Arc<ModalResponse>> {
        let mut last = self.last_response.0.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        if let Some((_, response)) = last.as_ref().filter(|(a, _)| *a == amplitude_deg) {
            return Ok(response.clone());
        }
        let saccade = self.saccade(amplitude_deg)?;
        let response = Arc::new(ModalResponse::new(&self.basis, saccade.frame_motion(self.problem.scales.time_s, self.problem.lens_distance)));
        *last = Some((amplitude_deg, response.clone()));
        Ok(response)
    }

    /// G(t) (nondimensional) over the saccade and the decay after it.
    pub fn energy_release(&self, amplitude_deg: f64) -> Result<EnergyReleaseCurve> {
        let response = self.response(amplitude_deg)?;
        energy_release_curve(&self.basis, &self.probe, &response, CURVE_SAMPLES)
    }

    /// The tractions on the retina at `points` wall points over the saccade and the decay after it
    /// (the window of G(t)), at `samples` instants: the wall points, the times and each instant's
    /// tractions (nondimensional).
    pub fn traction(&self, amplitude_deg: f64, points: usize, samples: usize) -> Result<(Arc<WallTraction>, Vec<f64>, Vec<WallTractions>)> {
        if !(2..=MAX_TRACTION_SAMPLES).contains(&samples) {
            return Err(VitreousError::invalid("samples", format!("give from 2 to {MAX_TRACTION_SAMPLES} instants (got {samples})")));
        }
        let wall = {
            let mut cached = self.wall.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
            match cached.as_ref().filter(|w| w.angles.len() == points) {
                Some(w) => w.clone(),
                None => {
                    let w = Arc::new(WallTraction::new(&self.basis, points)?);
                    *cached = Some(w.clone());
                    w
                }
            }
        };
        let response = self.response(amplitude_deg)?;
        let along = response.along_window(samples);
        let tractions = wall.evaluate(&self.basis, &along.states)?;
        Ok((wall, along.time.clone(), tractions))
    }

    /// G_max(A) − 4γ.
    fn excess(&self, amplitude_deg: f64) -> Result<f64> {
        Ok(self.energy_release(amplitude_deg)?.g_max - self.problem.critical_energy_release)
    }

    /// A_cr: the amplitude at which G_max = 4γ, searched in [10°, 50°] (None where G_max does not
    /// cross 4γ upwards in the window: never extrapolated), and where G_max lies against 4γ over
    /// the window's sampled amplitudes. `table` holds already computed (A, G_max) pairs used to
    /// bracket the crossing.
    pub fn critical_amplitude(&self, table: &[(f64, f64)]) -> Result<(Option<f64>, GrowthWindow)> {
        let (low, high) = CRITICAL_AMPLITUDE_RANGE_DEG;
        let level = self.problem.critical_energy_release;
        let mut points: Vec<(f64, f64)> = table.iter().filter(|(a, _)| (low..=high).contains(a)).map(|&(a, g)| (a, g - level)).collect();
        for end in [low, high] {
            if !points.iter().any(|(a, _)| (*a - end).abs() < 1e-12) {
                points.push((end, self.excess(end)?));
            }
        }
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        let window = if points.iter().all(|p| p.1 >= 0.0) {
            GrowthWindow::EveryAmplitude
        } else if points.iter().all(|p| p.1 < 0.0) {
            GrowthWindow::NoAmplitude
        } else {
            GrowthWindow::SomeAmplitudes
        };
        let Some(pair) = points.windows(2).find(|w| w[0].1 < 0.0 && w[1].1 >= 0.0) else {
            return Ok((None, window));
        };
        // Brent on G_max/4γ − 1 (order one), to 1e-10° in A.
        let relative = |a: f64| self.excess(a).map(|e| e / level);
        Ok((Some(brent("critical amplitude search", relative, pair[0].0, pair[1].0, Tolerance::in_x(1e-10))?), window))
    }
}

/// Where G_max lies against the critical 4γ over the amplitude window 10°–50°: "every" and "none"
/// are two different answers that an absent A_cr alone does not tell apart.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum GrowthWindow {
    /// G_max ≥ 4γ at every amplitude of the window: the detachment grows under any saccade there.
    EveryAmplitude,
    /// G_max < 4γ at every amplitude of the window: no saccade there makes it grow.
    NoAmplitude,
    /// G_max crosses 4γ inside the window (at A_cr when it crosses upwards).
    SomeAmplitudes,
}

impl GrowthWindow {
    /// The word the CLI's threshold table prints where there is no A_cr.
    pub fn word(self) -> &'static str {
        match self {
            Self::EveryAmplitude => "all",
            Self::NoAmplitude => "none",
            Self::SomeAmplitudes => "falls",
        }
    }
}

/// One detachment size of the threshold path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThresholdRow {
    pub detachment: f64,
    /// G_max per amplitude (nondimensional).
    pub g_max: Vec<f64>,
    pub critical_amplitude_deg: Option<f64>,
    /// Where G_max lies against 4γ over the window.
    pub growth: GrowthWindow,
    /// Natural frequencies (nondimensional) of this configuration's basis (eigenmodes only).
    pub omega: Vec<f64>,
    /// Whether each belongs to the excited family.
    pub symmetric: Vec<bool>,
}

/// G_max over `amplitudes_deg` and A_cr at detachment size `detachment`.
pub fn threshold_row(inputs: &Inputs, detachment: f64, amplitudes_deg: &[f64]) -> Result<ThresholdRow> {
    check_list_length("amplitudes", amplitudes_deg)?;
    let solver = Solver::new(&Inputs { detachment, ..inputs.clone() })?;
    let g_max = amplitudes_deg.iter().map(|&a| Ok(solver.energy_release(a)?.g_max)).collect::<Result<Vec<_>>>()?;
    let table: Vec<(f64, f64)> = amplitudes_deg.iter().copied().zip(g_max.iter().copied()).collect();
    let (critical_amplitude_deg, growth) = solver.critical_amplitude(&table)?;
    Ok(ThresholdRow {
        detachment,
        g_max,
        critical_amplitude_deg,
        growth,
        omega: solver.basis.modes.iter().filter(|m| !m.static_correction).map(|m| m.omega).collect(),
        symmetric: solver.basis.modes.iter().filter(|m| !m.static_correction).map(|m| m.symmetric).collect(),
    })
}

/// Stability of growth along the threshold path: "unstable" where A_cr falls with δ (the next step
/// needs less than the current saccade: growth runs away), "stable" where it rises, "none" where
/// A_cr is not in range. Central differences inside, one-sided at the ends.
pub fn threshold_stability(detachments: &[f64], critical: &[Option<f64>]) -> Result<Vec<&'static str>> {
    if detachments.len() != critical.len() {
        return Err(VitreousError::invalid(
            "critical_amplitude_deg",
            format!("needs one critical amplitude per detachment size ({} sizes, {} amplitudes)", detachments.len(), critical.len()),
        ));
    }
    if detachments.iter().any(|d| !d.is_finite()) || detachments.windows(2).any(|w| w[1] <= w[0]) {
        return Err(VitreousError::invalid("detachments", "must be finite and strictly increasing"));
    }
    let n = detachments.len();
    Ok((0..n)
        .map(|k| {
            let (lo, hi) = (k.saturating_sub(1), (k + 1).min(n.saturating_sub(1)));
            match (critical.get(lo).copied().flatten(), critical.get(hi).copied().flatten(), critical[k]) {
                (Some(a), Some(b), Some(_)) if hi > lo => {
                    let slope = (b - a) / (detachments[hi] - detachments[lo]);
                    if slope < 0.0 { "unstable" } else { "stable" }
                }
                _ => "none",
            }
        })
        .collect())
}

/// Where a detachment grown by one saccade stops.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Progression {
    /// δ visited, starting at the initial size.
    pub detachment: Vec<f64>,
    pub stopped_at: f64,
    /// "no growth" (G_max < 4γ at the start), "arrest" (G_max falls below 4γ), "vitreous base".
    pub reason: &'static str,
}

/// Steps δ forward by `step` from `inputs.detachment` while G_max(A, δ) ≥ 4γ (§3.3.6).
pub fn progression(inputs: &Inputs, step: f64) -> Result<Progression> {
    progression_with(inputs, step, &mut |_| {})
}

/// [`progression`], calling `visited(δ)` after each detachment size it has computed (for progress).
pub fn progression_with(inputs: &Inputs, step: f64, visited: &mut dyn FnMut(f64)) -> Result<Progression> {
    let problem = inputs.problem()?;
    let (low, high) = PROGRESSION_STEP_RANGE;
    if !(step >= low && step <= high) {
        return Err(VitreousError::invalid("step", format!("must lie between {low} and {high} (got {})", crate::choice::number_text(step))));
    }
    let (_, max) = detachment_range(problem.lens_distance);
    let mut delta = inputs.detachment;
    let mut path = vec![delta];
    let mut grows = |d: f64| -> Result<bool> {
        let solver = Solver::new(&Inputs { detachment: d, ..inputs.clone() })?;
        let grows = solver.energy_release(inputs.amplitude_deg)?.g_max >= solver.problem.critical_energy_release;
        visited(d);
        Ok(grows)
    };
    if !grows(delta)? {
        return Ok(Progression { detachment: path, stopped_at: delta, reason: "no growth" });
    }
    loop {
        let next = (delta + step).min(max);
        if next <= delta {
            return Ok(Progression { detachment: path, stopped_at: delta, reason: "vitreous base" });
        }
        path.push(next);
        if !grows(next)? {
            return Ok(Progression { detachment: path, stopped_at: next, reason: "arrest" });
        }
        delta = next;
    }
}
