//! # intervade-sim
//!
//! A simulator of groups of 3D robots for comparing intervade's interval methods with ORCA,
//! a potential field and straight-to-goal (docs/design.md §7), in the style of RVO2's façade:
//!
//! ```
//! use intervade_sim::{holonomic, AgentSpec, MethodKind, SimConfig, Simulation};
//! use intervade::Vec3;
//!
//! let config = SimConfig { method: MethodKind::Bisect, ..SimConfig::default() };
//! let mut sim = Simulation::new(config).unwrap();
//! let limits = holonomic(2.0, 0.125);
//! let a = sim.add_agent(AgentSpec::cooperative(Vec3::new(-5.0, 0.0, 0.0), Vec3::new(5.0, 0.0, 0.0), 0.5, limits)).unwrap();
//! sim.add_agent(AgentSpec::cooperative(Vec3::new(5.0, 0.0, 0.0), Vec3::new(-5.0, 0.0, 0.0), 0.5, limits)).unwrap();
//! sim.add_agent(AgentSpec::sphere(Vec3::new(0.0, 3.0, 0.0), 1.0)).unwrap();
//! let metrics = sim.run(200).unwrap();
//! assert_eq!(metrics.guarantee_violations, 0);
//! println!("{} at {:?}", a, sim.agents()[a].state.position);
//! ```
//!
//! Public API (kept small and stable for `intervade-cli`):
//! - [`SimConfig`] (with [`MethodKind`], [`Noise`], [`IntervalParams`], [`PotentialParams`]),
//!   [`AgentSpec`] (with [`AgentKind`], [`Path`], [`Shape`], [`TimedPoint`], [`Walk`]), [`holonomic`].
//! - [`Simulation`]: `new(SimConfig)`, `add_agent(AgentSpec) -> AgentId`, `set_goal`,
//!   `step() -> StepReport`, `run(max_steps) -> Metrics` (stops once every cooperative agent
//!   has reached its goal), `agents() -> &[SimAgent]`, `metrics()`, `series()`,
//!   `trajectories()`, `time()`, `steps_done()`, `set_scenario_name`, `record_replay(path)`
//!   and `finish_replay()` (the replay file, docs/replay.md: [`REPLAY_FILE`],
//!   [`REPLAY_FORMAT`], [`REPLAY_VERSION`]).
//! - [`Metrics`] (serde; the JSON keys are its field names), [`StepSeries`], [`StepReport`].
//! - [`Scenario`]: `load(name_or_path)`, `parse(file, text)`, `BUILTIN` names,
//!   `simulation()`; errors are [`ScenarioError`] (`file: field: reason`).
//!
//! Model (docs/design.md §2, §7): every agent holds its command's velocity in a straight line for `dt`.
//! Collisions are checked in continuous time per step ([`geometry`]). Everything is
//! deterministic for a given seed whatever the thread count: random streams are keyed by
//! (seed, agent, step), parallel results are collected in agent order. ORCA's velocity is
//! clamped to the vehicle's limits (speed range, acceleration, turn rates) after ORCA
//! chose it: see `crates/intervade-swarm/src/orca.rs` and `crates/intervade-sim/docs/methods.md`.
//! Every decision is the swarm façade's (`intervade_swarm::Swarm`, `docs/swarm.md`): the
//! simulator senses, moves and accounts; it does not decide.

// The workspace lints ask for core/alloc paths where they exist (the core is no_std).
extern crate alloc;

mod accounting;
mod actual_execution;
mod admit;
mod advance;
mod compare;
mod config;
mod error;
pub mod geometry;
mod members;
mod metrics;
mod metrics_table;
mod reference_orca;
mod replay;
mod rng;
pub mod scenario;
mod sensing;
mod simulation;
mod spec;
mod step;

pub use actual_execution::ActualExecution;
pub use compare::{
    compare, compare_scenario, compare_with, distinct_methods, CompareOptions, CompareRun, DEFAULT_COMPARE_METHODS,
};
pub use config::{
    IntervalParams, Localisation, MethodKind, Noise, OrcaParams, PotentialParams, Preference, SimConfig, UndecidedModel,
};
pub use error::{ScenarioError, SimError};
pub use intervade_swarm::{clamp_velocity, holonomic};
pub use metrics::{quantile, Metrics, StepSeries};
pub use metrics_table::{metrics_row, metrics_table, TextTable, METRICS_COLUMNS};
pub use reference_orca::{run_reference_orca, ReferenceOrcaRun};
pub use replay::{REPLAY_FILE, REPLAY_FORMAT, REPLAY_VERSION};
pub use scenario::Scenario;
pub use simulation::{SimAgent, Simulation, StepReport};
pub use spec::{AgentId, AgentKind, AgentSpec, Path, Shape, TimedPoint, Walk};
