//! The energy release rate as an energy derivative: a domain integral over the support of a
//! virtual extension θ of the detachment (docs/MODEL.md, (D1)–(D4)).

//! Detachment (§2.5, §3.3.6, §4.2.5): the energy release rate G(t) at the detachment points, its
//! maximum over a saccade, the critical amplitude, the threshold path and the progression.

use nalgebra::DMatrix;

use crate::error::Result;
use crate::modal::{Coverage, Displacement, ModalBasis, ModeState, Rescaling, driven_modes};
use crate::params::DomainSupport;
use crate::physics::continuum::{TrialValue, density, strains, stress, viscous_factor};
use crate::physics::geometry::Region;
use crate::physics::saccade::FrameMotion;

/// Which participation of a mode a transported load pairs with: (Euler, centripetal).
type Participation = fn(&(f64, f64)) -> f64;

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// Cartesian gradient of a polar component q: ∇q = q_r e_r + (q_φ/r) e_φ.
fn gradient(q: &TrialValue, r: f64, e_r: [f64; 2], e_phi: [f64; 2]) -> [f64; 2] {
    [q.d_r * e_r[0] + q.d_phi / r * e_phi[0], q.d_r * e_r[1] + q.d_phi / r * e_phi[1]]
}

/// The change of the strains (ε_rr, ε_φφ, γ) of a field whose polar components are carried with
/// the virtual extension x → x + hθ, per unit h (docs/MODEL.md, "Energy release rate as an energy
/// derivative"): the gradients rotate, ∇q → −(∇θ)ᵀ∇q, and the frame moves under them,
/// D_θ e_r = ω e_φ, D_θ e_φ = −ω e_r, D_θ(1/r) = −θ_r/r², ω = θ_φ/r:
/// ```text
/// dε_rr = e_r·g_u + ω e_φ·∇u
/// dε_φφ = e_φ·g_v − ω e_r·∇v − u θ_r/r²
/// dγ    = e_φ·g_u + e_r·g_v − ω e_r·∇u + ω e_φ·∇v + v θ_r/r²,   g_q = −(∇θ)ᵀ∇q.
/// ```
/// (`gu`, `gv` = ∇u, ∇v of `d`.)
#[allow(clippy::too_many_arguments)]
fn strain_change(d: &Displacement, r: f64, e_r: [f64; 2], e_phi: [f64; 2], theta: [f64; 2], grad_theta: &[[f64; 2]; 2], gu: [f64; 2], gv: [f64; 2]) -> [f64; 3] {
    let rotate = |g: [f64; 2]| [0, 1].map(|j| -(grad_theta[0][j] * g[0] + grad_theta[1][j] * g[1]));
    let (hu, hv) = (rotate(gu), rotate(gv));
    let (theta_r, omega) = (dot(theta, e_r), dot(theta, e_phi) / r);
    [
        dot(e_r, hu) + omega * dot(e_phi, gu),
        dot(e_phi, hv) - omega * dot(e_r, gv) - d.u.value * theta_r / (r * r),
        dot(e_phi, hu) + dot(e_r, hv) - omega * dot(e_r, gu) + omega * dot(e_phi, gv) + d.v.value * theta_r / (r * r),
    ]
}

/// The frame turn's part of the carried field, α J q = (−α v, α u) in polar components, with its
/// derivatives: the field a slipping wall's frame adds to the polar carry (docs/MODEL.md, "The
/// slip wall"). `turn_r`, `turn_phi` are ∂α/∂r and ∂α/∂φ.
fn turned(d: &Displacement, turn: f64, turn_r: f64, turn_phi: f64) -> (TrialValue, TrialValue) {
    let rotated = |q: &TrialValue, sign: f64| TrialValue {
        value: sign * turn * q.value,
        d_r: sign * (turn_r * q.value + turn * q.d_r),
        d_phi: sign * (turn_phi * q.value + turn * q.d_phi),
        d_r_phi: 0.0,
    };
    (rotated(&d.v, -1.0), rotated(&d.u, 1.0))
}

/// Σ_r x_r y_rᵀ over rows r (x_r, y_r: one value per mode), gathered in blocks of rows and
/// summed by one matrix product per block (the domain probe's forms: count² updates per
/// quadrature point otherwise, the larger part of a finite-element basis's cost). X is kept
/// transposed (a column per row r) so that the block's product X Y is a plain product, which
/// nalgebra hands to matrixmultiply (its transposed product gemm_tr is a loop of dot products).
struct OuterSum {
    x_transposed: DMatrix<f64>,
    y: DMatrix<f64>,
    rows: usize,
    sum: DMatrix<f64>,
}

impl OuterSum {
    const BLOCK: usize = 512;

    fn new(count: usize) -> Self {
        Self { x_transposed: DMatrix::zeros(count, Self::BLOCK), y: DMatrix::zeros(Self::BLOCK, count), rows: 0, sum: DMatrix::zeros(count, count) }
    }

    fn push(&mut self, x: impl Fn(usize) -> f64, y: impl Fn(usize) -> f64) {
        for a in 0..self.sum.ncols() {
            self.x_transposed[(a, self.rows)] = x(a);
            self.y[(self.rows, a)] = y(a);
        }
        self.rows += 1;
        if self.rows == Self::BLOCK {
            self.flush();
        }
    }

    fn flush(&mut self) {
        let rows = self.rows;
        self.sum.gemm(1.0, &self.x_transposed.columns(0, rows), &self.y.rows(0, rows), 1.0);
        self.rows = 0;
    }

    fn finish(mut self) -> DMatrix<f64> {
        self.flush();
        self.sum
    }
}

/// The energy release rate as the derivative of the energy with respect to the detachment size,
/// evaluated as a domain integral over the support of a virtual extension θ of the detachment
/// (G-θ / virtual crack extension; docs/MODEL.md, "Energy release rate as an energy derivative").
/// With the detachment growing by da at a and b, dRd = −τ da (τ = e_t·(−e_r) = d0 sin φa, Eq.
/// 2.36), so G = −dΠ/da = τ dΠ/dRd, and for the moving modes (η, η̇, η̈):
/// ```text
/// G(t) = τ [ Σ_mn (η_m + μ η̇_m) η_n A_mn  +  ü_o Σ_n η_n L_n  −  w Σ_n η_n L′_n  −  Σ_mn η̈_m η_n I_mn ]
/// A_mn = sym ∫ [ ½ σ_m:ε_n div θ + σ_m:dε_n ] dA          (strain energy and viscous work, per region)
/// L_n  = ∫ ρ [ (g·q_n) div θ + (D_θ g)·q_n ] dA            (the frame's load −ρ ü_o g, transported)
/// L′_n = the same with g_c                                  (the centripetal load +ρ w g_c, w = d0ψ̇²)
/// I_mn = ∫ ρ q_m·(∇q_n θ) dA                                (inertia −ρ q̈, fixed in space)
/// ```
/// The kinetic-energy terms of the transversality condition cancel identically: ρ1 = ρ2 and the
/// velocity is continuous across C4, so −∫ div(Tθ) dA = 0. What this G owes to θ's support away
/// from a and b — the viscous work's term P (D3) and the work of the modal sum's residual forces Q
/// (D4) — is subtracted, so `evaluate` returns the support-independent G − τ(P + Q), in which the
/// inertia form cancels:
/// ```text
/// G(t) = τ [ Σ_mn ((η_m + μ η̇_m) η_n (A + D)_mn − ½ μ D_mn (η̇_m η_n − η_m η̇_n))  +  ü_o Σ_n η_n (L + J)_n  −  w Σ_n η_n (L′ + J′)_n ]
/// D_mn = ∫ ρ d_m·(∇q_n θ) dA,  div σ(q_m) = −ρ d_m        (per region; d_m = ω_m² q_m for an eigenmode)
/// J_n  = ∫ ρ g·(∇q_n θ) dA,  J′_n the same with g_c
/// ```
#[derive(Debug, Clone)]
pub struct DomainProbe {
    /// The modes in motion (nonzero participation).
    moving: Vec<usize>,
    /// A per region [S1, S2] over the moving modes.
    strain_forms: [DMatrix<f64>; 2],
    /// L alone: the static form of the compliance check.
    load_form: Vec<f64>,
    /// L + J and L′ + J′ (D4): what the loads contribute to the support-independent G; J_n =
    /// ∫ ρ g·(∇q_n θ) dA is the load's work on the transported modes (J′ with g_c).
    released_load: Vec<f64>,
    released_centripetal: Vec<f64>,
    /// D per region [S1, S2]: ∫ ρ d_m·(∇q_n θ) dA with div σ(q_m) = −ρ d_m (D4).
    divergence_forms: [DMatrix<f64>; 2],
    tangent_projection: f64,
}

impl DomainProbe {
    /// The forms of `basis` over its modes with nonzero participation, θ on `support`.
    pub fn new(basis: &ModalBasis, support: DomainSupport) -> Result<Self> {
        let driven = driven_modes(basis);
        let moving: Vec<usize> = (0..basis.modes.len()).filter(|&k| driven[k] != (0.0, 0.0)).collect();
        let count = moving.len();
        let vectors: Vec<&[f64]> = moving.iter().map(|&k| basis.modes[k].coefficients.as_slice()).collect();
        let m = &basis.material;
        let eye = &basis.eye;
        let mut strain_sums = [OuterSum::new(count), OuterSum::new(count)];
        let mut inertia_sums = [OuterSum::new(count), OuterSum::new(count)];
        let mut load_form = vec![0.0; count];
        let mut centripetal_form = vec![0.0; count];
        let mut load_transports = [vec![0.0; count], vec![0.0; count]];
        let mut centripetal_transports = [vec![0.0; count], vec![0.0; count]];
        // Per mode at one point (reused from point to point): σ, the strain factor of A per unit σ,
        // w [½ ε div θ + dε], and ρ w ∇q θ of u and v.
        let (mut sigma, mut strain_factor, mut transport) = (Vec::with_capacity(count), Vec::with_capacity(count), Vec::with_capacity(count));
        let coverage = basis.shapes.extension(&vectors, support, &mut |point, shapes| {
            let at = point.at;
            let r = at.r;
            let phi = at.mapped_angle / eye.angle_scale(r).s;
            let (e_r, e_phi) = ([phi.cos(), phi.sin()], [-phi.sin(), phi.cos()]);
            let (theta, grad) = (point.theta, point.grad_theta);
            let div = grad[0][0] + grad[1][1];
            let rho = density(m, at.region);
            let w = point.weight;
            let slot = usize::from(at.region == Region::Detached);
            // g (and g_c) and its derivative along θ (central differences of the analytic field).
            let along_theta = |field: &dyn Fn(f64, f64) -> (f64, f64)| {
                let h = 1e-6;
                let shifted = |sign: f64| {
                    let (x, y) = (r * phi.cos() + sign * h * theta[0], r * phi.sin() + sign * h * theta[1]);
                    field(x.hypot(y), y.atan2(x))
                };
                let (gp, gm) = (shifted(1.0), shifted(-1.0));
                (field(r, phi), ((gp.0 - gm.0) / (2.0 * h), (gp.1 - gm.1) / (2.0 * h)))
            };
            let (g, dg) = along_theta(&|r, phi| eye.load_at(r, phi));
            let centripetal = eye.keeps_centripetal().then(|| along_theta(&|r, phi| eye.centripetal_at(r, phi).unwrap_or_default()));
            sigma.clear();
            strain_factor.clear();
            transport.clear();
            let turn = point.frame_turn;
            let (turn_r, turn_phi) = (dot(point.grad_frame_turn, e_r), r * dot(point.grad_frame_turn, e_phi));
            for d in shapes {
                let (gu, gv) = (gradient(&d.u, r, e_r, e_phi), gradient(&d.v, r, e_r, e_phi));
                sigma.push(stress(m, at.region, &d.strain(r)));
                let (eps, mut deps) = (d.strains(r), strain_change(d, r, e_r, e_phi, theta, &grad, gu, gv));
                // The carried field's change at a fixed point is −(∇q θ − α J q): the turn adds
                // ε(α J q) to dε and takes α J q = (−αv, αu) off the transport.
                let (du, dv) = turned(d, turn, turn_r, turn_phi);
                for (k, e) in strains(r, &du, &dv).into_iter().enumerate() {
                    deps[k] += e;
                }
                strain_factor.push([0, 1, 2].map(|k| w * (0.5 * eps[k] * div + deps[k])));
                transport.push([(gu, -du.value), (gv, -dv.value)].map(|(g, t)| rho * w * (dot(g, theta) + t)));
            }
            for a in 0..count {
                let (ua, va) = (shapes[a].u.value, shapes[a].v.value);
                // The load's work on the carried field, g·(q + h α J q): α (g_v u − g_u v).
                let turned_work = |f: (f64, f64)| turn * (f.1 * ua - f.0 * va);
                load_form[a] += w * rho * ((g.0 * ua + g.1 * va) * div + dg.0 * ua + dg.1 * va + turned_work(g));
                load_transports[slot][a] += g.0 * transport[a][0] + g.1 * transport[a][1];
                if let Some((gc, dgc)) = centripetal {
                    centripetal_form[a] += w * rho * ((gc.0 * ua + gc.1 * va) * div + dgc.0 * ua + dgc.1 * va + turned_work(gc));
                    centripetal_transports[slot][a] += gc.0 * transport[a][0] + gc.1 * transport[a][1];
                }
            }
            for k in 0..3 {
                strain_sums[slot].push(|a| sigma[a][k], |b| strain_factor[b][k]);
            }
            inertia_sums[slot].push(|a| shapes[a].u.value, |b| transport[b][0]);
            inertia_sums[slot].push(|a| shapes[a].v.value, |b| transport[b][1]);
        })?;
        // Over a half section the mirror half doubles what is even — a pair of one family, a
        // load with the family it drives (the frame's load the excited family, v even; the
        // centripetal load the other) — and cancels the rest.
        let symmetric: Vec<bool> = moving.iter().map(|&k| basis.modes[k].symmetric).collect();
        let weight = |even: bool| {
            if coverage == Coverage::Whole {
                1.0
            } else if even {
                2.0
            } else {
                0.0
            }
        };
        let fold = |form: DMatrix<f64>| DMatrix::from_fn(count, count, |a, b| weight(symmetric[a] == symmetric[b]) * form[(a, b)]);
        let strain_forms = strain_sums.map(|s| {
            let form = fold(s.finish());
            (&form + form.transpose()) * 0.5
        });
        let inertia_forms = inertia_sums.map(|s| fold(s.finish()));
        for (a, &sym) in symmetric.iter().enumerate() {
            load_form[a] *= weight(sym);
            centripetal_form[a] *= weight(!sym);
            for slot in 0..2 {
                load_transports[slot][a] *= weight(sym);
                centripetal_transports[slot][a] *= weight(!sym);
            }
        }
        // d_m = ω_m² q_m for an eigenmode; the static correction r solves K r ∝ the load its
        // family's modes leave out, so d_r = (ω_r²/P_r) (g − Σ_k P_k q_k) (D4).
        let divergence_forms: [DMatrix<f64>; 2] = std::array::from_fn(|slot| {
            let inertia = &inertia_forms[slot];
            DMatrix::from_fn(count, count, |a, b| {
                let mode = &basis.modes[moving[a]];
                if !mode.static_correction {
                    return mode.omega.powi(2) * inertia[(a, b)];
                }
                let (loads, participation): (&[f64], Participation) =
                    if mode.symmetric { (&load_transports[slot], |d| d.0) } else { (&centripetal_transports[slot], |d| d.1) };
                let spanned: f64 = (0..count)
                    .filter(|&k| !basis.modes[moving[k]].static_correction)
                    .map(|k| participation(&driven[moving[k]]) * inertia[(k, b)])
                    .sum();
                mode.omega.powi(2) / participation(&driven[moving[a]]) * (loads[b] - spanned)
            })
        });
        let released = |form: &[f64], [attached, detached]: &[Vec<f64>; 2]| -> Vec<f64> {
            form.iter().zip(attached.iter().zip(detached)).map(|(l, (x, y))| l + (x + y)).collect()
        };
        let (released_load, released_centripetal) = (released(&load_form, &load_transports), released(&centripetal_form, &centripetal_transports));
        Ok(Self {
            moving,
            strain_forms,
            load_form,
            released_load,
            released_centripetal,
            divergence_forms,
            tangent_projection: eye.wall_tangent_projection(),
        })
    }

    /// The probe of a basis whose modes are those of `parts`' bases side by side — the symmetry
    /// families of a finite-element basis, each probed on its own: `parts` pairs each probe with
    /// the basis's index of each of its basis's modes. Over the half section the pairs of two
    /// families cancel, so each form is block-diagonal over the families and a family's block is
    /// its own probe's, entry for entry (tests/families.rs: G(t) to the last bit).
    pub fn merged(parts: &[(&DomainProbe, &[usize])]) -> Self {
        let mut moving: Vec<(usize, usize, usize)> = parts.iter().enumerate().flat_map(|(p, (probe, placed))| probe.moving.iter().enumerate().map(move |(a, &k)| (placed[k], p, a))).collect();
        moving.sort_unstable();
        let count = moving.len();
        let matrix = |form: &dyn Fn(&DomainProbe) -> &DMatrix<f64>| {
            DMatrix::from_fn(count, count, |i, j| {
                let ((_, p, a), (_, q, b)) = (moving[i], moving[j]);
                if p == q { form(parts[p].0)[(a, b)] } else { 0.0 }
            })
        };
        let vector = |form: &dyn Fn(&DomainProbe) -> &Vec<f64>| moving.iter().map(|&(_, p, a)| form(parts[p].0)[a]).collect();
        Self {
            strain_forms: [0, 1].map(|slot| matrix(&|d| &d.strain_forms[slot])),
            divergence_forms: [0, 1].map(|slot| matrix(&|d| &d.divergence_forms[slot])),
            load_form: vector(&|d| &d.load_form),
            released_load: vector(&|d| &d.released_load),
            released_centripetal: vector(&|d| &d.released_centripetal),
            tangent_projection: parts.first().map_or(0.0, |(d, _)| d.tangent_projection),
            moving: moving.iter().map(|&(k, _, _)| k).collect(),
        }
    }

    /// As numbers, for a browser worker to hand over with its family ([`DomainProbe::decode`]):
    /// the count c of moving modes, their indices, the four c × c forms (column-major), the three
    /// load forms and the wall's tangent projection.
    pub fn encode(&self) -> Vec<f64> {
        let mut out = vec![self.moving.len() as f64];
        out.extend(self.moving.iter().map(|&k| k as f64));
        for m in self.strain_forms.iter().chain(&self.divergence_forms) {
            out.extend(m.as_slice());
        }
        for v in [&self.load_form, &self.released_load, &self.released_centripetal] {
            out.extend(v);
        }
        out.push(self.tangent_projection);
        out
    }

    /// The probe [`DomainProbe::encode`] wrote, for a basis of `modes` modes; None for numbers of
    /// another length, indices that are no ascending mode indices, or any number not finite.
    pub fn decode(numbers: &[f64], modes: usize) -> Option<Self> {
        let c = *numbers.first()?;
        if !(c >= 0.0 && c.fract() == 0.0 && c <= modes as f64 && numbers.iter().all(|x| x.is_finite())) {
            return None;
        }
        let c = c as usize;
        if numbers.len() != 1 + c + 4 * c * c + 3 * c + 1 {
            return None;
        }
        let moving: Vec<usize> = numbers[1..=c].iter().map(|&k| k as usize).collect();
        let ascending = numbers[1..=c].iter().all(|&k| k >= 0.0 && k.fract() == 0.0 && (k as usize) < modes) && moving.windows(2).all(|w| w[0] < w[1]);
        if !ascending {
            return None;
        }
        let forms = &numbers[1 + c..];
        let matrix = |k: usize| DMatrix::from_column_slice(c, c, &forms[k * c * c..(k + 1) * c * c]);
        let vector = |k: usize| forms[4 * c * c + k * c..4 * c * c + (k + 1) * c].to_vec();
        Some(Self {
            moving,
            strain_forms: [matrix(0), matrix(1)],
            divergence_forms: [matrix(2), matrix(3)],
            load_form: vector(0),
            released_load: vector(1),
            released_centripetal: vector(2),
            tangent_projection: forms[forms.len() - 1],
        })
    }

    /// For the basis rescaled by `by`: A (stress × strain of two modes) and D (ω² × the inertia form
    /// of two modes; the static correction's row alike) by a/b, the loads' forms (ρ × one mode) by √b.
    pub fn rescaled(&self, by: Rescaling) -> Self {
        let (quadratic, linear) = (by.stiffness(), by.load());
        let scale = |v: &[f64]| v.iter().map(|x| x * linear).collect();
        Self {
            strain_forms: self.strain_forms.clone().map(|m| m * quadratic),
            divergence_forms: self.divergence_forms.clone().map(|m| m * quadratic),
            load_form: scale(&self.load_form),
            released_load: scale(&self.released_load),
            released_centripetal: scale(&self.released_centripetal),
            ..self.clone()
        }
    }

    /// G(t) for modal states `states` at time t: (D2) less the terms (D3) and (D4) by which it
    /// depends on θ's support, i.e. its limit as the support shrinks onto a and b.
    pub fn evaluate(&self, basis: &ModalBasis, states: &[ModeState], frame: &FrameMotion, t: f64) -> f64 {
        let m = &basis.material;
        let (acceleration, centripetal) = (frame.acceleration_at(t), frame.centripetal_at(t));
        let eta: Vec<f64> = self.moving.iter().map(|&k| states[k].displacement).collect();
        let viscous: Vec<f64> = self.moving.iter().map(|&k| states[k].viscous).collect();
        let mut total = 0.0;
        for (slot, region) in [Region::Attached, Region::Detached].into_iter().enumerate() {
            let kappa = viscous_factor(m, region);
            let (strain, divergence) = (&self.strain_forms[slot], &self.divergence_forms[slot]);
            for a in 0..eta.len() {
                for b in 0..eta.len() {
                    // (η + κw)_a η_b (A + D)_ab, less P of (D3) with D for ω² I (Kelvin–Voigt: κw = μη̇).
                    total += (eta[a] + kappa * viscous[a]) * eta[b] * (strain[(a, b)] + divergence[(a, b)])
                        - 0.5 * kappa * divergence[(a, b)] * (viscous[a] * eta[b] - eta[a] * viscous[b]);
                }
            }
        }
        for a in 0..eta.len() {
            total += (acceleration * self.released_load[a] - centripetal * self.released_centripetal[a]) * eta[a];
        }
        self.tangent_projection * total
    }

    /// G of a static displacement with coefficients `c` (one vector over the basis's shape
    /// functions) under a constant frame acceleration `acceleration`: the compliance check. The
    /// frame's load moves the excited family, so the displacement is of that family (the fold of a
    /// half-section extension reads it), whatever family the basis's first mode is of. θ on `support`.
    pub fn static_release(basis: &ModalBasis, c: &[f64], acceleration: f64, support: DomainSupport) -> Result<f64> {
        let single = ModalBasis {
            modes: vec![crate::modal::Mode {
                participation: 1.0,
                centripetal_participation: 0.0,
                symmetric: true,
                coefficients: c.to_vec(),
                ..basis.modes[0].clone()
            }],
            ..basis.clone()
        };
        let probe = Self::new(&single, support)?;
        Ok(probe.tangent_projection * (probe.strain_forms[0][(0, 0)] + probe.strain_forms[1][(0, 0)] + acceleration * probe.load_form[0]))
    }
}

