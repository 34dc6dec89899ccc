//! The built-in strategies as costs over candidate commands (lower is better).

use super::angle_memo::AngleMemo;
use super::Strategy;
use crate::model::{Command, Vec3};
use crate::real::{per_precision, Real};

/// Weight of the goal distance in [`Strategy::Fastest`]: small, so that speed comes first,
/// yet not lost in the rounding of `-speed` (ulp 2.2e-16 at 1 m/s in `f64`, 1.2e-7 in `f32`).
const TIE_BREAK: Real = per_precision(1e-9, 1e-5);

/// Weight of the heading in [`Strategy::GoalDirected`], relative to the preferred speed: at
/// low speed every heading gives nearly the same velocity, and a vehicle that cannot turn on
/// the spot would otherwise have no reason to turn toward where it wants to go.
const HEADING: Real = 0.01;

/// What the built-in costs compare against.
pub(crate) struct CostContext {
    preferred: Vec3,
    /// `|preferred|`, which every goal-directed cost reads.
    preferred_speed: Real,
    current: Vec3,
    /// The candidates' directions share their angles.
    angles: AngleMemo,
}

impl CostContext {
    /// The costs against the preferred and the current velocity.
    pub(crate) fn new(preferred: Vec3, current: Vec3) -> Self {
        let preferred_speed = crate::real::sqrt(preferred.dot(preferred));
        Self { preferred, preferred_speed, current, angles: AngleMemo::new() }
    }
}

/// Cost of `c` under `strategy`; `clearance` is only called by `MostClearance`.
pub(crate) fn builtin_cost(
    strategy: Strategy,
    ctx: &CostContext,
    c: &Command,
    clearance: impl FnOnce() -> Real,
) -> Real {
    // One direction per candidate: it serves the velocity and the heading.
    let direction = ctx.angles.direction(c.yaw, c.pitch);
    let v = direction * c.speed;
    let to = |w: Vec3| {
        let d = v - w;
        d.dot(d)
    };
    match strategy {
        Strategy::GoalDirected => {
            // |p|²·|d(c) − p/|p||² = |(|p|·d(c)) − p|²: the heading's miss at the preferred speed.
            let p = ctx.preferred;
            let d = direction * ctx.preferred_speed;
            to(p) + HEADING * (d - p).dot(d - p)
        }
        // Speed first; the goal distance only breaks near-ties.
        Strategy::Fastest => -c.speed + TIE_BREAK * to(ctx.preferred),
        Strategy::LeastChange => to(ctx.current),
        Strategy::MostClearance => -clearance(),
    }
}
