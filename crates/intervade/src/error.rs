//! The one error type of the core: which field was wrong, and why.

/// Invalid input: the field (dotted path) and the reason, both static so no allocation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Error {
    /// The offending field, e.g. `"limits.speed_max"`.
    pub field: &'static str,
    /// Why it was rejected, e.g. `"must be finite"`.
    pub reason: &'static str,
}

impl Error {
    /// An error for `field` with `reason`.
    pub const fn new(field: &'static str, reason: &'static str) -> Self {
        Self { field, reason }
    }
}

impl core::fmt::Display for Error {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "invalid {}: {}", self.field, self.reason)
    }
}

impl core::error::Error for Error {}

/// `Ok(x)` if `x` is finite, else an error naming `field`.
pub(crate) fn finite(field: &'static str, x: crate::Real) -> Result<crate::Real, Error> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::new(field, "must be finite (not NaN or infinite)"))
    }
}

/// `Ok(x)` if `x` is finite and `>= 0`, else an error naming `field`.
pub(crate) fn non_negative(field: &'static str, x: crate::Real) -> Result<crate::Real, Error> {
    if finite(field, x)? < 0.0 {
        Err(Error::new(field, "must be non-negative"))
    } else {
        Ok(x)
    }
}

/// `Ok(x)` if `x` is finite and `> 0`, else an error naming `field`.
pub(crate) fn positive(field: &'static str, x: crate::Real) -> Result<crate::Real, Error> {
    if finite(field, x)? <= 0.0 {
        Err(Error::new(field, "must be positive"))
    } else {
        Ok(x)
    }
}

/// Why a yaw beyond [`crate::model::MAX_YAW`] is rejected.
#[cfg(not(feature = "f32"))]
const YAW_REASON: &str = "must be within [-2^20, 2^20] rad (MAX_YAW): farther out, rounding would shrink the \
                          yaw range of a step, yaw ± yaw_rate_max·dt, toward a point";
/// Why a yaw beyond [`crate::model::MAX_YAW`] is rejected.
#[cfg(feature = "f32")]
const YAW_REASON: &str = "must be within [-2^12, 2^12] rad (MAX_YAW in f32): farther out, rounding would shrink \
                          the yaw range of a step, yaw ± yaw_rate_max·dt, toward a point";

/// `Ok(x)` if `x` is a yaw within `±MAX_YAW` (finite), else an error naming `field`.
pub(crate) fn yaw(field: &'static str, x: crate::Real) -> Result<crate::Real, Error> {
    if finite(field, x)?.abs() > crate::model::MAX_YAW {
        Err(Error::new(field, YAW_REASON))
    } else {
        Ok(x)
    }
}
