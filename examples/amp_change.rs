//! Debug: what one amplitude change costs on a cached basis, call by call, as the page's solver
//! worker makes them (response report, G(t), tractions 121 × 134, the eye section's 81² field at
//! G's peak). `cargo run --release --example amp_change -- [configuration or fe] [amplitudes]`.
use std::time::Instant;
use vitreous::app::inputs::Inputs;
use vitreous::app::report::{ResponseReport, Snapshot, TractionReport, field_frame};
use vitreous::app::solver::Solver;
use vitreous::outputs::fields::{FieldGrid, Quantity};

fn main() {
    let name = std::env::args().nth(1).unwrap_or_else(|| "physical".into());
    let n: usize = std::env::args().nth(2).map_or(30, |s| s.parse().expect("a count of amplitudes"));
    let mut inputs = Inputs::default();
    if name == "fe" {
        inputs.model = "fe".parse().expect("a model");
    } else {
        inputs.configure(vitreous::app::catalog::configuration(&name).expect("a configuration")).expect("its inputs");
    }
    let s = Solver::new(&inputs).expect("a basis");
    let grid = FieldGrid::new(&s.basis, 81, 81).expect("a grid");
    let mut spent = [0.0; 4];
    for i in 0..n {
        let a = 20.0 + 0.37 * i as f64;
        let mut time = |k: usize, f: &mut dyn FnMut()| {
            let t = Instant::now();
            f();
            spent[k] += t.elapsed().as_secs_f64();
        };
        time(0, &mut || drop(ResponseReport::new(&s, &s.response(a).unwrap())));
        let mut peak = 0.0;
        time(1, &mut || peak = s.energy_release(a).unwrap().time_of_max);
        time(2, &mut || drop(TractionReport::new(&s, a, 121, 134).unwrap()));
        let time_s = peak * s.problem.scales.time_s;
        time(3, &mut || drop(field_frame(&s, &grid, Snapshot::Response { amplitude_deg: a, time_s }, Quantity::SigmaPhiphi).unwrap()));
    }
    let ms = |x: f64| x * 1e3 / n as f64;
    println!("{name}: response {:.2} ms, G(t) {:.2} ms, tractions {:.2} ms, field 81² {:.2} ms", ms(spent[0]), ms(spent[1]), ms(spent[2]), ms(spent[3]));
}
