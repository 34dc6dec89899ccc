//! Collision sets and free sets: `seed`, `bisect` and `paving` (docs/design.md §5).

mod bisect;
mod paving;
mod seed;

pub use bisect::bisect_collision_box;
pub use paving::{pave, PavingCounts};
pub use seed::seed_collision_box;
