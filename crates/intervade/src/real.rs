//! The scalar type of the core and the few `libm` functions it needs.
//!
//! Everything numeric goes through [`Real`] so that the precision is chosen in one place.

/// Scalar type of every position, speed, angle and time in the core.
pub type Real = f64;

/// π in [`Real`].
pub const PI: Real = core::f64::consts::PI;
/// 2π in [`Real`].
pub const TAU: Real = core::f64::consts::TAU;
/// π/2 in [`Real`].
pub const FRAC_PI_2: Real = core::f64::consts::FRAC_PI_2;

/// Square root (IEEE correctly rounded).
#[inline]
pub fn sqrt(x: Real) -> Real {
    libm::sqrt(x)
}

/// Sine; `libm`'s error is below one ulp.
#[inline]
pub fn sin(x: Real) -> Real {
    libm::sin(x)
}

/// Cosine; `libm`'s error is below one ulp.
#[inline]
pub fn cos(x: Real) -> Real {
    libm::cos(x)
}

/// Sine and cosine with one shared range reduction; each within one ulp.
#[inline]
pub fn sincos(x: Real) -> (Real, Real) {
    libm::sincos(x)
}

/// Four-quadrant arctangent (used only for preferences, never inside a proof).
#[inline]
pub fn atan2(y: Real, x: Real) -> Real {
    libm::atan2(y, x)
}

/// Largest integer not above `x`.
#[inline]
pub fn floor(x: Real) -> Real {
    libm::floor(x)
}

/// `x` limited to `[lo, hi]` (`lo <= hi`). Unlike `f64::clamp` it never panics, so no float
/// formatting is linked into embedded builds; a NaN `x` gives `lo`.
#[inline]
pub fn clamp(x: Real, lo: Real, hi: Real) -> Real {
    x.max(lo).min(hi)
}
