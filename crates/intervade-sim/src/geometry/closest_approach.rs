//! Closest approach of straight-line motions, the simulator's own (independent of the core's
//! `intervade::model::min_distance_linear`, which the accounting checks: the twin-test rule).
//!
//! The core clamps the minimiser `t* = −dp·dv / |dv|²` of `|dp + t·dv|` to `[0, T]` and
//! evaluates there. Here no parameter is solved for: both motions are taken by their
//! endpoints, and the question becomes the distance from the origin to the segment
//! `[e0, e1]` of the relative positions at the start and at the end of the step. Its nearest
//! point is inside the segment exactly when the squared distance `|e0 + s·d|²`, `d = e1 − e0`,
//! decreases at `s = 0` and increases at `s = 1` (`e0·d < 0 < e1·d`); then the distance is the
//! height of the triangle `(0, e0, e1)` over the side `d`, `|e0 × d| / |d|` (Lagrange's
//! identity `|e0|²|d|² − (e0·d)² = |e0 × d|²`, without its cancellation); otherwise it is the
//! nearer endpoint, `min(|e0|, |e1|)`. Still (d = 0), parallel, touching and through-the-origin
//! motions need no special case, and nothing is divided by a length that can be 0.

use intervade::Vec3;

fn cross(a: Vec3, b: Vec3) -> Vec3 {
    Vec3::new(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x)
}

/// Least distance from the origin to the segment `[e0, e1]`.
pub fn segment_origin_distance(e0: Vec3, e1: Vec3) -> f64 {
    let d = e1 - e0;
    let ends = e0.norm().min(e1.norm());
    if e0.dot(d) < 0.0 && e1.dot(d) > 0.0 {
        // Both tests strict: d ≠ 0. The height is at most the nearer end; the `min` only
        // matters by an ulp of rounding, or when |e0 × d| or |d|² over- or underflows
        // (coordinates beyond ~1e±154), where the quotient would be ∞ or NaN.
        (cross(e0, d).norm() / d.norm()).min(ends)
    } else {
        ends
    }
}

/// Least distance from the segment `[a, b]` to the point `c`.
pub fn segment_point_distance(a: Vec3, b: Vec3, c: Vec3) -> f64 {
    segment_origin_distance(a - c, b - c)
}

/// Least distance from the segment `[a, b]` to the sphere of centre `c` and radius `r`
/// (0 if the segment meets the ball).
pub fn segment_sphere_distance(a: Vec3, b: Vec3, c: Vec3, r: f64) -> f64 {
    (segment_point_distance(a, b, c) - r).max(0.0)
}

/// Least distance during `[0, dt]` between `p + t·v` and `q + t·w`: the relative positions at
/// the two ends of the step, `q − p` and `(q + w·dt) − (p + v·dt)` (the end points computed as
/// the simulator moves its agents), and the segment between them.
pub fn moving_points_distance(p: Vec3, v: Vec3, q: Vec3, w: Vec3, dt: f64) -> f64 {
    segment_origin_distance(q - p, (q + w * dt) - (p + v * dt))
}
