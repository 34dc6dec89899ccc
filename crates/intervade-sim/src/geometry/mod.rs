//! Exact continuous-time distances for collision accounting (docs/design.md §7): two points
//! moving in straight lines, a segment against a point or a sphere, a segment against a box.
//!
//! This is the simulator's own geometry, written apart from the core's
//! (`intervade::model::min_distance_linear`, which the interval methods' proofs rest on), so
//! that the accounting's "0 guarantee violations" is an independent check: the two are
//! compared in `tests/accounting_geometry.rs` (10⁵ random cases within a documented
//! tolerance, and exact constructed cases).

mod closest_approach;
mod segment_box;

pub use closest_approach::{
    moving_points_distance, segment_origin_distance, segment_point_distance, segment_sphere_distance,
};
pub use segment_box::{point_box_distance, segment_box_distance};
