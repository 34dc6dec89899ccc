//! Settings of one run: the swarm's settings (`intervade_swarm::SwarmConfig`, whose defaults
//! they take), plus what only a simulation has: sensing noise, the goal tolerance and the
//! recording of trajectories. The TOML `[config]` table of a scenario is this struct.

use crate::actual_execution::ActualExecution;
use crate::error::SimError;
use crate::scenario::strict::table;
use intervade::Strategy;
use intervade_swarm::{non_negative, SwarmConfig};
pub use intervade_swarm::{IntervalParams, MethodKind, OrcaParams, PotentialParams, Preference, UndecidedModel};
use serde::{Deserialize, Serialize};

/// Bounded sensing errors (docs/design.md §4), drawn per agent and step.
///
/// Every agent's localisation (what it knows of its own position and shares in its
/// messages) is the true position plus uniform noise in `[-position, position]` on each
/// axis, given as `measured ± position`, which contains the truth. Non-cooperative movers
/// are sensed with position and velocity noise, `delay_steps` old, widened by what their
/// limits allow over the delay. Cooperative agents know their own speed and heading (the
/// command they hold) and share them exactly; by default each intersects its measured
/// position with where its last estimate and executed command put it (`localisation`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Noise {
    /// Position error bound per axis (m).
    pub position: f64,
    /// Velocity error bound per axis (m/s), for sensing non-cooperative movers.
    pub velocity: f64,
    /// Measurements of non-cooperative movers are this many steps old (at most
    /// [`SimConfig::MAX_DELAY_STEPS`]).
    pub delay_steps: usize,
    /// What a cooperative agent knows of its position.
    pub localisation: Localisation,
}

/// What a cooperative agent knows of its own position (`docs/guarantee.md`, "Localisation").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Localisation {
    /// Its measurement intersected with the prediction of its last estimate under the command
    /// it executed (`intervade_swarm::Localiser`).
    #[default]
    Contracted,
    /// Its measurement alone.
    Measured,
}

/// Settings of a simulation run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimConfig {
    /// Step (s): each command is held this long.
    pub dt: f64,
    /// Look-ahead of the interval methods (s), `>= dt`.
    pub horizon: f64,
    /// Extra distance added to the sum of radii by the interval methods (m).
    pub margin: f64,
    /// Method of the controlled agents.
    pub method: MethodKind,
    /// Choice among proved-free commands (interval methods).
    pub strategy: Strategy,
    /// Interval-method parameters.
    #[serde(deserialize_with = "table")]
    pub interval: IntervalParams,
    /// Potential-field parameters.
    #[serde(deserialize_with = "table")]
    pub potential: PotentialParams,
    /// ORCA parameters.
    #[serde(deserialize_with = "table")]
    pub orca: OrcaParams,
    /// Sensing noise.
    #[serde(deserialize_with = "table")]
    pub noise: Noise,
    /// Seed of every random stream (noise, random movers, generators, priorities).
    pub seed: u64,
    /// Cap on priority rounds of the cooperative protocol per step (see `docs/swarm.md`).
    pub max_rounds: usize,
    /// How a decider models cooperative neighbours that decide after it this step.
    pub undecided: UndecidedModel,
    /// Most neighbours (movers) given to one decision.
    pub max_neighbours: usize,
    /// Movers this close (m) are seen even beyond the interaction range.
    pub sensing_range: f64,
    /// A controlled agent has reached its goal once within this distance of it (m).
    pub goal_tolerance: f64,
    /// Record every agent's position at every step (`Simulation::trajectories`).
    pub record_trajectories: bool,
    /// The execution error the simulator applies to the controlled agents' commands
    /// (`[config.actual_execution]`), apart from the one they declare
    /// (`[config.interval.execution]`, which their proofs cover).
    #[serde(deserialize_with = "table", skip_serializing_if = "ActualExecution::is_zero")]
    pub actual_execution: ActualExecution,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self::from_swarm(&SwarmConfig::default())
    }
}

impl SimConfig {
    /// Most steps a sensing delay may span (`noise.delay_steps`): the simulation keeps that
    /// many past states of every agent.
    pub const MAX_DELAY_STEPS: usize = 10_000;

    /// The swarm's settings with the simulator's defaults for the rest.
    pub fn from_swarm(s: &SwarmConfig) -> Self {
        Self {
            dt: s.dt,
            horizon: s.horizon,
            margin: s.margin,
            method: s.method,
            strategy: s.strategy,
            interval: s.interval,
            potential: s.potential,
            orca: s.orca,
            noise: Noise::default(),
            seed: s.seed,
            max_rounds: s.max_rounds,
            undecided: s.undecided,
            max_neighbours: s.max_neighbours,
            sensing_range: s.sensing_range,
            goal_tolerance: 0.5,
            record_trajectories: true,
            actual_execution: ActualExecution::default(),
        }
    }

    /// The settings of the swarm that decides for the run's agents.
    pub fn swarm(&self) -> SwarmConfig {
        SwarmConfig {
            dt: self.dt,
            horizon: self.horizon,
            margin: self.margin,
            method: self.method,
            strategy: self.strategy,
            interval: self.interval,
            potential: self.potential,
            orca: self.orca,
            seed: self.seed,
            max_rounds: self.max_rounds,
            undecided: self.undecided,
            max_neighbours: self.max_neighbours,
            sensing_range: self.sensing_range,
        }
    }

    /// Checks every field. Sensing errors reach ORCA (the measured boxes), so they are
    /// bounded as the swarm's lengths and speeds are (`intervade_swarm::MAX_LENGTH`,
    /// `MAX_SPEED`).
    pub fn validate(&self) -> Result<(), SimError> {
        self.swarm().validate()?;
        intervade_swarm::length("config.noise.position", self.noise.position)?;
        intervade_swarm::speed("config.noise.velocity", self.noise.velocity)?;
        if self.noise.delay_steps > Self::MAX_DELAY_STEPS {
            return Err(SimError::new(
                "config.noise.delay_steps",
                format!("must be at most {}, got {}", Self::MAX_DELAY_STEPS, self.noise.delay_steps),
            ));
        }
        self.actual_execution.validate()?;
        non_negative("config.goal_tolerance", self.goal_tolerance)
    }
}
