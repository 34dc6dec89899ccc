#![no_std]
#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

#[cfg(feature = "std")]
extern crate std;

pub mod error;
pub mod inclusion;
pub mod interval;
pub mod model;
pub mod real;
pub mod secondary;

pub use error::Error;
pub use interval::{IBox3, Inclusion, Interval};
pub use model::{Agent, AgentState, Command, CommandBox, Limits, Sector, Vec3};
pub use real::Real;
pub use secondary::{Motion, Secondary};
