//! Native benchmarks of the operations the page performs (docs/PERFORMANCE.md):
//! `cargo bench --bench solver`. The wasm counterparts run in headless Chromium (scripts/bench.sh).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use vitreous::outputs::fields::{FieldGrid, Quantity};
use vitreous::params::{BasisSize, ModelKind, ReleaseRate};
use vitreous::app::inputs::Inputs;
use vitreous::app::report::{ResponseReport, TractionReport};
use vitreous::app::solver::{Solver, threshold_row};

/// A model's inputs as the page runs them (www/js/catalog.js): the domain release rate for the
/// converged models.
fn inputs(model: ModelKind) -> Inputs {
    let release_rate = if model.caps().converged { ReleaseRate::Domain } else { ReleaseRate::Point };
    Inputs { model, release_rate, ..Default::default() }
}

/// Every model at its defaults (the meshed models take 0.2–0.5 s each: 10 samples).
fn basis(c: &mut Criterion) {
    let mut g = c.benchmark_group("basis");
    for &model in ModelKind::ALL {
        g.sample_size(if model.caps().uses_mesh { 10 } else { 20 });
        g.bench_function(model.name(), |b| b.iter(|| Solver::new(black_box(&inputs(model))).unwrap()));
    }
    g.finish();
}

/// Cost of the FE basis against the mesh size (shear-only S2, excited family, 12 modes).
fn fe_mesh(c: &mut Criterion) {
    let mut g = c.benchmark_group("fe_mesh");
    g.sample_size(10);
    for h in [0.12, 0.09, 0.06, 0.045, 0.03] {
        let i = Inputs { mesh_size: h, ..inputs(ModelKind::Fe) };
        g.bench_function(format!("fe_{h}"), |b| b.iter(|| Solver::new(black_box(&i)).unwrap()));
    }
    g.finish();
}

/// The physical configuration (`--configuration physical`: both symmetry families, for its centripetal load).
fn physical() -> Inputs {
    let mut i = inputs(ModelKind::Fe);
    i.configure(vitreous::app::catalog::configuration("physical").unwrap()).unwrap();
    i
}

/// The physical readings beside the default fe (C4 fixed, shear-only S2, Kelvin–Voigt): C4 free,
/// the incompressible (liquid) S2, the physical configuration, and G(t) under the standard linear
/// solid and of the physical configuration (its modes coupled by the liquid's viscosity) from a
/// cached basis.
fn variants(c: &mut Criterion) {
    use vitreous::params::{DampingLaw, DetachedLaw, InterfaceRadial};
    let mut g = c.benchmark_group("variants");
    g.sample_size(10);
    for (name, i) in [
        ("basis_fe_c4_free", Inputs { interface_radial: InterfaceRadial::Free, ..inputs(ModelKind::Fe) }),
        ("basis_fe_incompressible", Inputs { detached_law: DetachedLaw::Incompressible, ..inputs(ModelKind::Fe) }),
        ("basis_physical", physical()),
    ] {
        g.bench_function(name, |b| b.iter(|| Solver::new(black_box(&i)).unwrap()));
    }
    let sls = Solver::new(&Inputs { damping_law: DampingLaw::StandardLinearSolid, ..inputs(ModelKind::Fe) }).unwrap();
    let mut amplitude = amplitudes();
    g.bench_function("energy_release_fe_sls", |b| b.iter(|| sls.energy_release(black_box(amplitude())).unwrap()));
    // the liquid's own viscosity couples the modes (two families of 13)
    let coupled = Solver::new(&physical()).unwrap();
    g.bench_function("energy_release_physical", |b| b.iter(|| coupled.energy_release(black_box(amplitude())).unwrap()));
    // what the page's solver worker computes for an amplitude change (www/js/solver-worker.js)
    g.bench_function("amplitude_change_physical", |b| {
        b.iter(|| {
            let a = black_box(amplitude());
            (ResponseReport::new(&coupled, &coupled.response(a).unwrap()), coupled.energy_release(a).unwrap(), TractionReport::new(&coupled, a, 121, 134).unwrap())
        })
    });
    g.finish();
}

fn basis_growth(c: &mut Criterion) {
    let mut g = c.benchmark_group("basis_growth");
    g.sample_size(10);
    for (v_n, v_j, u_n, u_j) in [(4, 2, 4, 3), (6, 3, 6, 4), (8, 4, 8, 6), (10, 5, 10, 8)] {
        let i = Inputs { model: ModelKind::Full, basis: BasisSize { v_n, v_j, u_n, u_j }, ..Default::default() };
        let size = v_n * v_j + u_n * u_j;
        g.bench_function(format!("full_{size}"), |b| b.iter(|| Solver::new(black_box(&i)).unwrap()));
    }
    g.finish();
}

/// 20° and 20.5° in turn: every call a new amplitude, so that the solver's last response (kept
/// for the next call at the same amplitude) is never what is timed.
fn amplitudes() -> impl FnMut() -> f64 {
    let mut turn = false;
    move || {
        turn = !turn;
        if turn { 20.5 } else { 20.0 }
    }
}

fn from_cached_basis(c: &mut Criterion) {
    let mut g = c.benchmark_group("cached");
    let mut amplitude = amplitudes();
    for &model in ModelKind::ALL {
        let solver = Solver::new(&inputs(model)).unwrap();
        g.bench_function(format!("energy_release_{}", model.name()), |b| b.iter(|| solver.energy_release(black_box(amplitude())).unwrap()));
        // the page's traction profile: 121 wall points × 134 instants (www/js/compute.js)
        g.bench_function(format!("traction_121x134_{}", model.name()), |b| b.iter(|| TractionReport::new(&solver, black_box(amplitude()), 121, 134).unwrap()));
        let response = solver.response(20.0).unwrap();
        let states = response.states(0.3);
        g.sample_size(10);
        g.bench_function(format!("field_grid_build_128_{}", model.name()), |b| b.iter(|| FieldGrid::new(&solver.basis, 128, 128).unwrap()));
        let grid = FieldGrid::new(&solver.basis, 128, 128).unwrap();
        g.bench_function(format!("field_evaluate_128_{}", model.name()), |b| {
            b.iter(|| grid.evaluate(&solver.basis, black_box(&states), 0.0, Quantity::SigmaPhiphi).unwrap())
        });
        g.sample_size(100);
    }
    g.finish();
}

fn field_growth(c: &mut Criterion) {
    let mut g = c.benchmark_group("field_growth");
    g.sample_size(10);
    let solver = Solver::new(&inputs(ModelKind::Full)).unwrap();
    let states = solver.response(20.0).unwrap().states(0.3);
    for n in [32, 64, 128, 256] {
        let grid = FieldGrid::new(&solver.basis, n, n).unwrap();
        g.bench_function(format!("evaluate_{n}"), |b| b.iter(|| grid.evaluate(&solver.basis, black_box(&states), 0.0, Quantity::V).unwrap()));
    }
    g.finish();
}

fn threshold(c: &mut Criterion) {
    let mut g = c.benchmark_group("threshold_path_30x9");
    g.sample_size(10);
    let amplitudes: Vec<f64> = (0..9).map(|k| 10.0 + 5.0 * k as f64).collect();
    let deltas: Vec<f64> = (0..30).map(|k| 0.036 + 0.4 * k as f64 / 29.0).collect();
    // The converged models' tables are precomputed (scripts/converged_tables.py): not timed here.
    for &model in ModelKind::ALL.iter().filter(|m| !m.caps().uses_mesh) {
        let i = inputs(model);
        g.bench_function(model.name(), |b| b.iter(|| deltas.iter().for_each(|&d| drop(threshold_row(&i, d, &amplitudes).unwrap()))));
    }
    g.finish();
}

criterion_group!(benches, basis, fe_mesh, variants, basis_growth, from_cached_basis, field_growth, threshold);
criterion_main!(benches);
