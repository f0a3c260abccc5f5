//! The WebAssembly boundary (docs/API.md): thin wrappers over [`crate::solver`], serde objects in,
//! typed arrays out, every error a JS `Error` with a `field` property where it belongs to an input.

use std::cell::RefCell;

use js_sys::{Array, Float64Array, Int32Array, Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::error::VitreousError;
use crate::fields::{FieldGrid, Quantity, QuantityKind};
use crate::geometry::Eye;
use crate::oscillator::State;
use crate::params::{Inputs, detachment_range};
use crate::solver::{self, threshold_row, threshold_stability};

/// The one error conversion: message plus the offending input's name.
fn js_error(e: VitreousError) -> JsValue {
    let error = js_sys::Error::new(&e.to_string());
    if let Some(field) = e.field() {
        let _ = Reflect::set(&error, &"field".into(), &field.into());
    }
    error.into()
}

fn parse_inputs(value: JsValue) -> Result<Inputs, JsValue> {
    serde_wasm_bindgen::from_value(value).map_err(|e| js_error(VitreousError::invalid("inputs", e.to_string())))
}

fn to_js<T: Serialize>(value: &T) -> JsValue {
    value.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).unwrap_or(JsValue::NULL)
}

/// A plain JS object built key by key.
struct Obj(Object);

impl Obj {
    fn new() -> Self {
        Self(Object::new())
    }
    fn set(self, key: &str, value: impl Into<JsValue>) -> Self {
        let _ = Reflect::set(&self.0, &key.into(), &value.into());
        self
    }
    fn array(self, key: &str, values: &[f64]) -> Self {
        self.set(key, Float64Array::from(values))
    }
    fn done(self) -> JsValue {
        self.0.into()
    }
}

fn xy(points: &[(f64, f64)], mm: f64) -> JsValue {
    Obj::new()
        .array("x_mm", &points.iter().map(|p| p.0 * mm).collect::<Vec<_>>())
        .array("y_mm", &points.iter().map(|p| p.1 * mm).collect::<Vec<_>>())
        .done()
}

/// The inputs' defaults (the seed's values).
#[wasm_bindgen(js_name = defaultInputs)]
pub fn default_inputs() -> JsValue {
    to_js(&Inputs::default())
}

/// Validation messages for `inputs`: [] when valid, else [{field, message}].
#[wasm_bindgen(js_name = checkInputs)]
pub fn check_inputs(inputs: JsValue) -> Array {
    let out = Array::new();
    let error = match parse_inputs(inputs) {
        Err(e) => Some(("inputs".to_string(), e.as_string().unwrap_or_else(|| js_sys::Error::from(e).message().into()))),
        Ok(i) => i.problem().err().map(|e| (e.field().unwrap_or("inputs").to_string(), e.to_string())),
    };
    if let Some((field, message)) = error {
        out.push(&Obj::new().set("field", field).set("message", message).done());
    }
    out
}

/// Valid detachment sizes for the inputs' geometry.
#[wasm_bindgen(js_name = detachmentRange)]
pub fn js_detachment_range(inputs: JsValue) -> Result<JsValue, JsValue> {
    let inputs = parse_inputs(inputs)?;
    let (min, max) = detachment_range(inputs.lens_distance_mm / inputs.eye_radius_mm);
    Ok(Obj::new().set("min", min).set("max", max).done())
}

/// One problem with its cached modal basis; amplitude and time can change without recomputing it.
#[wasm_bindgen(js_name = Solver)]
pub struct WasmSolver {
    inner: solver::Solver,
    grid: RefCell<Option<CachedGrid>>,
}

/// The last field grid with its node positions already in JavaScript: they depend on the grid only,
/// so every field on it returns the same two arrays instead of copying them again.
struct CachedGrid {
    grid: FieldGrid,
    x_mm: Float64Array,
    y_mm: Float64Array,
}

#[wasm_bindgen(js_class = Solver)]
impl WasmSolver {
    #[wasm_bindgen(constructor)]
    pub fn new(inputs: JsValue) -> Result<WasmSolver, JsValue> {
        let inputs = parse_inputs(inputs)?;
        Ok(Self { inner: solver::Solver::new(&inputs).map_err(js_error)?, grid: RefCell::new(None) })
    }

    fn mm(&self) -> f64 {
        self.inner.problem.scales.length_m * 1e3
    }

    /// Outline, interface and points a, b in mm (x along the axis towards the posterior pole).
    pub fn geometry(&self) -> JsValue {
        let eye = &self.inner.basis.eye;
        let mm = self.mm();
        let d0 = eye.lens_distance;
        let rc = eye.lens_edge_radius;
        let start = rc.atan2(-d0); // angle about the centre of the point (0, rc)
        let arc: Vec<(f64, f64)> = (0..=180).map(|k| {
            let theta = start - 2.0 * start * k as f64 / 180.0;
            (d0 + theta.cos(), theta.sin())
        }).collect();
        let phi_a = eye.detachment_point_angle();
        let rd = eye.detachment_radius;
        let interface: Vec<(f64, f64)> = (0..=90).map(|k| Eye::position(rd, -phi_a + 2.0 * phi_a * k as f64 / 90.0)).collect();
        let (ax, ay) = Eye::position(rd, phi_a);
        Obj::new()
            .set("eye_radius_mm", mm)
            .set("lens_distance_mm", d0 * mm)
            .set("detachment_radius_mm", rd * mm)
            .set("max_radius_mm", eye.max_radius * mm)
            .set("lens_edge_radius_mm", rc * mm)
            .set("detachment_length_mm", eye.detachment() * mm)
            .set("point_a", Obj::new().set("x_mm", ax * mm).set("y_mm", ay * mm).done())
            .set("point_b", Obj::new().set("x_mm", ax * mm).set("y_mm", -ay * mm).done())
            .set("outline", xy(&arc, mm))
            .set("interface", xy(&interface, mm))
            .done()
    }

    /// Frequencies, damping ratios, participations and labels, ascending.
    pub fn modes(&self) -> JsValue {
        let modes = &self.inner.basis.modes;
        let scales = self.inner.problem.scales;
        let col = |f: &dyn Fn(&crate::modal::Mode) -> f64| modes.iter().map(f).collect::<Vec<_>>();
        let symmetric = Array::new();
        let fields = Array::new();
        for m in modes {
            symmetric.push(&m.symmetric.into());
            fields.push(&(if m.dominant.field == crate::trial::Component::Radial { "u" } else { "v" }).into());
        }
        Obj::new()
            .set("model", self.inner.problem.model.name())
            .set("count", modes.len() as u32)
            .array("omega", &col(&|m| m.omega))
            .array("frequency_hz", &col(&|m| scales.frequency_hz(m.omega)))
            .array("zeta", &col(&|m| m.zeta))
            .array("participation", &col(&|m| m.participation))
            .set("symmetric", symmetric)
            .set("dominant_field", fields)
            .set("n", Int32Array::from(&modes.iter().map(|m| m.dominant.n as i32).collect::<Vec<_>>()[..]))
            .set("j", Int32Array::from(&modes.iter().map(|m| m.dominant.j as i32).collect::<Vec<_>>()[..]))
            .done()
    }

    /// The saccade profile sampled over twice its duration.
    pub fn saccade(&self, amplitude_deg: f64) -> Result<JsValue, JsValue> {
        let s = self.inner.saccade(amplitude_deg).map_err(js_error)?;
        let time: Vec<f64> = (0..=300).map(|k| 2.0 * s.duration_s * k as f64 / 300.0).collect();
        Ok(Obj::new()
            .set("duration_s", s.duration_s)
            .set("peak_time_s", s.peak_time_s)
            .set("peak_velocity_deg_s", s.peak_velocity_deg_s())
            .array("angle_deg", &time.iter().map(|&t| s.angle_deg(t)).collect::<Vec<_>>())
            .array("velocity_deg_s", &time.iter().map(|&t| s.velocity_deg_s(t)).collect::<Vec<_>>())
            .array("time_s", &time)
            .done())
    }

    /// Modal coordinates η(t), mode-major.
    pub fn response(&self, amplitude_deg: f64) -> Result<JsValue, JsValue> {
        let response = self.inner.response(amplitude_deg).map_err(js_error)?;
        let t_end = response.settling_time(6.0);
        let t0 = self.inner.problem.scales.time_s;
        let times: Vec<f64> = (0..=300).map(|k| t_end * k as f64 / 300.0).collect();
        let n = self.inner.basis.modes.len();
        let mut eta = vec![0.0; n * times.len()];
        for (k, states) in response.states_along(&times).iter().enumerate() {
            for (m, s) in states.iter().enumerate() {
                eta[m * times.len() + k] = s.displacement;
            }
        }
        Ok(Obj::new()
            .set("n_modes", n as u32)
            .array("time_s", &times.iter().map(|t| t * t0).collect::<Vec<_>>())
            .array("eta", &eta)
            .done())
    }

    /// G(t) in J/m², its maximum and the critical level 4γ.
    #[wasm_bindgen(js_name = energyRelease)]
    pub fn energy_release(&self, amplitude_deg: f64) -> Result<JsValue, JsValue> {
        let curve = self.inner.energy_release(amplitude_deg).map_err(js_error)?;
        let scales = self.inner.problem.scales;
        let unit = scales.energy_release_j_m2;
        let critical = self.inner.problem.critical_energy_release;
        Ok(Obj::new()
            .array("time_s", &curve.time.iter().map(|t| t * scales.time_s).collect::<Vec<_>>())
            .array("g_j_m2", &curve.g.iter().map(|g| g * unit).collect::<Vec<_>>())
            .set("g_max_j_m2", curve.g_max * unit)
            .set("time_of_max_s", curve.time_of_max * scales.time_s)
            .set("critical_j_m2", critical * unit)
            .set("propagates", curve.g_max >= critical)
            .done())
    }

    fn grid(&self, nr: usize, nphi: usize) -> Result<std::cell::Ref<'_, CachedGrid>, JsValue> {
        let stale = self.grid.borrow().as_ref().is_none_or(|c| c.grid.radial_nodes != nr || c.grid.angular_nodes != nphi);
        if stale {
            let grid = FieldGrid::new(&self.inner.basis, nr, nphi).map_err(js_error)?;
            let mm = self.mm();
            let x_mm = Float64Array::from(&grid.positions().iter().map(|p| p.0 * mm).collect::<Vec<_>>()[..]);
            let y_mm = Float64Array::from(&grid.positions().iter().map(|p| p.1 * mm).collect::<Vec<_>>()[..]);
            *self.grid.borrow_mut() = Some(CachedGrid { grid, x_mm, y_mm });
        }
        Ok(std::cell::Ref::map(self.grid.borrow(), |c| c.as_ref().expect("grid just built")))
    }

    fn field_object(&self, cached: &CachedGrid, states: &[State], acceleration: f64, quantity: &str, normalise: bool) -> Result<JsValue, JsValue> {
        let q = Quantity::parse(quantity).map_err(js_error)?;
        let grid = &cached.grid;
        let field = grid.evaluate(&self.inner.basis, states, acceleration, q).map_err(js_error)?;
        let scales = self.inner.problem.scales;
        let unit = match q.kind() {
            QuantityKind::Displacement => "µm",
            QuantityKind::Stress => "Pa",
            QuantityKind::BodyForce => "N/m³",
        };
        let factor = q.kind().si_factor(&scales);
        let peak = field.values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        // Mode shapes are shown normalised to a largest |value| of 1, their arrows with the same factor.
        let (unit, factor, displacement_factor) = if normalise { ("1", 1.0 / peak.max(f64::MIN_POSITIVE), 1.0 / peak.max(f64::MIN_POSITIVE)) } else { (unit, factor, scales.displacement_um()) };
        let values: Vec<f64> = field.values.iter().map(|v| v * factor).collect();
        let (min, max) = values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        Ok(Obj::new()
            .set("quantity", q.name())
            .set("unit", unit)
            .set("nr", grid.radial_nodes as u32)
            .set("nphi", grid.angular_nodes as u32)
            .set("x_mm", cached.x_mm.clone())
            .set("y_mm", cached.y_mm.clone())
            .array("values", &values)
            .array("u_um", &field.displacement.iter().map(|d| d.0 * displacement_factor).collect::<Vec<_>>())
            .array("v_um", &field.displacement.iter().map(|d| d.1 * displacement_factor).collect::<Vec<_>>())
            .set("min", min)
            .set("max", max)
            .done())
    }

    /// A field at time `time_s` of the saccade of amplitude `amplitude_deg`.
    pub fn field(&self, amplitude_deg: f64, time_s: f64, quantity: &str, nr: usize, nphi: usize) -> Result<JsValue, JsValue> {
        if !(time_s.is_finite() && time_s >= 0.0) {
            return Err(js_error(VitreousError::invalid("time_s", "must be a time ≥ 0")));
        }
        let response = self.inner.response(amplitude_deg).map_err(js_error)?;
        let t = time_s / self.inner.problem.scales.time_s;
        let grid = self.grid(nr, nphi)?;
        self.field_object(&grid, &response.states(t), response.frame.acceleration_at(t), quantity, false)
    }

    /// Mode `mode_index`'s shape (η = 1), normalised to a largest magnitude of 1.
    #[wasm_bindgen(js_name = modeField)]
    pub fn mode_field(&self, mode_index: usize, quantity: &str, nr: usize, nphi: usize) -> Result<JsValue, JsValue> {
        let count = self.inner.basis.modes.len();
        if mode_index >= count {
            return Err(js_error(VitreousError::invalid("mode", format!("must be from 0 to {} (got {mode_index})", count - 1))));
        }
        let mut states = vec![State::default(); count];
        states[mode_index].displacement = 1.0;
        let grid = self.grid(nr, nphi)?;
        self.field_object(&grid, &states, 0.0, quantity, true)
    }
}

/// One detachment size of the threshold path (for a Web Worker loop).
#[wasm_bindgen(js_name = thresholdRow)]
pub fn js_threshold_row(inputs: JsValue, detachment: f64, amplitudes_deg: Vec<f64>) -> Result<JsValue, JsValue> {
    let inputs = parse_inputs(inputs)?;
    let problem = inputs.problem().map_err(js_error)?;
    let row = threshold_row(&inputs, detachment, &amplitudes_deg).map_err(js_error)?;
    let unit = problem.scales.energy_release_j_m2;
    Ok(Obj::new()
        .set("detachment", detachment)
        .array("g_max_j_m2", &row.g_max.iter().map(|g| g * unit).collect::<Vec<_>>())
        .set("critical_amplitude_deg", row.critical_amplitude_deg.unwrap_or(f64::NAN))
        .array("frequency_hz", &row.omega.iter().map(|&w| problem.scales.frequency_hz(w)).collect::<Vec<_>>())
        .done())
}

/// "unstable" / "stable" / "none" along a threshold path (NaN = no critical amplitude).
#[wasm_bindgen(js_name = thresholdStability)]
pub fn js_threshold_stability(detachments: Vec<f64>, critical_amplitude_deg: Vec<f64>) -> Array {
    let critical: Vec<Option<f64>> = critical_amplitude_deg.iter().map(|&a| a.is_finite().then_some(a)).collect();
    threshold_stability(&detachments, &critical).into_iter().map(JsValue::from).collect()
}

/// Growth of the detachment from `inputs.detachment` under `inputs.amplitude_deg`.
#[wasm_bindgen]
pub fn progression(inputs: JsValue) -> Result<JsValue, JsValue> {
    let inputs = parse_inputs(inputs)?;
    let p = solver::progression(&inputs, 0.01).map_err(js_error)?;
    Ok(Obj::new().array("detachment", &p.detachment).set("stopped_at", p.stopped_at).set("reason", p.reason).done())
}
