//! A body's true path: straight segments, each a velocity held from its start time (true
//! time, the fleet's clock without any offset). What the accounting checks.

use intervade::Vec3;
use serde::{Deserialize, Serialize};

/// From `time` on (until the next segment) the body moves at `velocity` from `position`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// Start (s, true time).
    pub time: f64,
    /// Position at `time`.
    pub position: Vec3,
    /// Velocity held (m/s).
    pub velocity: Vec3,
}

impl Segment {
    /// Position at `t` (`t >= time`).
    pub fn position_at(&self, t: f64) -> Vec3 {
        self.position + self.velocity * (t - self.time)
    }
}

/// The segment in force at `t` (the last one starting at or before it), if any.
pub fn segment_at(path: &[Segment], t: f64) -> Option<&Segment> {
    let i = path.partition_point(|s| s.time <= t);
    i.checked_sub(1).map(|i| &path[i])
}
