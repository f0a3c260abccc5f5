//! The results both front ends show, in SI units (plus the nondimensional values the CLI has
//! always printed: `omega`, `G`, `G_max`), with their sampling grids named here once. The CLI's
//! `--json` and the wasm API serialise these same structs; `src/app/wasm.rs` only turns [`Samples`]
//! into `Float64Array`s (see [`Samples`]).

use std::cell::Cell;
use std::collections::BTreeMap;

use serde::{Serialize, Serializer};

use crate::error::{Result, VitreousError};
use crate::outputs::fields::{FieldGrid, Quantity};
use crate::physics::geometry::Eye;
use crate::modal::{Dominant, ModalResponse, ModeState};
use crate::outputs::disc::ValidationDisc;
use crate::params::{ModelKind, Problem, ReleaseRate};
use crate::physics::saccade::Saccade;
use crate::app::catalog::{InputSpec, inputs};
use crate::app::inputs::Inputs;
use crate::app::solver::{GrowthWindow, Progression, Solver, ThresholdRow, threshold_stability};
use crate::physics::continuum::Component;

/// Samples of the saccade profile: over twice its duration.
pub const SACCADE_SAMPLES: usize = 301;
/// Samples of the modal response: up to the settling time (6 decades of the slowest decay), on
/// the response's shared window grid (G(t)'s instants).
pub const RESPONSE_SAMPLES: usize = crate::modal::WINDOW_SAMPLES;
/// Points on the retina's arc of the eye outline.
pub const OUTLINE_POINTS: usize = 181;
/// Points on the interface C4 of the eye outline.
pub const INTERFACE_POINTS: usize = 91;

thread_local! {
    static TYPED_ARRAYS: Cell<bool> = const { Cell::new(false) };
}

/// Runs `serialise` with [`Samples`] written as raw little-endian f64 bytes (for wasm.rs, which
/// turns each such byte array into a `Float64Array`: one copy instead of one JS call per number).
pub fn with_typed_arrays<T>(serialise: impl FnOnce() -> T) -> T {
    TYPED_ARRAYS.with(|flag| flag.set(true));
    let out = serialise();
    TYPED_ARRAYS.with(|flag| flag.set(false));
    out
}

#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen(typescript_custom_section)]
const SAMPLES_TYPESCRIPT: &'static str = "export type Samples = Float64Array;";

/// A sampled curve or field: a JSON array, or a `Float64Array` in JavaScript.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Samples(pub Vec<f64>);

impl Serialize for Samples {
    fn serialize<S: Serializer>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error> {
        if TYPED_ARRAYS.with(Cell::get) {
            let bytes: Vec<u8> = self.0.iter().flat_map(|x| x.to_le_bytes()).collect();
            serializer.serialize_bytes(&bytes)
        } else {
            self.0.serialize(serializer)
        }
    }
}

impl From<Vec<f64>> for Samples {
    fn from(v: Vec<f64>) -> Self {
        Self(v)
    }
}

/// `n` points from `start` to `end` inclusive.
fn uniform(start: f64, end: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| start + (end - start) * k as f64 / (n - 1) as f64).collect()
}

/// The saccade (Eqs. 2.7–2.10), with its profile sampled over twice its duration.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SaccadeReport {
    pub amplitude_deg: f64,
    pub duration_s: f64,
    pub peak_time_s: f64,
    pub peak_velocity_deg_s: f64,
    /// [c0, …, c5] of ψ(t) = Σ c_k t^k (degrees, seconds).
    pub coefficients: [f64; 6],
    pub time_s: Samples,
    pub angle_deg: Samples,
    pub velocity_deg_s: Samples,
}

impl SaccadeReport {
    pub fn new(s: &Saccade) -> Self {
        let time = uniform(0.0, 2.0 * s.duration_s, SACCADE_SAMPLES);
        Self {
            amplitude_deg: s.amplitude_deg,
            duration_s: s.duration_s,
            peak_time_s: s.peak_time_s,
            peak_velocity_deg_s: s.peak_velocity_deg_s(),
            coefficients: s.coefficients,
            angle_deg: time.iter().map(|&t| s.angle_deg(t)).collect::<Vec<_>>().into(),
            velocity_deg_s: time.iter().map(|&t| s.velocity_deg_s(t)).collect::<Vec<_>>().into(),
            time_s: time.into(),
        }
    }
}

/// One mode of a [`ModeTable`].
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeRow {
    /// Orders (n, j) of the dominant trial.
    pub n: usize,
    pub j: usize,
    /// ω, nondimensional (time scale T0).
    pub omega: f64,
    pub frequency_hz: f64,
    pub zeta: f64,
    pub modal_mass: f64,
    /// Modal force per unit frame acceleration (nondimensional).
    pub participation: f64,
    pub rayleigh_quotient_true_domain: f64,
    /// Whether v is even in φ (the family the saccade excites).
    pub symmetric: bool,
    /// "sym" (v even in φ) or "anti".
    pub symmetry: &'static str,
    /// "u" or "v": the component of the dominant trial.
    pub dominant_field: Component,
    pub dominant: Dominant,
    /// Coefficients over the basis's trials, divided by the largest (Appendix A form); empty for
    /// finite elements (whose coefficients are nodal values).
    pub coefficients: Vec<f64>,
    /// Not an eigenmode: the static correction of the modes a finite-element basis leaves out.
    pub static_correction: bool,
}

/// A trial function of the basis.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrialRow {
    pub field: Component,
    pub n: usize,
    pub j: usize,
}

/// The modes of one basis, ascending in ω.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeTable {
    pub model: ModelKind,
    pub detachment: f64,
    pub count: usize,
    pub modes: Vec<ModeRow>,
    pub trials: Vec<TrialRow>,
    /// Zero-energy deformations removed from the modes (finite elements with a shear-only S2).
    pub kernel_dimension: usize,
}

impl ModeTable {
    pub fn new(solver: &Solver) -> Self {
        let scales = solver.problem.scales;
        let modes: Vec<ModeRow> = solver
            .basis
            .modes
            .iter()
            .map(|m| {
                let largest = m.coefficients.iter().fold(0.0_f64, |a, c| a.max(c.abs()));
                ModeRow {
                    n: m.dominant.n,
                    j: m.dominant.j,
                    omega: m.omega,
                    frequency_hz: scales.frequency_hz(m.omega),
                    zeta: m.zeta,
                    modal_mass: 1.0,
                    participation: m.participation,
                    rayleigh_quotient_true_domain: m.rayleigh_quotient,
                    symmetric: m.symmetric,
                    symmetry: if m.symmetric { "sym" } else { "anti" },
                    dominant_field: m.dominant.field,
                    dominant: m.dominant,
                    coefficients: if solver.basis.shapes.trial_labels().is_empty() { Vec::new() } else { m.coefficients.iter().map(|c| c / largest).collect() },
                    static_correction: m.static_correction,
                }
            })
            .collect();
        Self {
            model: solver.problem.model,
            detachment: solver.problem.detachment,
            count: modes.len(),
            modes,
            trials: solver.basis.shapes.trial_labels().into_iter().map(|t| TrialRow { field: t.component, n: t.n, j: t.j }).collect(),
            kernel_dimension: solver.basis.kernel_dimension,
        }
    }
}

/// The modal coordinates η(t) of every mode, sampled up to the settling time.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResponseReport {
    pub n_modes: usize,
    pub time_s: Samples,
    /// η, mode-major: eta[m·nt + k] is mode m at time_s[k].
    pub eta: Samples,
}

impl ResponseReport {
    pub fn new(solver: &Solver, response: &ModalResponse) -> Self {
        let along = response.along_window(RESPONSE_SAMPLES);
        let times = &along.time;
        let n = solver.basis.modes.len();
        let mut eta = vec![0.0; n * times.len()];
        for (k, states) in along.states.iter().enumerate() {
            for (m, s) in states.iter().enumerate() {
                eta[m * times.len() + k] = s.displacement;
            }
        }
        let t0 = solver.problem.scales.time_s;
        Self { n_modes: n, time_s: times.iter().map(|t| t * t0).collect::<Vec<_>>().into(), eta: eta.into() }
    }
}

/// One variant of the asked configuration and its G_max.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Variant {
    /// The input changed and its value ("interface_radial=free").
    pub name: String,
    pub g_max_j_m2: f64,
    /// G_max of the variant over the asked configuration's.
    pub ratio: f64,
}

/// How far the headline G_max is from the discretisation's limit, and how far defensible readings
/// of the physics move it (`err --uncertainty`; docs/MODEL.md, "Uncertainty of the headline").
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Uncertainty {
    /// Discretisation: G_max on a mesh of half the size, and with 40 modes per family, relative
    /// to the asked configuration's (value/asked − 1).
    pub discretisation: DiscretisationUncertainty,
    /// Model: one input changed at a time to its other defensible reading.
    pub model: ModelUncertainty,
}

#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DiscretisationUncertainty {
    pub mesh_relative: f64,
    pub modes_relative: f64,
    /// The larger of the two in magnitude.
    pub relative: f64,
}

#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelUncertainty {
    pub variants: Vec<Variant>,
    /// Largest over smallest G_max of the asked configuration and its variants (≥ 1).
    pub spread: f64,
    /// What is not varied, and why.
    pub not_varied: &'static str,
}

/// The other defensible readings of each physical choice (one input changed at a time): C4 held or
/// free radially, the detached region resisting shear only or a liquid that keeps its volume, the
/// detached retina clamped, sliding along it or free of it, the seed's printed load or the rigid
/// rotation's, the seed's Kelvin–Voigt damping or the standard linear solid fitted in the globe,
/// the detached region damped as the gel or with water's viscosity.
const PHYSICAL_VARIANTS: [(&str, &[&str]); 6] = [
    ("interface_radial", &["fixed", "free"]),
    ("detached_law", &["shear", "incompressible"]),
    ("detached_wall", &["clamped", "slip", "free"]),
    ("load", &["printed", "rotation"]),
    ("damping_law", &["kelvin-voigt", "sls"]),
    ("detached_viscosity_pa_s", &["auto", "water-37c"]),
];

/// Finer than the default mesh by this factor, and this many modes, for the discretisation part.
const FINER_MESH: f64 = 0.5;
const MANY_MODES: usize = 40;

impl Uncertainty {
    /// The uncertainty of `inputs`' G_max at `amplitude_deg` (a converged model with the
    /// energy-derivative G); `asked` is that G_max (J/m²).
    pub fn new(inputs: &Inputs, amplitude_deg: f64, asked: f64) -> Result<Self> {
        let caps = inputs.model.caps();
        if !caps.converged || inputs.release_rate != ReleaseRate::Domain {
            return Err(VitreousError::invalid("uncertainty", "is measured for the converged models with the energy-derivative release rate (--model fe or fe-vonly --err domain)"));
        }
        let g_max = |i: &Inputs| -> Result<f64> { EnergyReleaseReport::new(&Solver::new(i)?, amplitude_deg).map(|r| r.g_max_j_m2) };
        let relative = |x: f64| x / asked - 1.0;
        let mesh_relative = relative(g_max(&Inputs { mesh_size: inputs.mesh_size * FINER_MESH, ..inputs.clone() })?);
        let modes_relative = relative(g_max(&Inputs { fe_modes: MANY_MODES.max(inputs.fe_modes), ..inputs.clone() })?);
        let mut variants = Vec::new();
        let tree = serde_json::to_value(inputs).map_err(|e| VitreousError::invalid("inputs", e.to_string()))?;
        for (key, values) in PHYSICAL_VARIANTS {
            // the value as the variants name it: a choice's name, "auto" for an optional number left out, a preset's name
            let current = match &tree[key] {
                serde_json::Value::String(name) => name.clone(),
                serde_json::Value::Null => "auto".to_string(),
                number => crate::app::catalog::input(key).presets.iter().find(|p| Some(p.value) == number.as_f64()).map_or_else(|| number.to_string(), |p| p.name.to_string()),
            };
            for value in values.iter().filter(|v| **v != current) {
                let mut variant = inputs.clone();
                variant.apply(key, value)?;
                // A reading the model cannot take (e.g. C4 free without radial motion) is not one of its variants.
                if crate::app::solver::check(&variant).is_err() {
                    continue;
                }
                let g = g_max(&variant)?;
                variants.push(Variant { name: format!("{key}={value}"), g_max_j_m2: g, ratio: g / asked });
            }
        }
        let all = variants.iter().map(|v| v.g_max_j_m2).chain([asked]);
        let (low, high) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), g| (l.min(g.abs()), h.max(g.abs())));
        Ok(Self {
            discretisation: DiscretisationUncertainty { mesh_relative, modes_relative, relative: if mesh_relative.abs() > modes_relative.abs() { mesh_relative } else { modes_relative } },
            model: ModelUncertainty {
                variants,
                spread: high / low,
                not_varied: "the moduli, the density and the standard linear solid's parameters (inputs, not readings)",
            },
        })
    }
}

/// The largest traction of one kind on the attached retina of one half, where and when.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TractionPeak {
    /// The traction (Pa): the largest pull σ_nn > 0 (0 if the gel only presses), or the shear
    /// σ_nt of largest magnitude (signed).
    pub value_pa: f64,
    /// Where: arc length from the posterior pole (mm; negative on b's half).
    pub arc_mm: f64,
    pub time_s: f64,
}

/// How far from a and b, and from the lens corners, the traction peaks are sought (mm): the stress
/// is singular at those corners of the boundary conditions, so the value of the wall sample nearest
/// to them says more about the mesh there than about the retina (measured: the pull next to the
/// lens corner moves 3 % from h = 0.06 to 0.03, the shear 0.5 mm from a by 0.06 %). The profile
/// `normal_pa`, `shear_pa` keeps every point.
pub const TRACTION_PEAK_CLEARANCE_MM: f64 = 0.5;

/// The peaks on the attached retina of one half of the wall (a's or b's).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SideTractionPeaks {
    /// Arc length of the detachment point (a or b) from the pole (mm).
    pub detachment_point_arc_mm: f64,
    /// The peaks are sought on the attached retina at least this far from the detachment point and
    /// from the lens corner (mm).
    pub clearance_mm: f64,
    pub pull: TractionPeak,
    pub shear: TractionPeak,
}

/// The normal and shear traction the gel applies to the retina along the whole wall, against
/// time (the CLI's `traction --json`; src/outputs/traction.rs).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TractionReport {
    pub model: ModelKind,
    pub detachment: f64,
    pub amplitude_deg: f64,
    /// Arc length of each wall point from the posterior pole (mm), b's half negative, a's positive.
    pub arc_mm: Samples,
    /// Whether each point lies on the attached retina (beyond a or b from the pole).
    pub attached: Vec<bool>,
    pub time_s: Samples,
    /// σ_nn[time][point] (Pa): positive where the gel pulls the retina off the wall.
    pub normal_pa: Vec<Samples>,
    /// σ_nt[time][point] (Pa), along the wall towards a.
    pub shear_pa: Vec<Samples>,
    /// The peaks on the attached retina of a's half (φ > 0) and of b's.
    pub a: SideTractionPeaks,
    pub b: SideTractionPeaks,
    /// What a measured adhesion compares with.
    pub note: &'static str,
}

/// What the traction compares with (the report's `note`).
pub const TRACTION_NOTE: &str = "σ_nn is the stress pulling the retina off the eye wall and σ_nt the stress sliding it along the wall: they compare with an adhesive strength (a stress, Pa). Peel forces per width (N/m) and adhesion energies (J/m²) compare with the energy release rate G and the critical bond energy γ_cr, not with a traction. At a and b themselves the stress is singular (the corner between the bonded and the detached retina): as is the lens corner, where the wall meets the lens plane: the peaks are sought at least 0.5 mm from both, and the profile next to them grows as the mesh is refined there.";

/// The validation disc's answers (`vitreous disc`, docs/VALIDATION.md): its torsional modes and
/// the wall shear under one saccade, nondimensional (lengths R̄, moduli Ḡ_ref, time T0), for
/// comparison with the closed form (tests/fixtures/disc/gen_disc.py).
#[derive(Debug, Clone, Serialize)]
pub struct DiscReport {
    pub mesh_size: f64,
    pub fe_modes: usize,
    pub amplitude_deg: f64,
    pub time_scale_s: f64,
    pub modulus_pa: f64,
    /// ω T0 of each torsional mode, ascending, and its participation |P|.
    pub torsional_omega: Vec<f64>,
    pub torsional_participation: Vec<f64>,
    /// The static correction's ω T0 (one oscillator for the modes left out).
    pub static_correction_omega: Option<f64>,
    /// t_k/T0 = 3 (ts/T0) (k − ½)/samples, k = 1 … samples: the saccade and twice its duration
    /// after it, never at the jumps of the law's acceleration (t = 0, ts).
    pub times: Samples,
    /// σ_nt/Ḡ_ref at the posterior pole and at the wall point 90° from it about the eye centre.
    pub pole_shear: Samples,
    pub side_shear: Samples,
    /// The largest |σ_nt| at the pole (signed, over Ḡ_ref) and its time (over T0).
    pub peak_shear: f64,
    pub peak_time: f64,
}

/// Most instants a disc history takes.
pub const MAX_DISC_SAMPLES: usize = 2000;

impl DiscReport {
    /// The disc of checked `inputs` under their saccade.
    pub fn new(inputs: &Inputs, samples: usize) -> Result<Self> {
        let problem = crate::app::solver::check(inputs)?;
        let disc = ValidationDisc::new(&problem)?;
        Self::of(&disc, &problem, &inputs.saccade(inputs.amplitude_deg)?, samples)
    }

    /// `disc` (of `problem`) under `saccade`, at `samples` instants.
    pub fn of(disc: &ValidationDisc, problem: &Problem, saccade: &Saccade, samples: usize) -> Result<Self> {
        if !(1..=MAX_DISC_SAMPLES).contains(&samples) {
            return Err(VitreousError::invalid("samples", format!("give from 1 to {MAX_DISC_SAMPLES} instants (got {samples})")));
        }
        let frame = saccade.frame_motion(problem.scales.time_s, problem.lens_distance);
        let window = 3.0 * frame.duration;
        let response = ModalResponse::new(&disc.basis, frame);
        let times: Vec<f64> = (1..=samples).map(|k| window * (k as f64 - 0.5) / samples as f64).collect();
        let [pole_shear, side_shear] = disc.wall_shear(&response, &times)?;
        let (peak_shear, peak_time) = disc.peak_shear(&response, window)?;
        let torsional = disc.torsional_modes();
        Ok(Self {
            mesh_size: problem.fe.mesh_size,
            fe_modes: problem.fe.modes,
            amplitude_deg: saccade.amplitude_deg,
            time_scale_s: problem.scales.time_s,
            modulus_pa: problem.scales.modulus_pa,
            torsional_omega: torsional.iter().map(|m| m.omega).collect(),
            torsional_participation: torsional.iter().map(|m| m.participation.abs()).collect(),
            static_correction_omega: disc.basis.modes.iter().find(|m| m.static_correction).map(|m| m.omega),
            pole_shear: pole_shear.into(),
            side_shear: side_shear.into(),
            times: times.into(),
            peak_shear,
            peak_time,
        })
    }
}

impl TractionReport {
    pub fn new(solver: &Solver, amplitude_deg: f64, points: usize, samples: usize) -> Result<Self> {
        let (wall, time, tractions) = solver.traction(amplitude_deg, points, samples)?;
        let scales = solver.problem.scales;
        let (pa, mm) = (scales.modulus_pa, scales.length_m * 1e3);
        let arc: Vec<f64> = wall.angles.iter().map(|psi| psi * mm).collect();
        let attached = wall.attached();
        let eye = &solver.basis.eye;
        let psi_a = eye.wall_angle_about_centre(eye.detachment_radius);
        // The lens corner, where the wall meets the lens plane.
        let corner_mm = eye.wall_angle_about_centre(eye.lens_edge_radius) * mm;
        let side = |sign: f64| {
            let (from_point, to_corner) = (psi_a * mm + TRACTION_PEAK_CLEARANCE_MM, corner_mm - TRACTION_PEAK_CLEARANCE_MM);
            let on_side = |k: usize| attached[k] && (from_point..=to_corner).contains(&(arc[k] * sign));
            let mut pull = TractionPeak { value_pa: 0.0, arc_mm: sign * psi_a * mm, time_s: 0.0 };
            let mut shear = pull;
            for (t, instant) in time.iter().zip(&tractions) {
                for k in (0..arc.len()).filter(|&k| on_side(k)) {
                    let (n, s) = (instant.normal[k] * pa, instant.shear[k] * pa);
                    if n > pull.value_pa {
                        pull = TractionPeak { value_pa: n, arc_mm: arc[k], time_s: t * scales.time_s };
                    }
                    if s.abs() > shear.value_pa.abs() {
                        shear = TractionPeak { value_pa: s, arc_mm: arc[k], time_s: t * scales.time_s };
                    }
                }
            }
            SideTractionPeaks { detachment_point_arc_mm: sign * psi_a * mm, clearance_mm: TRACTION_PEAK_CLEARANCE_MM, pull, shear }
        };
        Ok(Self {
            model: solver.problem.model,
            detachment: solver.problem.detachment,
            amplitude_deg,
            a: side(1.0),
            b: side(-1.0),
            arc_mm: arc.into(),
            attached,
            time_s: time.iter().map(|t| t * scales.time_s).collect::<Vec<_>>().into(),
            normal_pa: tractions.iter().map(|x| x.normal.iter().map(|v| v * pa).collect::<Vec<_>>().into()).collect(),
            shear_pa: tractions.iter().map(|x| x.shear.iter().map(|v| v * pa).collect::<Vec<_>>().into()).collect(),
            note: TRACTION_NOTE,
        })
    }
}

/// G(t) over the saccade and the decay after it, its maximum and the critical level 4γ.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(non_snake_case)]
pub struct EnergyReleaseReport {
    pub model: ModelKind,
    /// How G was evaluated ("point": Eq. 2.38; "domain": the energy derivative).
    pub release_rate: ReleaseRate,
    pub time_s: Samples,
    /// G, nondimensional (× `G_scale_j_m2` for J/m²).
    pub G: Samples,
    pub g_j_m2: Samples,
    pub G_max: f64,
    pub g_max_j_m2: f64,
    pub time_of_max_s: f64,
    /// Ḡ_ref R̄: J/m² per nondimensional unit of G.
    pub G_scale_j_m2: f64,
    /// 4γ, nondimensional.
    pub critical_G: f64,
    pub critical_j_m2: f64,
    /// G_max ≥ 4γ: the detachment grows.
    pub propagates: bool,
    /// γ_cr = G_max/4 (J/m²): this saccade can extend this detachment only if the bond energy is
    /// below it (2γ at a and at b), whatever γ is set to.
    pub critical_bond_energy_j_m2: f64,
}

impl EnergyReleaseReport {
    pub fn new(solver: &Solver, amplitude_deg: f64) -> Result<Self> {
        let curve = solver.energy_release(amplitude_deg)?;
        let scales = solver.problem.scales;
        let unit = scales.energy_release_j_m2;
        let critical = solver.problem.critical_energy_release;
        Ok(Self {
            model: solver.problem.model,
            release_rate: solver.problem.release_rate,
            time_s: curve.time.iter().map(|t| t * scales.time_s).collect::<Vec<_>>().into(),
            g_j_m2: curve.g.iter().map(|g| g * unit).collect::<Vec<_>>().into(),
            G: curve.g.into(),
            G_max: curve.g_max,
            g_max_j_m2: curve.g_max * unit,
            time_of_max_s: curve.time_of_max * scales.time_s,
            G_scale_j_m2: unit,
            critical_G: critical,
            critical_j_m2: critical * unit,
            propagates: curve.g_max >= critical,
            critical_bond_energy_j_m2: curve.g_max * unit / 4.0,
        })
    }
}

/// A point in mm.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PointMm {
    pub x_mm: f64,
    pub y_mm: f64,
}

/// A polyline in mm.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PolylineMm {
    pub x_mm: Samples,
    pub y_mm: Samples,
}

impl PolylineMm {
    fn new(points: &[(f64, f64)], mm: f64) -> Self {
        Self { x_mm: points.iter().map(|p| p.0 * mm).collect::<Vec<_>>().into(), y_mm: points.iter().map(|p| p.1 * mm).collect::<Vec<_>>().into() }
    }
}

/// The eye's outline, the interface C4 and the points a, b, in mm. Origin O = the posterior lens
/// point, x along the eye's axis towards the posterior pole, y lateral.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GeometryReport {
    pub eye_radius_mm: f64,
    pub lens_distance_mm: f64,
    pub detachment_radius_mm: f64,
    pub max_radius_mm: f64,
    pub lens_edge_radius_mm: f64,
    /// δ·R̄: the thickness of the detached layer at the posterior pole.
    pub detachment_length_mm: f64,
    pub point_a: PointMm,
    pub point_b: PointMm,
    /// The retina from the lens edge round the posterior pole to the other lens edge.
    pub outline: PolylineMm,
    /// C4, the arc r = Rd from b to a.
    pub interface: PolylineMm,
}

impl GeometryReport {
    pub fn new(eye: &Eye, eye_radius_mm: f64) -> Self {
        let mm = eye_radius_mm;
        let d0 = eye.lens_distance;
        let rc = eye.lens_edge_radius;
        // Angle about the centre of the lens edge (0, r_c).
        let start = eye.wall_angle_about_centre(rc);
        let arc: Vec<(f64, f64)> = uniform(start, -start, OUTLINE_POINTS).into_iter().map(|theta| (d0 + theta.cos(), theta.sin())).collect();
        let phi_a = eye.detachment_point_angle();
        let rd = eye.detachment_radius;
        let interface: Vec<(f64, f64)> = uniform(-phi_a, phi_a, INTERFACE_POINTS).into_iter().map(|phi| Eye::position(rd, phi)).collect();
        let (ax, ay) = Eye::position(rd, phi_a);
        Self {
            eye_radius_mm: mm,
            lens_distance_mm: d0 * mm,
            detachment_radius_mm: rd * mm,
            max_radius_mm: eye.max_radius * mm,
            lens_edge_radius_mm: rc * mm,
            detachment_length_mm: eye.detachment() * mm,
            point_a: PointMm { x_mm: ax * mm, y_mm: ay * mm },
            point_b: PointMm { x_mm: ax * mm, y_mm: -ay * mm },
            outline: PolylineMm::new(&arc, mm),
            interface: PolylineMm::new(&interface, mm),
        }
    }
}

/// One quantity on a field grid, in SI units (or normalised to a largest |value| of 1 for mode shapes).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FieldValuesReport {
    pub quantity: Quantity,
    /// "µm", "Pa", "N/m³", or "1" for a normalised mode shape.
    pub unit: &'static str,
    pub values: Samples,
    pub min: f64,
    pub max: f64,
}

/// One quantity at one instant (or of one mode shape) on a grid, with the displacement
/// components for arrows. Node positions are the grid's ([`GridPositions`]): the CLI writes them
/// beside the fields, the wasm API hands out one cached pair of arrays per grid.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FieldFrame {
    pub nr: usize,
    pub nphi: usize,
    #[serde(flatten)]
    pub field: FieldValuesReport,
    /// Displacement components at every node (µm, or with the shape's normalisation).
    pub u_um: Samples,
    pub v_um: Samples,
}

/// Node positions of a field grid in mm: node (i, k) at index i·nphi + k.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GridPositions {
    pub nr: usize,
    pub nphi: usize,
    pub x_mm: Samples,
    pub y_mm: Samples,
}

impl GridPositions {
    pub fn new(grid: &FieldGrid, eye_radius_mm: f64) -> Self {
        let p = grid.positions();
        Self {
            nr: grid.radial_nodes,
            nphi: grid.angular_nodes,
            x_mm: p.iter().map(|q| q.0 * eye_radius_mm).collect::<Vec<_>>().into(),
            y_mm: p.iter().map(|q| q.1 * eye_radius_mm).collect::<Vec<_>>().into(),
        }
    }
}

/// What a field frame shows: the response at an instant or one mode's shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Snapshot {
    /// The response to the saccade of this amplitude at this time (s).
    Response { amplitude_deg: f64, time_s: f64 },
    /// Mode `index` with η = 1, normalised to a largest |value| of 1.
    Mode { index: usize },
}

/// `quantity` on `grid` for `snapshot`.
pub fn field_frame(solver: &Solver, grid: &FieldGrid, snapshot: Snapshot, quantity: Quantity) -> Result<FieldFrame> {
    let basis = &solver.basis;
    let scales = solver.problem.scales;
    let (states, acceleration, normalise) = match snapshot {
        Snapshot::Response { amplitude_deg, time_s } => {
            if !(time_s.is_finite() && time_s >= 0.0) {
                return Err(VitreousError::invalid("time_s", "must be a time ≥ 0"));
            }
            let response = solver.response(amplitude_deg)?;
            let t = time_s / scales.time_s;
            (response.states(t), response.frame.acceleration_at(t), false)
        }
        Snapshot::Mode { index } => {
            let count = basis.modes.len();
            if index >= count {
                return Err(VitreousError::invalid("mode", format!("must be from 0 to {} (got {index})", count - 1)));
            }
            let mut states = vec![ModeState::default(); count];
            states[index].displacement = 1.0;
            (states, 0.0, true)
        }
    };
    let field = grid.evaluate(basis, &states, acceleration, quantity)?;
    let peak = field.values.iter().fold(0.0_f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE);
    // Mode shapes are shown normalised to a largest |value| of 1, their arrows with the same factor.
    let (unit, factor, displacement_factor) =
        if normalise { ("1", 1.0 / peak, 1.0 / peak) } else { (quantity.kind().unit(), quantity.kind().si_factor(&scales), scales.displacement_um()) };
    let values: Vec<f64> = field.values.iter().map(|v| v * factor).collect();
    let (min, max) = values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    Ok(FieldFrame {
        nr: grid.radial_nodes,
        nphi: grid.angular_nodes,
        field: FieldValuesReport { quantity, unit, values: values.into(), min, max },
        u_um: field.displacement.iter().map(|d| d.0 * displacement_factor).collect::<Vec<_>>().into(),
        v_um: field.displacement.iter().map(|d| d.1 * displacement_factor).collect::<Vec<_>>().into(),
    })
}

/// Several quantities at one instant with the grid's node positions (the CLI's `fields --json`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FieldSnapshot {
    pub model: ModelKind,
    pub detachment: f64,
    pub amplitude_deg: f64,
    pub time_ms: f64,
    #[serde(flatten)]
    pub grid: GridPositions,
    pub u_um: Samples,
    pub v_um: Samples,
    /// By quantity name.
    pub fields: BTreeMap<&'static str, FieldValuesReport>,
}

/// One detachment size of the threshold path.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(non_snake_case)]
pub struct ThresholdRowReport {
    pub detachment: f64,
    pub amplitudes_deg: Vec<f64>,
    /// G_max per amplitude, nondimensional.
    pub G_max: Vec<f64>,
    pub g_max_j_m2: Samples,
    /// None when G_max stays on one side of 4γ over 10°–50°.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "number | null"))]
    pub critical_amplitude_deg: Option<f64>,
    /// Where G_max lies against 4γ over 10°–50° (tells "every amplitude" from "none" where there is no A_cr).
    pub growth: GrowthWindow,
    /// γ_cr = G_max/4 per amplitude (J/m²): the bond energy below which each saccade extends the detachment.
    pub critical_bond_energy_j_m2: Samples,
    pub omega: Vec<f64>,
    pub frequency_hz: Samples,
    /// Whether each frequency's mode belongs to the excited family (v even in φ).
    pub symmetric: Vec<bool>,
}

impl ThresholdRowReport {
    pub fn new(row: &ThresholdRow, amplitudes_deg: &[f64], scales: &crate::params::Scales) -> Self {
        Self {
            detachment: row.detachment,
            amplitudes_deg: amplitudes_deg.to_vec(),
            G_max: row.g_max.clone(),
            g_max_j_m2: row.g_max.iter().map(|g| g * scales.energy_release_j_m2).collect::<Vec<_>>().into(),
            critical_amplitude_deg: row.critical_amplitude_deg,
            growth: row.growth,
            critical_bond_energy_j_m2: row.g_max.iter().map(|g| g * scales.energy_release_j_m2 / 4.0).collect::<Vec<_>>().into(),
            omega: row.omega.clone(),
            frequency_hz: row.omega.iter().map(|&w| scales.frequency_hz(w)).collect::<Vec<_>>().into(),
            symmetric: row.symmetric.clone(),
        }
    }
}

/// The threshold path over detachment sizes (the CLI's `threshold --json`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(non_snake_case)]
pub struct ThresholdTable {
    pub model: ModelKind,
    pub detachment: Vec<f64>,
    pub amplitudes: Vec<f64>,
    /// G_max[δ][A], nondimensional.
    pub G_max: Vec<Vec<f64>>,
    pub critical_amplitude: Vec<Option<f64>>,
    /// Per δ: where G_max lies against 4γ over 10°–50° ("every_amplitude", "no_amplitude", "some_amplitudes").
    pub growth: Vec<GrowthWindow>,
    /// γ_cr[δ][A] = G_max/4 (J/m²).
    pub critical_bond_energy_j_m2: Vec<Vec<f64>>,
    /// Ã_cr = A_cr/(4γ) (Eq. 3.31), in °·m²/J.
    pub critical_amplitude_per_bond_energy: Vec<Option<f64>>,
    pub stability: Vec<&'static str>,
    pub bond_energy_j_m2: f64,
    pub rows: Vec<ThresholdRowReport>,
}

impl ThresholdTable {
    pub fn new(model: ModelKind, bond_energy_j_m2: f64, detachments: &[f64], amplitudes: &[f64], rows: Vec<ThresholdRowReport>) -> Result<Self> {
        let critical: Vec<Option<f64>> = rows.iter().map(|r| r.critical_amplitude_deg).collect();
        let per_bond = 1.0 / (4.0 * bond_energy_j_m2);
        Ok(Self {
            model,
            detachment: detachments.to_vec(),
            amplitudes: amplitudes.to_vec(),
            G_max: rows.iter().map(|r| r.G_max.clone()).collect(),
            growth: rows.iter().map(|r| r.growth).collect(),
            critical_bond_energy_j_m2: rows.iter().map(|r| r.critical_bond_energy_j_m2.0.clone()).collect(),
            critical_amplitude_per_bond_energy: critical.iter().map(|c| c.map(|a| a * per_bond)).collect(),
            stability: threshold_stability(detachments, &critical)?,
            critical_amplitude: critical,
            bond_energy_j_m2,
            rows,
        })
    }
}

/// Where a growing detachment stops (δ is nondimensional; × R̄ for mm).
pub type ProgressionReport = Progression;

/// Everything the page needs to build its controls, in one object (the wasm export `catalog()`).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Serialize)]
pub struct Catalog {
    pub inputs: &'static [InputSpec],
    pub defaults: Inputs,
    pub models: Vec<ModelInfo>,
    /// Named sets of input values (`--configuration`), which the page shows beside the models.
    pub configurations: &'static [crate::app::catalog::Configuration],
    pub quantities: Vec<crate::outputs::fields::QuantityInfo>,
}

/// A model as the page lists it.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Serialize)]
pub struct ModelInfo {
    pub name: &'static str,
    pub label: &'static str,
    pub help: &'static str,
    /// Whether the basis counts (v_n, v_j, u_n, u_j) apply.
    pub uses_basis: bool,
    /// Whether the mesh inputs apply.
    pub uses_mesh: bool,
    /// Whether it has radial displacement.
    pub radial_motion: bool,
    /// Whether its answers are converged (not properties of a fixed small basis).
    pub converged: bool,
    /// What it assumes beyond the seed's equations.
    pub assumptions: &'static str,
    /// Why its answers differ from the converged model's.
    pub why_it_differs: &'static str,
    /// Whether a basis takes long enough (≳ 0.1 s) to be built off the page's main thread.
    pub slow: bool,
}

/// The catalog.
pub fn catalog() -> Catalog {
    Catalog {
        inputs: inputs(),
        defaults: Inputs::default(),
        models: ModelKind::ALL
            .iter()
            .map(|&m| {
                let caps = m.caps();
                ModelInfo {
                    name: m.name(),
                    label: m.label(),
                    help: m.help(),
                    uses_basis: caps.uses_basis,
                    uses_mesh: caps.uses_mesh,
                    radial_motion: caps.radial_motion,
                    converged: caps.converged,
                    assumptions: caps.assumptions,
                    why_it_differs: caps.why_it_differs,
                    slow: caps.slow,
                }
            })
            .collect(),
        configurations: crate::app::catalog::CONFIGURATIONS,
        quantities: crate::outputs::fields::Quantity::ALL.iter().map(|&q| q.info()).collect(),
    }
}

