//! The domain-integral energy release rate (detachment.rs, docs/MODEL.md) on fields where its
//! boundary form is exact: the constrained model's separable modes on the mapped half-disk
//! (`--metric mapped`) are smooth eigenfunctions, so by the divergence theorem the domain
//! integral over the band around C4 must equal the line integral over C4,
//! ```text
//! G = τ ∫_C4 [[ e − σ_rφ ∂v/∂r ]] ds,   e = ½ σ:ε,   [[·]] = S1 side − S2 side,
//! ```
//! for a mode in free vibration (η = 1, η̇ = 0, no load; the inertia term carries −ρ q̈ = ρω² q).
//! Any error in the transported strains, the frame terms or the inertia breaks the equality.
//! It also shows how the seed's point formula (2.38) differs from this energy derivative.

use vitreous::detachment::{DomainProbe, EnergyReleaseProbe};
use vitreous::geometry::{Region, gauss_legendre};
use vitreous::oscillator::State;
use vitreous::params::{Inputs, Metric, ModelKind};
use vitreous::solver::Solver;
use vitreous::trial::stress;

#[test]
fn the_domain_form_equals_its_line_form_on_exact_modes() {
    for delta in [0.136, 0.236, 0.436] {
        let solver = Solver::new(&Inputs { model: ModelKind::Constrained, metric: Metric::Mapped, detachment: delta, ..Default::default() }).unwrap();
        let basis = &solver.basis;
        let probe = DomainProbe::new(basis).unwrap();
        let point_probe = EnergyReleaseProbe::new(basis).unwrap();
        let eye = &basis.eye;
        let rd = eye.detachment_radius;
        let tau = eye.wall_tangent_projection();
        let frame = solver.response(20.0).unwrap().frame;
        let after = frame.duration * 2.0; // ü_o = u̇_o = 0
        let rule = gauss_legendre(96, -std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
        let mut checked = 0;
        for (k, mode) in basis.modes.iter().enumerate().filter(|(_, m)| m.symmetric).take(6) {
            let mut states = vec![State::default(); basis.modes.len()];
            states[k].displacement = 1.0;
            let domain = probe.evaluate(basis, &states, &frame, after);
            let mut line = 0.0;
            for &(angle, w) in &rule {
                let mut jump = 0.0;
                for (region, sign) in [(Region::Attached, 1.0), (Region::Detached, -1.0)] {
                    let d = basis.mode_displacements(rd, angle, region).unwrap()[k];
                    let sigma = stress(&basis.material, region, &d.strain(rd));
                    let e = d.strains(rd);
                    let energy = 0.5 * (sigma[0] * e[0] + sigma[1] * e[1] + sigma[2] * e[2]);
                    jump += sign * (energy - sigma[2] * d.v.d_r);
                }
                // Mapped metric: φ = φ*, ds = Rd dφ.
                line += w * rd * jump;
            }
            line *= tau;
            assert!((domain - line).abs() <= 1e-7 * line.abs(), "δ {delta} mode {k} ({}, {}): domain {domain:e}, line {line:e}", mode.dominant.n, mode.dominant.j);
            let point = point_probe.evaluate(basis, &states, &frame, after).total;
            println!("δ {delta} mode ({}, {}): domain = line = {line:.6e}; the seed's point formula {point:.6e} (ratio {:.3})", mode.dominant.n, mode.dominant.j, point / line);
            checked += 1;
        }
        assert_eq!(checked, 6);
    }
}
