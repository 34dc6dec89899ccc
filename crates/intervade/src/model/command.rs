//! A command `(speed, yaw, pitch)` held over a step (docs/design.md §2).

use super::Vec3;
use crate::error::{finite, non_negative, Error};
use crate::real::{Real, FRAC_PI_2};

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
        finite("command.yaw", yaw)?;
        if finite("command.pitch", pitch)?.abs() > FRAC_PI_2 {
            return Err(Error::new("command.pitch", "must be within [-pi/2, pi/2]"));
        }
        Ok(Self { speed, yaw, pitch })
    }

    /// The command whose velocity is `v` (yaw 0 for a vertical or null `v`).
    pub fn from_velocity(v: Vec3) -> Self {
        let horizontal = crate::real::sqrt(v.x * v.x + v.y * v.y);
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
    pub fn toward(from: Vec3, goal: Vec3, speed_max: Real, dt: Real) -> Self {
        let d = goal - from;
        let dist = d.norm();
        if dist == 0.0 {
            return Self::new(0.0, 0.0, 0.0);
        }
        let speed = speed_max.min(dist / dt);
        Self::from_velocity(d * (speed / dist))
    }
}
