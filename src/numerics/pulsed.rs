//! Linear systems driven by polynomial pulses, solved exactly by matrix exponentials:
//! ẏ = A y + Σ_i e_{s_i} g_i(t), y(0) = 0, each g_i = Σ_k q_ik t^k on [0, ts] and 0 after.
//!
//! The pulses' powers (t/ts)^k are carried as extra states (d/dt (t/ts)^k = (k/ts)(t/ts)^{k−1},
//! (t/ts)^0 = 1), so the forced system is autonomous: no particular solution, no cancellation, and
//! its flow is a semigroup, so a uniform grid reuses one exponential (as the free flow does after
//! ts). Used for the standard linear solid's mode (`oscillator::RelaxingOscillator`) and for modes
//! coupled by a damping that is not proportional to the stiffness ([`CoupledOscillators`]).

use std::sync::OnceLock;

use nalgebra::DMatrix;

use crate::numerics::oscillator::{PULSE_TERMS, PolynomialPulse, exponential, increments, squarings_for};

/// A system ẏ = A y driven by pulses of one duration ts from rest (see the module's text).
#[derive(Debug, Clone, PartialEq)]
pub struct PulsedSystem {
    /// A, row-major, `size` × `size`.
    generator: Vec<f64>,
    size: usize,
    /// A with the pulses' powers as states `size`.. (row-major, `augmented_size` squared).
    augmented: Vec<f64>,
    augmented_size: usize,
    duration: f64,
}

/// One flow of a [`Sampler`] along a grid: a step equal to the one before it reuses (or computes
/// once) the exponential e^{Mh}, so a uniform grid costs one exponential and a matrix–vector
/// product a sample; any other step is taken by the dyadic flow (matrix–vector products only).
struct Flow<'a> {
    dyadic: &'a Dyadic,
    previous: Option<f64>,
    exponential: Option<(f64, Vec<f64>)>,
}

impl<'a> Flow<'a> {
    fn new(dyadic: &'a Dyadic) -> Self {
        Self { dyadic, previous: None, exponential: None }
    }

    /// e^{Mh} x. `enclosing`: a flow whose matrix has this one's as its leading block, with zeros
    /// below it (the forced flow for the free one), whose exponential at h has e^{Mh} as its block.
    fn step(&mut self, x: &[f64], h: f64, enclosing: Option<&Flow>) -> Vec<f64> {
        let same = |a: Option<f64>| matches!(a, Some(h0) if (h - h0).abs() <= 1e-12 * h0.abs());
        let repeated = same(self.previous);
        self.previous = Some(h);
        if h == 0.0 {
            return x.to_vec();
        }
        let n = self.dyadic.size;
        if !same(self.exponential.as_ref().map(|(h0, _)| *h0)) {
            let inherited = enclosing.and_then(|f| f.exponential.as_ref().filter(|(h0, _)| same(Some(*h0))).map(|(h0, e)| (*h0, leading_block(e, f.dyadic.size, n))));
            self.exponential = match inherited {
                Some(block) => Some(block),
                None if repeated => Some((h, exponential(&self.dyadic.matrix, n, h))),
                None => return self.dyadic.apply(x, h),
            };
        }
        times(&self.exponential.as_ref().expect("set above").1, n, x)
    }
}

/// The leading `k` × `k` block of a row-major `n` × `n` matrix.
fn leading_block(m: &[f64], n: usize, k: usize) -> Vec<f64> {
    m.chunks_exact(n).take(k).flat_map(|row| &row[..k]).copied().collect()
}

/// M x for a row-major n × n M.
fn times(m: &[f64], n: usize, x: &[f64]) -> Vec<f64> {
    m.chunks_exact(n).map(|row| row.iter().zip(x).map(|(a, b)| a * b).sum()).collect()
}

impl PulsedSystem {
    /// A (`size` × `size`, row-major) driven by `drives`: (the state the pulse enters, the pulse),
    /// all pulses of one duration.
    pub fn new(generator: Vec<f64>, size: usize, drives: &[(usize, PolynomialPulse)]) -> Self {
        let duration = drives.first().map_or(1.0, |(_, p)| p.duration);
        assert!(drives.iter().all(|(s, p)| *s < size && p.duration == duration), "pulses of one duration into states of the system");
        let terms = drives.iter().filter_map(|(_, p)| p.coefficients.iter().rposition(|&c| c != 0.0)).max().map_or(0, |k| k + 1);
        let n = size + terms;
        let mut augmented = vec![0.0; n * n];
        for (i, row) in generator.chunks_exact(size).enumerate() {
            augmented[i * n..i * n + size].copy_from_slice(row);
        }
        for (state, pulse) in drives {
            // g = Σ q_k ts^k (t/ts)^k enters the state's rate
            for k in 0..terms.min(PULSE_TERMS) {
                augmented[state * n + size + k] += pulse.coefficients[k] * duration.powi(k as i32);
            }
        }
        for k in 1..terms {
            // the power k is fed by the power k − 1
            augmented[(size + k) * n + size + k - 1] = k as f64 / duration;
        }
        Self { generator, size, augmented, augmented_size: n, duration }
    }

    /// The augmented state at rest: zero, with the constant power (t/ts)^0 = 1.
    fn rest(&self) -> Vec<f64> {
        let mut y = vec![0.0; self.augmented_size];
        if self.augmented_size > self.size {
            y[self.size] = 1.0;
        }
        y
    }

    /// The state at time t ≥ 0 (forced on [0, ts], free after), by one exponential of each flow.
    pub fn at(&self, t: f64) -> Vec<f64> {
        let (n, t) = (self.augmented_size, t.max(0.0));
        let forced = times(&exponential(&self.augmented, n, t.min(self.duration)), n, &self.rest());
        let x = forced[..self.size].to_vec();
        if t <= self.duration { x } else { times(&exponential(&self.generator, self.size, t - self.duration), self.size, &x) }
    }
}

/// Bits below the scaling of the exponential that a [`Dyadic`] flow's increments go: its finest
/// increment is e^{X} − I with ‖X‖₁ ≤ 2^{−7}, so the remainder of any τ is a short Taylor series.
const DYADIC_EXTRA_BITS: u32 = 6;

/// e^{Mτ} applied to a vector for any τ ≥ 0, exactly: τ = (w + Σ_j b_j 2^{−j}) span + r with the
/// increments e^{M span 2^{−j}} − I, j = 0..=bits, of one scaling and squaring ([`increments`])
/// kept (a matrix–vector product for each whole span w and each bit set), and the remainder
/// r < span 2^{−bits} by the Taylor series of e^{Mr} on the vector (‖Mr‖₁ < 2^{−7}: a few
/// products). No exponential per instant.
#[derive(Debug, Clone, PartialEq)]
struct Dyadic {
    matrix: Vec<f64>,
    size: usize,
    span: f64,
    /// increments[j] = e^{M span 2^{−j}} − I.
    increments: Vec<Vec<f64>>,
}

impl Dyadic {
    fn new(m: &[f64], size: usize, span: f64) -> Self {
        // at most 60 bits: a fraction of τ/span is resolved in a u64
        let bits = (squarings_for(m, size, span) + DYADIC_EXTRA_BITS).min(60);
        let mut increments = increments(m, size, span, bits);
        increments.reverse();
        Self { matrix: m.to_vec(), size, span, increments }
    }

    /// The flow of the leading `k` × `k` block of M, where M has zeros below it: its increments'
    /// leading blocks (M's powers keep the form, so every function of M does).
    fn leading(&self, k: usize) -> Self {
        let block = |m: &Vec<f64>| leading_block(m, self.size, k);
        Self { matrix: block(&self.matrix), size: k, span: self.span, increments: self.increments.iter().map(block).collect() }
    }

    /// e^{Mτ} x.
    fn apply(&self, x: &[f64], tau: f64) -> Vec<f64> {
        let (n, bits) = (self.size, self.increments.len() as i32 - 1);
        let whole = (tau / self.span).floor().max(0.0);
        let scaled = ((tau / self.span - whole) * 2f64.powi(bits)).max(0.0);
        let set = scaled.floor();
        let remainder = (scaled - set) * self.span / 2f64.powi(bits);
        let mut y = x.to_vec();
        let step = |f: &[f64], y: &mut Vec<f64>| {
            let fy = times(f, n, y);
            y.iter_mut().zip(fy).for_each(|(a, b)| *a += b);
        };
        for _ in 0..whole as usize {
            step(&self.increments[0], &mut y);
        }
        let set = set as u64;
        for j in 0..=bits {
            if set & (1 << (bits - j)) != 0 {
                step(&self.increments[j as usize], &mut y);
            }
        }
        // e^{Mr} y = Σ (Mr)^k y / k!, its terms shrinking by ≥ 2^{−7} each
        let norm = |v: &[f64]| v.iter().map(|a| a.abs()).sum::<f64>();
        let mut term = y.clone();
        for k in 1..=16 {
            term = times(&self.matrix, n, &term).into_iter().map(|a| a * remainder / k as f64).collect();
            y.iter_mut().zip(&term).for_each(|(a, b)| *a += b);
            if norm(&term) <= 1e-18 * norm(&y) {
                break;
            }
        }
        y
    }
}

/// A [`PulsedSystem`] prepared for states at many instants (a maximum's refinement asks for
/// dozens, and grids for hundreds): its forced and free flows as [`Dyadic`] powers and the state
/// at ts, built at the first instant asked.
#[derive(Debug, Clone, PartialEq)]
pub struct Sampler {
    system: PulsedSystem,
    flows: OnceLock<(Dyadic, Dyadic, Vec<f64>)>,
}

impl Sampler {
    pub fn new(system: PulsedSystem) -> Self {
        Self { system, flows: OnceLock::new() }
    }

    fn flows(&self) -> &(Dyadic, Dyadic, Vec<f64>) {
        let s = &self.system;
        self.flows.get_or_init(|| {
            // the augmented matrix is [[A, B], [0, N]]: its flow's leading block is the free flow's
            let forced = Dyadic::new(&s.augmented, s.augmented_size, s.duration);
            let end = forced.apply(&s.rest(), s.duration)[..s.size].to_vec();
            let free = forced.leading(s.size);
            (forced, free, end)
        })
    }

    /// The state at time t ≥ 0, as [`PulsedSystem::at`].
    pub fn at(&self, t: f64) -> Vec<f64> {
        let s = &self.system;
        let (forced, free, end) = self.flows();
        let t = t.max(0.0);
        if t <= s.duration { forced.apply(&s.rest(), t)[..s.size].to_vec() } else { free.apply(end, t - s.duration) }
    }

    /// The state at each of `times` (ascending for speed: a time before the previous one starts
    /// from rest again, or from ts after it), each from the one before: a uniform grid costs one
    /// exponential, the forced flow's, whose leading block the free flow takes ([`Flow`]).
    pub fn along(&self, times: &[f64]) -> Vec<Vec<f64>> {
        let (s, (forced_flow, free_flow, end)) = (&self.system, self.flows());
        let (mut forced, mut free) = (Flow::new(forced_flow), Flow::new(free_flow));
        // (time, augmented state) inside the pulse; (time, state) after it
        let mut inside: (f64, Vec<f64>) = (0.0, s.rest());
        let mut after: (f64, Vec<f64>) = (s.duration, end.clone());
        times
            .iter()
            .map(|&t| {
                let t = t.max(0.0);
                if t <= s.duration {
                    if t < inside.0 {
                        inside = (0.0, s.rest());
                    }
                    inside.1 = forced.step(&inside.1, t - inside.0, None);
                    inside.0 = t;
                    inside.1[..s.size].to_vec()
                } else {
                    if t < after.0 {
                        after = (s.duration, end.clone());
                    }
                    after.1 = free.step(&after.1, t - after.0, Some(&forced));
                    after.0 = t;
                    after.1.clone()
                }
            })
            .collect()
    }
}

/// N modes of unit modal mass coupled by their damping: η̈ + D η̇ + Ω² η = g(t), Ω = diag(ω),
/// D symmetric positive semi-definite. A damping that is not proportional to the stiffness (two
/// regions of one elastic law with viscosities in another ratio) has a D that is not diagonal in
/// the modes, and the modes then move together.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledOscillators {
    pub omega: Vec<f64>,
    /// D, N × N.
    pub damping: DMatrix<f64>,
}

impl CoupledOscillators {
    /// The first-order system's matrix for y = (η, η̇): [[0, I], [−Ω², −D]] (row-major, 2N).
    fn generator(&self) -> Vec<f64> {
        let n = self.omega.len();
        let mut a = vec![0.0; 4 * n * n];
        for i in 0..n {
            a[i * 2 * n + n + i] = 1.0;
            a[(n + i) * 2 * n + i] = -self.omega[i] * self.omega[i];
            for j in 0..n {
                a[(n + i) * 2 * n + n + j] = -self.damping[(i, j)];
            }
        }
        a
    }

    /// The system driven by one pulse per mode (in the modes' order), its states (η, η̇).
    pub fn driven(&self, pulses: &[PolynomialPulse]) -> PulsedSystem {
        let n = self.omega.len();
        assert_eq!(pulses.len(), n, "one pulse per mode");
        let drives: Vec<(usize, PolynomialPulse)> = pulses.iter().enumerate().filter(|(_, p)| !p.is_zero()).map(|(m, p)| (n + m, *p)).collect();
        PulsedSystem::new(self.generator(), 2 * n, &drives)
    }

    /// Slowest decay rate of the free response: the smallest −Re λ over the eigenvalues λ of the
    /// first-order system.
    pub fn slowest_decay_rate(&self) -> f64 {
        let n = 2 * self.omega.len();
        let a = DMatrix::from_row_slice(n, n, &self.generator());
        a.complex_eigenvalues().iter().map(|l| -l.re).fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::oscillator::Oscillator;

    #[test]
    fn uncoupled_modes_move_as_their_closed_form_oscillators() {
        // D diagonal: each mode is the closed-form Kelvin–Voigt oscillator with ζ = D_mm/(2ω).
        let omega = vec![0.7, 2.3, 9.0];
        let damping = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![0.1, 3.0, 30.0]));
        let pulses: Vec<PolynomialPulse> = (0..3).map(|m| PolynomialPulse::new(&[0.0, 1.0 + m as f64, -0.5, 0.02], 1.3)).collect();
        let system = CoupledOscillators { omega: omega.clone(), damping: damping.clone() };
        let times: Vec<f64> = (0..40).map(|k| 0.1 * k as f64).collect();
        let sampler = Sampler::new(system.driven(&pulses));
        let along = sampler.along(&times);
        for (k, &t) in times.iter().enumerate() {
            for m in 0..3 {
                let exact = Oscillator { omega: omega[m], zeta: damping[(m, m)] / (2.0 * omega[m]) }.response(&pulses[m], t);
                let scale = 1e-12 * (1.0 + exact.displacement.abs() + exact.velocity.abs());
                assert!((along[k][m] - exact.displacement).abs() < scale && (along[k][3 + m] - exact.velocity).abs() < scale, "t {t}, mode {m}: {} vs {exact:?}", along[k][m]);
            }
        }
        // a time before the previous one starts from rest again (or from ts after it)
        let back = sampler.along(&[2.0, 0.5, 3.0, 1.7]);
        for (y, t) in back.iter().zip([2.0, 0.5, 3.0, 1.7]) {
            let exact = system.driven(&pulses).at(t);
            assert!(y.iter().zip(&exact).all(|(a, b)| (a - b).abs() <= 1e-13 * (1.0 + b.abs())), "t {t}: {y:?} against {exact:?}");
        }
        // single instants from the dyadic flows, inside the pulse, at its end and many spans
        // after it, against one exponential per flow (τ is not rounded: its remainder below the
        // finest increment goes by its Taylor series)
        let scale = along.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
        for t in [0.0, 1e-7, 0.37, 1.3, 1.3 + 1e-9, 1.3 + 1e-14, 2.9, 11.0] {
            let (exact, sampled) = (system.driven(&pulses).at(t), sampler.at(t));
            assert!(exact.iter().zip(&sampled).all(|(a, b)| (a - b).abs() <= 1e-13 * scale), "t {t}: {sampled:?} against {exact:?}");
        }
    }
}
