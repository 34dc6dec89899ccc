//! Settings of the protocol: step, horizon, method, its parameters, ORCA's proposal, the
//! priority rounds and the broad-phase caps. One source of their defaults (the core's for
//! the core's settings): the simulator, the CLI and the bindings convert, never restate.

use crate::error::SwarmError;
use core::fmt;
use core::str::FromStr;
use intervade::{Config, Continuation, ExecutionError, Fallback, Method, Strategy};
use serde::{Deserialize, Serialize};

/// How the controlled (cooperative) agents choose their commands in a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MethodKind {
    /// intervade, Algorithm 1 of the seed report as written (not sound).
    Seed,
    /// intervade, sound per-dimension bisection.
    Bisect,
    /// intervade, SIVIA paving of the admissible box.
    Paving,
    /// ORCA through `dodgy_3d` (RVO2-3D port), its velocity then clamped to the vehicle's limits.
    Orca,
    /// Attractive goal + repulsive neighbours, clamped to the limits (seed report §2).
    PotentialField,
    /// Straight to the goal, no avoidance.
    Straight,
}

impl MethodKind {
    /// Every method, in the order of the comparison tables.
    pub const ALL: [MethodKind; 6] = [
        MethodKind::Seed,
        MethodKind::Bisect,
        MethodKind::Paving,
        MethodKind::Orca,
        MethodKind::PotentialField,
        MethodKind::Straight,
    ];

    /// The name used in scenario files, on the command line and in metrics (`potential-field`).
    pub fn name(self) -> &'static str {
        match self {
            MethodKind::Seed => "seed",
            MethodKind::Bisect => "bisect",
            MethodKind::Paving => "paving",
            MethodKind::Orca => "orca",
            MethodKind::PotentialField => "potential-field",
            MethodKind::Straight => "straight",
        }
    }

    /// Whether the method runs the intervade core (and so the cooperative protocol).
    pub fn is_interval(self) -> bool {
        matches!(self, MethodKind::Seed | MethodKind::Bisect | MethodKind::Paving)
    }
}

impl fmt::Display for MethodKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for MethodKind {
    type Err = SwarmError;
    fn from_str(s: &str) -> Result<Self, SwarmError> {
        MethodKind::ALL.into_iter().find(|m| m.name() == s).ok_or_else(|| {
            SwarmError::new(
                "method",
                format!("unknown method `{s}` (seed, bisect, paving, orca, potential-field, straight)"),
            )
        })
    }
}

/// Parameters of the interval methods (see `intervade::Method`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IntervalParams {
    /// Bisections per dimension from each side (seed, bisect): speed, yaw, pitch.
    pub steps: [usize; 3],
    /// Smallest box width relative to `U` (paving).
    pub eps: f64,
    /// Most boxes tested (paving).
    pub max_boxes: usize,
    /// Candidate lattice per dimension over `U` (seed, bisect).
    pub grid: usize,
    /// What the core does when nothing is proved free.
    pub fallback: Fallback,
    /// Time slices per inclusion test.
    pub time_slices: usize,
    /// Extra clearance (m) a decision first tries to keep, on top of `margin`; only if no
    /// command is proved free with it does the decision retry without it. Agents then keep
    /// a little apart instead of skimming at contact distance, where nothing can be proved
    /// for the next step.
    pub buffer: f64,
    /// Bisect: test candidates inside collision boxes on their own (`intervade::Config::refine`).
    pub refine: bool,
    /// Look-ahead (s) of the goal-directed choice among proved-free commands: commands
    /// whose extrapolation meets a neighbour's predicted motion within it cost more. 0: off.
    /// Used with `preference = "goal"` only (ORCA anticipates on its own).
    pub anticipation: f64,
    /// The preferred command given to the strategy.
    pub preference: Preference,
    /// What a decision assumes of its agent after the step (`intervade::Continuation`); with
    /// `brake`, cooperative neighbours are taken to brake after their step too (the
    /// protocol's contingency, `docs/swarm.md`).
    pub continuation: Continuation,
    /// The execution error every agent of the swarm declares (`intervade::ExecutionError`):
    /// its decisions are proved against it, and its messages tell its neighbours (left out
    /// of the serde form when zero).
    #[serde(skip_serializing_if = "ExecutionError::is_zero")]
    pub execution: ExecutionError,
}

/// What an interval method's strategy is given as the preferred command: the proof decides
/// what is allowed, this only what is wanted.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Preference {
    /// Straight to the goal at top speed.
    Goal,
    /// ORCA's reciprocal velocity (`SimConfig::orca`), clamped to the limits: ORCA proposes,
    /// the interval method proves. ORCA plans with every radius enlarged by `buffer`, so that
    /// what it proposes keeps the clearance the proof asks for (else the proof clips most
    /// proposals, and a dense crowd jams).
    Orca,
}

/// Parameters of ORCA, the peer (and the `orca` preference of the interval methods).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OrcaParams {
    /// Time horizon (s) of the velocity obstacles.
    pub time_horizon: f64,
    /// Nearest sensed neighbours ORCA takes into account.
    pub max_neighbours: usize,
    /// Half-side (m/s) of the seeded perturbation of the preferred velocity (RVO2's remedy
    /// for deadlocks of perfect symmetry); 0: none.
    pub perturbation: f64,
}

impl Default for OrcaParams {
    /// RVO2-3D's Sphere example: time horizon 10 s, 10 neighbours; the perturbation of
    /// its Blocks and Circle examples, 10 times larger (theirs is 1e-4 m/s, in `f32` near
    /// speeds of 1–2 m/s: a few ulps).
    fn default() -> Self {
        Self { time_horizon: 10.0, max_neighbours: 10, perturbation: 1e-3 }
    }
}

impl Default for IntervalParams {
    /// The core's defaults for the core's settings; the protocol's own for the rest.
    fn default() -> Self {
        let core = Config::default();
        Self {
            steps: Method::DEFAULT_STEPS,
            eps: Method::DEFAULT_EPS,
            max_boxes: Method::DEFAULT_MAX_BOXES,
            grid: core.grid,
            fallback: core.fallback,
            time_slices: core.time.max_slices,
            buffer: 0.1,
            refine: core.refine,
            anticipation: 1.0,
            preference: Preference::Orca,
            continuation: core.continuation,
            execution: core.execution,
        }
    }
}

/// Parameters of the potential-field baseline.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PotentialParams {
    /// Neighbours whose surface distance is below this range repel (m).
    pub range: f64,
    /// Gain of the repulsion (m²/s): speed added is `gain · (1/d − 1/range) / d`.
    pub gain: f64,
}

impl Default for PotentialParams {
    fn default() -> Self {
        Self { range: 3.0, gain: 1.0 }
    }
}

/// Settings of a swarm: what every decision of every agent uses.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SwarmConfig {
    /// Step (s): each command is held this long.
    pub dt: f64,
    /// Look-ahead of the interval methods (s), `>= dt`.
    pub horizon: f64,
    /// Extra distance added to the sum of radii by the interval methods (m).
    pub margin: f64,
    /// Method of the agents.
    pub method: MethodKind,
    /// Choice among proved-free commands (interval methods).
    pub strategy: Strategy,
    /// Interval-method parameters.
    pub interval: IntervalParams,
    /// Potential-field parameters.
    pub potential: PotentialParams,
    /// ORCA parameters (the peer, and the `orca` preference).
    pub orca: OrcaParams,
    /// Seed of the priorities and of ORCA's perturbation.
    pub seed: u64,
    /// Cap on priority rounds of the cooperative protocol per decision (`docs/swarm.md`).
    pub max_rounds: usize,
    /// How a decider models cooperative neighbours that decide after it.
    pub undecided: UndecidedModel,
    /// Most neighbours (movers) given to one decision: the nearest are kept; a cut of one
    /// within the interaction range is reported (`AgentDecision::capped`). Of the movers
    /// the proof does not cover, only those a decision reads are kept
    /// (`SwarmConfig::movers_read`).
    pub max_neighbours: usize,
    /// Movers this close (m) are seen even beyond the interaction range: ORCA and the choice
    /// among proved-free commands look further ahead than the proof needs.
    pub sensing_range: f64,
}

impl Default for SwarmConfig {
    fn default() -> Self {
        let core = Config::default();
        Self {
            dt: core.dt,
            horizon: core.horizon,
            margin: core.margin,
            method: MethodKind::Bisect,
            strategy: core.strategy,
            interval: IntervalParams::default(),
            potential: PotentialParams::default(),
            orca: OrcaParams::default(),
            seed: 0,
            max_rounds: 64,
            undecided: UndecidedModel::Yield,
            max_neighbours: 32,
            sensing_range: 15.0,
        }
    }
}

impl SwarmConfig {
    /// How many of the nearest movers a decision reads, interacting or not: ORCA (the method,
    /// or the interval methods' `orca` preference) its nearest `orca.max_neighbours`; the
    /// potential field and the interval methods' look-ahead all `max_neighbours`; nothing
    /// else reads a mover the proof does not cover. (The interval methods' proof reads the
    /// nearest `max_neighbours` interacting ones besides.)
    pub fn movers_read(&self) -> usize {
        let orca = self.max_neighbours.min(self.orca.max_neighbours);
        match self.method {
            MethodKind::Orca => orca,
            MethodKind::PotentialField => self.max_neighbours,
            MethodKind::Straight => 0,
            MethodKind::Seed | MethodKind::Bisect | MethodKind::Paving => match self.interval.preference {
                Preference::Orca => orca,
                Preference::Goal if self.anticipates() => self.max_neighbours,
                Preference::Goal => 0,
            },
        }
    }

    /// Whether the interval methods choose among proved-free commands by a look-ahead of
    /// the movers around (`interval.anticipation`, with the goal preference, goal-directed).
    pub(crate) fn anticipates(&self) -> bool {
        self.interval.anticipation > 0.0
            && self.strategy == Strategy::GoalDirected
            && self.interval.preference == Preference::Goal
    }

    /// The core's configuration of one decision (interval methods; `bisect` for the others).
    pub fn core(&self) -> Config {
        let p = &self.interval;
        let method = match self.method {
            MethodKind::Seed => Method::Seed { steps: p.steps },
            MethodKind::Paving => Method::Paving { eps: p.eps, max_boxes: p.max_boxes },
            _ => Method::Bisect { steps: p.steps },
        };
        Config {
            dt: self.dt,
            horizon: self.horizon,
            continuation: p.continuation,
            margin: self.margin,
            method,
            strategy: self.strategy,
            fallback: p.fallback,
            time: intervade::inclusion::TimeBisection { max_slices: p.time_slices },
            grid: p.grid,
            refine: p.refine,
            execution: p.execution,
        }
    }
}

/// How a cooperative agent models the cooperative neighbours that decide after it in the
/// same step (`docs/swarm.md`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UndecidedModel {
    /// As braking (holding their heading at their least reachable speed): they will decide
    /// knowing this agent's command, so the pair's safety is proved by their decision, and
    /// braking stays free for them. Needs the protocol's rounds.
    Yield,
    /// As random within their limits (the report's scheme): every decision covers every
    /// neighbour on its own.
    Random,
}
