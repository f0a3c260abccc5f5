//! The damped modal oscillator driven by the saccade (Eqs. 3.23, 3.25, 3.28; 4.29), in closed form
//! for every damping ratio — no time stepping.
//!
//! η̈ + 2ζω η̇ + ω² η = g(t),  η(0) = η̇(0) = 0,  g = q0 + q1 t + q2 t² + q3 t³ on [0, ts], 0 after.
//!
//! On [0, ts] the solution is a cubic particular solution plus homogeneous terms; after ts it decays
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

/// Piecewise-cubic forcing: g(t) = Σ q_k t^k for 0 ≤ t ≤ duration, zero afterwards.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CubicPulse {
    pub coefficients: [f64; 4],
    pub duration: f64,
}

impl CubicPulse {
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
            let root = a.sqrt();
            let slow = -w * w / (z * w + root); // −ζω + √a without cancellation
            let fast = -z * w - root;
            let (es, ef) = ((slow * tau).exp(), (fast * tau).exp());
            (0.5 * (es + ef), 0.5 * (es - ef) / root)
        }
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

    /// Cubic particular solution p(t) = Σ p_k t^k of p̈ + 2ζω ṗ + ω² p = Σ q_k t^k.
    fn particular(&self, q: &[f64; 4]) -> [f64; 4] {
        let w2 = self.omega * self.omega;
        let c = 2.0 * self.zeta * self.omega;
        let p3 = q[3] / w2;
        let p2 = (q[2] - 3.0 * c * p3) / w2;
        let p1 = (q[1] - 2.0 * c * p2 - 6.0 * p3) / w2;
        let p0 = (q[0] - c * p1 - 2.0 * p2) / w2;
        [p0, p1, p2, p3]
    }

    /// η(t), η̇(t) for the pulse, starting at rest (Eqs. 3.25/3.28 evaluated analytically).
    pub fn response(&self, pulse: &CubicPulse, t: f64) -> State {
        if t <= 0.0 {
            return State::default();
        }
        let p = self.particular(&pulse.coefficients);
        let particular_at = |t: f64| State {
            displacement: ((p[3] * t + p[2]) * t + p[1]) * t + p[0],
            velocity: (3.0 * p[3] * t + 2.0 * p[2]) * t + p[1],
        };
        let inside = |t: f64| {
            let homogeneous = self.free(State { displacement: -p[0], velocity: -p[1] }, t);
            let part = particular_at(t);
            State {
                displacement: part.displacement + homogeneous.displacement,
                velocity: part.velocity + homogeneous.velocity,
            }
        };
        if t <= pulse.duration {
            if (2.0 * self.zeta + 1.0) * self.omega * t <= 4.0 { self.taylor(&pulse.coefficients, t) } else { inside(t) }
        } else {
            self.free(inside(pulse.duration), t - pulse.duration)
        }
    }

    /// η(t), η̇(t) from rest by the Taylor series at t = 0, used while (2ζ + 1)ωt ≤ 4, where the
    /// particular and homogeneous parts nearly cancel: (k+2)(k+1)a_{k+2} = q_k − 2ζω(k+1)a_{k+1} − ω²a_k.
    fn taylor(&self, q: &[f64; 4], t: f64) -> State {
        let (c, w2) = (2.0 * self.zeta * self.omega, self.omega * self.omega);
        let (mut a0, mut a1) = (0.0, 0.0);
        let (mut displacement, mut velocity) = (0.0, 0.0);
        let mut power = 1.0; // t^k
        for k in 0..160 {
            let forcing = if k < 4 { q[k] } else { 0.0 };
            let kf = k as f64;
            let a2 = (forcing - c * (kf + 1.0) * a1 - w2 * a0) / ((kf + 2.0) * (kf + 1.0));
            // a_{k+2} t^{k+2} into η, (k+2) a_{k+2} t^{k+1} into η̇.
            let term = a2 * power * t * t;
            displacement += term;
            velocity += (kf + 2.0) * a2 * power * t;
            if k > 6 && term.abs() <= 1e-18 * displacement.abs() {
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
            self.omega / (self.zeta + (self.zeta * self.zeta - 1.0).sqrt())
        }
    }
}
