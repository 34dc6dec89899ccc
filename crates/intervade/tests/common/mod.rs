//! Shared test support: random problems, their true motions, exact distances.
//!
//! Precision-generic: the tests run on the `f64` core (`intervade`) and on the `f32` one
//! (`intervade-f32`, imported as `intervade`). Problems are drawn in `f64` and stored in the
//! core's types, so in the `f32` build every input is rounded to `f32` once, when drawn. The
//! checker (`truth`) then reads those stored values back, exactly, as `f64` and computes in
//! `f64` on its own (`std`'s `f64` math, not the core's), so it sees the very numbers the core
//! decided on, with an error far below its tolerance in both builds.
#![allow(dead_code)]

pub mod harsh;
pub mod problem;
pub mod rng;
pub mod truth;

use intervade::decide::SecondaryResult;
use intervade::{Command, CommandBox, Real};

/// A value of the core as the checker's `f64`: exact (the identity in the `f64` build).
#[allow(clippy::useless_conversion)]
pub fn wide(x: Real) -> f64 {
    x.into()
}

/// A drawn `f64` as the core's scalar: rounded to nearest in the `f32` build.
#[allow(clippy::unnecessary_cast)]
pub fn real(x: f64) -> Real {
    x as Real
}

/// Whether `c` is in the free set of a per-secondary collision-box method: in none of the
/// pieces of any secondary's collision set.
pub fn free_of_boxes(results: &[SecondaryResult], c: &Command) -> bool {
    let v = [c.speed, c.yaw, c.pitch];
    results.iter().all(|r| r.pieces.as_slice().iter().all(|j| (0..3).any(|d| !j.get(d).contains(v[d]))))
}

/// Whether `c` is outside every secondary's collision box (the hull of its pieces).
pub fn free_of_hulls(results: &[SecondaryResult], c: &Command) -> bool {
    let v = [c.speed, c.yaw, c.pitch];
    results.iter().all(|r| r.collision_box.as_ref().is_none_or(|j| (0..3).any(|d| !j.get(d).contains(v[d]))))
}

/// Whether `c` is in one of the paving's free boxes.
pub fn in_free_boxes(free: &[CommandBox], c: &Command) -> bool {
    free.iter().any(|b| b.contains(c))
}

/// A number drawn in `[lo, hi]` (bounds drawn often), in the core's precision.
pub fn real_in(rng: &mut rng::Rng, lo: Real, hi: Real) -> Real {
    real(rng.range(wide(lo), wide(hi)))
}

/// A command drawn in `u` (bounds drawn often).
pub fn command_in(rng: &mut rng::Rng, u: &CommandBox) -> Command {
    Command::new(
        real_in(rng, u.speed.lo, u.speed.hi),
        real_in(rng, u.yaw.lo, u.yaw.hi),
        real_in(rng, u.pitch.lo, u.pitch.hi),
    )
}
