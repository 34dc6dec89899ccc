//! Kinematic limits of a 3D unicycle (docs/design.md §2).

use crate::error::{non_negative, Error};
use crate::real::{Real, FRAC_PI_2};

/// Speed range, acceleration and turn-rate limits. Rates are per second.
///
/// A holonomic robot has no turn-rate limit: give a rate with `rate · dt >= π`, which makes
/// the admissible yaw range the full circle.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Limits {
    /// Least speed (m/s), `>= 0`.
    pub speed_min: Real,
    /// Greatest speed (m/s), `>= speed_min`.
    pub speed_max: Real,
    /// Greatest speed change per second (m/s²).
    pub accel_max: Real,
    /// Greatest yaw rate (rad/s).
    pub yaw_rate_max: Real,
    /// Greatest pitch rate (rad/s); 0 keeps the elevation fixed, as in the report.
    pub pitch_rate_max: Real,
    /// Greatest |pitch| (rad), at most π/2.
    pub pitch_max: Real,
}

impl Limits {
    /// Validated limits.
    pub fn new(
        speed_min: Real,
        speed_max: Real,
        accel_max: Real,
        yaw_rate_max: Real,
        pitch_rate_max: Real,
        pitch_max: Real,
    ) -> Result<Self, Error> {
        let l = Self { speed_min, speed_max, accel_max, yaw_rate_max, pitch_rate_max, pitch_max };
        l.validate()?;
        Ok(l)
    }

    /// Checks every field; public fields may have been set directly.
    pub fn validate(&self) -> Result<(), Error> {
        non_negative("limits.speed_min", self.speed_min)?;
        non_negative("limits.speed_max", self.speed_max)?;
        non_negative("limits.accel_max", self.accel_max)?;
        non_negative("limits.yaw_rate_max", self.yaw_rate_max)?;
        non_negative("limits.pitch_rate_max", self.pitch_rate_max)?;
        non_negative("limits.pitch_max", self.pitch_max)?;
        if self.speed_min > self.speed_max {
            return Err(Error::new("limits.speed_min", "must not exceed limits.speed_max"));
        }
        if self.pitch_max > FRAC_PI_2 {
            return Err(Error::new("limits.pitch_max", "must be at most pi/2"));
        }
        Ok(())
    }
}
