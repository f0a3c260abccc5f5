//! The saccade (§2.4): a quintic angle profile ψ(t) over [0, ts], held at A afterwards (Eq. 2.9).

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use crate::error::{Result, VitreousError};
use crate::numerics::oscillator::polynomial;
use crate::choice::check_range;
use crate::params::SaccadeOnset;

/// Saccade duration ts = 0.0025 A + 0.025 s, A in degrees (Eq. 2.7).
pub fn duration_s(amplitude_deg: f64) -> f64 {
    0.0025 * amplitude_deg + 0.025
}

/// Fraction of the duration at which the velocity peaks, tp/ts = 0.5 − 0.005 A (Eq. 2.8).
pub fn peak_fraction(amplitude_deg: f64) -> f64 {
    0.5 - 0.005 * amplitude_deg
}

/// ψ(t) = c2 t² + c3 t³ + c4 t⁴ + c5 t⁵ on [0, ts] (degrees, seconds), Eqs. (2.9)–(2.10).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Saccade {
    pub amplitude_deg: f64,
    pub duration_s: f64,
    pub peak_time_s: f64,
    /// [c0, …, c5] in degrees and seconds (c0 = c1 = 0 by 2.10a, 2.10c).
    pub coefficients: [f64; 6],
}

/// Coefficients a2..a5 of ψ/A as a polynomial in τ = t/ts.
type Shape = [f64; 4];

/// The three conditions every member shares — ψ(ts) = A, ψ′(ts) = 0, ψ″(tp) = 0 (2.10b, d, f) —
/// as rows over (a2, a3, a4, a5).
fn shared_conditions(tau_p: f64) -> [[f64; 4]; 3] {
    [
        [1.0, 1.0, 1.0, 1.0],
        [2.0, 3.0, 4.0, 5.0],
        [2.0, 6.0 * tau_p, 12.0 * tau_p.powi(2), 20.0 * tau_p.powi(3)],
    ]
}

/// ∫₀¹ (d³(ψ/A)/dτ³)² dτ as the quadratic form over (a2..a5): ψ‴ = Σ k(k−1)(k−2) a_k τ^{k−3}.
pub fn jerk_form() -> [[f64; 4]; 4] {
    let mut q = [[0.0; 4]; 4];
    for (i, k) in (2..=5).enumerate() {
        for (j, l) in (2..=5).enumerate() {
            let ck = (k * (k - 1) * (k - 2)) as f64;
            let cl = (l * (l - 1) * (l - 2)) as f64;
            if ck != 0.0 && cl != 0.0 {
                q[i][j] = ck * cl / ((k + l - 5) as f64);
            }
        }
    }
    q
}

/// The member of the family that minimises ∫ψ‴² (asymmetric minimum jerk, MODEL.md §3): the KKT system
/// [2Q Cᵀ; C 0][a; λ] = [0; d].
fn minimum_jerk_shape(tau_p: f64) -> Result<Shape> {
    let q = jerk_form();
    let c = shared_conditions(tau_p);
    let mut kkt = DMatrix::<f64>::zeros(7, 7);
    let mut rhs = DVector::<f64>::zeros(7);
    for i in 0..4 {
        for j in 0..4 {
            kkt[(i, j)] = 2.0 * q[i][j];
        }
    }
    for (row, cond) in c.iter().enumerate() {
        for j in 0..4 {
            kkt[(4 + row, j)] = cond[j];
            kkt[(j, 4 + row)] = cond[j];
        }
    }
    rhs[4] = 1.0;
    let solution = kkt
        .lu()
        .solve(&rhs)
        .ok_or_else(|| VitreousError::InadmissibleSaccade("the minimum-jerk system is singular".into()))?;
    Ok([solution[0], solution[1], solution[2], solution[3]])
}

/// The member with ψ′(tp) = Ωp (Eq. 2.10e); `peak` is Ωp·ts/A.
fn peak_velocity_shape(tau_p: f64, peak: f64) -> Result<Shape> {
    let c = shared_conditions(tau_p);
    let mut m = DMatrix::<f64>::zeros(4, 4);
    for (row, cond) in c.iter().enumerate() {
        for j in 0..4 {
            m[(row, j)] = cond[j];
        }
    }
    for (j, k) in (2..=5).enumerate() {
        m[(3, j)] = k as f64 * tau_p.powi(k - 1);
    }
    let rhs = DVector::from_vec(vec![1.0, 0.0, 0.0, peak]);
    let solution = m
        .lu()
        .solve(&rhs)
        .ok_or_else(|| VitreousError::InadmissibleSaccade("the peak-velocity conditions are singular".into()))?;
    Ok([solution[0], solution[1], solution[2], solution[3]])
}

/// The largest amplitude whose minimum-jerk profile under the laws (2.7)–(2.8) moves one way:
/// 67.41999° by bisection (tests/saccade.rs checks it), rounded down. The validator accepts no
/// more, so every accepted amplitude computes.
pub const LARGEST_AMPLITUDE_DEG: f64 = 67.4;
/// The smallest amplitude accepted (1°: below it the saccade is a microsaccade, outside the law).
pub const SMALLEST_AMPLITUDE_DEG: f64 = 1.0;
/// Where the saccade law (2.7)–(2.8) is fitted (the page warns outside it).
pub const FITTED_AMPLITUDE_DEG: [f64; 2] = [10.0, 50.0];

/// The amplitude (degrees) if the saccade law accepts it, else the error naming `amplitude_deg`.
pub fn validate_amplitude(amplitude_deg: f64) -> Result<f64> {
    check_range("amplitude_deg", "°", "", amplitude_deg, SMALLEST_AMPLITUDE_DEG, LARGEST_AMPLITUDE_DEG)
}

impl Saccade {
    /// The saccade of amplitude `amplitude_deg`; `peak_velocity_deg_s` = None picks minimum jerk.
    /// Errors when the amplitude is out of range or the profile's velocity changes sign.
    pub fn new(amplitude_deg: f64, peak_velocity_deg_s: Option<f64>) -> Result<Self> {
        Self::with_onset(amplitude_deg, peak_velocity_deg_s, SaccadeOnset::Law)
    }

    /// The saccade of amplitude `amplitude_deg` with onset `onset`: the law's quintic (minimum jerk,
    /// or the member of peak velocity `peak_velocity_deg_s`) or the smooth one, which fixes the
    /// whole profile (a peak velocity is then refused).
    pub fn with_onset(amplitude_deg: f64, peak_velocity_deg_s: Option<f64>, onset: SaccadeOnset) -> Result<Self> {
        let amplitude_deg = validate_amplitude(amplitude_deg)?;
        let saccade = match onset {
            SaccadeOnset::Law => Self::profile(amplitude_deg, peak_velocity_deg_s)?,
            SaccadeOnset::Smooth => {
                let smooth = Self::smooth(amplitude_deg);
                if peak_velocity_deg_s.is_some() {
                    return Err(VitreousError::invalid(
                        "peak_velocity_deg_s",
                        format!("the smooth onset fixes the whole profile (its peak velocity is {:.0} °/s at A = {amplitude_deg}°): leave the peak velocity out, or use the law's onset", smooth.peak_velocity_deg_s()),
                    ));
                }
                smooth
            }
        };
        let Some((t, velocity)) = saccade.first_reversal() else { return Ok(saccade) };
        Err(match peak_velocity_deg_s {
            Some(peak) => {
                let range = match Self::admissible_peaks(amplitude_deg) {
                    Some((low, high)) => format!("peak velocities from {low:.0} to {high:.0} °/s give a profile that runs one way at A = {amplitude_deg}°"),
                    None => format!("no peak velocity gives a profile that runs one way at A = {amplitude_deg}°"),
                };
                VitreousError::invalid(
                    "peak_velocity_deg_s",
                    format!("at {peak} °/s the eye would run backwards ({velocity:.3} °/s at t = {t:.4} s); {range} (omit it for the minimum-jerk profile)"),
                )
            }
            None => VitreousError::InadmissibleSaccade(format!(
                "the eye would run backwards ({velocity:.3} °/s at t = {t:.4} s); the time-to-peak law (2.8) admits no monotone minimum-jerk profile at A = {amplitude_deg}°; the law is fitted on 10°–50°"
            )),
        })
    }

    /// ψ = A(10τ³ − 15τ⁴ + 6τ⁵) over the law's duration (2.7): the symmetric minimum-jerk motion,
    /// at rest with zero acceleration at both ends (Flash & Hogan 1985).
    fn smooth(amplitude_deg: f64) -> Self {
        let ts = duration_s(amplitude_deg);
        let mut coefficients = [0.0; 6];
        for (k, a) in [(3, 10.0), (4, -15.0), (5, 6.0)] {
            coefficients[k] = amplitude_deg * a / ts.powi(k as i32);
        }
        Self { amplitude_deg, duration_s: ts, peak_time_s: 0.5 * ts, coefficients }
    }

    /// The quintic of Eqs. (2.9)–(2.10) for a valid amplitude, monotone or not.
    fn profile(amplitude_deg: f64, peak_velocity_deg_s: Option<f64>) -> Result<Self> {
        let ts = duration_s(amplitude_deg);
        let tau_p = peak_fraction(amplitude_deg);
        if !(tau_p > 0.0 && tau_p < 1.0) {
            return Err(VitreousError::InadmissibleSaccade(format!(
                "the time-to-peak law (2.8) gives tp/ts = {tau_p:.3} for A = {amplitude_deg}°, outside (0, 1)"
            )));
        }
        let shape = match peak_velocity_deg_s {
            None => minimum_jerk_shape(tau_p)?,
            Some(peak) => peak_velocity_shape(tau_p, peak * ts / amplitude_deg)?,
        };
        let mut coefficients = [0.0; 6];
        for (j, k) in (2..=5).enumerate() {
            coefficients[k] = amplitude_deg * shape[j] / ts.powi(k as i32);
        }
        Ok(Self { amplitude_deg, duration_s: ts, peak_time_s: tau_p * ts, coefficients })
    }

    /// The first sampled (t, velocity) where the profile runs backwards, if any (4000 samples on [0, ts]).
    fn first_reversal(&self) -> Option<(f64, f64)> {
        let samples = 4000;
        let scale = self.amplitude_deg / self.duration_s;
        (1..samples)
            .map(|i| self.duration_s * i as f64 / samples as f64)
            .map(|t| (t, self.velocity_deg_s(t)))
            .find(|&(_, velocity)| velocity < -1e-12 * scale)
    }

    /// The peak velocities (°/s, within the accepted 1–5000) whose profile runs one way at this
    /// amplitude, by bisection from the minimum-jerk profile's peak to either side (for messages).
    fn admissible_peaks(amplitude_deg: f64) -> Option<(f64, f64)> {
        let centre = Self::profile(amplitude_deg, None).ok().filter(|s| s.first_reversal().is_none())?.peak_velocity_deg_s();
        let monotone = |peak: f64| Self::profile(amplitude_deg, Some(peak)).is_ok_and(|s| s.first_reversal().is_none());
        let edge = |inside: f64, outside: f64| {
            if monotone(outside) {
                return outside;
            }
            let (mut good, mut bad) = (inside, outside);
            for _ in 0..40 {
                let mid = 0.5 * (good + bad);
                if monotone(mid) { good = mid } else { bad = mid }
            }
            good
        };
        Some((edge(centre, 1.0), edge(centre, 5000.0)))
    }

    fn derivative(&self, t_s: f64, order: usize) -> f64 {
        if t_s <= 0.0 || t_s >= self.duration_s {
            return if order == 0 && t_s >= self.duration_s { self.amplitude_deg } else { 0.0 };
        }
        (order..6)
            .map(|k| {
                let falling: f64 = (0..order).map(|i| (k - i) as f64).product();
                falling * self.coefficients[k] * t_s.powi((k - order) as i32)
            })
            .sum()
    }

    /// ψ(t) in degrees (A after ts).
    pub fn angle_deg(&self, t_s: f64) -> f64 {
        self.derivative(t_s, 0)
    }

    /// ψ′(t) in °/s.
    pub fn velocity_deg_s(&self, t_s: f64) -> f64 {
        self.derivative(t_s, 1)
    }

    /// ψ″(t) in °/s².
    pub fn acceleration_deg_s2(&self, t_s: f64) -> f64 {
        self.derivative(t_s, 2)
    }

    /// Ωp = ψ′(tp).
    pub fn peak_velocity_deg_s(&self) -> f64 {
        self.velocity_deg_s(self.peak_time_s)
    }

    /// The motion of O in nondimensional time for time scale `time_scale_s` (T0) and lens distance d0.
    pub fn frame_motion(&self, time_scale_s: f64, lens_distance: f64) -> FrameMotion {
        let to_rad = std::f64::consts::PI / 180.0;
        let mut acceleration = [0.0; 4];
        let mut velocity = [0.0; 5];
        for k in 2..6 {
            let c = lens_distance * to_rad * self.coefficients[k] * time_scale_s.powi(k as i32);
            acceleration[k - 2] = (k * (k - 1)) as f64 * c;
            velocity[k - 1] = k as f64 * c;
        }
        // d0 ψ̇² = u̇_o²/d0: the centripetal acceleration's scale (degree 8).
        let mut centripetal = [0.0; 9];
        for (i, a) in velocity.iter().enumerate() {
            for (j, b) in velocity.iter().enumerate() {
                centripetal[i + j] += a * b / lens_distance;
            }
        }
        FrameMotion { duration: self.duration_s / time_scale_s, acceleration, velocity, centripetal }
    }
}

/// Motion of the frame point O, u_o = d0 ψ (ψ in radians), in nondimensional time (Eq. 2.12).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameMotion {
    /// ts / T0.
    pub duration: f64,
    /// ü_o(t) = Σ q_k t^k on [0, ts], zero afterwards.
    pub acceleration: [f64; 4],
    /// u̇_o(t) = Σ p_k t^k on [0, ts], zero afterwards.
    pub velocity: [f64; 5],
    /// d0 ψ̇²(t) = u̇_o²/d0 = Σ c_k t^k on [0, ts], zero afterwards: the scale of the centripetal
    /// acceleration ψ̇²(P − C) = d0 ψ̇² (P − C)/d0 of the rigid-rotation load.
    pub centripetal: [f64; 9],
}

impl FrameMotion {
    /// ü_o(t).
    pub fn acceleration_at(&self, t: f64) -> f64 {
        if t < 0.0 || t > self.duration { 0.0 } else { polynomial(&self.acceleration, t) }
    }

    /// u̇_o(t).
    pub fn velocity_at(&self, t: f64) -> f64 {
        if t < 0.0 || t > self.duration { 0.0 } else { polynomial(&self.velocity, t) }
    }

    /// d0 ψ̇²(t).
    pub fn centripetal_at(&self, t: f64) -> f64 {
        if t < 0.0 || t > self.duration { 0.0 } else { polynomial(&self.centripetal, t) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symmetric_case_beats_the_classic_profile() {
        // With ψ″(0) free (only 2.10a–d, f bind), the family's minimum-jerk member at tp = ts/2 is
        // 2.5τ² − 2.5τ⁴ + τ⁵ (∫ψ‴² = 120 A²/ts⁵), not the classic 10τ³ − 15τ⁴ + 6τ⁵ (720), which is
        // admissible but has zero initial acceleration imposed. (Derived by hand and with numpy.)
        let shape = minimum_jerk_shape(0.5).unwrap();
        for (a, b) in shape.iter().zip([2.5, 0.0, -2.5, 1.0]) {
            assert!((a - b).abs() < 1e-12, "{shape:?}");
        }
        let q = jerk_form();
        let jerk = |x: [f64; 4]| -> f64 { (0..4).flat_map(|i| (0..4).map(move |j| (i, j))).map(|(i, j)| x[i] * q[i][j] * x[j]).sum() };
        assert!((jerk(shape) - 120.0).abs() < 1e-9);
        assert!((jerk([0.0, 10.0, -15.0, 6.0]) - 720.0).abs() < 1e-9);
    }
}
