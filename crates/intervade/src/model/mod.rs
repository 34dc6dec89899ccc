//! The model: agents, limits, commands, command boxes and sectors (docs/design.md §2).

mod braking;
mod closest_approach;
mod command;
mod command_box;
mod contact;
mod execution;
mod limits;
mod sector;
mod state;
mod vec3;

pub(crate) use braking::Along;
pub use braking::BrakingPath;
pub use closest_approach::min_distance_linear;
pub use command::{Command, MAX_YAW};
pub(crate) use command_box::direction_from;
pub(crate) use command_box::validate_interval;
pub use command_box::{direction_enclosure, CommandBox, DIMS};
pub use contact::{contact_distance, contact_distance_lower};
pub use execution::ExecutionError;
pub use limits::Limits;
pub use sector::Sector;
pub use state::{Agent, AgentState};
pub use vec3::Vec3;
