use vitreous::constrained::*;
use vitreous::geometry::*;
use vitreous::params::*;
fn main() {
    let p = Inputs::default().problem().unwrap();
    for delta in [0.036, 0.136, 0.236, 0.436] {
        let eye = Eye::new(p.lens_distance, delta, Metric::True).unwrap();
        let t = std::time::Instant::now();
        let b = constrained_basis(&eye, &p.material, 6, 3, QuadratureOrder::default()).unwrap();
        println!("delta {delta} time {:?}", t.elapsed());
        for m in &b.modes { println!("  n{} j{} w={:.6} zeta={:.4} P={:+.5e} k1={:.3} k2={:.3}", m.dominant.n, m.dominant.j, m.omega, m.zeta, m.participation, m.stiffness_attached, m.stiffness_detached); }
    }
}
