//! The exact external check (issue 25): the validation disc of `Mesh::disc` — a homogeneous
//! Kelvin–Voigt disc held on its whole wall, turned by the saccade (the rotation load) — against
//! its closed form (tests/fixtures/disc/gen_disc.py, SciPy): torsional modes J₁(j_n ρ) with
//! ω_n = j_n, and the wall shear σ_nt(t) = 2 (1 + τ ∂t) Σ Q_n(t). The same finite-element code as
//! the eye's (P2 Scott–Vogelius, the modal basis with its static correction, the modal response);
//! only the mesh differs.

use serde_json::Value;
use vitreous::app::inputs::Inputs;
use vitreous::fe::mesh::Mesh;
use vitreous::fe::model::fe_basis_on;
use vitreous::modal::{Displacement, Location, ModalBasis, ModalResponse, total_stress};
use vitreous::params::{DetachedLaw, LoadField, ModelKind};
use vitreous::physics::geometry::{Eye, Region};
use vitreous::physics::saccade::Saccade;

fn fixture() -> Value {
    serde_json::from_str(include_str!("fixtures/disc/disc.json")).expect("disc.json")
}

/// The disc's basis at mesh size `h` with `modes` modes, under the fixture's material (the
/// catalog's defaults: Ḡ = Ḡ_ref, so G = ρ = 1 in the model's units).
fn disc(h: f64, modes: usize) -> ModalBasis {
    // (The detached region's law has no cells to act on; incompressible keeps the shear-only kernel out.)
    let inputs = Inputs { model: ModelKind::Fe, load: LoadField::Rotation, detached_law: DetachedLaw::Incompressible, mesh_size: h, ..Default::default() };
    let mut problem = inputs.problem().expect("inputs");
    problem.fe.modes = modes;
    let f = fixture();
    assert_eq!(problem.material.g1, 1.0);
    assert_eq!(problem.material.rho1, 1.0);
    assert_eq!(problem.material.mu1, f["damping"].as_f64().unwrap());
    assert!((problem.scales.time_s - f["time_scale_s"].as_f64().unwrap()).abs() < 1e-15);
    let eye = Eye::new(problem.lens_distance, problem.detachment, problem.metric).unwrap().with_load(LoadField::Rotation);
    fe_basis_on(&problem, Mesh::disc(&eye, h).expect("disc mesh")).expect("disc basis")
}

/// The torsional participation |P_n| = 2√π/(j_n d0) of the unit-mass mode J₁(j_n ρ)/(√π |J₀(j_n)|)
/// under the load direction g = ẑ × (P − C)/d0: ∫∫ (ρ/d0) J₁(j_n ρ) ρ dρ dθ = 2π J₂(j_n)/(j_n d0).
fn torsional_participation(omega: f64, d0: f64) -> f64 {
    2.0 * std::f64::consts::PI.sqrt() / (omega * d0)
}

/// The modes the rotation drives, ascending, without the static correction: the torsional ones,
/// told from the others (whose participation is the mesh's asymmetry only, ≲ 1e-3 of it) by a
/// participation of at least half the torsional one at their frequency.
fn driven_modes(basis: &ModalBasis) -> Vec<&vitreous::modal::Mode> {
    let d0 = basis.eye.lens_distance;
    basis.modes.iter().filter(|m| !m.static_correction && m.participation.abs() > 0.5 * torsional_participation(m.omega, d0)).collect()
}

fn driven_omegas(basis: &ModalBasis) -> Vec<f64> {
    driven_modes(basis).iter().map(|m| m.omega).collect()
}

/// σ_nt = t·σn on the wall at angle `psi` about C from the posterior pole, n = P − C, t = ẑ × n,
/// at time t (nondimensional) of `response`.
fn wall_shear(basis: &ModalBasis, response: &ModalResponse, psi: f64, t: f64) -> f64 {
    let d0 = basis.eye.lens_distance;
    let (x, y) = (d0 + psi.cos(), psi.sin());
    let (r, phi) = (x.hypot(y) * (1.0 - 1e-12), y.atan2(x));
    let at = Location { r, mapped_angle: phi * basis.eye.angle_scale(r).s, region: Region::Attached };
    let shapes = basis.evaluate_modes(&[at]).unwrap().remove(0);
    let (mut d, mut rate) = (Displacement::default(), Displacement::default());
    for (shape, state) in shapes.iter().zip(response.states(t)) {
        d.add_scaled(shape, state.displacement);
        rate.add_scaled(shape, state.velocity);
    }
    let [srr, spp, srp] = total_stress(&basis.material, Region::Attached, r, &d, &rate);
    // n and t in the polar frame about O at P
    let (n_r, n_phi) = (psi.cos() * phi.cos() + psi.sin() * phi.sin(), -psi.cos() * phi.sin() + psi.sin() * phi.cos());
    let traction = [srr * n_r + srp * n_phi, srp * n_r + spp * n_phi];
    -traction[0] * n_phi + traction[1] * n_r
}

fn response(basis: &ModalBasis, amplitude_deg: f64) -> ModalResponse {
    let problem = Inputs::default().problem().unwrap();
    let saccade = Saccade::new(amplitude_deg, None).unwrap();
    ModalResponse::new(basis, saccade.frame_motion(problem.scales.time_s, problem.lens_distance))
}

/// The mesh and modes both tests use: h = 0.03 with 80 modes (8 of them torsional). Measured
/// (disc_convergence_table): the 20° peak is +1.3 % off with the default 12 modes at any mesh
/// size (3 torsional modes and the static correction, whose one oscillator at ω = 15.55 lumps
/// the rest: the closed form of that truncation is +1.26 % off too), +0.16 % here.
fn test_disc() -> &'static ModalBasis {
    static BASIS: std::sync::OnceLock<ModalBasis> = std::sync::OnceLock::new();
    BASIS.get_or_init(|| disc(0.03, 80))
}

/// The driven frequencies are j_n, the zeros of J₁, to ≤ 1e-4 (the first five), and their
/// participations are the torsional ones, 2√π/(j_n d0), to ≤ 1e-4.
#[test]
fn the_disc_turns_at_the_zeros_of_j1() {
    let f = fixture();
    let exact: Vec<f64> = f["disc_omegas"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let basis = test_disc();
    let driven = driven_modes(basis);
    assert!(driven.len() >= 5, "{} torsional modes among the lowest 80", driven.len());
    for (k, (mode, j)) in driven.iter().zip(&exact).take(5).enumerate() {
        let error = (mode.omega - j).abs() / j;
        let expected = torsional_participation(*j, basis.eye.lens_distance);
        let participation_error = (mode.participation.abs() - expected).abs() / expected;
        eprintln!("ω{} = {:.8} against j = {j:.8}: {error:.2e}; |P| {:.6} against {expected:.6}: {participation_error:.2e}", k + 1, mode.omega, mode.participation.abs());
        assert!(error <= 1e-4, "torsional mode {}: ω = {} against j = {j} ({error:.2e})", k + 1, mode.omega);
        assert!(participation_error <= 1e-4, "torsional mode {}: |P| = {} against {expected} ({participation_error:.2e})", k + 1, mode.participation.abs());
    }
}

/// The wall-shear history under 10°, 20° and 40° saccades against the closed form: the peak to
/// ≤ 0.5 %, the history to ≤ 0.5 % of the peak, and the same at a wall point 90° from the pole
/// (the disc is axisymmetric; the mesh is not).
#[test]
fn the_disc_wall_shear_follows_the_closed_form() {
    let f = fixture();
    let basis = test_disc();
    for case in f["cases"].as_array().unwrap() {
        let amplitude = case["amplitude_deg"].as_f64().unwrap();
        let response = response(basis, amplitude);
        let times: Vec<f64> = case["times"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        let exact: Vec<f64> = case["disc_wall_shear"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        let peak = case["disc_peak"].as_f64().unwrap();
        let peak_time = case["disc_peak_time"].as_f64().unwrap();
        let at_peak = wall_shear(basis, &response, 0.0, peak_time);
        let peak_error = (at_peak - peak).abs() / peak.abs();
        let history_error = times.iter().zip(&exact).map(|(&t, &s)| (wall_shear(basis, &response, 0.0, t) - s).abs()).fold(0.0, f64::max) / peak.abs();
        let side_error = times.iter().zip(&exact).step_by(9).map(|(&t, &s)| (wall_shear(basis, &response, std::f64::consts::FRAC_PI_2, t) - s).abs()).fold(0.0, f64::max) / peak.abs();
        eprintln!("A = {amplitude}°: peak {at_peak:.6} against {peak:.6} ({peak_error:.2e}); history to {history_error:.2e} of the peak, 90° from the pole {side_error:.2e}");
        assert!(peak_error <= 5e-3, "A = {amplitude}°: the pole-shear peak is {at_peak}, the closed form's {peak} ({peak_error:.2e})");
        assert!(history_error <= 5e-3, "A = {amplitude}°: the history is off by {history_error:.2e} of the peak");
        assert!(side_error <= 5e-3, "A = {amplitude}°: 90° from the pole the history is off by {side_error:.2e} of the peak");
    }
}

/// The convergence table of docs/VALIDATION.md (run with --ignored --nocapture).
#[test]
#[ignore]
fn disc_convergence_table() {
    let f = fixture();
    let exact: Vec<f64> = f["disc_omegas"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let case = &f["cases"][1];
    let (peak, peak_time) = (case["disc_peak"].as_f64().unwrap(), case["disc_peak_time"].as_f64().unwrap());
    for h in [0.12, 0.06, 0.03] {
        for modes in [12, 40, 80, 120] {
            let basis = disc(h, modes);
            let omegas = driven_omegas(&basis);
            let errors: Vec<String> = omegas.iter().zip(&exact).take(4).map(|(w, j)| format!("{:.1e}", (w - j) / j)).collect();
            let response = response(&basis, 20.0);
            let at_peak = wall_shear(&basis, &response, 0.0, peak_time);
            eprintln!("h = {h}, {modes} modes ({} torsional): ω errors {errors:?}; 20° peak {:+.3e}", omegas.len(), (at_peak - peak) / peak);
        }
    }
}
