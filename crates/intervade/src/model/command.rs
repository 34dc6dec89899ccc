//! A command `(speed, yaw, pitch)` held over a step (docs/design.md §2).

use super::Vec3;
use crate::error::{finite, non_negative, yaw as check_yaw, Error};
use crate::real::{per_precision, Real, FRAC_PI_2};

/// Greatest |yaw| (rad) of a state or command: `2^20` in `f64`, `2^12` in `f32`.
///
/// Yaw is unwrapped (a vehicle that keeps turning accumulates it), but not without end: the
/// admissible yaw range of a step, `yaw ± yaw_rate_max·dt`, is computed in floats, and far
/// out its ends round back toward `yaw` (at 1e300 it is a point). Up to the bound an ulp of a
/// yaw is at most `2^-32` rad in `f64` (`2^-11` rad in `f32`), so any turn per step above that
/// keeps its width. A yaw beyond is rejected, by field, rather than reduced modulo 2π: no
/// float reduction is exact (2π is not a float), and a silently different yaw would make
/// the returned command disagree with the caller's state.
pub const MAX_YAW: Real = per_precision(1_048_576.0, 4096.0);

/// Speed (m/s), yaw and pitch (rad).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Command {
    /// Speed (m/s).
    pub speed: Real,
    /// Yaw (rad).
    pub yaw: Real,
    /// Pitch (rad).
    pub pitch: Real,
}

impl Command {
    /// `(speed, yaw, pitch)` without checks.
    #[inline]
    pub const fn new(speed: Real, yaw: Real, pitch: Real) -> Self {
        Self { speed, yaw, pitch }
    }

    /// A validated command.
    pub fn checked(speed: Real, yaw: Real, pitch: Real) -> Result<Self, Error> {
        non_negative("command.speed", speed)?;
        check_yaw("command.yaw", yaw)?;
        if finite("command.pitch", pitch)?.abs() > FRAC_PI_2 {
            return Err(Error::new("command.pitch", "must be within [-pi/2, pi/2]"));
        }
        Ok(Self { speed, yaw, pitch })
    }

    /// The command whose velocity is `v` (yaw 0 for a vertical or null `v`). The norms do
    /// not overflow or underflow where they are representable ([`Vec3::norm`]).
    pub fn from_velocity(v: Vec3) -> Self {
        let horizontal = Vec3::new(v.x, v.y, 0.0).norm();
        let speed = v.norm();
        if speed == 0.0 {
            return Self::new(0.0, 0.0, 0.0);
        }
        let yaw = if horizontal > 0.0 { crate::real::atan2(v.y, v.x) } else { 0.0 };
        Self::new(speed, yaw, crate::real::atan2(v.z, horizontal))
    }

    /// Velocity `speed · d(yaw, pitch)`.
    #[inline]
    pub fn velocity(&self) -> Vec3 {
        Vec3::direction(self.yaw, self.pitch) * self.speed
    }

    /// The velocity that reaches `goal` from `from` at up to `speed_max` in a straight line,
    /// arriving (not overshooting) within a step `dt`.
    ///
    /// Far goals keep their speed and heading: neither `|goal − from|²` (beyond about 1e154
    /// in `f64`) nor `goal − from` itself (beyond `Real::MAX`) may overflow into a speed of 0.
    pub fn toward(from: Vec3, goal: Vec3, speed_max: Real, dt: Real) -> Self {
        let (mut d, mut scale) = (goal - from, 1.0);
        let mut dist = d.norm();
        if !dist.is_finite() {
            // The difference or its norm overflows: a quarter of it (exact, short of
            // subnormals) has a norm below `Real::MAX`.
            (d, scale) = (goal * 0.25 - from * 0.25, 4.0);
            dist = d.norm();
        }
        if dist == 0.0 {
            return Self::new(0.0, 0.0, 0.0);
        }
        if dist < Real::MIN_POSITIVE / Real::EPSILON {
            // Components near or below the subnormal range have lost bits, and `d · k` would
            // carry their error into the speed: the direction comes from `d` scaled up by
            // 1/MIN_POSITIVE (a power of two, so exact: no component is above 1/EPSILON).
            let e = d * (1.0 / Real::MIN_POSITIVE);
            let n = e.norm();
            let speed = speed_max.min(dist / dt);
            return Self::from_velocity(Vec3::new(e.x / n, e.y / n, e.z / n) * speed);
        }
        let speed = speed_max.min(dist * scale / dt);
        let k = speed / dist;
        if scale == 1.0 && k.is_normal() {
            // As always for ordinary distances (bit for bit).
            return Self::from_velocity(d * k);
        }
        // The unit direction first: `speed / dist` may be subnormal (or 0) for a far goal.
        Self::from_velocity(Vec3::new(d.x / dist, d.y / dist, d.z / dist) * speed)
    }
}
