//! Bessel functions of real order: one thin wrapper over `amos-bessel-rs` (a pure-Rust AMOS
//! translation). Orders used by the models: ν ∈ {0, 1, 2} and ν = ξn (Eq. 3.17).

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

type Sequence = fn(Complex<f64>, f64, Scaling, &mut [Complex<f64>]) -> std::result::Result<amos_bessel_rs::SequenceInfo, amos_bessel_rs::BesselError<f64>>;

/// C_ν(x) and C_ν′(x) = (ν/x) C_ν(x) − C_{ν+1}(x) for C = J or Y (DLMF 10.6.2), from one
/// two-order AMOS sequence call.
fn with_slope(sequence: Sequence, order: f64, x: f64) -> Result<ValueAndSlope> {
    if !(x > 0.0 && x.is_finite() && order >= 0.0 && order.is_finite()) {
        return Err(VitreousError::SpecialFunction {
            order,
            argument: x,
            message: "needs a finite order ≥ 0 and a finite argument > 0".into(),
        });
    }
    let mut out = [Complex::new(0.0, 0.0); 2];
    sequence(Complex::new(x, 0.0), order, Scaling::Unscaled, &mut out).map_err(|e| {
        VitreousError::SpecialFunction { order, argument: x, message: e.to_string() }
    })?;
    let (value, next) = (out[0].re, out[1].re);
    if !value.is_finite() || !next.is_finite() {
        return Err(VitreousError::SpecialFunction { order, argument: x, message: "overflow".into() });
    }
    Ok(ValueAndSlope { value, slope: order / x * value - next })
}

/// J_ν(x) and J_ν′(x), x > 0, ν ≥ 0.
pub fn bessel_j(order: f64, x: f64) -> Result<ValueAndSlope> {
    with_slope(complex_bessel_j_into, order, x)
}

/// Y_ν(x) and Y_ν′(x), x > 0, ν ≥ 0.
pub fn bessel_y(order: f64, x: f64) -> Result<ValueAndSlope> {
    with_slope(complex_bessel_y_into, order, x)
}
