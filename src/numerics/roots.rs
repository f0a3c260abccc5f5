//! Bracketed root finding by Brent's method (R. P. Brent, *Algorithms for Minimization without
//! Derivatives*, 1973, ch. 4; the `zeroin` of Forsythe, Malcolm & Moler), with the function allowed
//! to fail: its error is returned as it is, never turned into a NaN that the iteration would chase.
//!
//! Two separate stopping rules, because a root's location and its residual live on different
//! scales (one shared tolerance made the frequency search accept points where a tiny, unscaled
//! F(ω) was merely small, MODEL.md §5):
//! - `x`: the bracket is shorter than 2·(4 ε_mach |b| + x_absolute/2) (Brent's rule), or
//! - `f`: |f(b)| ≤ f_absolute (0 disables it; an exact zero always stops).
//!
//! Beside it, [`refined_maximum`]: a sampled curve's maximum refined by golden-section search
//! (G(t)'s maximum, the validation disc's wall-shear peak).

pub use crate::error::RootFailure;
use crate::error::{Result, VitreousError};

/// Stopping rules of [`brent`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Absolute tolerance in x (added to Brent's relative 4 ε_mach |x|).
    pub x_absolute: f64,
    /// |f| at or below which the search stops (0: only an exact zero stops on f).
    pub f_absolute: f64,
    /// Function evaluations allowed after the two at the ends.
    pub max_evaluations: usize,
}

impl Tolerance {
    /// Stop on the bracket only: |b − a| below `x_absolute` (plus rounding).
    pub fn in_x(x_absolute: f64) -> Self {
        Self { x_absolute, f_absolute: 0.0, max_evaluations: 200 }
    }
}

fn failure(what: &str, cause: RootFailure) -> VitreousError {
    VitreousError::RootSearch { what: what.to_string(), cause }
}

/// The root of `f` in the bracket [a, b] (either order) by Brent's method: inverse quadratic or
/// secant steps where they stay inside the bracket and shrink it fast enough, bisection otherwise.
/// `what` names the search in error messages.
pub fn brent(what: &str, mut f: impl FnMut(f64) -> Result<f64>, a: f64, b: f64, tolerance: Tolerance) -> Result<f64> {
    let mut eval = |x: f64| -> Result<f64> {
        let value = f(x)?;
        if value.is_finite() { Ok(value) } else { Err(failure(what, RootFailure::NotFinite { x, value })) }
    };
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (eval(a)?, eval(b)?);
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() {
        return Err(failure(what, RootFailure::NoSignChange { a, fa, b, fb }));
    }
    // b: best estimate, a: previous b, c: the other end of the bracket [b, c].
    let (mut c, mut fc) = (a, fa);
    let (mut d, mut e) = (b - a, b - a);
    for _ in 0..tolerance.max_evaluations {
        if fb.signum() == fc.signum() {
            (c, fc) = (a, fa);
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            (a, fa, b, fb, c, fc) = (b, fb, c, fc, b, fb);
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * tolerance.x_absolute;
        let half = 0.5 * (c - b);
        if half.abs() <= tol || fb == 0.0 || fb.abs() <= tolerance.f_absolute {
            return Ok(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            // Interpolation: secant when a == c, inverse quadratic otherwise.
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * half * s, 1.0 - s)
            } else {
                let (qa, r) = (fa / fc, fb / fc);
                (s * (2.0 * half * qa * (qa - r) - (b - a) * (r - 1.0)), (qa - 1.0) * (r - 1.0) * (s - 1.0))
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * half * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = half;
                e = d;
            }
        } else {
            d = half;
            e = d;
        }
        (a, fa) = (b, fb);
        b += if d.abs() > tol { d } else { tol.copysign(half) };
        fb = eval(b)?;
    }
    Err(failure(what, RootFailure::TooManyEvaluations { evaluations: tolerance.max_evaluations, a: b, b: c }))
}

/// The largest value of `f` near the best of its samples `values` at `times` (ascending): a
/// golden-section search between the best sample's neighbours, down to an interval of
/// `tolerance` in t, and the sample itself where the search finds less (a maximum at an end of
/// the samples). Returns (t, f(t)). A curve sampled finely enough to hold one maximum between the
/// neighbours is then exact to the tolerance.
pub fn refined_maximum(mut f: impl FnMut(f64) -> f64, times: &[f64], values: &[f64], tolerance: f64) -> (f64, f64) {
    let samples = values.len();
    let best = (0..samples).max_by(|&a, &b| values[a].total_cmp(&values[b])).unwrap_or(0);
    let (mut lo, mut hi) = (times[best.saturating_sub(1)], times[(best + 1).min(samples - 1)]);
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (hi - ratio * (hi - lo), lo + ratio * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    while hi - lo > tolerance {
        if f1 > f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - ratio * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + ratio * (hi - lo);
            f2 = f(x2);
        }
    }
    let (t_refined, f_refined) = if f1 > f2 { (x1, f1) } else { (x2, f2) };
    if f_refined >= values[best] { (t_refined, f_refined) } else { (times[best], values[best]) }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn count<'a>(calls: &'a mut usize, f: impl Fn(f64) -> f64 + 'a) -> impl FnMut(f64) -> Result<f64> + 'a {
        move |x| {
            *calls += 1;
            Ok(f(x))
        }
    }

    #[test]
    fn finds_roots_to_the_x_tolerance() {
        // (f, a, b, root, most evaluations): superlinear for simple roots; a triple root makes the
        // interpolation crawl, and Brent's safeguard then costs about 3× bisection (the reference
        // zeroin takes the same 135 evaluations there).
        // (f, bracket a, b, the root, Brent's evaluations at most)
        type Case = (fn(f64) -> f64, f64, f64, f64, usize);
        let cases: [Case; 4] = [
            (|x| x * x - 2.0, 0.0, 2.0, std::f64::consts::SQRT_2, 12),
            (|x| x.cos() - x, 0.0, 1.0, 0.739_085_133_215_160_6, 12),
            (|x| x.exp() - 10.0, 0.0, 5.0, 10f64.ln(), 15),
            (|x| (x - 1.0).powi(3), 0.0, 3.0, 1.0, 140),
        ];
        for (f, a, b, root, most) in cases {
            let mut calls = 0;
            let x = brent("test", count(&mut calls, f), a, b, Tolerance::in_x(1e-13)).unwrap();
            assert!((x - root).abs() <= 1e-12, "{x} vs {root}");
            assert!(calls <= most, "{root}: {calls} evaluations");
        }
    }

    #[test]
    fn swapped_brackets_give_the_same_root() {
        let f = |x: f64| Ok(x.sin() - 0.5);
        let t = Tolerance::in_x(1e-14);
        let forward = brent("test", f, 0.0, 1.5, t).unwrap();
        let backward = brent("test", f, 1.5, 0.0, t).unwrap();
        assert!((forward - backward).abs() <= 1e-14);
        assert!((forward - std::f64::consts::FRAC_PI_6).abs() <= 1e-14);
    }

    #[test]
    fn f_tolerance_stops_before_the_x_tolerance_and_x_tolerance_ignores_small_f() {
        // A root of a tiny function: with only the x rule the root is still located exactly.
        let tiny = |x: f64| Ok(1e-20 * (x - 0.3));
        let x = brent("test", tiny, 0.0, 1.0, Tolerance::in_x(1e-14)).unwrap();
        assert!((x - 0.3).abs() <= 1e-13, "{x}");
        // With an f tolerance above the function's scale, the better end is accepted at once.
        let loose = Tolerance { x_absolute: 1e-14, f_absolute: 1e-10, max_evaluations: 100 };
        let x = brent("test", tiny, 0.0, 1.0, loose).unwrap();
        assert!(x == 0.0 || x == 1.0, "stopped on |f| at an end of the bracket, got {x}");
    }

    #[test]
    fn no_sign_change_is_an_error_naming_the_bracket() {
        let err = brent("the test search", |x| Ok(x * x + 1.0), -1.0, 2.0, Tolerance::in_x(1e-12)).unwrap_err();
        let text = err.to_string();
        assert!(text.starts_with("the test search: no sign change"), "{text}");
        assert!(matches!(err, VitreousError::RootSearch { cause: RootFailure::NoSignChange { .. }, .. }));
    }

    #[test]
    fn the_functions_error_propagates_unchanged() {
        let failing = |x: f64| if x > 0.5 { Err(VitreousError::invalid("probe", "failed on purpose")) } else { Ok(x - 0.7) };
        let err = brent("test", failing, 0.0, 1.0, Tolerance::in_x(1e-12)).unwrap_err();
        assert_eq!(err, VitreousError::invalid("probe", "failed on purpose"));
        let nan = brent("test", |x| Ok(if x > 0.4 { f64::NAN } else { x - 0.7 }), 0.0, 1.0, Tolerance::in_x(1e-12)).unwrap_err();
        assert!(matches!(nan, VitreousError::RootSearch { cause: RootFailure::NotFinite { .. }, .. }), "{nan}");
    }

    #[test]
    fn exhausting_the_evaluations_is_an_error() {
        let t = Tolerance { x_absolute: 0.0, f_absolute: 0.0, max_evaluations: 3 };
        let err = brent("test", |x| Ok(x.powi(3) - 0.1), -1.0, 1.0, t).unwrap_err();
        assert!(matches!(err, VitreousError::RootSearch { cause: RootFailure::TooManyEvaluations { .. }, .. }), "{err}");
    }

    #[test]
    fn an_end_that_is_a_root_is_returned() {
        assert_eq!(brent("test", |x| Ok(x - 1.0), 1.0, 3.0, Tolerance::in_x(1e-12)).unwrap(), 1.0);
        assert_eq!(brent("test", |x| Ok(x - 3.0), 1.0, 3.0, Tolerance::in_x(1e-12)).unwrap(), 3.0);
    }
}
