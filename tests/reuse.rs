//! What a what-if may reuse (issue 28): a change of the amplitude, the peak velocity, the bond
//! energy or the damping leaves every mode shape and frequency as it was, so `Solver::reusing`
//! keeps the basis; its answers must equal a solver built from scratch to rounding.

use vitreous::app::inputs::Inputs;
use vitreous::app::solver::Solver;
use vitreous::params::{ModelKind, ReleaseRate};

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn the_damping_and_the_bond_energy_reuse_the_basis_exactly() {
    for model in ModelKind::ALL.iter().copied() {
        let release_rate = if model.caps().converged { ReleaseRate::Domain } else { ReleaseRate::Point };
        let base = Inputs { model, release_rate, mesh_size: 0.12, ..Default::default() };
        let solver = Solver::new(&base).unwrap();
        for changed in [
            Inputs { damping: 0.1, ..base.clone() },
            Inputs { damping: 0.0, ..base.clone() },
            Inputs { bond_energy_j_m2: 1e-5, ..base.clone() },
            Inputs { amplitude_deg: 35.0, peak_velocity_deg_s: Some(400.0), ..base.clone() },
            Inputs { saccade_onset: vitreous::params::SaccadeOnset::Smooth, ..base.clone() },
        ] {
            let reused = solver.reusing(&changed).expect("reusable").unwrap();
            let fresh = Solver::new(&changed).unwrap();
            let what = format!("{model:?}, μ = {}, γ = {}", changed.damping, changed.bond_energy_j_m2);
            for (a, b) in reused.basis.modes.iter().zip(&fresh.basis.modes) {
                assert!(relative(a.zeta, b.zeta) <= 1e-12 || (a.zeta - b.zeta).abs() <= 1e-15, "{what}: ζ {} against {}", a.zeta, b.zeta);
            }
            let (g, h) = (reused.energy_release(changed.amplitude_deg).unwrap(), fresh.energy_release(changed.amplitude_deg).unwrap());
            assert!(relative(g.g_max, h.g_max) <= 1e-10, "{what}: G_max {} against {}", g.g_max, h.g_max);
            assert_eq!(reused.problem.critical_energy_release, fresh.problem.critical_energy_release, "{what}: 4γ");
        }
        // The traction profile reuses the wall too, and equals a fresh one.
        let smooth = Inputs { saccade_onset: vitreous::params::SaccadeOnset::Smooth, damping: 0.2, ..base.clone() };
        let (reused, fresh) = (solver.reusing(&smooth).unwrap().unwrap(), Solver::new(&smooth).unwrap());
        let _ = solver.traction(20.0, 21, 9).unwrap(); // the wall the reused solver shares
        let (a, b) = (reused.traction(20.0, 21, 9).unwrap().2, fresh.traction(20.0, 21, 9).unwrap().2);
        for (x, y) in a.iter().zip(&b) {
            for (p, q) in x.shear.iter().chain(&x.normal).zip(y.shear.iter().chain(&y.normal)) {
                assert!((p - q).abs() <= 1e-10 * q.abs().max(1e-3), "{model:?}: traction {p} against {q}");
            }
        }
        // Anything that enters the modes needs a new basis.
        assert!(solver.reusing(&Inputs { shear_modulus_pa: 20.0, ..base.clone() }).is_none(), "{model:?}: G1");
        assert!(solver.reusing(&Inputs { detachment: 0.3, ..base.clone() }).is_none(), "{model:?}: δ");
        // An input the validator refuses is refused here too.
        assert!(solver.reusing(&Inputs { damping: -1.0, ..base.clone() }).expect("same basis").is_err(), "{model:?}: μ < 0");
    }
}
