//! The scalar type of the core and the few `libm` functions it needs.
//!
//! Everything numeric goes through [`Real`] so that the precision is chosen in one place:
//! `f64` in the `intervade` package, `f32` in the `intervade-f32` package (the same sources
//! built with its `f32` feature, for FPUs without double precision such as the Cortex-M4F).
//! Every rounding argument of the core is written in terms of `Real::EPSILON` and
//! `Real::MIN_POSITIVE`, so it holds in both (`docs/intervals.md`).

#[cfg(not(feature = "f32"))]
mod precision {
    /// Scalar type of every position, speed, angle and time in the core.
    pub type Real = f64;
    pub(super) use core::f64::consts;
    pub(super) use libm::{atan2, cos, floor, fma, sin, sincos, sqrt};
}

#[cfg(feature = "f32")]
mod precision {
    /// Scalar type of every position, speed, angle and time in the core.
    pub type Real = f32;
    pub(super) use core::f32::consts;
    pub(super) use libm::{
        atan2f as atan2, cosf as cos, floorf as floor, fmaf as fma, sincosf as sincos, sinf as sin, sqrtf as sqrt,
    };
}

use precision::consts;
pub use precision::Real;

/// π in [`Real`].
pub const PI: Real = consts::PI;
/// 2π in [`Real`].
pub const TAU: Real = consts::TAU;
/// π/2 in [`Real`].
pub const FRAC_PI_2: Real = consts::FRAC_PI_2;

/// A tolerance that is not a multiple of the rounding error but a choice per precision
/// (a heuristic's "touching" distance, a tie-break weight): `in_f64` in the `f64` build,
/// `in_f32` in the `f32` build, where the `f64` value would lie below the resolution.
#[cfg(not(feature = "f32"))]
#[inline]
pub(crate) const fn per_precision(in_f64: f64, _in_f32: f32) -> Real {
    in_f64
}

/// A tolerance chosen per precision (see the `f64` build's).
#[cfg(feature = "f32")]
#[inline]
pub(crate) const fn per_precision(_in_f64: f64, in_f32: f32) -> Real {
    in_f32
}

/// Square root (IEEE correctly rounded).
#[inline]
pub fn sqrt(x: Real) -> Real {
    precision::sqrt(x)
}

/// Sine; `libm`'s error is below one ulp (`docs/intervals.md`, both precisions).
#[inline]
pub fn sin(x: Real) -> Real {
    precision::sin(x)
}

/// Cosine; `libm`'s error is below one ulp.
#[inline]
pub fn cos(x: Real) -> Real {
    precision::cos(x)
}

/// Sine and cosine with one shared range reduction; each within one ulp.
#[inline]
pub fn sincos(x: Real) -> (Real, Real) {
    precision::sincos(x)
}

/// Four-quadrant arctangent (used only for preferences, never inside a proof).
#[inline]
pub fn atan2(y: Real, x: Real) -> Real {
    precision::atan2(y, x)
}

/// Largest integer not above `x` (exact).
#[inline]
pub fn floor(x: Real) -> Real {
    precision::floor(x)
}

/// `x·y + z` rounded once (IEEE `fusedMultiplyAdd`): its sign is the sign of the exact value,
/// which makes comparisons such as `k·dt <= t` exact.
#[inline]
pub(crate) fn fma(x: Real, y: Real, z: Real) -> Real {
    precision::fma(x, y, z)
}

/// The bit pattern of `x` as a `u64` in both precisions: a key that tells apart every value
/// (`-0` from `0` too), for the memos of sines and cosines.
#[allow(clippy::useless_conversion)] // The identity in the `f64` build.
#[inline]
pub(crate) fn bits_key(x: Real) -> u64 {
    x.to_bits().into()
}

/// `x` limited to `[lo, hi]` (`lo <= hi`). Unlike `f64::clamp` it never panics, so no float
/// formatting is linked into embedded builds; a NaN `x` gives `lo`.
#[inline]
pub fn clamp(x: Real, lo: Real, hi: Real) -> Real {
    x.max(lo).min(hi)
}
