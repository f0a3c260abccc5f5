//! The in-browser suite: the solver compiled to wasm32 and run in headless Chromium reproduces the
//! native values (tests/fixtures/native_reference.json) to rounding, and the JS boundary reports
//! errors with the offending field. The reports the wasm API returns equal, field by field, what the
//! CLI prints with `--json` for the same inputs (`reports` in the fixture, every model).
#![cfg(target_arch = "wasm32")]

use serde::Serialize;
use serde_json::Value;
use js_sys::{Array, Float64Array, Object, Reflect};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

use vitreous::params::{Inputs, ModelKind};
use vitreous::saccade::Saccade;
use vitreous::solver::Solver;
use vitreous::special::bessel_j;

wasm_bindgen_test_configure!(run_in_browser);

mod common;

fn reference() -> Value {
    serde_json::from_str(include_str!("fixtures/native_reference.json")).unwrap()
}

fn assert_rel(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol * b.abs().max(1e-300), "{what}: wasm {a:e} vs native {b:e}");
}

#[wasm_bindgen_test]
fn bessel_and_saccade_match_native() {
    let r = reference();
    for case in r["bessel_j"].as_array().unwrap() {
        let (nu, x, v) = (case[0].as_f64().unwrap(), case[1].as_f64().unwrap(), case[2].as_f64().unwrap());
        assert_rel(bessel_j(nu, x).unwrap().value, v, 1e-13, "J");
    }
    let s = Saccade::new(20.0, None).unwrap();
    for (a, b) in s.coefficients.iter().zip(r["saccade_20deg"].as_array().unwrap()) {
        assert_rel(*a, b.as_f64().unwrap(), 1e-13, "saccade coefficient");
    }
}

#[wasm_bindgen_test]
fn both_models_match_native() {
    let r = reference();
    for model in [ModelKind::Constrained, ModelKind::Full] {
        let native = &r["models"][model.name()];
        let solver = Solver::new(&Inputs { model, ..Default::default() }).unwrap();
        for (m, w) in solver.basis.modes.iter().zip(native["omega"].as_array().unwrap()) {
            assert_rel(m.omega, w.as_f64().unwrap(), 1e-11, "omega");
        }
        for (m, p) in solver.basis.modes.iter().zip(native["participation"].as_array().unwrap()) {
            // Antisymmetric participations are zero: compare on the symmetric modes' scale.
            assert!((m.participation - p.as_f64().unwrap()).abs() <= 1e-10, "participation");
        }
        let curve = solver.energy_release(20.0).unwrap();
        assert_rel(curve.g_max, native["g_max_20deg"].as_f64().unwrap(), 1e-9, "G_max");
        assert_rel(curve.time_of_max, native["time_of_max_20deg"].as_f64().unwrap(), 1e-6, "time of G_max");
    }
}

#[wasm_bindgen_test]
fn js_boundary_builds_a_solver_and_reports_bad_fields() {
    let inputs = vitreous::wasm::default_inputs();
    let solver = vitreous::wasm::WasmSolver::new(inputs.clone()).unwrap();
    let modes = solver.modes();
    let count = js_sys::Reflect::get(&modes, &"count".into()).unwrap().as_f64().unwrap();
    assert_eq!(count, 18.0);
    let field = solver.field(20.0, 0.03, "sigma_phiphi", 17, 13).unwrap();
    let values: js_sys::Float64Array = js_sys::Reflect::get(&field, &"values".into()).unwrap().into();
    assert_eq!(values.length(), 17 * 13);
    // Node positions are shared by the fields of one grid, and follow a new grid size.
    let get = |o: &JsValue, k: &str| js_sys::Reflect::get(o, &k.into()).unwrap();
    let later = solver.field(20.0, 0.05, "v", 17, 13).unwrap();
    assert!(js_sys::Object::is(&get(&field, "x_mm"), &get(&later, "x_mm")), "same x_mm array for the same grid");
    let mode = solver.mode_field(0, "v", 17, 13).unwrap();
    assert!(js_sys::Object::is(&get(&field, "y_mm"), &get(&mode, "y_mm")), "same y_mm array for a mode shape on that grid");
    let finer = solver.field(20.0, 0.05, "v", 21, 13).unwrap();
    let x: js_sys::Float64Array = get(&finer, "x_mm").into();
    assert_eq!(x.length(), 21 * 13, "a new grid size brings new positions");
    let first: js_sys::Float64Array = get(&field, "x_mm").into();
    assert_eq!(first.get_index(0), x.get_index(0), "both grids start at the eye centre");
    js_sys::Reflect::set(&inputs, &"poisson".into(), &JsValue::from(0.5)).unwrap();
    let err = vitreous::wasm::WasmSolver::new(inputs).err().expect("ν = 0.5 is rejected");
    assert_eq!(js_sys::Reflect::get(&err, &"field".into()).unwrap().as_string().as_deref(), Some("poisson"));
}

/// A JS value (plain objects, arrays, `Float64Array`s, numbers, strings, booleans, null) as JSON.
fn to_json(value: &JsValue) -> Value {
    if value.is_null() || value.is_undefined() {
        Value::Null
    } else if let Some(b) = value.as_bool() {
        Value::Bool(b)
    } else if let Some(x) = value.as_f64() {
        serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
    } else if let Some(s) = value.as_string() {
        Value::String(s)
    } else if let Some(samples) = value.dyn_ref::<Float64Array>() {
        Value::Array(samples.to_vec().into_iter().map(|x| serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)).collect())
    } else if Array::is_array(value) {
        Value::Array(value.unchecked_ref::<Array>().iter().map(|item| to_json(&item)).collect())
    } else {
        let object: &Object = value.unchecked_ref();
        Value::Object(Object::keys(object).iter().map(|key| (key.as_string().unwrap(), to_json(&Reflect::get(object, &key).unwrap()))).collect())
    }
}

#[wasm_bindgen_test]
fn wasm_reports_equal_the_cli_field_by_field() {
    use vitreous::wasm::{WasmSolver, js_threshold_row};
    let r = reference();
    let js = |v: &Value| v.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).unwrap();
    let mut failures = Vec::new();
    let mut check = |what: String, cli: &Value, wasm: &JsValue, tol: f64| {
        // The time of a flat maximum moves with last-bit changes of G.
        let tol = |path: &str| if path.contains("time_of_max") { 1e-6 } else { tol };
        common::compare_json(&what, cli, &to_json(wasm), &tol, &mut failures);
    };
    let saccade = WasmSolver::new(js(&serde_json::json!({}))).unwrap().saccade(20.0).unwrap();
    check("saccade".into(), &r["saccade_report"], &saccade, 1e-12);
    for case in r["reports"].as_array().unwrap() {
        let inputs = &case["inputs"];
        // FE: faer's kernels sum in a different order in wasm (no SIMD), so eigenvectors agree to
        // the Lanczos tolerance's rounding, not to the last bit.
        let tol = if inputs["model"].as_str().is_some_and(|m| m.starts_with("fe")) { 1e-7 } else { 1e-9 };
        let solver = WasmSolver::new(js(inputs)).unwrap();
        check(format!("{inputs} modes"), &case["modes"], &solver.modes(), tol);
        check(format!("{inputs} err"), &case["err"], &solver.energy_release(20.0).unwrap(), tol);
        // The CLI prints every quantity of one frame under `fields`; the wasm frame is one quantity.
        let mut frame = case["fields"].clone();
        let quantity = frame["fields"]["sigma_rphi"].clone();
        let frame = frame.as_object_mut().unwrap();
        for context in ["model", "detachment", "amplitude_deg", "time_ms", "fields"] {
            frame.remove(context);
        }
        frame.extend(quantity.as_object().unwrap().clone());
        check(format!("{inputs} field"), &Value::Object(frame.clone()), &solver.field(20.0, 0.03, "sigma_rphi", 9, 7).unwrap(), tol);
        let row = js_threshold_row(js(inputs), 0.236, vec![15.0, 20.0, 25.0]).unwrap();
        check(format!("{inputs} threshold row"), &case["threshold"]["rows"][0], &row, tol);
    }
    assert!(failures.is_empty(), "wasm and CLI reports differ:\n{}", failures.join("\n"));
}
