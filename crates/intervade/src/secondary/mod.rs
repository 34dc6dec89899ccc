//! Secondary agents of every type the report names (docs/design.md §4).

mod affine;
mod cooperative;
mod obstacle;
mod predictable;
mod prediction;
mod random;
mod reach_ball;
#[allow(clippy::module_inception)]
mod secondary;

pub use affine::Affine;
pub use cooperative::Cooperative;
pub use obstacle::Obstacle;
pub use predictable::{ConstantVelocity, Waypoint, Waypoints};
pub use random::{RandomMover, Reach, SensedState, MAX_STEPS};
pub(crate) use reach_ball::ReachBall;
pub use secondary::{Motion, Prepared, Secondary};
