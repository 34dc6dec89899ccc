//! The decision: free set, strategy, fallback (docs/design.md §5).

mod angle_memo;
mod candidates;
mod config;
#[allow(clippy::module_inception)]
mod decide;
mod decision;
mod fallback;
mod fast_path;
mod paving_tests;
mod problem;
mod stop;
mod strategy_cost;
mod workspace;

pub use crate::collision::{PavingCounts, Pending};
pub use config::{Config, Continuation, Fallback, Method, Strategy, MAX_BOXES, MAX_STEPS_PER_DIM};
pub use decide::{decide, decide_with};
pub use decision::{Decision, SecondaryResult};
pub use problem::{primary_motion, primary_reach};
pub use stop::stop_horizon;
pub use workspace::{Buffers, Workspace};
