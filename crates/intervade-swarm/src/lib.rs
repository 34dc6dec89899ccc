//! # intervade-swarm
//!
//! intervade's cooperative protocol as a library (`docs/swarm.md`): priority rounds, shared
//! commands, braking continuations, per-pair margins and ORCA's proposal, around the core's
//! sound decision. Two entry points:
//!
//! - [`Swarm`], the façade in RVO2's shape: add agents (→ id), movers and obstacles, set their
//!   measured states and targets, `decide(now)` for everyone. It does not move anything.
//! - [`Robot`], the per-robot decision for robots that decide on board:
//!   `decide(own state, surroundings, now) -> (decision, message)`. The façade's rounds are
//!   the special case where every [`Message`] arrives at once.
//!
//! ```
//! use intervade::Vec3;
//! use intervade_swarm::{holonomic, Measured, Swarm, SwarmConfig, Target};
//!
//! let mut swarm = Swarm::new(SwarmConfig::default()).unwrap();
//! let limits = holonomic(2.0, 0.125);
//! let at = |x: f64| Measured::exact(0.0, &intervade::AgentState::new(Vec3::new(x, 0.0, 0.0), 0.0, 0.0, 0.0).unwrap());
//! let a = swarm.add_agent(0.5, limits, at(-5.0), Target::Goal(Vec3::new(5.0, 0.0, 0.0))).unwrap();
//! let b = swarm.add_agent(0.5, limits, at(5.0), Target::Goal(Vec3::new(-5.0, 0.0, 0.0))).unwrap();
//! let step = swarm.decide(0.0).unwrap();
//! assert!(step.decisions.iter().all(|d| d.proved_free));
//! assert_eq!((step.decisions[0].id, step.decisions[1].id), (a, b));
//! ```

// The workspace lints ask for core/alloc paths where they exist.
extern crate alloc;

mod anticipation;
mod asynchronous;
mod config;
mod config_check;
mod cpu;
mod decision;
mod entity;
mod error;
mod gather;
pub mod grid;
mod limits;
mod localiser;
mod margin;
mod measured;
mod message;
mod near;
mod nearest;
mod orca;
mod potential;
mod preferred;
pub mod rng;
mod robot;
mod rounds;
mod secondaries;
mod seen;
mod swarm;
mod view;

pub use asynchronous::sender_state;
pub use config::{IntervalParams, MethodKind, OrcaParams, PotentialParams, Preference, SwarmConfig, UndecidedModel};
pub use config_check::{
    finite, length, non_negative, positive, speed, time, velocity, MAX_HORIZON_STEPS, MAX_LENGTH, MAX_SPEED, MAX_TIME,
    MEASURED, MIN_TIME,
};
pub use cpu::{process_cpu_seconds, PhaseCpu};
pub use decision::{Against, AgentDecision, Model};
pub use entity::{Id, Mover, MoverMotion, Obstacle, Target, TimedPoint};
pub use error::SwarmError;
pub use limits::{clamp_velocity, holonomic};
pub use localiser::Localiser;
pub use measured::{is_same_time, Measured};
pub use message::Message;
pub use robot::{tick, Robot, Surroundings};
pub use seen::path_position;
pub use swarm::{Outcome, Swarm};
