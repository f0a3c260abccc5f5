//! A finite-element basis built from a symmetry family solved apart (the page's second worker:
//! `other_family` in one, `SolverBuild` in the other) is the basis `Solver::new` builds, to the
//! last bit, and its release-rate probe, made of each family's block, gives the G(t) of the
//! probe built over the whole basis at once, to the last bit; a family handed over for other
//! inputs, or damaged on the way, is refused.

use vitreous::app::inputs::Inputs;
use vitreous::app::solver::{Solver, SolverBuild, family_count, other_family};
use vitreous::outputs::release_rate::{ReleaseRateProbe, energy_release_curve};

fn physical() -> Inputs {
    let mut inputs = Inputs::default();
    inputs.configure(vitreous::app::catalog::configuration("physical").unwrap()).unwrap();
    inputs
}

/// Every mode, the coupling matrix, the kernel and G(t) at 20° equal, bit for bit.
fn assert_same_solver(a: &Solver, b: &Solver, what: &str) {
    assert_eq!(a.basis.modes.len(), b.basis.modes.len(), "{what}: mode count");
    for (k, (x, y)) in a.basis.modes.iter().zip(&b.basis.modes).enumerate() {
        assert_eq!(x, y, "{what}: mode {k}");
    }
    assert_eq!(a.basis.detached_coupling, b.basis.detached_coupling, "{what}: the modes' coupling through K2");
    assert_eq!(a.basis.kernel_dimension, b.basis.kernel_dimension, "{what}: kernel");
    let (ga, gb) = (a.energy_release(20.0).unwrap(), b.energy_release(20.0).unwrap());
    assert_eq!(ga.g, gb.g, "{what}: G(t)");
    assert_eq!(ga.g_max.to_bits(), gb.g_max.to_bits(), "{what}: G_max");
}

#[test]
fn a_family_solved_apart_gives_the_solver_new_gives() {
    let inputs = physical();
    assert_eq!(family_count(&inputs).unwrap(), 2, "the physical configuration solves both families");
    let whole = Solver::new(&inputs).unwrap();
    let handed = other_family(&inputs).unwrap();
    let apart = SolverBuild::start(&inputs).unwrap().finish(Some(&handed)).unwrap();
    assert_same_solver(&whole, &apart, "the other family handed over");
    let here = SolverBuild::start(&inputs).unwrap().finish(None).unwrap();
    assert_same_solver(&whole, &here, "the other family solved at the end");
    // the release-rate probe's per-family blocks against the probe built over the whole basis at once
    let probe = ReleaseRateProbe::new(&whole.basis, inputs.release_rate, inputs.domain_support).unwrap();
    for amplitude in [10.0, 20.0, 45.0] {
        let at_once = energy_release_curve(&whole.basis, &probe, &whole.response(amplitude).unwrap(), vitreous::app::solver::CURVE_SAMPLES).unwrap();
        let blocks = whole.energy_release(amplitude).unwrap();
        assert_eq!(blocks.g, at_once.g, "G(t) at {amplitude}°: the probe of the families' blocks and of the whole basis");
        assert_eq!(blocks.g_max.to_bits(), at_once.g_max.to_bits());
    }
    // both families carry modes (the other family's are not dropped on the way)
    assert!(apart.basis.modes.iter().any(|m| !m.symmetric) && apart.basis.modes.iter().any(|m| m.symmetric));
}

#[test]
fn with_the_point_release_rate_the_probe_is_built_on_the_whole_basis() {
    let inputs = Inputs { release_rate: vitreous::params::ReleaseRate::Point, ..physical() };
    let handed = other_family(&inputs).unwrap();
    assert_eq!(handed.len(), 1 + handed[0] as usize, "no probe block handed over");
    assert_same_solver(&Solver::new(&inputs).unwrap(), &SolverBuild::start(&inputs).unwrap().finish(Some(&handed)).unwrap(), "point release rate");
}

#[test]
fn one_family_bases_build_alike_and_have_no_second_family() {
    let inputs = Inputs { model: vitreous::params::ModelKind::Fe, ..Inputs::default() };
    assert_eq!(family_count(&inputs).unwrap(), 1);
    assert_same_solver(&Solver::new(&inputs).unwrap(), &SolverBuild::start(&inputs).unwrap().finish(None).unwrap(), "fe");
    assert_eq!(other_family(&inputs).unwrap_err().field(), Some("fe_families"));
    let constrained = Inputs { model: vitreous::params::ModelKind::Constrained, ..Inputs::default() };
    assert_eq!(family_count(&constrained).unwrap(), 1);
    assert_eq!(SolverBuild::start(&constrained).err().and_then(|e| e.field()), Some("model"));
    assert_eq!(other_family(&constrained).unwrap_err().field(), Some("model"));
}

#[test]
fn a_family_for_other_inputs_or_damaged_on_the_way_is_refused() {
    let inputs = physical();
    let handed = other_family(&inputs).unwrap();
    let refused = |numbers: &[f64], for_inputs: &Inputs| SolverBuild::start(for_inputs).unwrap().finish(Some(numbers)).err().map(|e| (e.field(), e.to_string()));
    // the damping changes ζ and the moduli ω: a family is taken only for the very inputs it was solved for
    let other_damping = Inputs { damping: inputs.damping * 2.0, ..inputs.clone() };
    let (field, why) = refused(&handed, &other_damping).expect("other inputs refused");
    assert_eq!(field, Some("family"));
    assert!(why.contains("other inputs"), "{why}");
    // [the family's count, the family (its form, family, counts, …), the family's probe block]
    let family_length = handed[0] as usize;
    let mut short = handed.clone();
    short[0] -= 1.0; // the family one number short: its last number read as the probe's
    assert!(refused(&short, &inputs).unwrap().1.contains("length"));
    let cut = &handed[..handed.len() - 1];
    assert!(refused(cut, &inputs).unwrap().1.contains("probe is damaged"));
    let no_probe = &handed[..1 + family_length];
    assert!(refused(no_probe, &inputs).unwrap().1.contains("release rate"));
    let mut not_finite = handed.clone();
    not_finite[21] = f64::NAN;
    assert!(refused(&not_finite, &inputs).unwrap().1.contains("not finite"));
    let mut other_form = handed.clone();
    other_form[1] = 2.0;
    assert!(refused(&other_form, &inputs).unwrap().1.contains("form"));
    let mut excited = handed.clone();
    excited[2] = 0.0; // named the excited family, which the build has solved itself
    assert_eq!(refused(&excited, &inputs).unwrap().0, Some("fe_families"));
    let mut flag = handed.clone();
    flag[1 + 7 + 7] = 0.5; // the first mode's "symmetric"
    assert!(refused(&flag, &inputs).unwrap().1.contains("flag"));
    let mut moving = handed;
    moving[2 + family_length] = 1e6; // the probe's first moving mode: no mode of the family
    assert!(refused(&moving, &inputs).unwrap().1.contains("probe is damaged"));
}
