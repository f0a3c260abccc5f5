//! The exact external check (issue 25): the validation disc (`outputs::disc`, `vitreous disc`) —
//! a homogeneous Kelvin–Voigt disc held on its whole wall, turned by the saccade — against its
//! closed form (tests/fixtures/disc/gen_disc.py, SciPy): torsional modes J₁(j_n ρ) with
//! ω_n = j_n, and the wall shear σ_nt(t) = 2 (1 + τ ∂t) Σ Q_n(t). The same finite-element code
//! as the eye's (P2 Scott–Vogelius, the modal basis with its static correction, the modal
//! response); only the mesh differs.

use serde_json::Value;
use vitreous::app::inputs::Inputs;
use vitreous::app::report::DiscReport;
use vitreous::outputs::disc::ValidationDisc;
use vitreous::params::{LoadField, ModelKind, Problem};
use vitreous::physics::saccade::Saccade;

fn fixture() -> Value {
    serde_json::from_str(include_str!("fixtures/disc/disc.json")).expect("disc.json")
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().expect("a list").iter().map(|x| x.as_f64().expect("a number")).collect()
}

/// The disc's problem at mesh size `h` with `modes` modes, under the fixture's material (the
/// catalog's defaults: Ḡ = Ḡ_ref, so G = ρ = 1 in the model's units).
fn problem(h: f64, modes: usize) -> Problem {
    let inputs = Inputs { model: ModelKind::Fe, load: LoadField::Rotation, mesh_size: h, fe_modes: modes, ..Default::default() };
    let problem = inputs.problem().expect("inputs");
    let f = fixture();
    assert_eq!((problem.material.g1, problem.material.rho1), (1.0, 1.0));
    assert_eq!(problem.material.mu1, f["damping"].as_f64().unwrap());
    assert!((problem.scales.time_s - f["time_scale_s"].as_f64().unwrap()).abs() < 1e-15);
    problem
}

/// The mesh and modes both tests use: h = 0.03 with 80 modes (8 of them torsional). Measured
/// (disc_convergence_table): the 20° peak is +1.3 % off with the default 12 modes at any mesh
/// size (3 torsional modes and the static correction, whose one oscillator at ω = 15.55 lumps
/// the rest: the closed form of that truncation is +1.26 % off too), +0.18 % here.
fn test_disc() -> &'static (Problem, ValidationDisc) {
    static DISC: std::sync::OnceLock<(Problem, ValidationDisc)> = std::sync::OnceLock::new();
    DISC.get_or_init(|| {
        let problem = problem(0.03, 80);
        let disc = ValidationDisc::new(&problem).expect("disc");
        (problem, disc)
    })
}

fn report(problem: &Problem, disc: &ValidationDisc, amplitude_deg: f64) -> DiscReport {
    DiscReport::of(disc, problem, &Saccade::new(amplitude_deg, None).unwrap(), 90).expect("disc report")
}

/// The driven frequencies are j_n, the zeros of J₁, to ≤ 1e-4 (the first five), and their
/// participations are the torsional ones, 2√π/(j_n d0), to ≤ 1e-4.
#[test]
fn the_disc_turns_at_the_zeros_of_j1() {
    let exact = numbers(&fixture()["disc_omegas"]);
    let (problem, disc) = test_disc();
    let r = report(problem, disc, 20.0);
    assert!(r.torsional_omega.len() >= 5, "{} torsional modes among the lowest 80", r.torsional_omega.len());
    for (k, ((w, p), j)) in r.torsional_omega.iter().zip(&r.torsional_participation).zip(&exact).take(5).enumerate() {
        let error = (w - j).abs() / j;
        // 2√π/(j d0), written here from the closed form (not the library's formula)
        let expected = 2.0 * std::f64::consts::PI.sqrt() / (j * problem.lens_distance);
        let participation_error = (p - expected).abs() / expected;
        eprintln!("ω{} = {w:.8} against j = {j:.8}: {error:.2e}; |P| {p:.6} against {expected:.6}: {participation_error:.2e}", k + 1);
        assert!(error <= 1e-4, "torsional mode {}: ω = {w} against j = {j} ({error:.2e})", k + 1);
        assert!(participation_error <= 1e-4, "torsional mode {}: |P| = {p} against {expected} ({participation_error:.2e})", k + 1);
    }
}

/// The wall-shear history under 10°, 20° and 40° saccades against the closed form: the peak to
/// ≤ 0.5 %, the history from ts/10 on to ≤ 0.5 % of the peak (≤ 1 % with the onset), and the
/// same at a wall point 90° from the pole (the disc is axisymmetric; the mesh is not).
#[test]
fn the_disc_wall_shear_follows_the_closed_form() {
    let (problem, disc) = test_disc();
    for case in fixture()["cases"].as_array().unwrap() {
        let amplitude = case["amplitude_deg"].as_f64().unwrap();
        let r = report(problem, disc, amplitude);
        let (times, exact) = (numbers(&case["times"]), numbers(&case["disc_wall_shear"]));
        assert_eq!(r.times.0.len(), times.len());
        for (t, s) in r.times.0.iter().zip(&times) {
            assert!((t - s).abs() <= 1e-12 * s, "the report's instants are the fixture's: {t} against {s}");
        }
        let (peak, peak_time) = (case["disc_peak"].as_f64().unwrap(), case["disc_peak_time"].as_f64().unwrap());
        let peak_error = (r.peak_shear - peak).abs() / peak.abs();
        // The largest difference over the history, and over it from t = ts/10 on: right after the
        // onset, where the law's acceleration jumps, the shear rises within a boundary layer at the
        // wall of thickness ~√(τt) that the mesh resolves last.
        let settled = times.iter().position(|&t| t >= 0.1 * case["duration"].as_f64().unwrap()).unwrap();
        let off = |ours: &[f64], from: usize| ours.iter().zip(&exact).skip(from).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / peak.abs();
        let (history_error, side_error) = (off(&r.pole_shear.0, settled), off(&r.side_shear.0, settled));
        let (onset_error, onset_side_error) = (off(&r.pole_shear.0, 0), off(&r.side_shear.0, 0));
        eprintln!(
            "A = {amplitude}°: peak {:.6} at t = {:.5} against {peak:.6} at {peak_time:.5} ({peak_error:.2e}); history to {history_error:.2e} of the peak from ts/10 on, 90° from the pole {side_error:.2e}; with the onset {onset_error:.2e} and {onset_side_error:.2e}",
            r.peak_shear, r.peak_time
        );
        assert!(peak_error <= 5e-3, "A = {amplitude}°: the pole-shear peak is {}, the closed form's {peak} ({peak_error:.2e})", r.peak_shear);
        assert!((r.peak_time - peak_time).abs() <= 0.02 * peak_time, "A = {amplitude}°: the peak is at t = {}, the closed form's at {peak_time}", r.peak_time);
        assert!(history_error <= 5e-3, "A = {amplitude}°: the history is off by {history_error:.2e} of the peak");
        assert!(side_error <= 5e-3, "A = {amplitude}°: 90° from the pole the history is off by {side_error:.2e} of the peak");
        assert!(onset_error.max(onset_side_error) <= 1e-2, "A = {amplitude}°: with the onset the history is off by {onset_error:.2e} / {onset_side_error:.2e} of the peak");
    }
}

/// With the default 12 modes (3 of them torsional) the peak is off by the modal truncation alone:
/// the closed form of three modes and one static-correction oscillator (at the Rayleigh quotient of
/// the rest, carrying their static response) is +1.26 % off at 20°; the basis's error matches it
/// to the mesh's share (≤ 0.2 % of the peak at h = 0.03).
#[test]
fn the_default_basis_is_off_by_its_truncation_only() {
    let problem = problem(0.03, 12);
    let disc = ValidationDisc::new(&problem).unwrap();
    let r = report(&problem, &disc, 20.0);
    let case = &fixture()["cases"][1];
    let truncated = &case["truncated_basis"][r.torsional_omega.len().to_string()];
    assert!(truncated.is_object(), "{} torsional modes: no truncation in the fixture", r.torsional_omega.len());
    let (omega, expected) = (truncated["static_correction_omega"].as_f64().unwrap(), truncated["peak_error"].as_f64().unwrap());
    let ours = r.peak_shear / case["disc_peak"].as_f64().unwrap() - 1.0;
    let correction = r.static_correction_omega.unwrap();
    eprintln!("12 modes: peak {ours:+.4e} against the truncation's {expected:+.4e}; static correction ω {correction:.5} against {omega:.5}");
    assert!((correction - omega).abs() <= 1e-3 * omega, "the static correction's ω is {correction}, the closed form's {omega}");
    assert!((ours - expected).abs() <= 2e-3, "the peak is {ours:+.3e} off, the truncation alone {expected:+.3e}");
}

/// The disc is defined by the fe model under the rotation load: the others are refused by name.
#[test]
fn the_disc_refuses_what_does_not_define_it() {
    for (inputs, field) in [
        (Inputs { model: ModelKind::FeVonly, load: LoadField::Rotation, ..Default::default() }, "model"),
        (Inputs { model: ModelKind::Fe, load: LoadField::Printed, ..Default::default() }, "load"),
    ] {
        let e = DiscReport::new(&inputs, 9).expect_err("refused");
        assert_eq!(e.field(), Some(field), "{e}");
    }
    let fe = Inputs { model: ModelKind::Fe, load: LoadField::Rotation, mesh_size: 0.25, ..Default::default() };
    assert_eq!(DiscReport::new(&fe, 0).expect_err("no instants").field(), Some("samples"));
}

/// The convergence table of docs/VALIDATION.md (run with --ignored --nocapture).
#[test]
#[ignore]
fn disc_convergence_table() {
    let f = fixture();
    let exact = numbers(&f["disc_omegas"]);
    let peak = f["cases"][1]["disc_peak"].as_f64().unwrap();
    for h in [0.12, 0.06, 0.03] {
        for modes in [12, 40, 80, 120] {
            let problem = problem(h, modes);
            let disc = ValidationDisc::new(&problem).unwrap();
            let r = report(&problem, &disc, 20.0);
            let errors: Vec<String> = r.torsional_omega.iter().zip(&exact).take(4).map(|(w, j)| format!("{:.1e}", (w - j) / j)).collect();
            eprintln!("h = {h}, {modes} modes ({} torsional): ω errors {errors:?}; 20° peak {:+.3e}", r.torsional_omega.len(), (r.peak_shear - peak) / peak);
        }
    }
}
