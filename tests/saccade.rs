//! The saccade (§2.4): the six conditions (2.10), minimum-jerk optimality, monotone profiles.

use vitreous::physics::saccade::{Saccade, duration_s, jerk_form, peak_fraction};

fn jerk(shape: &[f64; 4]) -> f64 {
    let q = jerk_form();
    (0..4).flat_map(|i| (0..4).map(move |j| (i, j))).map(|(i, j)| shape[i] * q[i][j] * shape[j]).sum()
}

fn shape_of(s: &Saccade) -> [f64; 4] {
    [2, 3, 4, 5].map(|k| s.coefficients[k] * s.duration_s.powi(k as i32) / s.amplitude_deg)
}

#[test]
fn all_six_conditions_hold() {
    for a in [10.0, 20.0, 35.0, 50.0] {
        let s = Saccade::new(a, None).unwrap();
        let ts = s.duration_s;
        let tp = s.peak_time_s;
        let scale = [a, a / ts, a / ts / ts];
        let poly = |t: f64, order: usize| -> f64 {
            (order..6).map(|k| (0..order).map(|i| (k - i) as f64).product::<f64>() * s.coefficients[k] * t.powi((k - order) as i32)).sum()
        };
        assert!(poly(0.0, 0).abs() <= 1e-12 * scale[0]);
        assert!(poly(0.0, 1).abs() <= 1e-12 * scale[1]);
        assert!((poly(ts, 0) - a).abs() <= 1e-12 * scale[0], "ψ(ts) = {}", poly(ts, 0));
        assert!(poly(ts, 1).abs() <= 1e-12 * scale[1], "ψ′(ts) = {}", poly(ts, 1));
        assert!(poly(tp, 2).abs() <= 1e-12 * scale[2], "ψ″(tp) = {}", poly(tp, 2));
        assert!((ts - duration_s(a)).abs() < 1e-15 && (tp / ts - peak_fraction(a)).abs() < 1e-12);
        // (2.10e) with a given peak velocity: the family member through it.
        let with_peak = Saccade::new(a, Some(s.peak_velocity_deg_s() * 1.02)).unwrap();
        assert!((with_peak.peak_velocity_deg_s() - 1.02 * s.peak_velocity_deg_s()).abs() <= 1e-12 * scale[1]);
    }
}

#[test]
fn minimum_jerk_member_beats_every_admissible_perturbation() {
    for a in [10.0, 30.0, 50.0] {
        let s = Saccade::new(a, None).unwrap();
        let best = jerk(&shape_of(&s));
        for factor in [0.99, 0.999, 1.001, 1.01] {
            let other = Saccade::new(a, Some(s.peak_velocity_deg_s() * factor)).unwrap();
            assert!(jerk(&shape_of(&other)) > best, "A = {a}, factor {factor}");
        }
    }
}

#[test]
fn velocity_never_negative_over_the_seeds_range() {
    for a in (10..=50).map(f64::from) {
        let s = Saccade::new(a, None).unwrap();
        for k in 0..=2000 {
            let t = s.duration_s * k as f64 / 2000.0;
            assert!(s.velocity_deg_s(t) >= -1e-9, "A = {a}, t = {t}");
        }
        assert_eq!(s.angle_deg(10.0), a);
    }
}

#[test]
fn backwards_running_profiles_are_rejected_with_a_reason() {
    let err = Saccade::new(20.0, Some(2000.0)).unwrap_err();
    assert!(err.to_string().contains("backwards"), "{err}");
    assert_eq!(err.field(), Some("peak_velocity_deg_s"), "{err}");
    // The message states the admissible peak velocities; they hold at their ends.
    let text = err.to_string();
    let high: f64 = text.split(" to ").nth(1).and_then(|t| t.split(' ').next()).and_then(|t| t.parse().ok()).expect("an upper peak velocity in the message");
    assert!(Saccade::new(20.0, Some(high - 1.0)).is_ok(), "{high} − 1 °/s runs one way");
    assert!(Saccade::new(20.0, Some(high + 1.0)).is_err(), "{high} + 1 °/s runs backwards");
    assert!(Saccade::new(0.2, None).is_err());
    // Beyond 67.4° the fitted laws (2.7)-(2.8) give no monotone minimum-jerk member: refused by
    // the validator, naming the amplitude and its largest value.
    for a in [67.5, 70.0, 90.0] {
        let err = Saccade::new(a, None).unwrap_err();
        assert_eq!(err.field(), Some("amplitude_deg"), "{err}");
        assert!(err.to_string().contains("67.4"), "{err}");
    }
    assert!(Saccade::new(f64::NAN, None).is_err());
}

#[test]
fn the_largest_accepted_amplitude_is_where_the_law_stops_moving_one_way() {
    // The constant is 67.41999° (bisection on the profile's monotonicity, before the validator
    // refused larger amplitudes) rounded down: the profile at it runs one way, sampled here.
    use vitreous::physics::saccade::LARGEST_AMPLITUDE_DEG;
    let monotone = |a: f64| {
        let s = Saccade::new(a, None).unwrap();
        (1..4000).all(|i| s.velocity_deg_s(s.duration_s * i as f64 / 4000.0) >= 0.0)
    };
    assert!(monotone(LARGEST_AMPLITUDE_DEG), "the largest accepted amplitude runs one way");
    // Just above the constant the validator refuses, naming the amplitude and its limit.
    let refused = Saccade::new(LARGEST_AMPLITUDE_DEG + 0.01, None).expect_err("above the limit");
    assert_eq!(refused.field(), Some("amplitude_deg"), "{refused}");
    assert!(refused.to_string().contains("67.4"), "{refused}");
}

/// The law's peak velocity rises to 523.8 °/s near 46.3° and falls beyond (VALIDATION §18): the
/// caveat says so from there on with the law's own profile, never below it, and never for a
/// peak velocity given by the user, nor for the smooth onset (whose peak velocity rises with A).
#[test]
fn the_caveat_of_a_falling_peak_velocity_starts_at_the_laws_maximum() {
    use vitreous::app::solver::saccade_caveats;
    use vitreous::physics::saccade::Saccade;
    let peak = |a: f64| Saccade::new(a, None).unwrap().peak_velocity_deg_s();
    use vitreous::app::inputs::Inputs;
    let caveats = |a: f64, peak: Option<f64>, onset| saccade_caveats(&Inputs { amplitude_deg: a, peak_velocity_deg_s: peak, saccade_onset: onset, ..Default::default() });
    let falls = |a: f64| caveats(a, None, vitreous::params::SaccadeOnset::Law).iter().any(|c| c.contains("falls as the amplitude grows"));
    for a in [10.0, 20.0, 30.0, 40.0, 45.0, 46.0] {
        assert!(peak(a + 0.5) > peak(a) && !falls(a), "at {a}°: rising, no caveat");
    }
    for a in [47.0, 50.0, 55.0, 60.0, 66.0] {
        assert!(peak(a + 0.5) < peak(a) && falls(a), "at {a}°: falling, the caveat");
    }
    // at the largest accepted amplitude, from the last half degree
    let top = vitreous::physics::saccade::LARGEST_AMPLITUDE_DEG;
    assert!(peak(top) < peak(top - 0.5) && falls(top), "at {top}°: falling, the caveat");
    assert!(caveats(55.0, Some(600.0), vitreous::params::SaccadeOnset::Law).iter().all(|c| !c.contains("falls")), "a given peak velocity has no such caveat");
    assert!(caveats(55.0, None, vitreous::params::SaccadeOnset::Smooth).iter().all(|c| !c.contains("falls")), "the smooth onset's peak velocity rises with A");
}

/// The smooth onset is the symmetric minimum-jerk motion A(10τ³ − 15τ⁴ + 6τ⁵) over the law's
/// duration: at rest with zero acceleration at both ends, its peak velocity 1.875 A/ts at ts/2.
#[test]
fn the_smooth_onset_starts_and_ends_without_acceleration() {
    use vitreous::params::SaccadeOnset;
    use vitreous::physics::saccade::{Saccade, duration_s};
    for a in [1.0, 10.0, 20.0, 40.0, 67.4] {
        let s = Saccade::with_onset(a, None, SaccadeOnset::Smooth).unwrap();
        let ts = duration_s(a);
        let scale = a / ts.powi(2);
        for t in [0.0, ts] {
            assert!(s.acceleration_deg_s2(t).abs() <= 1e-9 * scale, "A = {a}°: ψ″({t}) = {}", s.acceleration_deg_s2(t));
            assert!(s.velocity_deg_s(t).abs() <= 1e-9 * a / ts, "A = {a}°: ψ′({t})");
        }
        assert!((s.angle_deg(ts) - a).abs() <= 1e-9 * a);
        assert!((s.peak_velocity_deg_s() - 1.875 * a / ts).abs() <= 1e-9 * a / ts, "A = {a}°: peak {}", s.peak_velocity_deg_s());
        assert_eq!(s.peak_time_s, 0.5 * ts);
    }
    let e = Saccade::with_onset(20.0, Some(400.0), SaccadeOnset::Smooth).unwrap_err();
    assert_eq!(e.field(), Some("peak_velocity_deg_s"), "{e}");
}

/// Why the smooth onset is not a member of the law's family (docs/MODEL.md): with ψ″(0) = 0 the
/// conditions ψ(ts) = A, ψ′(ts) = 0 and ψ″(tp) = 0 of (2.8)–(2.10) fix ψ/A = a3τ³ + a4τ⁴ + a5τ⁵,
/// and that profile runs backwards at every amplitude the law accepts.
#[test]
fn the_laws_family_has_no_member_without_an_onset_jump() {
    use nalgebra::{Matrix3, Vector3};
    for k in 0..=664 {
        let a = 1.0 + 0.1 * k as f64;
        let tp = 0.5 - 0.005 * a;
        let m = Matrix3::new(1.0, 1.0, 1.0, 3.0, 4.0, 5.0, 6.0 * tp, 12.0 * tp * tp, 20.0 * tp.powi(3));
        let c = m.lu().solve(&Vector3::new(1.0, 0.0, 0.0)).unwrap();
        let runs_back = (1..4000).map(|i| i as f64 / 4000.0).any(|t| 3.0 * c[0] * t * t + 4.0 * c[1] * t.powi(3) + 5.0 * c[2] * t.powi(4) < -1e-9);
        assert!(runs_back, "A = {a}°: the ψ″(0) = 0 member runs one way");
    }
}
