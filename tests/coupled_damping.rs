//! A detached region damped otherwise than the gel (`--detached-viscosity`): the modes move
//! coupled by D = μ1 K̃1 + μ2 K̃2 (docs/MODEL.md, "The damping law"). Checked against a direct
//! time integration of the whole finite-element system, by each mode's energy balance, and by
//! the proportional limit; the refusals.

use vitreous::app::inputs::Inputs;
use vitreous::app::solver::Solver;
use vitreous::fe::assembly::{DofMap, Family, Representation, assemble, linear_combination, symmetric_product};
use vitreous::fe::cholesky::Cholesky;
use vitreous::fe::mesh::Mesh;
use vitreous::params::{DampingLaw, DetachedLaw, DetachedWall, InterfaceRadial, ModelKind, ReleaseRate};
use vitreous::physics::geometry::gauss_legendre;

/// Water at 37 °C (Pa·s), the catalog's preset.
const WATER: f64 = 6.925e-4;

/// The physical configuration's detached region (incompressible, a tenth of the gel's modulus,
/// slipping, bonded on C4) with water's viscosity, under the printed load (one family).
fn liquid(fe_modes: usize) -> Inputs {
    Inputs {
        model: ModelKind::Fe,
        detached_law: DetachedLaw::Incompressible,
        detached_shear_modulus_pa: 1.0,
        detached_wall: DetachedWall::Slip,
        interface_radial: InterfaceRadial::Free,
        release_rate: ReleaseRate::Domain,
        detached_viscosity_pa_s: Some(WATER),
        fe_modes,
        ..Default::default()
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[test]
fn the_coupled_modes_follow_a_direct_integration_of_the_whole_system() {
    // M ẍ + (μ1 K1 + μ2 K2) ẋ + (K1 + K2) x = −P ü_o(t) on the half mesh (P the load whose
    // modal force is −P_m ü_o), integrated by the trapezoidal rule (Newmark β = 1/4, γ = 1/2) at
    // ts/800, from rest to 2 ts. Each mode's coordinate in it is η_m = 2 c_mᵀ M x (c_m the mode's
    // half-mesh coefficients, of mass ½). The modal response with the coupled damping follows it;
    // the seed's diagonal damping (each mode its own ζ) does not.
    let solver = Solver::new(&liquid(40)).unwrap();
    let (material, basis) = (solver.problem.material, &solver.basis);
    assert!(material.mu2 < 0.05 * material.mu1, "water is far less viscous than the gel's law: μ2 = {:e}, μ1 = {:e}", material.mu2, material.mu1);
    let mesh = Mesh::for_size(&basis.eye, solver.problem.fe.mesh_size).unwrap();
    let dofs = DofMap::new(&mesh, Representation::Cartesian, Family::Excited, DetachedWall::Slip, InterfaceRadial::Free);
    let system = assemble(&mesh, &material, dofs).unwrap();
    let [k1, k2] = system.stiffness();
    let frame = solver.response(20.0).unwrap().frame;
    let (ts, steps) = (frame.duration, 1600);
    let h = 2.0 * ts / steps as f64;
    let effective = linear_combination(&[(system.mass(), 1.0), (k1, 0.25 * h * h + 0.5 * h * material.mu1), (k2, 0.25 * h * h + 0.5 * h * material.mu2)]).unwrap();
    let factor = Cholesky::new(effective).unwrap();
    let n = system.load.len();
    let force = |t: f64| -> Vec<f64> { system.load.iter().map(|p| -p * frame.acceleration_at(t)).collect() };
    let residual = |x: &[f64], v: &[f64], t: f64| -> Vec<f64> {
        let (kx1, kx2, cv1, cv2) = (symmetric_product(k1, x), symmetric_product(k2, x), symmetric_product(k1, v), symmetric_product(k2, v));
        let f = force(t);
        (0..n).map(|i| f[i] - kx1[i] - kx2[i] - material.mu1 * cv1[i] - material.mu2 * cv2[i]).collect()
    };
    let (mut x, mut v) = (vec![0.0; n], vec![0.0; n]);
    // at rest, M a0 = f(0)
    let mut a = Cholesky::new(linear_combination(&[(system.mass(), 1.0)]).unwrap()).unwrap().solve(&force(0.0));
    let driven: Vec<usize> = (0..basis.modes.len()).filter(|&k| basis.modes[k].symmetric && !basis.modes[k].static_correction).take(4).collect();
    let half = |k: usize| -> &[f64] { &basis.modes[k].coefficients[..n] };
    let coordinate = |k: usize, x: &[f64]| 2.0 * dot(half(k), &symmetric_product(system.mass(), x));
    let mut direct = vec![vec![0.0; driven.len()]];
    for step in 1..=steps {
        let t = step as f64 * h;
        // predictor, then M_eff a_{n+1} = f − C(v + h/2 a) − K(x + h v + h²/4 a)
        let xp: Vec<f64> = (0..n).map(|i| x[i] + h * v[i] + 0.25 * h * h * a[i]).collect();
        let vp: Vec<f64> = (0..n).map(|i| v[i] + 0.5 * h * a[i]).collect();
        let next = factor.solve(&residual(&xp, &vp, t));
        x = (0..n).map(|i| xp[i] + 0.25 * h * h * next[i]).collect();
        v = (0..n).map(|i| vp[i] + 0.5 * h * next[i]).collect();
        a = next;
        direct.push(driven.iter().map(|&k| coordinate(k, &x)).collect());
    }
    let times: Vec<f64> = (0..=steps).map(|s| s as f64 * h).collect();
    // The largest difference over the window, per mode, relative to the mode's peak.
    let errors = |solver: &Solver| -> Vec<f64> {
        let states = solver.response(20.0).unwrap().states_along(&times);
        driven
            .iter()
            .enumerate()
            .map(|(slot, &k)| {
                let (peak, off) = (0..times.len()).fold((0.0_f64, 0.0_f64), |(p, e), s| (p.max(direct[s][slot].abs()), e.max((states[s][k].displacement - direct[s][slot]).abs())));
                off / peak
            })
            .collect()
    };
    let mut diagonal = solver.clone();
    diagonal.basis.detached_coupling = None;
    let fewer = Solver::new(&liquid(12)).unwrap();
    let (coupled, diagonal, fewer) = (errors(&solver), errors(&diagonal), errors(&fewer));
    for (slot, &k) in driven.iter().enumerate() {
        let mode = &basis.modes[k];
        eprintln!("mode {k} (ω = {:.3}, P = {:+.3}): off the direct integration by {:.2e} (coupled, 40 modes), {:.2e} (12), {:.2e} (diagonal)", mode.omega, mode.participation, coupled[slot], fewer[slot], diagonal[slot]);
    }
    // The driving mode: the coupling to the modes left out is the error, and it shrinks with
    // more modes; the diagonal damping is ten times further off.
    assert!(coupled[0] < 1.2e-2 && coupled[0] < 0.7 * fewer[0], "the coupled response: {coupled:?} (40 modes), {fewer:?} (12)");
    assert!(diagonal[0] > 10.0 * coupled[0], "the diagonal damping {diagonal:?} against the coupled {coupled:?}");
}

#[test]
fn every_coupled_response_balances_work_stored_and_dissipated_energy() {
    // Σ_m ∫ g_m η̇_m dt = ½|η̇|² + ½ Σ ω_m² η_m² + ∫ η̇ᵀ D η̇ dt, D = μ1 Ω² + (μ2 − μ1) K̃2 from the
    // basis's stiffness of S2 between the modes (whose diagonal is each mode's k̃2 and which is
    // symmetric), by Gauss–Legendre on [0, ts] and [ts, 3 ts]; for the finite elements and for
    // the seed's Ritz model, the gel's law below and above the liquid's.
    let ritz = Inputs { model: ModelKind::Full, detached_viscosity_pa_s: Some(1.5), ..Default::default() };
    for inputs in [liquid(12), Inputs { detached_viscosity_pa_s: Some(2.0), ..liquid(12) }, ritz] {
        let solver = Solver::new(&inputs).unwrap();
        let basis = &solver.basis;
        let k2 = basis.detached_coupling.as_ref().unwrap();
        for (i, mode) in basis.modes.iter().enumerate() {
            assert!((k2[(i, i)] - mode.stiffness_detached).abs() <= 1e-6 * mode.omega.powi(2), "{:?} mode {i}: k̃2 {} against {}", inputs.model, k2[(i, i)], mode.stiffness_detached);
            for j in 0..i {
                assert!(k2[(i, j)] == k2[(j, i)], "{:?}: K̃2 not symmetric at ({i}, {j}): {} against {}", inputs.model, k2[(i, j)], k2[(j, i)]);
            }
        }
        let (mu1, mu2) = (basis.material.mu1, basis.material.mu2);
        let response = solver.response(20.0).unwrap();
        let frame = response.frame;
        let t_end = 3.0 * frame.duration;
        let panels = 600;
        let rules: Vec<(f64, f64)> = [(0.0, frame.duration), (frame.duration, t_end)]
            .into_iter()
            .flat_map(|(a, b)| (0..panels).flat_map(move |p| gauss_legendre(8, a + (b - a) * p as f64 / panels as f64, a + (b - a) * (p + 1) as f64 / panels as f64)))
            .collect();
        let (mut work, mut dissipated) = (0.0, 0.0);
        for &(t, w) in &rules {
            let s = response.states(t);
            for (m, mode) in basis.modes.iter().enumerate() {
                work += w * -mode.participation * frame.acceleration_at(t) * s[m].velocity;
                for (n, other) in basis.modes.iter().enumerate() {
                    let d = if m == n { mu1 * mode.omega.powi(2) } else { 0.0 } + (mu2 - mu1) * k2[(m, n)];
                    dissipated += w * s[m].velocity * d * s[n].velocity * f64::from(mode.symmetric == other.symmetric);
                }
            }
        }
        let end = response.states(t_end);
        let stored: f64 = basis.modes.iter().zip(&end).map(|(mode, s)| 0.5 * s.velocity.powi(2) + 0.5 * (mode.omega * s.displacement).powi(2)).sum();
        eprintln!("{:?}, μ2/μ1 = {:.3e}: work {work:.6e}, stored {stored:.3e}, dissipated {dissipated:.6e}", inputs.model, mu2 / mu1);
        assert!((work - stored - dissipated).abs() <= 1e-7 * work.abs(), "{:?}: work {work:e}, stored {stored:e}, dissipated {dissipated:e}", inputs.model);
    }
}

#[test]
fn the_coupled_response_tends_to_the_uncoupled_one_as_the_viscosities_become_proportional() {
    // η̄2 = μ T0 Ḡ2 (1 + ε): μ2 = μ1 (1 + ε), D = μ1 Ω² + ε μ1 K̃2, so G_max moves linearly in ε
    // from the uncoupled answer (the coupled path is taken for every ε ≠ 0).
    let base = Inputs { model: ModelKind::Fe, release_rate: ReleaseRate::Domain, ..Default::default() };
    let solver = Solver::new(&base).unwrap();
    let proportional = solver.energy_release(20.0).unwrap().g_max;
    let follows = base.damping * solver.problem.scales.time_s * base.detached_shear_modulus_pa;
    let slope = |epsilon: f64| {
        let g = Solver::new(&Inputs { detached_viscosity_pa_s: Some(follows * (1.0 + epsilon)), ..base.clone() }).unwrap().energy_release(20.0).unwrap().g_max;
        eprintln!("ε = {epsilon:e}: G_max {g:.12e} against {proportional:.12e}");
        (g - proportional) / proportional / epsilon
    };
    let (coarse, fine) = (slope(1e-3), slope(1e-5));
    eprintln!("dG/G per ε: {coarse:.5} (ε = 1e-3), {fine:.5} (ε = 1e-5)");
    assert!(fine.abs() < 10.0 && ((coarse - fine) / fine).abs() < 0.01, "not linear in ε: {coarse} against {fine}");
}

#[test]
fn a_viscosity_of_its_own_is_refused_where_modes_cannot_couple_unused_by_the_relaxing_law_and_computes_at_its_ends() {
    let constrained = Solver::new(&Inputs { detached_viscosity_pa_s: Some(WATER), ..Default::default() }).unwrap_err();
    assert_eq!(constrained.field(), Some("detached_viscosity_pa_s"));
    assert!(constrained.to_string().contains("3.27a") && constrained.to_string().contains("fe"), "{constrained}");
    // like μ, it belongs to the Kelvin–Voigt law: the standard linear solid relaxes both regions alike
    let relaxing = |eta| Solver::new(&Inputs { damping_law: DampingLaw::StandardLinearSolid, detached_viscosity_pa_s: eta, ..liquid(12) }).unwrap().energy_release(20.0).unwrap().g_max;
    assert_eq!(relaxing(Some(WATER)), relaxing(None));
    for eta in [0.0, 10.0] {
        let g = Solver::new(&Inputs { detached_viscosity_pa_s: Some(eta), ..liquid(12) }).unwrap().energy_release(20.0).unwrap().g_max;
        assert!(g.is_finite() && g > 0.0, "η̄2 = {eta}: G_max {g}");
    }
    let beyond = Inputs { detached_viscosity_pa_s: Some(11.0), ..liquid(12) }.problem().unwrap_err();
    assert_eq!(beyond.field(), Some("detached_viscosity_pa_s"));
}

#[test]
fn the_shared_window_grid_gives_the_states_of_single_instants_for_each_grid_asked() {
    // The physical configuration (both families, coupled): G(t)'s 400 instants, a traction grid
    // that is every third of them (134), and one that is not (120) each march the coupled systems
    // (one exponential per flow, the free flow's from the forced one's, other steps by the dyadic
    // flows); single instants come from the dyadic flows alone. Both must give the same states.
    let mut inputs = Inputs::default();
    inputs.configure(vitreous::app::catalog::configuration("physical").unwrap()).unwrap();
    let solver = Solver::new(&inputs).unwrap();
    let response = solver.response(20.0).unwrap();
    // each state's scale from single instants over the window
    let direct: Vec<_> = response.window(400).iter().flat_map(|&t| response.states(t)).collect();
    let peak = |f: fn(&vitreous::modal::ModeState) -> f64| direct.iter().map(|s| f(s).abs()).fold(0.0, f64::max);
    let (eta_scale, rate_scale) = (peak(|s| s.displacement), peak(|s| s.velocity));
    for samples in [400, 134, 120] {
        let along = response.along_window(samples);
        let window = response.window(samples);
        assert_eq!(along.time.len(), samples);
        for (k, (&t, &w)) in along.time.iter().zip(&window).enumerate() {
            assert!((t - w).abs() <= 1e-12 * window[samples - 1], "{samples} instants: t[{k}] {t} against the window's {w}");
            for (m, (a, d)) in along.states[k].iter().zip(response.states(t)).enumerate() {
                assert!((a.displacement - d.displacement).abs() <= 1e-12 * eta_scale && (a.velocity - d.velocity).abs() <= 1e-12 * rate_scale, "{samples} instants, t {t}, mode {m}: {a:?} against {d:?}");
            }
        }
    }
    // every third instant of the shared grid is the 134-instant grid itself
    let (fine, coarse) = (response.along_window(400), response.along_window(134));
    assert!((0..134).all(|k| coarse.time[k] == fine.time[3 * k] && coarse.states[k] == fine.states[3 * k]));
}
