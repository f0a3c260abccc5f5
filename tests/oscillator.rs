//! The closed-form modal oscillator against an independent high-accuracy solution
//! (tests/fixtures/oscillator.json: mpmath convolution, cross-checked with DOP853), and its
//! continuity across critical damping.

mod common;
use common::{fixture, numbers};
use vitreous::oscillator::{CubicPulse, Oscillator};

#[test]
fn closed_form_matches_the_reference_for_every_damping_regime() {
    let data = fixture("oscillator.json");
    let ts = data["ts"].as_f64().unwrap();
    let mut worst: f64 = 0.0;
    for case in data["cases"].as_array().unwrap() {
        let osc = Oscillator { omega: case["omega"].as_f64().unwrap(), zeta: case["zeta"].as_f64().unwrap() };
        let q = numbers(&case["q"]);
        let pulse = CubicPulse { coefficients: [q[0], q[1], q[2], q[3]], duration: ts };
        let (times, eta, eta_dot) = (numbers(&case["times"]), numbers(&case["eta"]), numbers(&case["eta_dot"]));
        let scale_eta = eta.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let scale_dot = eta_dot.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        for k in 0..times.len() {
            let s = osc.response(&pulse, times[k]);
            // Relative to the value, with the case's peak as floor where the response crosses zero.
            let e1 = (s.displacement - eta[k]).abs() / eta[k].abs().max(1e-3 * scale_eta);
            let e2 = (s.velocity - eta_dot[k]).abs() / eta_dot[k].abs().max(1e-3 * scale_dot);
            assert!(e1 <= 1e-9 && e2 <= 1e-9, "ω = {}, ζ = {}, t = {}: η {} vs {}, η̇ {} vs {}", osc.omega, osc.zeta, times[k], s.displacement, eta[k], s.velocity, eta_dot[k]);
            worst = worst.max(e1).max(e2);
        }
    }
    println!("worst relative error {worst:e}");
}

#[test]
fn response_is_continuous_across_critical_damping() {
    let pulse = CubicPulse { coefficients: [0.0, -7.5, 21.0, -14.0], duration: 0.68 };
    let peak = (0..200).map(|k| Oscillator { omega: 6.0, zeta: 1.0 }.response(&pulse, 0.02 * k as f64).displacement.abs()).fold(0.0, f64::max);
    let peak_rate = (0..200).map(|k| Oscillator { omega: 6.0, zeta: 1.0 }.response(&pulse, 0.02 * k as f64).velocity.abs()).fold(0.0, f64::max);
    for t in [0.1, 0.5, 0.68, 1.0, 2.5] {
        let at = |zeta: f64| Oscillator { omega: 6.0, zeta }.response(&pulse, t);
        let critical = at(1.0);
        for eps in [1e-4, 1e-7, 1e-10] {
            for z in [1.0 - eps, 1.0 + eps] {
                let s = at(z);
                // Smooth in ζ: the change is of order eps × the response's peak.
                assert!((s.displacement - critical.displacement).abs() <= 10.0 * eps * peak, "t {t} ζ {z}");
                assert!((s.velocity - critical.velocity).abs() <= 10.0 * eps * peak_rate, "t {t} ζ {z}");
            }
        }
    }
}

#[test]
fn rest_before_the_saccade_and_decay_long_after() {
    let pulse = CubicPulse { coefficients: [1.0, -2.0, 0.5, 0.25], duration: 0.68 };
    for zeta in [0.2, 1.0, 5.0] {
        let o = Oscillator { omega: 6.0, zeta };
        assert_eq!(o.response(&pulse, 0.0).displacement, 0.0);
        let late = o.response(&pulse, 400.0);
        assert!(late.displacement.abs() < 1e-12 && late.velocity.is_finite(), "ζ {zeta}: {late:?}");
    }
}
