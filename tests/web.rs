//! The in-browser suite: the solver compiled to wasm32 and run in headless Chromium reproduces the
//! native values (tests/fixtures/native_reference.json) to rounding, and the JS boundary reports
//! errors with the offending field.
#![cfg(target_arch = "wasm32")]

use serde_json::Value;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

use vitreous::params::{Inputs, ModelKind};
use vitreous::saccade::Saccade;
use vitreous::solver::Solver;
use vitreous::special::bessel_j;

wasm_bindgen_test_configure!(run_in_browser);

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
