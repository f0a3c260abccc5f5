//! The damped modal oscillator driven by the saccade (Eqs. 3.23, 3.25, 3.28; 4.29), in closed form
//! for every damping ratio — no time stepping.
//!
//! η̈ + 2ζω η̇ + ω² η = g(t),  η(0) = η̇(0) = 0,  g = Σ_{k ≤ 8} q_k t^k on [0, ts], 0 after (degree 3:
//! the frame's acceleration; degree 8: the centripetal ψ̇² of the rigid-rotation load).
//!
//! On [0, ts] the solution is a polynomial particular solution plus homogeneous terms; after ts it decays
//! freely from its state at ts. The homogeneous part uses the free-response kernels
//! E·C(τ) = e^{−ζωτ} cosh(√a τ) and E·S(τ) = e^{−ζωτ} sinh(√a τ)/√a with a = ω²(ζ² − 1):
//!
//! | branch     | valid where           | evaluation                                         |
//! |------------|-----------------------|----------------------------------------------------|
//! | series     | \|a\| τ² < 1          | Taylor series of cosh/sinh in a τ² (covers ζ = 1)  |
//! | underdamped| a < 0, \|a\| τ² ≥ 1   | cos, sin of ω sqrt(1 − ζ²) τ                       |
//! | overdamped | a > 0, a τ² ≥ 1       | the two real exponentials, slow rate −ω/(ζ + z)    |
//!
//! While (2ζ + 1)ωt ≤ 4 inside the pulse, the Taylor series of η at t = 0 replaces the sum of
//! particular and homogeneous parts, which cancel there.
//!
//! (The seed's ω_d = sqrt(1 − ζ²) and z = sqrt(ζ − 1) are typos for ω sqrt(1 − ζ²) and sqrt(ζ² − 1).)

use crate::numerics::pulsed::PulsedSystem;

/// One mode's oscillator: natural frequency ω > 0 and damping ratio ζ ≥ 0 (unit modal mass).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oscillator {
    pub omega: f64,
    pub zeta: f64,
}

/// A state (η, η̇).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    pub displacement: f64,
    pub velocity: f64,
}

/// Transition matrix Φ(τ) of the free response (see [`Oscillator::transition`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition(pub [[f64; 2]; 2]);

impl Transition {
    /// Φ (η, η̇).
    pub fn apply(&self, s: State) -> State {
        let [[a, b], [c, d]] = self.0;
        State { displacement: a * s.displacement + b * s.velocity, velocity: c * s.displacement + d * s.velocity }
    }
}

/// Σ c_k t^k by Horner's rule (coefficients lowest degree first).
pub fn polynomial(coefficients: &[f64], t: f64) -> f64 {
    coefficients.iter().rev().fold(0.0, |acc, &c| acc * t + c)
}

/// Damping ratio from which the forced response is evaluated from its two first-order parts
/// ([`Oscillator::split`]; roots apart by at least 1.3ω).
const SPLIT_DAMPING: f64 = 1.2;

/// Number of polynomial coefficients a pulse carries (degree ≤ 8).
pub const PULSE_TERMS: usize = 9;

/// Piecewise-polynomial forcing: g(t) = Σ q_k t^k for 0 ≤ t ≤ duration, zero afterwards.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolynomialPulse {
    pub coefficients: [f64; PULSE_TERMS],
    pub duration: f64,
}

impl PolynomialPulse {
    /// The pulse Σ q_k t^k (at most [`PULSE_TERMS`] coefficients, lowest degree first).
    pub fn new(q: &[f64], duration: f64) -> Self {
        assert!(q.len() <= PULSE_TERMS, "a pulse has degree ≤ {}", PULSE_TERMS - 1);
        let mut coefficients = [0.0; PULSE_TERMS];
        coefficients[..q.len()].copy_from_slice(q);
        Self { coefficients, duration }
    }

    /// Whether the forcing vanishes (the mode stays at rest).
    pub fn is_zero(&self) -> bool {
        self.coefficients.iter().all(|&c| c == 0.0)
    }
}

impl Oscillator {
    /// (e^{−ζωτ} C(τ), e^{−ζωτ} S(τ)) with C = cosh(√a τ), S = sinh(√a τ)/√a, a = ω²(ζ² − 1).
    fn kernels(&self, tau: f64) -> (f64, f64) {
        let (w, z) = (self.omega, self.zeta);
        let a = w * w * (z * z - 1.0);
        let x = a * tau * tau;
        if x.abs() < 1.0 {
            // Series: C = Σ x^k/(2k)!, S = τ Σ x^k/(2k+1)!; 24 terms reach 1e-40 for |x| < 1.
            let (mut c, mut s) = (0.0, 0.0);
            let mut term_c = 1.0;
            let mut term_s = 1.0;
            for k in 0..24 {
                c += term_c;
                s += term_s;
                let k2 = 2.0 * k as f64;
                term_c *= x / ((k2 + 1.0) * (k2 + 2.0));
                term_s *= x / ((k2 + 2.0) * (k2 + 3.0));
            }
            let e = (-z * w * tau).exp();
            (e * c, e * s * tau)
        } else if a < 0.0 {
            let wd = (-a).sqrt();
            let e = (-z * w * tau).exp();
            (e * (wd * tau).cos(), e * (wd * tau).sin() / wd)
        } else {
            let (slow, fast) = self.real_roots();
            let (es, ef) = ((slow * tau).exp(), (fast * tau).exp());
            (0.5 * (es + ef), (es - ef) / (slow - fast))
        }
    }

    /// The real roots (slow, fast) of λ² + 2ζωλ + ω² for ζ ≥ 1: −ζω ± ω√(ζ² − 1), the slow one
    /// as −ω²/(ζω + ω√(ζ² − 1)), without cancellation.
    fn real_roots(&self) -> (f64, f64) {
        let (w, z) = (self.omega, self.zeta);
        let root = (w * w * (z * z - 1.0)).sqrt();
        (-w * w / (z * w + root), -z * w - root)
    }

    /// The free response's transition matrix over τ ≥ 0, (η, η̇)(τ) = Φ(τ) (η, η̇)(0):
    /// Φ = [[h0, h1], [−ω² h1, h1′]] with h1 = E·S, h1′ = E·C − ζω E·S, h0 = h1′ + 2ζω h1.
    pub fn transition(&self, tau: f64) -> Transition {
        let (ec, es) = self.kernels(tau);
        let zw = self.zeta * self.omega;
        let h1 = es;
        let dh1 = ec - zw * es;
        Transition([[dh1 + 2.0 * zw * h1, h1], [-self.omega * self.omega * h1, dh1]])
    }

    /// Free response from `start` after time τ ≥ 0.
    pub fn free(&self, start: State, tau: f64) -> State {
        self.transition(tau).apply(start)
    }

    /// Polynomial particular solution p(t) = Σ p_k t^k of p̈ + 2ζω ṗ + ω² p = Σ q_k t^k, from the
    /// highest degree down: ω² p_k = q_k − 2ζω (k+1) p_{k+1} − (k+2)(k+1) p_{k+2}.
    fn particular(&self, q: &[f64; PULSE_TERMS]) -> [f64; PULSE_TERMS] {
        let w2 = self.omega * self.omega;
        let c = 2.0 * self.zeta * self.omega;
        let mut p = [0.0; PULSE_TERMS];
        for k in (0..PULSE_TERMS).rev() {
            let next = if k + 1 < PULSE_TERMS { (k + 1) as f64 * p[k + 1] } else { 0.0 };
            let after = if k + 2 < PULSE_TERMS { ((k + 2) * (k + 1)) as f64 * p[k + 2] } else { 0.0 };
            p[k] = (q[k] - c * next - after) / w2;
        }
        p
    }

    /// η(t), η̇(t) for the pulse, starting at rest (Eqs. 3.25/3.28 evaluated analytically).
    pub fn response(&self, pulse: &PolynomialPulse, t: f64) -> State {
        if t <= 0.0 {
            return State::default();
        }
        let p = self.particular(&pulse.coefficients);
        let particular_at = |t: f64| State {
            displacement: polynomial(&p, t),
            velocity: p.iter().enumerate().skip(1).rev().fold(0.0, |acc, (k, &c)| acc * t + k as f64 * c),
        };
        let inside = |t: f64| {
            let homogeneous = self.free(State { displacement: -p[0], velocity: -p[1] }, t);
            let part = particular_at(t);
            State {
                displacement: part.displacement + homogeneous.displacement,
                velocity: part.velocity + homogeneous.velocity,
            }
        };
        let forced = |t: f64| {
            if (2.0 * self.zeta + 1.0) * self.omega * t <= 4.0 {
                self.taylor(&pulse.coefficients, t)
            } else if self.zeta >= SPLIT_DAMPING {
                self.split(&pulse.coefficients, t)
            } else {
                inside(t)
            }
        };
        if t <= pulse.duration { forced(t) } else { self.free(forced(pulse.duration), t - pulse.duration) }
    }

    /// η, η̇ of a well overdamped oscillator from its two first-order parts: with real roots
    /// λs, λf of λ² + 2ζωλ + ω² and x′ = λx + g, x(0) = 0 for each, η = (xs − xf)/(λs − λf) and
    /// η̇ = (λs xs − λf xf)/(λs − λf). Each part is evaluated where it is well conditioned: the
    /// Taylor series at 0 while |λ|t ≤ 8 (terms of at most e^8 times the result), else its
    /// polynomial particular solution x_p = −Σ g^(k)/λ^(k+1) minus e^{λt} x_p(0). (Together, the
    /// particular solution of the second-order equation has coefficients of order (2ζ/ω)^k k!, which
    /// cancel against the slow homogeneous term for a forcing of degree 8.)
    fn split(&self, q: &[f64; PULSE_TERMS], t: f64) -> State {
        let (slow, fast) = self.real_roots();
        let first_order = |lambda: f64| -> f64 {
            if lambda.abs() * t <= 8.0 {
                // (k+1) b_{k+1} = λ b_k + q_k, b_0 = 0.
                let (mut b, mut sum, mut power) = (0.0, 0.0, 1.0);
                for k in 0..200 {
                    let forcing = if k < PULSE_TERMS { q[k] } else { 0.0 };
                    b = (lambda * b + forcing) / (k + 1) as f64;
                    power *= t;
                    let term = b * power;
                    sum += term;
                    if k >= PULSE_TERMS && term.abs() <= 1e-18 * sum.abs() {
                        break;
                    }
                }
                sum
            } else {
                // x_p(t) = −Σ_k g^(k)(t)/λ^(k+1): the derivatives of g by Horner on its coefficients.
                let particular = |t: f64| {
                    let mut d = *q;
                    let (mut x, mut scale) = (0.0, -1.0 / lambda);
                    for k in 0..PULSE_TERMS {
                        x += scale * polynomial(&d[k..], t);
                        for j in k + 1..PULSE_TERMS {
                            d[j] *= (j - k) as f64;
                        }
                        scale /= lambda;
                    }
                    x
                };
                particular(t) - (lambda * t).exp() * particular(0.0)
            }
        };
        let (xs, xf) = (first_order(slow), first_order(fast));
        let gap = slow - fast;
        State { displacement: (xs - xf) / gap, velocity: (slow * xs - fast * xf) / gap }
    }

    /// η(t), η̇(t) from rest by the Taylor series at t = 0, used while (2ζ + 1)ωt ≤ 4, where the
    /// particular and homogeneous parts nearly cancel: (k+2)(k+1)a_{k+2} = q_k − 2ζω(k+1)a_{k+1} − ω²a_k.
    fn taylor(&self, q: &[f64; PULSE_TERMS], t: f64) -> State {
        let (c, w2) = (2.0 * self.zeta * self.omega, self.omega * self.omega);
        let (mut a0, mut a1) = (0.0, 0.0);
        let (mut displacement, mut velocity) = (0.0, 0.0);
        let mut power = 1.0; // t^k
        for k in 0..160 {
            let forcing = if k < PULSE_TERMS { q[k] } else { 0.0 };
            let kf = k as f64;
            let a2 = (forcing - c * (kf + 1.0) * a1 - w2 * a0) / ((kf + 2.0) * (kf + 1.0));
            // a_{k+2} t^{k+2} into η, (k+2) a_{k+2} t^{k+1} into η̇.
            let term = a2 * power * t * t;
            displacement += term;
            velocity += (kf + 2.0) * a2 * power * t;
            if k > PULSE_TERMS + 2 && term.abs() <= 1e-18 * displacement.abs() {
                break;
            }
            a0 = a1;
            a1 = a2;
            power *= t;
        }
        State { displacement, velocity }
    }

    /// Slowest decay rate of the free response (1/time): ζω when underdamped, ω/(ζ + sqrt(ζ² − 1)) otherwise.
    pub fn slowest_decay_rate(&self) -> f64 {
        if self.zeta < 1.0 {
            self.zeta * self.omega
        } else {
            -self.real_roots().0
        }
    }
}

/// c = a b of row-major n × n matrices, into a buffer the caller keeps (one allocation per
/// exponential, not per product); the zeros of a (a pulse's sparse generator) are skipped.
pub fn product(a: &[f64], b: &[f64], n: usize, c: &mut [f64]) {
    c.fill(0.0);
    for i in 0..n {
        for k in 0..n {
            let aik = a[i * n + k];
            if aik != 0.0 {
                for j in 0..n {
                    c[i * n + j] += aik * b[k * n + j];
                }
            }
        }
    }
}

/// Share of the Taylor series' norm below which its terms are dropped ([`increments`]).
const TAYLOR_TAIL: f64 = 1e-18;

/// ‖M‖₁ (the largest column sum) of a row-major n × n M.
fn norm1(m: &[f64], n: usize) -> f64 {
    (0..n).map(|j| (0..n).map(|i| m[i * n + j].abs()).sum::<f64>()).fold(0.0, f64::max)
}

/// Squarings s that bring ‖Mt‖₁ 2^{−s} to ≤ 1/2, where 16 Taylor terms leave under 1e-18 of the norm.
pub fn squarings_for(m: &[f64], n: usize, t: f64) -> u32 {
    let norm = norm1(m, n) * t.abs();
    if norm > 0.5 { (norm / 0.5).log2().ceil() as u32 } else { 0 }
}

/// e^{Mτ} − I at τ = t 2^{−s}, t 2^{−s+1}, …, t (s + 1 row-major n × n matrices, finest first), s at
/// least [`squarings_for`]: the Taylor series at t 2^{−s} without its identity, then s squarings
/// in the form F ← 2F + F² (e^{2X} − I = 2(e^X − I) + (e^X − I)²). That keeps the increment's own
/// precision where it is small: squaring I + F instead loses it (after 40 squarings from a tiny
/// step, 2^40 × 1e-16 of it).
pub fn increments(m: &[f64], n: usize, t: f64, squarings: u32) -> Vec<Vec<f64>> {
    let scaled = t / 2f64.powi(squarings as i32);
    let step: Vec<f64> = m.iter().map(|x| x * scaled).collect();
    let mut sum = step.clone();
    let mut term = step.clone();
    let mut scratch = vec![0.0; n * n];
    let sum_norm = norm1(&sum, n);
    for k in 2..=16 {
        product(&term, &step, n, &mut scratch);
        for ((t, s), x) in term.iter_mut().zip(sum.iter_mut()).zip(&scratch) {
            *t = x / k as f64;
            *s += *t;
        }
        // the later terms shrink by at least half each (‖step‖₁ ≤ 1/2): their tail is below twice
        // this one, so a term under 1e-18 of the series ends it (a tiny step, as the dyadic
        // flows' finest, needs two or three terms instead of sixteen)
        if norm1(&term, n) <= TAYLOR_TAIL * sum_norm {
            break;
        }
    }
    let mut out = vec![sum];
    for _ in 0..squarings {
        let f = out.last().expect("one increment at least");
        product(f, f, n, &mut scratch);
        let doubled = f.iter().zip(&scratch).map(|(a, b)| 2.0 * a + b).collect();
        out.push(doubled);
    }
    out
}

/// A square matrix's exponential e^{Mt} (row-major, n × n) by scaling and squaring of its Taylor
/// series ([`increments`]).
pub fn exponential(m: &[f64], n: usize, t: f64) -> Vec<f64> {
    let mut e = increments(m, n, t, squarings_for(m, n, t)).pop().expect("one increment at least");
    for i in 0..n {
        e[i * n + i] += 1.0;
    }
    e
}

/// One mode of a standard linear solid (a one-term Prony series, the Zener law): the relaxation
/// modulus G(t) = G0 [g∞ + g1 e^{−t/τ}], g1 = 1 − g∞, for the whole elastic law of both regions,
/// so the modes of the instantaneous modulus G0 stay uncoupled. With h = ∫ e^{−(t−s)/τ} η̇(s) ds
/// (unit modal mass, ω² the instantaneous stiffness):
///
/// η̈ + ω² (g∞ η + g1 h) = g(t),  ḣ + h/τ = η̇,  η = η̇ = h = 0 at t = 0.
///
/// Evaluated exactly: a matrix exponential of the state, with the pulse's powers of t/ts as extra
/// states (d/dt (t/ts)^k = (k/ts)(t/ts)^{k−1}), so the forced response needs no particular solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelaxingOscillator {
    pub omega: f64,
    /// g∞ = G∞/G0, in (0, 1).
    pub long_term_ratio: f64,
    /// τ, nondimensional.
    pub relaxation_time: f64,
}

/// A state (η, η̇, h) of a [`RelaxingOscillator`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RelaxingState {
    pub displacement: f64,
    pub velocity: f64,
    /// h = ∫ e^{−(t−s)/τ} η̇(s) ds: the part of η the relaxing branch still feels.
    pub relaxation: f64,
}

impl RelaxingOscillator {
    /// The first-order system's matrix, ẋ = A x for x = (η, η̇, h) without load.
    fn generator(&self) -> [f64; 9] {
        let w2 = self.omega * self.omega;
        let g = self.long_term_ratio;
        [0.0, 1.0, 0.0, -w2 * g, 0.0, -w2 * (1.0 - g), 0.0, 1.0, -1.0 / self.relaxation_time]
    }

    /// The free response's transition matrix e^{Aτ}.
    pub fn transition(&self, tau: f64) -> RelaxingTransition {
        RelaxingTransition(exponential(&self.generator(), 3, tau).try_into().expect("3 × 3"))
    }

    /// Free response from `start` after time τ ≥ 0.
    pub fn free(&self, start: RelaxingState, tau: f64) -> RelaxingState {
        self.transition(tau).apply(start)
    }

    /// The system driven by the pulse (its rate η̇ the state it enters).
    pub fn driven(&self, pulse: &PolynomialPulse) -> PulsedSystem {
        PulsedSystem::new(self.generator().to_vec(), 3, &[(1, *pulse)])
    }

    /// (η, η̇, h)(t) for the pulse, starting at rest.
    pub fn response(&self, pulse: &PolynomialPulse, t: f64) -> RelaxingState {
        if t <= 0.0 || pulse.is_zero() {
            return RelaxingState::default();
        }
        Self::state(&self.driven(pulse).at(t))
    }

    /// The state (η, η̇, h) of a system's vector.
    pub fn state(y: &[f64]) -> RelaxingState {
        RelaxingState { displacement: y[0], velocity: y[1], relaxation: y[2] }
    }

    /// Slowest decay rate of the free response: the smallest −Re λ over the roots of
    /// λ³ + λ²/τ + ω²λ + ω² g∞/τ (the real root lies in (−1/τ, 0); the other two sum to −1/τ − it).
    pub fn slowest_decay_rate(&self) -> f64 {
        let (c, w2, g) = (1.0 / self.relaxation_time, self.omega * self.omega, self.long_term_ratio);
        let p = |x: f64| ((x + c) * x + w2) * x + w2 * g * c;
        let (mut low, mut high) = (-c, 0.0);
        for _ in 0..200 {
            let mid = 0.5 * (low + high);
            if p(mid) < 0.0 { low = mid } else { high = mid }
        }
        let real = 0.5 * (low + high);
        let (sum, product) = (-c - real, -w2 * g * c / real);
        let discriminant = sum * sum - 4.0 * product;
        let pair = if discriminant < 0.0 { -0.5 * sum } else { -0.5 * (sum + discriminant.sqrt()) };
        (-real).min(pair)
    }
}

/// Transition matrix e^{Aτ} of a [`RelaxingOscillator`]'s free response (row-major 3 × 3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelaxingTransition(pub [f64; 9]);

impl RelaxingTransition {
    /// Φ (η, η̇, h).
    pub fn apply(&self, s: RelaxingState) -> RelaxingState {
        let (phi, x) = (&self.0, [s.displacement, s.velocity, s.relaxation]);
        let row = |i: usize| phi[3 * i] * x[0] + phi[3 * i + 1] * x[1] + phi[3 * i + 2] * x[2];
        RelaxingState { displacement: row(0), velocity: row(1), relaxation: row(2) }
    }
}
