//! Bessel functions of real order J_ν, Y_ν with their slopes, x > 0, ν ≥ 0. Orders used by the
//! models: ν = 1 (the detached region) and ν = ξn (Eq. 3.17).
//!
//! One entry point, three well-kept implementations chosen by cost (tests/special_functions.rs
//! checks every path against mpmath to 1e-10):
//! - ν ∈ {0, 1}: `libm` (FreeBSD msun rational approximations), ≈ 50 ns a function;
//! - other ν with x ≤ [`STEED_LIMIT`]: `puruspe::besseljy` (Temme's series for x < 2, Steed's
//!   continued fractions above), J, Y and both slopes from one call;
//! - beyond: `amos-bessel-rs` (a translation of AMOS).
//!
//! Along a dense sequence of arguments (quadrature nodes) [`march_cylinder`] replaces most direct
//! evaluations by Taylor steps of Bessel's equation, 3–4× cheaper than Steed's method.

use amos_bessel_rs::Scaling;
use amos_bessel_rs::amos::{complex_bessel_j_into, complex_bessel_y_into};
use num_complex::Complex;

use crate::error::{Result, VitreousError};

/// A function value and its derivative with respect to the argument.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValueAndSlope {
    pub value: f64,
    pub slope: f64,
}

/// J_ν(x) and Y_ν(x), each with its slope.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder {
    pub j: ValueAndSlope,
    pub y: ValueAndSlope,
}

/// Largest argument for Steed's method. Its error grows with x (against mpmath, tests/fixtures/
/// bessel.json: ≤ 2.3e-12 relative up to x = 100, 1.3e-11 up to 200, 1.1e-10 at 300), and puruspe
/// panics when its first continued fraction (≈ x terms) needs more than 10 000.
pub const STEED_LIMIT: f64 = 100.0;

/// J_ν(x), Y_ν(x) and their slopes. A non-finite J or Y (Y_ν overflows for x ≪ ν) is left to the
/// caller: [`bessel_j`] and [`bessel_y`] check the one they return.
fn cylinder(order: f64, x: f64) -> Result<Cylinder> {
    if !(x > 0.0 && x.is_finite() && order >= 0.0 && order.is_finite()) {
        return Err(special_error(order, x, "needs a finite order ≥ 0 and a finite argument > 0"));
    }
    if order == 0.0 {
        let (j0, j1, y0, y1) = (libm::j0(x), libm::j1(x), libm::y0(x), libm::y1(x));
        return Ok(Cylinder { j: ValueAndSlope { value: j0, slope: -j1 }, y: ValueAndSlope { value: y0, slope: -y1 } });
    }
    if order == 1.0 {
        let (j0, j1, y0, y1) = (libm::j0(x), libm::j1(x), libm::y0(x), libm::y1(x));
        // C1′ = C0 − C1/x (DLFM 10.6.2).
        return Ok(Cylinder {
            j: ValueAndSlope { value: j1, slope: j0 - j1 / x },
            y: ValueAndSlope { value: y1, slope: y0 - y1 / x },
        });
    }
    if x <= STEED_LIMIT {
        let (j, y, jp, yp) = puruspe::besseljy(order, x);
        return Ok(Cylinder { j: ValueAndSlope { value: j, slope: jp }, y: ValueAndSlope { value: y, slope: yp } });
    }
    Ok(Cylinder { j: amos(complex_bessel_j_into, order, x)?, y: amos(complex_bessel_y_into, order, x)? })
}

type Sequence = fn(Complex<f64>, f64, Scaling, &mut [Complex<f64>]) -> std::result::Result<amos_bessel_rs::SequenceInfo, amos_bessel_rs::BesselError<f64>>;

/// C_ν(x) and C_ν′(x) = (ν/x) C_ν(x) − C_{ν+1}(x) for C = J or Y (DLMF 10.6.2), from one
/// two-order AMOS sequence call.
fn amos(sequence: Sequence, order: f64, x: f64) -> Result<ValueAndSlope> {
    let mut out = [Complex::new(0.0, 0.0); 2];
    sequence(Complex::new(x, 0.0), order, Scaling::Unscaled, &mut out).map_err(|e| special_error(order, x, &e.to_string()))?;
    let (value, next) = (out[0].re, out[1].re);
    Ok(ValueAndSlope { value, slope: order / x * value - next })
}

fn special_error(order: f64, argument: f64, message: &str) -> VitreousError {
    VitreousError::SpecialFunction { order, argument, message: message.into() }
}

fn finite(order: f64, x: f64, c: ValueAndSlope) -> Result<ValueAndSlope> {
    if c.value.is_finite() && c.slope.is_finite() { Ok(c) } else { Err(special_error(order, x, "overflow")) }
}

/// J_ν(x) and J_ν′(x), x > 0, ν ≥ 0.
pub fn bessel_j(order: f64, x: f64) -> Result<ValueAndSlope> {
    finite(order, x, cylinder(order, x)?.j)
}

/// Y_ν(x) and Y_ν′(x), x > 0, ν ≥ 0.
pub fn bessel_y(order: f64, x: f64) -> Result<ValueAndSlope> {
    finite(order, x, cylinder(order, x)?.y)
}

/// J_ν and Y_ν with their slopes from one evaluation (both must be finite).
pub fn bessel_jy(order: f64, x: f64) -> Result<Cylinder> {
    let c = cylinder(order, x)?;
    Ok(Cylinder { j: finite(order, x, c.j)?, y: finite(order, x, c.y)? })
}

/// Longest Taylor step of Bessel's equation, relative to the distance |x0| to its singular point 0.
const TAYLOR_REACH: f64 = 0.125;
/// Terms after which a Taylor step gives up (the caller evaluates directly instead).
const TAYLOR_TERMS: usize = 100;
/// Below this |C| a value is too close to underflow to step from (precision lost).
const TAYLOR_FLOOR: f64 = 1e-280;

/// One Taylor step from x0 to x0 + h of a cylinder function C_ν (any solution of Bessel's equation
/// x²C″ + xC′ + (x² − ν²)C = 0, DLMF 10.2.1) given C and C′ at x0. With u_k = c_k h^k the
/// coefficients of C(x0 + τ) = Σ c_k τ^k, the equation's coefficient of τ^k gives (t = h/x0)
/// ```text
/// u_{k+2} = −[t(k+1)(2k+1) u_{k+1} + (t²(k² − ν²) + h²) u_k + 2t h² u_{k−1} + t² h² u_{k−2}] / ((k+1)(k+2)).
/// ```
/// None if two consecutive terms have not become negligible within [`TAYLOR_TERMS`].
fn taylor_step(order: f64, x0: f64, start: ValueAndSlope, h: f64) -> Option<ValueAndSlope> {
    let t = h / x0;
    let (t2, h2, nu2) = (t * t, h * h, order * order);
    let (mut back2, mut back1, mut u0, mut u1) = (0.0, 0.0, start.value, start.slope * h);
    let (mut value, mut slope_h) = (u0 + u1, u1);
    let mut negligible = 0;
    for k in 0..TAYLOR_TERMS {
        let kf = k as f64;
        let u2 = -(t * (kf + 1.0) * (2.0 * kf + 1.0) * u1 + (t2 * (kf * kf - nu2) + h2) * u0 + 2.0 * t * h2 * back1 + t2 * h2 * back2)
            / ((kf + 1.0) * (kf + 2.0));
        value += u2;
        slope_h += (kf + 2.0) * u2;
        // Two in a row: a single term may vanish by cancellation.
        negligible = if (kf + 2.0) * u2.abs() <= 1e-17 * (value.abs() + slope_h.abs()) { negligible + 1 } else { 0 };
        if negligible == 2 {
            return Some(ValueAndSlope { value, slope: slope_h / h });
        }
        (back2, back1, u0, u1) = (back1, u0, u1, u2);
    }
    None
}

/// A cylinder function C_ν and its slope at the arguments `xs`, visited in order: each from the
/// previous one (or from `start`) by a Taylor step where the step is short (|h| ≤ x/8) and C is
/// not near underflow, else by `direct`. Cheapest for dense sequences; stable where C dominates
/// in the direction of travel (J_ν ascending, any C where it oscillates, x > ν) —
/// tests/special_functions.rs compares it with direct evaluation on the models' quadrature nodes.
pub fn march_cylinder(
    order: f64,
    start: Option<(f64, ValueAndSlope)>,
    xs: impl IntoIterator<Item = f64>,
    mut direct: impl FnMut(f64) -> Result<ValueAndSlope>,
) -> Result<Vec<ValueAndSlope>> {
    let xs = xs.into_iter();
    let mut out = Vec::with_capacity(xs.size_hint().0);
    let mut last = start;
    for x in xs {
        let stepped = last
            .filter(|&(x0, c)| (x - x0).abs() <= TAYLOR_REACH * x0.abs() && c.value.abs().max(c.slope.abs()) >= TAYLOR_FLOOR)
            .and_then(|(x0, c)| if x == x0 { Some(c) } else { taylor_step(order, x0, c, x - x0) });
        let c = match stepped {
            Some(c) => c,
            None => direct(x)?,
        };
        out.push(c);
        last = Some((x, c));
    }
    Ok(out)
}
