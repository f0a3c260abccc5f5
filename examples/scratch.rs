use vitreous::params::*;
use vitreous::solver::*;
fn main() {
    for model in [ModelKind::Constrained, ModelKind::Vonly, ModelKind::Full] {
        for delta in [0.036, 0.136, 0.236, 0.436] {
            let inputs = Inputs { model, detachment: delta, ..Default::default() };
            let t = std::time::Instant::now();
            let s = Solver::new(&inputs).unwrap();
            let tb = t.elapsed();
            let w: Vec<String> = s.basis.modes.iter().filter(|m| m.symmetric).take(5).map(|m| format!("{:.4}({:?}{}{})", m.omega, m.dominant.field, m.dominant.n, m.dominant.j)).collect();
            let mut gs = vec![];
            for a in [10.0, 20.0, 30.0, 40.0, 50.0] { let c = s.energy_release(a).unwrap(); gs.push(format!("{:.4e}@{:.3}", c.g_max, c.time_of_max*0.11)); }
            println!("{:?} d={delta} basis {:?} w={:?}\n   Gmax {:?}", model, tb, w, gs);
        }
    }
}
