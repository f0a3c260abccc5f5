//! The WebAssembly boundary (docs/API.md): the structs of `report.rs` serialised to plain JS
//! objects, their [`Samples`](crate::app::report::Samples) as `Float64Array`s, every error a JS `Error`
//! with a `field` property where it belongs to an input. Nothing else lives here.

use std::cell::RefCell;

use js_sys::{Array, Float64Array, Object, Reflect, Uint8Array};
use serde::Serialize;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

use crate::app::report::catalog;
use crate::error::VitreousError;
use crate::outputs::fields::{FieldGrid, Quantity};
use crate::app::inputs::Inputs;
use crate::params::detachment_range;
use crate::app::report::{
    EnergyReleaseReport, GeometryReport, GridPositions, ModeTable, ResponseReport, SaccadeReport, Snapshot, ThresholdRowReport, TractionReport, field_frame, with_typed_arrays,
};
use crate::app::solver::{self, DEFAULT_PROGRESSION_STEP, MAX_LIST_LENGTH, threshold_row, threshold_stability};

// Types of the exports that are not report structs (those come from their serde definitions).
#[wasm_bindgen(typescript_custom_section)]
const TYPESCRIPT: &'static str = r#"
/** One broken rule: the input it belongs to ("inputs" for a malformed object) and a message. */
export interface InputProblem { field: string; message: string; }
/** Valid detachment sizes δ for an eye. */
export interface DetachmentRange { min: number; max: number; }
/** A field frame with the grid's node positions (shared by every frame of one grid: read, do not write). */
export type FieldFrameWithPositions = FieldFrame & { x_mm: Float64Array; y_mm: Float64Array };
/** Growth along the threshold path: A_cr falls with δ ("unstable"), rises ("stable"), or is not in range. */
export type Stability = "unstable" | "stable" | "none";
/** Every error the solver throws: a message a person can act on and, where it belongs to one input, its key. */
export interface SolverError extends Error { field?: string; }
"#;

/// The one error conversion: message plus the offending input's name.
fn js_error(e: VitreousError) -> JsValue {
    let error = js_sys::Error::new(&e.to_string());
    if let Some(field) = e.field() {
        let _ = Reflect::set(&error, &"field".into(), &field.into());
    }
    error.into()
}

/// Inputs from a plain JS object ([`Inputs::from_json`]): an array, a Date, a Map or any other
/// non-plain object is refused, and a non-finite number is refused under its key (JSON cannot
/// hold NaN, so it would otherwise arrive as null, which means "absent" for optional inputs).
fn parse_inputs(value: JsValue) -> Result<Inputs, JsValue> {
    inputs_from_js(value).map_err(js_error)
}

fn inputs_from_js(value: JsValue) -> Result<Inputs, VitreousError> {
    let plain = |v: &JsValue| {
        v.is_object() && !Array::is_array(v) && {
            let prototype = Object::get_prototype_of(v);
            prototype.is_null() || Object::is(&prototype, &Object::get_prototype_of(&Object::new()))
        }
    };
    if !plain(&value) {
        let what = if Array::is_array(&value) { "an array".to_string() } else if value.is_object() { "an object that is not a plain {…} object".to_string() } else { describe(&value) };
        return Err(VitreousError::invalid("inputs", format!("expected a plain object of inputs (as defaultInputs() returns), got {what}")));
    }
    let object: &Object = value.unchecked_ref();
    for (key, item) in Object::entries(object).iter().map(|e| { let e: Array = e.unchecked_into(); (e.get(0).as_string().unwrap_or_default(), e.get(1)) }) {
        let nested: Vec<(String, JsValue)> = if plain(&item) {
            Object::entries(item.unchecked_ref()).iter().map(|e| { let e: Array = e.unchecked_into(); (format!("{key}.{}", e.get(0).as_string().unwrap_or_default()), e.get(1)) }).collect()
        } else {
            vec![(key.clone(), item)]
        };
        for (path, item) in nested {
            // A BigInt is not a number here (serde would take 1n as 1).
            if item.is_bigint() {
                return Err(VitreousError::invalid(crate::app::catalog::key_of(&path), format!("must be a number, not a BigInt — '{}'", crate::choice::clip(&path))));
            }
            if let Some(x) = item.as_f64().filter(|x| !x.is_finite()) {
                return Err(VitreousError::invalid(crate::app::catalog::key_of(&path), format!("must be a finite number (got {x}) — '{}'", crate::choice::clip(&path))));
            }
        }
    }
    let json: serde_json::Value = serde_wasm_bindgen::from_value(value).map_err(|e| VitreousError::invalid("inputs", e.to_string()))?;
    Inputs::from_json(json)
}

/// Replaces every `Uint8Array` in `value` (objects and arrays, recursively) by a `Float64Array`
/// over the same bytes: [`Samples`](crate::app::report::Samples) arrive as raw f64 bytes.
fn typed_arrays(value: &JsValue) {
    if let Some(array) = value.dyn_ref::<Array>() {
        for (k, item) in array.iter().enumerate() {
            match item.dyn_ref::<Uint8Array>() {
                // (a list of sampled series, e.g. the traction's one per instant)
                Some(bytes) => array.set(k as u32, Float64Array::new(&bytes.buffer()).into()),
                None => typed_arrays(&item),
            }
        }
        return;
    }
    if !value.is_object() || value.is_instance_of::<Float64Array>() {
        return;
    }
    let object: &Object = value.unchecked_ref();
    for key in Object::keys(object).iter() {
        let Ok(item) = Reflect::get(object, &key) else { continue };
        if let Some(bytes) = item.dyn_ref::<Uint8Array>() {
            let _ = Reflect::set(object, &key, &Float64Array::new(&bytes.buffer()));
        } else if item.is_object() {
            typed_arrays(&item);
        }
    }
}

/// A report as a plain JS object with typed arrays (a report that cannot be serialised is an
/// error, never a silent null).
fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    let serializer = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true).serialize_missing_as_null(true);
    let out = with_typed_arrays(|| value.serialize(&serializer))
        .map_err(|e| js_error(VitreousError::NonConvergence(format!("a report could not be passed to JavaScript: {e}"))))?;
    typed_arrays(&out);
    Ok(out)
}

/// Everything the page builds its controls from: inputs (name, unit, range, default, help),
/// models and field quantities (see `catalog.rs`).
#[wasm_bindgen(js_name = catalog, unchecked_return_type = "Catalog")]
pub fn js_catalog() -> Result<JsValue, JsValue> {
    to_js(&catalog())
}

/// The inputs' defaults (the seed's values).
#[wasm_bindgen(js_name = defaultInputs, unchecked_return_type = "Inputs")]
pub fn default_inputs() -> Result<JsValue, JsValue> {
    to_js(&Inputs::default())
}

/// Validation messages for `inputs`: [] when valid, else [{field, message}].
/// `inputs` with the values of the configuration named `name` (the catalog's `configurations`):
/// the page's rule is the CLI's `--configuration` (`Inputs::configure`).
#[wasm_bindgen(unchecked_return_type = "Inputs")]
pub fn configure(#[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue, name: &str) -> Result<JsValue, JsValue> {
    let mut inputs = parse_inputs(inputs)?;
    inputs.configure(crate::app::catalog::configuration(name).map_err(js_error)?).map_err(js_error)?;
    to_js(&inputs)
}

#[wasm_bindgen(js_name = checkInputs, unchecked_return_type = "InputProblem[]")]
pub fn check_inputs(#[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue) -> Array {
    let out = Array::new();
    let error = inputs_from_js(inputs).and_then(|i| solver::check(&i).map(|_| ())).err().map(|e| (e.field().unwrap_or("inputs").to_string(), e.to_string()));
    if let Some((field, message)) = error {
        let entry = Object::new();
        let _ = Reflect::set(&entry, &"field".into(), &field.into());
        let _ = Reflect::set(&entry, &"message".into(), &message.into());
        out.push(&entry);
    }
    out
}

/// What to know about the saccade of the inputs (their amplitude, peak velocity and onset): outside
/// the law's fitted range, or where its peak velocity falls with the amplitude
/// ([`solver::saccade_caveats`]: the CLI prints the same lines).
#[wasm_bindgen(js_name = saccadeCaveats)]
pub fn js_saccade_caveats(#[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue) -> Result<Vec<String>, JsValue> {
    let inputs = parse_inputs(inputs)?;
    // caveats of a valid input set only (the check builds no basis)
    solver::check(&inputs).map_err(js_error)?;
    Ok(solver::saccade_caveats(&inputs))
}

/// How many symmetry families the inputs' basis solves ([`solver::family_count`]): where two (the
/// physical configuration), the page solves the second in a worker of its own (`otherFamily`)
/// while its solver worker solves the first (`SolverBuild`).
#[wasm_bindgen(js_name = familyCount)]
pub fn js_family_count(#[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue) -> Result<u32, JsValue> {
    let inputs = parse_inputs(inputs)?;
    solver::family_count(&inputs).map(|n| n as u32).map_err(js_error)
}

/// The second symmetry family of the inputs' finite-element basis, as the numbers
/// `SolverBuild.finish` takes for the same inputs.
#[wasm_bindgen(js_name = otherFamily)]
pub fn js_other_family(#[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue) -> Result<Vec<f64>, JsValue> {
    let inputs = parse_inputs(inputs)?;
    solver::other_family(&inputs).map_err(js_error)
}

/// A finite-element Solver under way: the constructor solves the basis's excited family;
/// `finish` takes the other family from `otherFamily` (another worker's, for the same inputs) or,
/// without it, solves it, and gives the Solver — the same as `new Solver(inputs)` to the last bit.
#[wasm_bindgen(js_name = SolverBuild)]
pub struct WasmSolverBuild {
    inner: solver::SolverBuild,
}

#[wasm_bindgen(js_class = SolverBuild)]
impl WasmSolverBuild {
    #[wasm_bindgen(constructor)]
    pub fn new(#[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue) -> Result<WasmSolverBuild, JsValue> {
        let inputs = parse_inputs(inputs)?;
        Ok(Self { inner: solver::SolverBuild::start(&inputs).map_err(js_error)? })
    }

    /// The Solver (this build is used up).
    pub fn finish(self, other: Option<Vec<f64>>) -> Result<WasmSolver, JsValue> {
        Ok(WasmSolver { inner: self.inner.finish(other.as_deref()).map_err(js_error)?, grid: RefCell::new(None) })
    }
}

/// The key of the inputs' modal basis: inputs with equal keys share one basis (`Solver.adopt`),
/// however their saccade, bond energy and damping differ.
#[wasm_bindgen(js_name = basisKey)]
pub fn js_basis_key(#[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue) -> Result<String, JsValue> {
    let inputs = parse_inputs(inputs)?;
    serde_json::to_string(&inputs.basis_inputs()).map_err(|e| js_error(VitreousError::NonConvergence(format!("the inputs could not be written as a key: {e}"))))
}

/// Valid detachment sizes for the inputs' geometry.
#[wasm_bindgen(js_name = detachmentRange, unchecked_return_type = "DetachmentRange")]
pub fn js_detachment_range(#[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue) -> Result<JsValue, JsValue> {
    let inputs = parse_inputs(inputs)?;
    // The geometry's own inputs must be valid for the range to mean anything (else NaN bounds).
    if let Err(e) = solver::check(&crate::app::inputs::Inputs { detachment: 0.01, ..inputs.clone() })
        && matches!(e.field(), Some("eye_radius_mm" | "lens_distance_mm"))
    {
        return Err(js_error(e));
    }
    let (min, max) = detachment_range(inputs.lens_distance_mm / inputs.eye_radius_mm);
    #[derive(Serialize)]
    struct Range {
        min: f64,
        max: f64,
    }
    to_js(&Range { min, max })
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
    x_mm: JsValue,
    y_mm: JsValue,
}

#[wasm_bindgen(js_class = Solver)]
impl WasmSolver {
    #[wasm_bindgen(constructor)]
    pub fn new(#[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue) -> Result<WasmSolver, JsValue> {
        let inputs = parse_inputs(inputs)?;
        Ok(Self { inner: solver::Solver::new(&inputs).map_err(js_error)?, grid: RefCell::new(None) })
    }

    /// Takes `inputs` on this solver's basis when they differ from its own only in what never
    /// enters a mode shape or a frequency (the saccade, the bond energy, the damping:
    /// `basisKey`): true, and the answers follow the new inputs at once. False, changing nothing,
    /// when they need another basis (build a new Solver).
    pub fn adopt(&mut self, #[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue) -> Result<bool, JsValue> {
        let inputs = parse_inputs(inputs)?;
        match self.inner.reusing(&inputs) {
            None => Ok(false),
            Some(solver) => {
                // the field grid depends on the shapes only: it stays
                self.inner = solver.map_err(js_error)?;
                Ok(true)
            }
        }
    }

    /// Outline, interface and points a, b in mm (x along the axis towards the posterior pole).
    #[wasm_bindgen(unchecked_return_type = "GeometryReport")]
    pub fn geometry(&self) -> Result<JsValue, JsValue> {
        to_js(&GeometryReport::new(&self.inner.basis.eye, self.inner.inputs.eye_radius_mm))
    }

    /// The modes, ascending in ω.
    #[wasm_bindgen(unchecked_return_type = "ModeTable")]
    pub fn modes(&self) -> Result<JsValue, JsValue> {
        to_js(&ModeTable::new(&self.inner))
    }

    /// The saccade profile sampled over twice its duration.
    #[wasm_bindgen(unchecked_return_type = "SaccadeReport")]
    pub fn saccade(&self, #[wasm_bindgen(unchecked_param_type = "number")] amplitude_deg: JsValue) -> Result<JsValue, JsValue> {
        to_js(&SaccadeReport::new(&self.inner.saccade(number("amplitude_deg", &amplitude_deg)?).map_err(js_error)?))
    }

    /// Modal coordinates η(t), mode-major.
    #[wasm_bindgen(unchecked_return_type = "ResponseReport")]
    pub fn response(&self, #[wasm_bindgen(unchecked_param_type = "number")] amplitude_deg: JsValue) -> Result<JsValue, JsValue> {
        let response = self.inner.response(number("amplitude_deg", &amplitude_deg)?).map_err(js_error)?;
        to_js(&ResponseReport::new(&self.inner, &response))
    }

    /// G(t), its maximum and the critical level 4γ.
    #[wasm_bindgen(js_name = energyRelease, unchecked_return_type = "EnergyReleaseReport")]
    pub fn energy_release(&self, #[wasm_bindgen(unchecked_param_type = "number")] amplitude_deg: JsValue) -> Result<JsValue, JsValue> {
        let amplitude_deg = number("amplitude_deg", &amplitude_deg)?;
        let report = EnergyReleaseReport::new(&self.inner, amplitude_deg).map_err(js_error)?;
        // web-sys's job: the answer's caveats (the same text the CLI prints to stderr) in the console.
        for caveat in solver::caveats(&self.inner.inputs, amplitude_deg) {
            web_sys::console::warn_1(&caveat.into());
        }
        to_js(&report)
    }

    fn grid(&self, nr: usize, nphi: usize) -> Result<std::cell::Ref<'_, CachedGrid>, JsValue> {
        let stale = self.grid.borrow().as_ref().is_none_or(|c| c.grid.radial_nodes != nr || c.grid.angular_nodes != nphi);
        if stale {
            let grid = FieldGrid::new(&self.inner.basis, nr, nphi).map_err(js_error)?;
            let positions = to_js(&GridPositions::new(&grid, self.inner.inputs.eye_radius_mm))?;
            let get = |key: &str| Reflect::get(&positions, &key.into()).unwrap_or(JsValue::NULL);
            *self.grid.borrow_mut() = Some(CachedGrid { x_mm: get("x_mm"), y_mm: get("y_mm"), grid });
        }
        Ok(std::cell::Ref::map(self.grid.borrow(), |c| c.as_ref().expect("grid just built")))
    }

    fn frame(&self, snapshot: Snapshot, quantity: JsValue, nr: JsValue, nphi: JsValue) -> Result<JsValue, JsValue> {
        let quantity = quantity.as_string().ok_or_else(|| js_error(VitreousError::invalid("quantity", format!("must be a quantity name such as \"v\" (got {})", describe(&quantity)))))?;
        let quantity = Quantity::parse(&quantity).map_err(js_error)?;
        let cached = self.grid(whole_number("nr", &nr)?, whole_number("nphi", &nphi)?)?;
        let frame = to_js(&field_frame(&self.inner, &cached.grid, snapshot, quantity).map_err(js_error)?)?;
        let _ = Reflect::set(&frame, &"x_mm".into(), &cached.x_mm);
        let _ = Reflect::set(&frame, &"y_mm".into(), &cached.y_mm);
        Ok(frame)
    }

    /// A field at time `time_s` of the saccade of amplitude `amplitude_deg`.
    #[wasm_bindgen(unchecked_return_type = "FieldFrameWithPositions")]
    pub fn field(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] amplitude_deg: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] time_s: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Quantity")] quantity: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] nr: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] nphi: JsValue,
    ) -> Result<JsValue, JsValue> {
        let snapshot = Snapshot::Response { amplitude_deg: number("amplitude_deg", &amplitude_deg)?, time_s: number("time_s", &time_s)? };
        self.frame(snapshot, quantity, nr, nphi)
    }

    /// The normal and shear traction of the gel on the retina at `points` wall points and `samples`
    /// instants of the saccade of amplitude `amplitude_deg` and the decay after it.
    #[wasm_bindgen(unchecked_return_type = "TractionReport")]
    pub fn traction(&self, #[wasm_bindgen(unchecked_param_type = "number")] amplitude_deg: JsValue, #[wasm_bindgen(unchecked_param_type = "number")] points: JsValue, #[wasm_bindgen(unchecked_param_type = "number")] samples: JsValue) -> Result<JsValue, JsValue> {
        let report = TractionReport::new(&self.inner, number("amplitude_deg", &amplitude_deg)?, whole_number("points", &points)?, whole_number("samples", &samples)?).map_err(js_error)?;
        to_js(&report)
    }

    /// Mode `mode_index`'s shape (η = 1), normalised to a largest magnitude of 1.
    #[wasm_bindgen(js_name = modeField, unchecked_return_type = "FieldFrameWithPositions")]
    pub fn mode_field(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] mode_index: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Quantity")] quantity: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] nr: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] nphi: JsValue,
    ) -> Result<JsValue, JsValue> {
        self.frame(Snapshot::Mode { index: whole_number("mode_index", &mode_index)? }, quantity, nr, nphi)
    }
}

/// A JS number that must be a whole number ≥ 0 (counts, indices): JS would otherwise truncate
/// 2.5 and wrap −1 to 4294967295 on the way into a usize.
fn whole_number(field: &'static str, value: &JsValue) -> Result<usize, JsValue> {
    let value = number(field, value)?;
    if value.is_finite() && value >= 0.0 && value.fract() == 0.0 && value <= 1e9 {
        Ok(value as usize)
    } else {
        Err(js_error(VitreousError::invalid(field, format!("must be a whole number ≥ 0 (got {})", crate::choice::number_text(value)))))
    }
}

/// A JS number, anything else (a BigInt, a string, undefined …) refused under `field`: a parameter
/// typed f64 would leave the conversion to the glue, which throws a TypeError naming no input for a
/// BigInt and turns a string into NaN or a number silently. Range checks are the callee's.
fn number(field: &'static str, value: &JsValue) -> Result<f64, JsValue> {
    value.as_f64().ok_or_else(|| js_error(VitreousError::invalid(field, format!("must be a number (got {})", describe(value)))))
}

/// A short description of a JS value for messages.
fn describe(value: &JsValue) -> String {
    match value.as_f64() {
        Some(x) => format!("the number {}", crate::choice::number_text(x)),
        None => value.js_typeof().as_string().unwrap_or_default(),
    }
}

/// Most amplitudes one `thresholdRow` call takes: each costs a G(t) curve (≈ 0.13 s with the
/// largest Ritz basis, 16,16,16,16), so a call stays under about 8 s; a longer list is refused with
/// this cap in the message, to be split into several calls (the page's rows take 9).
pub const MAX_ROW_AMPLITUDES: usize = 60;

/// A list of numbers from JS (an `Array` or a `Float64Array`), its length checked against `most`
/// before anything is copied into the instance's memory (which never shrinks: a refused list of
/// 2²⁷ doubles used to grow it to 1 GiB), each entry a number (a BigInt or a string is refused
/// under `field`, never coerced). `nan_allowed` lets NaN stand for "none".
fn number_list(field: &'static str, value: &JsValue, nan_allowed: bool, most: usize) -> Result<Vec<f64>, JsValue> {
    let refuse = |message: String| js_error(VitreousError::invalid(field, message));
    let length = if let Some(typed) = value.dyn_ref::<Float64Array>() {
        typed.length()
    } else if Array::is_array(value) {
        value.unchecked_ref::<Array>().length()
    } else {
        return Err(refuse(format!("must be an array of numbers (got {})", describe(value))));
    };
    solver::check_list_count(field, length as usize, most).map_err(js_error)?;
    if let Some(typed) = value.dyn_ref::<Float64Array>() {
        return Ok(typed.to_vec());
    }
    value
        .unchecked_ref::<Array>()
        .iter()
        .enumerate()
        .map(|(k, item)| match item.as_f64() {
            Some(x) if x.is_finite() || (nan_allowed && x.is_nan()) => Ok(x),
            _ => Err(refuse(format!("entry {k} must be a finite number (got {})", describe(&item)))),
        })
        .collect()
}

/// One detachment size of the threshold path (for a Web Worker loop).
#[wasm_bindgen(js_name = thresholdRow, unchecked_return_type = "ThresholdRowReport")]
pub fn js_threshold_row(
    #[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] detachment: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number[] | Float64Array")] amplitudes_deg: JsValue,
) -> Result<JsValue, JsValue> {
    let detachment = number("detachment", &detachment)?;
    let amplitudes_deg = number_list("amplitudes", &amplitudes_deg, false, MAX_ROW_AMPLITUDES)?;
    let inputs = parse_inputs(inputs)?;
    let problem = inputs.problem().map_err(js_error)?;
    let row = threshold_row(&inputs, detachment, &amplitudes_deg).map_err(js_error)?;
    to_js(&ThresholdRowReport::new(&row, &amplitudes_deg, &problem.scales))
}

/// "unstable" / "stable" / "none" along a threshold path (NaN = no critical amplitude).
#[wasm_bindgen(js_name = thresholdStability, unchecked_return_type = "Stability[]")]
pub fn js_threshold_stability(
    #[wasm_bindgen(unchecked_param_type = "number[] | Float64Array")] detachments: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number[] | Float64Array")] critical_amplitude_deg: JsValue,
) -> Result<Array, JsValue> {
    let detachments = number_list("detachments", &detachments, false, MAX_LIST_LENGTH)?;
    let critical_amplitude_deg = number_list("critical_amplitude_deg", &critical_amplitude_deg, true, MAX_LIST_LENGTH)?;
    let critical: Vec<Option<f64>> = critical_amplitude_deg.iter().map(|&a| a.is_finite().then_some(a)).collect();
    Ok(threshold_stability(&detachments, &critical).map_err(js_error)?.into_iter().map(JsValue::from).collect())
}

/// Growth of the detachment from `inputs.detachment` under `inputs.amplitude_deg`.
#[wasm_bindgen(unchecked_return_type = "Progression")]
pub fn progression(#[wasm_bindgen(unchecked_param_type = "Inputs")] inputs: JsValue) -> Result<JsValue, JsValue> {
    let inputs = parse_inputs(inputs)?;
    to_js(&solver::progression(&inputs, DEFAULT_PROGRESSION_STEP).map_err(js_error)?)
}
