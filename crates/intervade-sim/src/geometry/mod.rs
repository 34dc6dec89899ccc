//! Exact continuous-time distances for collision accounting (docs/design.md §7): two points moving in
//! straight lines (the core's `min_distance_linear`), and a segment against a box.

mod segment_box;

pub use intervade::model::min_distance_linear;
pub use segment_box::{point_box_distance, segment_box_distance};

use intervade::Vec3;

/// Least distance during `[0, dt]` between `p + t·v` and `q + t·w`.
pub fn moving_points_distance(p: Vec3, v: Vec3, q: Vec3, w: Vec3, dt: f64) -> f64 {
    min_distance_linear(q - p, w - v, dt)
}

/// Least distance from the segment `[a, b]` to the point `c`.
pub fn segment_point_distance(a: Vec3, b: Vec3, c: Vec3) -> f64 {
    // The point moves from a to b in unit time; the sphere's centre stays at c.
    min_distance_linear(c - a, a - b, 1.0)
}
