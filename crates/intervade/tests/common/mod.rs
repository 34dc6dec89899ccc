//! Shared test support: random problems, their true motions, exact distances.
#![allow(dead_code)]

pub mod problem;
pub mod rng;
pub mod truth;

use intervade::decide::SecondaryResult;
use intervade::{Command, CommandBox};

/// Whether `c` is in the free set of a per-secondary collision-box method.
pub fn free_of_boxes(results: &[SecondaryResult], c: &Command) -> bool {
    let v = [c.speed, c.yaw, c.pitch];
    results.iter().all(|r| r.collision_box.as_ref().is_none_or(|j| (0..3).any(|d| !j.get(d).contains(v[d]))))
}

/// Whether `c` is in one of the paving's free boxes.
pub fn in_free_boxes(free: &[CommandBox], c: &Command) -> bool {
    free.iter().any(|b| b.contains(c))
}

/// A command drawn in `u` (bounds drawn often).
pub fn command_in(rng: &mut rng::Rng, u: &CommandBox) -> Command {
    Command::new(rng.range(u.speed.lo, u.speed.hi), rng.range(u.yaw.lo, u.yaw.hi), rng.range(u.pitch.lo, u.pitch.hi))
}
