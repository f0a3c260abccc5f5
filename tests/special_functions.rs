//! Bessel J_ν, Y_ν and derivatives against mpmath (tests/fixtures/bessel.json, gen_bessel.py):
//! relative error ≤ 1e-10 away from zeros, ≤ 1e-10 × envelope near them.

mod common;
use common::fixture;
use vitreous::special::{bessel_j, bessel_y};

fn check(got: f64, expected: f64, near_zero: bool, envelope: f64) -> Option<f64> {
    let err = if near_zero { (got - expected).abs() / envelope } else { (got - expected).abs() / expected.abs() };
    if err.is_nan() { Some(f64::INFINITY) } else if err > 1e-10 { Some(err) } else { None }
}

#[test]
fn bessel_functions_match_mpmath() {
    let data = fixture("bessel.json");
    let mut failures = Vec::new();
    let mut checked = 0;
    for case in data["cases"].as_array().unwrap() {
        let nu = case["nu"].as_f64().unwrap();
        let x = case["x"].as_f64().unwrap();
        let env = case["envelope"].as_f64().unwrap();
        let env_p = case["envelope_p"].as_f64().unwrap();
        let j = bessel_j(nu, x).unwrap();
        for (name, got, key, flag, e) in [("J", j.value, "j", "j_near_zero", env), ("J'", j.slope, "jp", "jp_near_zero", env_p)] {
            checked += 1;
            if let Some(err) = check(got, case[key].as_f64().unwrap(), case[flag].as_bool().unwrap(), e) {
                failures.push(format!("{name}_{nu}({x}) err {err:e}"));
            }
        }
        if let Some(y_ref) = case["y"].as_f64() {
            let y = bessel_y(nu, x).unwrap();
            for (name, got, expected, flag, e) in [("Y", y.value, y_ref, "y_near_zero", env), ("Y'", y.slope, case["yp"].as_f64().unwrap(), "yp_near_zero", env_p)] {
                checked += 1;
                if let Some(err) = check(got, expected, case[flag].as_bool().unwrap(), e) {
                    failures.push(format!("{name}_{nu}({x}) err {err:e}"));
                }
            }
        }
    }
    assert!(checked > 3000, "only {checked} values checked");
    assert!(failures.is_empty(), "{} of {checked} values off:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn bad_arguments_are_errors_not_panics() {
    assert!(bessel_j(1.0, 0.0).is_err());
    assert!(bessel_j(1.0, f64::NAN).is_err());
    assert!(bessel_y(-1.0, 2.0).is_err());
}
