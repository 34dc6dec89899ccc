//! Exact closest approach of two straight-line motions (continuous-time checks).

use super::Vec3;
use crate::real::Real;

/// Smallest `|dp + t·dv|` for `t` in `[0, duration]`: the distance of two points moving in
/// straight lines, `dp` their offset at the start and `dv` their relative velocity.
pub fn min_distance_linear(dp: Vec3, dv: Vec3, duration: Real) -> Real {
    let a = dv.dot(dv);
    // d/dt |dp + t dv|² = 0 at t* = -dp·dv / |dv|²; clamp to the interval.
    let t = if a > 0.0 { crate::real::clamp(-dp.dot(dv) / a, 0.0, duration) } else { 0.0 };
    (dp + dv * t).norm()
}
