//! Shared test helpers: fixture loading and NaN-failing comparisons.
#![allow(dead_code)]

use serde_json::Value;

/// Parses `tests/fixtures/<name>`.
pub fn fixture(name: &str) -> Value {
    let path = format!("{}/tests/fixtures/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Numbers of a JSON array.
pub fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().expect("array").iter().map(|x| x.as_f64().expect("number")).collect()
}

/// |a − b| ≤ tol·max(|b|, floor); NaN fails.
pub fn close(a: f64, b: f64, tol: f64, floor: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(floor)
}

/// Asserts [`close`] with a message.
#[track_caller]
pub fn assert_close(a: f64, b: f64, tol: f64, floor: f64, what: &str) {
    assert!(close(a, b, tol, floor), "{what}: got {a:e}, expected {b:e} (rel tol {tol:e}, floor {floor:e})");
}
