//! Inclusion tests between the primary's command box and one secondary (docs/design.md §3).

mod geometric;
mod interval_test;
mod reach_ball_test;

pub use geometric::test_sector_sector;
pub(crate) use interval_test::test_free_or_not;
pub use interval_test::{clearance_motion_secondary, test_motion_secondary, PrimaryMotion, TimeBisection, MAX_SLICES};
pub(crate) use reach_ball_test::free_of_reach_ball;
