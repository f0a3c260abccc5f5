//! The `vitreous` command line: JSON shapes scripts rely on, and errors with non-zero exits.

use std::process::Command;

use serde_json::Value;

fn run(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_vitreous")).args(args).output().expect("runs");
    (out.status.success(), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

fn json(args: &[&str]) -> Value {
    let (ok, out, err) = run(args);
    assert!(ok, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: {e}\n{out}"))
}

#[test]
fn saccade_json_has_the_documented_keys() {
    let v = json(&["saccade", "--amplitude", "20", "--json"]);
    assert!((v["duration_s"].as_f64().unwrap() - 0.075).abs() < 1e-12);
    assert!((v["peak_time_s"].as_f64().unwrap() - 0.03).abs() < 1e-12);
    assert!(v["peak_velocity_deg_s"].as_f64().unwrap() > 100.0);
    assert_eq!(v["coefficients"].as_array().unwrap().len(), 6);
}

#[test]
fn modes_are_ascending_with_the_documented_keys() {
    for model in ["constrained", "full", "vonly"] {
        let v = json(&["modes", "--model", model, "--detachment", "0.236", "--json"]);
        assert_eq!(v["model"], model);
        let modes = v["modes"].as_array().unwrap();
        let omegas: Vec<f64> = modes.iter().map(|m| m["omega"].as_f64().unwrap()).collect();
        assert!(omegas.windows(2).all(|w| w[0] <= w[1]));
        for key in ["n", "j", "omega", "zeta", "modal_mass", "participation", "dominant", "coefficients"] {
            assert!(modes[0].get(key).is_some(), "{model}: missing {key}");
        }
    }
}

#[test]
fn err_and_fields_and_threshold_produce_data() {
    let v = json(&["err", "--detachment", "0.236", "--amplitude", "20", "--json"]);
    let g: Vec<f64> = v["G"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert_eq!(g.len(), v["time_s"].as_array().unwrap().len());
    assert!(v["G_max"].as_f64().unwrap() >= g.iter().copied().fold(f64::MIN, f64::max));
    let f = json(&["fields", "--detachment", "0.236", "--amplitude", "20", "--time-ms", "51", "--nr", "9", "--nphi", "7", "--json"]);
    assert_eq!(f["x_mm"].as_array().unwrap().len(), 63);
    assert_eq!(f["fields"]["sigma_phiphi"]["values"].as_array().unwrap().len(), 63);
    let (ok, csv, _) = run(&["fields", "--time-ms", "30", "--nr", "5", "--nphi", "5", "--quantity", "v", "--csv"]);
    assert!(ok && csv.starts_with("x_mm,y_mm,v_um") && csv.lines().count() == 26);
    let t = json(&["threshold", "--detachments", "0.136,0.236", "--amplitudes", "10,30,50", "--json"]);
    assert_eq!(t["G_max"].as_array().unwrap().len(), 2);
    assert_eq!(t["stability"].as_array().unwrap().len(), 2);
}

#[test]
fn bad_input_gives_a_message_and_a_non_zero_exit() {
    for (args, needle) in [
        (vec!["modes", "--poisson", "0.5"], "poisson"),
        (vec!["modes", "--detachment", "0.9"], "detachment"),
        (vec!["modes", "--shear-modulus=-1"], "shear_modulus"),
        (vec!["err", "--amplitude", "120"], "amplitude"),
        (vec!["saccade", "--amplitude", "20", "--peak-velocity", "3000"], "backwards"),
        (vec!["fields", "--time-ms", "20", "--quantity", "lambda", "--model", "full"], "constraint force"),
        (vec!["threshold", "--detachments", "0.1:0.2:1"], "count"),
    ] {
        let (ok, _, err) = run(&args);
        assert!(!ok, "{args:?} should fail");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}
