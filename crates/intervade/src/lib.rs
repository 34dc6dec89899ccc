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

pub use decide::{
    decide, decide_with, stop_horizon, Config, Continuation, Decision, Fallback, Method, Strategy, Workspace,
};
pub use error::Error;
pub use interval::{IBox3, Inclusion, Interval};
pub use model::{Agent, AgentState, Command, CommandBox, ExecutionError, Limits, Sector, Vec3};
pub use real::Real;
pub use secondary::{Motion, Secondary};

// The `intervade-f32` package builds these sources with its `f32` feature: without it, it
// would silently be a second `f64` build under the `f32` name.
const _: () = assert!(
    cfg!(feature = "f32") || !is_package("intervade-f32"),
    "intervade-f32 needs its `f32` feature: with --no-default-features, add --features f32"
);

/// Whether the crate is being built as package `name` (const: compares bytes).
const fn is_package(name: &str) -> bool {
    let Some(package) = option_env!("CARGO_PKG_NAME") else { return false };
    let (a, b) = (package.as_bytes(), name.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}
