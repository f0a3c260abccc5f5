//! Debug: fe ω1 (shear-only S2, clamped wall, δ = 0.236) against refining one cell count at a
//! time. Measured: only the cells along the S2 rays matter (twice as many: 1.96543 → 1.99108, near
//! the h = 0.03 value); three times as many invert a cell here, and twice as many invert cells at
//! the largest δ of every lens distance (examples/mesh_range.rs), so the default keeps h there.
use vitreous::fe::mesh::{Mesh, MeshCounts};
use vitreous::fe::model::fe_basis_on;
use vitreous::geometry::Eye;
use vitreous::params::{Inputs, ModelKind};

fn main() {
    let delta = 0.236;
    let inputs = Inputs { model: ModelKind::Fe, detachment: delta, ..Default::default() };
    let problem = inputs.problem().unwrap();
    let eye = Eye::new(problem.lens_distance, delta, problem.metric).unwrap();
    let base = MeshCounts::for_size(&eye, 0.06);
    for (name, counts) in [
        ("base", base),
        ("outer×2", MeshCounts { outer: 2 * base.outer, ..base }),
        ("angular×2", MeshCounts { angular: 2 * base.angular, ..base }),
        ("rays×2", MeshCounts { along_rays: 2 * base.along_rays, ..base }),
        ("h/2", MeshCounts::for_size(&eye, 0.03)),
    ] {
        let mesh = Mesh::new(&eye, counts).unwrap();
        let n = mesh.nodes.len();
        let basis = fe_basis_on(&problem, mesh).unwrap();
        let w: Vec<String> = basis.modes.iter().filter(|m| m.symmetric && !m.static_correction).take(3).map(|m| format!("{:.5}", m.omega)).collect();
        println!("{name:10} {w:?} nodes {n}");
    }
}
