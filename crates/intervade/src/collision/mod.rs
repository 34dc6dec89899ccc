//! Collision sets and free sets: `seed`, `bisect` and `paving` (docs/design.md §5).

mod bisect;
mod paving;
mod pieces;
mod seed;

pub use bisect::bisect_collision_box;
pub use paving::{pave, PavingCounts};
pub use pieces::{bisect_pieces, Pieces, MAX_PIECES, MAX_SPLITS, SPLIT_SHARE};
pub use seed::seed_collision_box;
