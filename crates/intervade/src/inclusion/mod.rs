//! Inclusion tests between the primary's command box and one secondary (docs/design.md §3).

mod geometric;
mod interval_test;

pub use geometric::test_sector_sector;
pub use interval_test::{clearance_motion_secondary, test_motion_secondary, PrimaryMotion, TimeBisection, MAX_SLICES};
