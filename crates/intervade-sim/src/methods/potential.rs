//! Potential-field baseline (the seed report's §2): attraction to the goal plus repulsion
//! from every neighbour and obstacle closer than `potential.range` (surface distance), the
//! sum capped at the top speed and then clamped to the limits.

use super::{obstacle_closest, Context};
use intervade::Vec3;

/// Repulsion of magnitude `gain · (1/d − 1/range) / d` for surface distance `d < range`.
fn push(away: Vec3, surface: f64, range: f64, gain: f64) -> Vec3 {
    let dist = away.norm();
    if dist == 0.0 || surface >= range {
        return Vec3::ZERO;
    }
    // Inside contact the push saturates instead of diverging.
    let d = surface.max(1e-3);
    away * (gain * (1.0 / d - 1.0 / range) / d / dist)
}

/// The field's velocity for agent `i`.
pub(crate) fn velocity(ctx: &Context, i: usize) -> Vec3 {
    let me = &ctx.agents[i];
    let p = me.state.position;
    let params = &ctx.config.potential;
    let mut v = ctx.preferred(i).velocity();
    for &j in &ctx.near[i].movers {
        let q = ctx.sense(i, j).position;
        let away = p - q;
        v = v + push(away, away.norm() - me.radius - ctx.agents[j].radius, params.range, params.gain);
    }
    for &j in &ctx.near[i].obstacles {
        let (c, r) = obstacle_closest(&ctx.agents[j], p);
        let away = p - c;
        v = v + push(away, away.norm() - me.radius - r, params.range, params.gain);
    }
    let speed = v.norm();
    let top = me.limits.speed_max;
    if speed > top {
        v * (top / speed)
    } else {
        v
    }
}
