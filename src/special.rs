//! Bessel functions of real order J_ν, Y_ν with their slopes, x > 0, ν ≥ 0. Orders used by the
//! models: ν = 1 (the detached region) and ν = ξn (Eq. 3.17).
//!
//! One entry point, three well-kept implementations chosen by cost (tests/special_functions.rs
//! checks every path against mpmath to 1e-10):
//! - ν ∈ {0, 1}: `libm` (FreeBSD msun rational approximations), ≈ 50 ns a function;
//! - other ν with x ≤ [`STEED_LIMIT`]: `puruspe::besseljy` (Temme's series for x < 2, Steed's
//!   continued fractions above), J, Y and both slopes from one call;
//! - beyond: `amos-bessel-rs` (a translation of AMOS).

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
