//! Inclusion tests between the primary's command box and one secondary (docs/design.md §3).

mod braking_memo;
mod certain_collision;
mod geometric;
mod interval_test;
mod path_length_test;
mod reach_ball_test;

pub(crate) use braking_memo::BrakingMemo;
pub use certain_collision::certain_collision;
pub use geometric::test_sector_sector;
pub use interval_test::{clearance_motion_secondary, test_motion_secondary, PrimaryMotion, TimeBisection, MAX_SLICES};
pub(crate) use interval_test::{test_free_or_not, test_remembering};
pub(crate) use path_length_test::{still_positions, test_along_path};
pub(crate) use reach_ball_test::free_of_reach_ball;
