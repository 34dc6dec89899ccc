//! # intervade-node
//!
//! intervade's robots as processes (`docs/decentralised.md`): each robot decides on board on
//! its own clock from the last message heard of each neighbour (the asynchronous protocol,
//! `intervade_swarm::Robot::decide_asynchronous`), over a real transport.
//!
//! - [`RobotNode`]: one robot, its body ([`KinematicBody`], or a physics engine's or a real
//!   one behind the same calls) and its [`Link`].
//! - Transports behind [`Link`]: [`ZenohLink`] (Zenoh, peer to peer, router optional) and
//!   [`MemoryLink`] (in process, for tests in virtual time); [`Faulty`] injects latency,
//!   jitter and loss on any of them.
//! - The fleet: [`Swap`] (the scenario), [`run_virtual`] (every node in one process) and the
//!   `intervade-fleet` binary (one process per robot over Zenoh); [`account`] for both.

mod accounting;
mod body;
mod codec;
mod error;
mod faults;
mod inbox;
mod link;
mod memory_link;
mod node;
mod record;
mod swap;
mod synchronous;
mod trajectory;
mod virtual_fleet;
pub mod wall_clock;
mod zenoh_link;

pub use accounting::{account, FleetOutcome};
pub use body::KinematicBody;
pub use codec::{decode, encode};
pub use error::NodeError;
pub use faults::{Faults, Faulty};
pub use inbox::Inbox;
pub use link::{Link, Traffic};
pub use memory_link::{MemoryBus, MemoryLink};
pub use node::{check_settings, NodeSettings, RobotNode};
pub use record::{DecisionRecord, NodeLog};
pub use swap::Swap;
pub use synchronous::run_synchronous;
pub use trajectory::{segment_at, Segment};
pub use virtual_fleet::{run_virtual, FleetRun};
pub use zenoh_link::{open_session, robots_key, ZenohLink};
