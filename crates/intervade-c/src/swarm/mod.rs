//! The swarm façade, the per-robot decision and its localisation in C (feature `swarm`, on
//! by default).
//!
//! Unlike the rest of the ABI this part allocates (the swarm grows with its agents, a
//! decision's lists are the swarm's) and needs std (and rayon's thread pool for the
//! façade's parallel decisions): its state lives behind opaque handles that the library
//! makes (`intervade_swarm_new`, `intervade_robot_new`, `intervade_localiser_new`) and frees
//! (`intervade_swarm_free`, `intervade_robot_free`, `intervade_localiser_free`). Everything
//! crossing the boundary is a plain C struct, with enums as `int32_t` codes checked on
//! entry; results are copied into the caller's structs. The status codes and
//! `intervade_error` are the rest of the ABI's; field paths are the swarm's
//! (`agents[3].radius`, `config.interval.buffer`) or the parameter's (`state`,
//! `messages[2].has_command`, `measured.time`).
//!
//! - `config.rs`: `intervade_swarm_config` (`SwarmConfig`) and its default.
//! - `state.rs`: `intervade_measured`, `intervade_target`, `intervade_holonomic_limits`.
//! - `message.rs`: `intervade_message`, the protocol's message.
//! - `decision.rs`: `intervade_agent_decision`, `intervade_model`.
//! - `handles.rs`: the handles' tag, busy flag and poisoning.
//! - `facade.rs`: `intervade_swarm`, adding, removing and updating its members.
//! - `decide.rs`: `intervade_swarm_decide` and reading its decisions.
//! - `robot.rs`: `intervade_robot`, the per-robot decision on messages.
//! - `localiser.rs`: `intervade_localiser`, a robot's position estimate from step to step.
//! - `error.rs`: failures with run-time field paths, the panic guard.

mod error;
mod handles;

// In this order in the header (cbindgen keeps the source order): settings, inputs, outputs,
// the façade, then the per-robot decision and its localisation.
mod config;

mod state;

mod message;

mod decision;

mod facade;

mod decide;

mod robot;

mod localiser;

pub use config::{
    intervade_preference, intervade_swarm_config, intervade_swarm_config_default, intervade_swarm_interval_params,
    intervade_swarm_method, intervade_swarm_orca_params, intervade_swarm_potential_params, intervade_undecided,
};
pub use decide::{
    intervade_swarm_decide, intervade_swarm_decision, intervade_swarm_decision_against, intervade_swarm_decision_count,
};
pub use decision::{intervade_agent_decision, intervade_model};
pub use facade::{
    intervade_swarm, intervade_swarm_add_agent, intervade_swarm_add_box, intervade_swarm_add_constant_velocity_mover,
    intervade_swarm_add_random_mover, intervade_swarm_add_sphere, intervade_swarm_add_waypoints_mover,
    intervade_swarm_free, intervade_swarm_new, intervade_swarm_remove, intervade_swarm_set_constant_velocity_mover,
    intervade_swarm_set_goal, intervade_swarm_set_preferred_velocity, intervade_swarm_set_random_mover,
    intervade_swarm_set_state,
};
pub use localiser::{
    intervade_localiser, intervade_localiser_executes, intervade_localiser_free, intervade_localiser_localise,
    intervade_localiser_new,
};
pub use message::intervade_message;
pub use robot::{
    intervade_mover, intervade_obstacle, intervade_obstacle_kind, intervade_robot, intervade_robot_announce,
    intervade_robot_decide, intervade_robot_decision_against, intervade_robot_free, intervade_robot_new,
    intervade_robot_set_target, intervade_robot_waiting_for,
};
pub use state::{intervade_holonomic_limits, intervade_measured, intervade_target, intervade_target_kind};

/// The swarm crate this part wraps, for Rust users of the rlib (the ABI tests compare with it).
pub use ::intervade_swarm as swarm_api;
