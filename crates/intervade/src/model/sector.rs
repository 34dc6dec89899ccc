//! The seed's interval in space: a spherical sector of reachable end positions (docs/design.md §2).

use super::{CommandBox, Vec3};
use crate::error::{positive, Error};
use crate::interval::Interval;
use crate::real::Real;

/// `S(p, [r], [yaw], [pitch]) = { p + r · d(yaw, pitch) }`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Sector {
    /// Apex (the agent's position).
    pub origin: Vec3,
    /// Ranges (m), `>= 0`.
    pub range: Interval,
    /// Yaws (rad), span at most 2π.
    pub yaw: Interval,
    /// Pitches (rad), within `[-π/2, π/2]`.
    pub pitch: Interval,
}

impl Sector {
    /// A validated sector.
    pub fn new(origin: Vec3, range: Interval, yaw: Interval, pitch: Interval) -> Result<Self, Error> {
        if !origin.is_finite() {
            return Err(Error::new("sector.origin", "must be finite (not NaN or infinite)"));
        }
        // Same rules as a command box: range plays the role of speed.
        let b = CommandBox::new(range, yaw, pitch).map_err(|e| Error::new(rename(e.field), e.reason))?;
        Ok(Self { origin, range: b.speed, yaw: b.yaw, pitch: b.pitch })
    }

    /// End positions after `dt` of the commands of `b` from `origin`: range `= speed · dt`.
    pub fn of_commands(origin: Vec3, b: &CommandBox, dt: Real) -> Result<Self, Error> {
        positive("dt", dt)?;
        Self::new(origin, b.speed.scale(dt), b.yaw, b.pitch)
    }
}

fn rename(field: &'static str) -> &'static str {
    match field {
        "command_box.speed" => "sector.range",
        "command_box.yaw" => "sector.yaw",
        _ => "sector.pitch",
    }
}
