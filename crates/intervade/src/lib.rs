#![no_std]
#![doc = include_str!("../README.md")]
#![warn(missing_docs)]
#![warn(clippy::std_instead_of_core, clippy::std_instead_of_alloc)]

#[cfg(feature = "std")]
extern crate std;

pub mod collision;
pub mod decide;
pub mod error;
pub mod inclusion;
pub mod interval;
pub mod model;
pub mod real;
pub mod secondary;

pub use decide::{decide, decide_with, Config, Decision, Fallback, Method, Strategy, Workspace};
pub use error::Error;
pub use interval::{IBox3, Inclusion, Interval};
pub use model::{Agent, AgentState, Command, CommandBox, Limits, Sector, Vec3};
pub use real::Real;
pub use secondary::{Motion, Secondary};
