//! Collision sets and free sets: `seed`, `bisect` and `paving` (docs/design.md §5).

mod active;
mod bisect;
mod paving;
mod pieces;
mod queue;
mod seed;

pub use active::Active;
pub use bisect::bisect_collision_box;
pub use paving::{pave, PavingCounts, PavingTests, LIKELY_COLLIDING};
pub use pieces::{bisect_pieces, Pieces, MAX_PIECES, MAX_SPLITS, SPLIT_SHARE};
pub use queue::Pending;
pub use seed::seed_collision_box;
