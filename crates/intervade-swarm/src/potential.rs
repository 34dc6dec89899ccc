//! Potential-field baseline (the seed report's §2): attraction to the goal plus repulsion
//! from every neighbour and obstacle closer than `potential.range` (surface distance), the
//! sum capped at the top speed and then clamped to the limits.

use crate::view::View;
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

/// The field's velocity.
pub(crate) fn velocity(view: &View) -> Vec3 {
    let p = view.centre;
    let params = &view.config.potential;
    let mut v = view.preferred.velocity();
    for s in view.kept_movers() {
        let away = p - s.position;
        v = v + push(away, away.norm() - view.radius - s.radius, params.range, params.gain);
    }
    for &k in &view.near.obstacles {
        let o = &view.obstacles[k];
        let away = p - o.closest(p);
        v = v + push(away, away.norm() - view.radius - o.radius, params.range, params.gain);
    }
    let speed = v.norm();
    let top = view.limits.speed_max;
    if speed > top {
        v * (top / speed)
    } else {
        v
    }
}
