//! Debug: what one amplitude change costs on a cached basis (response, G(t), tractions, field).
use std::time::Instant;
use vitreous::app::inputs::Inputs;
use vitreous::app::solver::Solver;

fn main() {
    let name = std::env::args().nth(1).unwrap_or_else(|| "physical".into());
    let mut inputs = Inputs::default();
    if name != "fe" { inputs.configure(vitreous::app::catalog::configuration(&name).unwrap()).unwrap(); }
    else { inputs.model = "fe".parse().unwrap(); }
    let s = Solver::new(&inputs).unwrap();
    let n: usize = std::env::args().nth(2).map(|s| s.parse().unwrap()).unwrap_or(30);
    let (mut tr, mut te, mut tt) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let a = 20.0 + 0.37 * i as f64;
        let t = Instant::now(); s.response(a).unwrap(); tr += t.elapsed().as_secs_f64();
        let t = Instant::now(); s.energy_release(a).unwrap(); te += t.elapsed().as_secs_f64();
        let t = Instant::now(); s.traction(a, 121, 134).unwrap(); tt += t.elapsed().as_secs_f64();
    }
    let ms = |x: f64| x * 1e3 / n as f64;
    println!("{name}: response {:.2} ms, G(t) {:.2} ms, traction {:.2} ms", ms(tr), ms(te), ms(tt));
}
