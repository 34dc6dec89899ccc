//! The JSON problem format of `intervade free` (documented in docs/cli.md).
//!
//! Every struct denies unknown fields and is read from an object only (never from an array,
//! by field order: `objects_only!`); angles are radians unless the field name ends in
//! `_deg`; positions and velocities of secondaries may be intervals per axis.

use super::secondary_schema::SecondaryInput;
use crate::input::objects_only;
use intervade::{Continuation, ExecutionError, Fallback, Strategy};
use serde::{Deserialize, Serialize};

// A sequence where one of these is expected is an error, not fields by order.
objects_only!(
    ProblemInput: "an object (the problem: primary, goal or preferred, secondaries, config)",
    PrimaryInput: "an object (the primary: position, speed, yaw, pitch, radius, limits)",
    LimitsInput: "an object (limits: speed_min, speed_max, accel_max, yaw_rate_max, ...)",
    CommandInput: "an object (a command: speed, yaw, pitch)",
    ConfigInput: "an object (settings: dt, horizon, method, ...)",
    MethodInput: "an object (a method: kind, steps, eps, max_boxes)",
);

/// One decision problem: the primary, what it wants, who is around, and the settings.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct ProblemInput {
    /// The agent that decides.
    pub primary: PrimaryInput,
    /// The command it would take with nobody around (or give `goal`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preferred: Option<CommandInput>,
    /// A goal point: the preferred command heads there at up to `speed_max`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal: Option<[f64; 3]>,
    /// Obstacles and other agents.
    #[serde(default)]
    pub secondaries: Vec<SecondaryInput>,
    /// Step, horizon, continuation, margin, method, strategy, fallback, refinement.
    #[serde(default)]
    pub config: ConfigInput,
}

/// The primary agent: state, body radius, limits.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct PrimaryInput {
    /// Position (m).
    pub position: [f64; 3],
    /// Speed (m/s).
    pub speed: f64,
    /// Yaw (rad); or `yaw_deg`. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw: Option<f64>,
    /// Yaw (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_deg: Option<f64>,
    /// Pitch (rad); or `pitch_deg`. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch: Option<f64>,
    /// Pitch (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch_deg: Option<f64>,
    /// Body radius (m).
    pub radius: f64,
    /// Kinematic limits.
    pub limits: LimitsInput,
}

/// Kinematic limits (rates per second).
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct LimitsInput {
    /// Least speed (m/s). Default 0.
    #[serde(default)]
    pub speed_min: f64,
    /// Greatest speed (m/s).
    pub speed_max: f64,
    /// Greatest speed change (m/s²).
    pub accel_max: f64,
    /// Greatest yaw rate (rad/s); or `yaw_rate_max_deg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_rate_max: Option<f64>,
    /// Greatest yaw rate (deg/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_rate_max_deg: Option<f64>,
    /// Greatest pitch rate (rad/s); or `pitch_rate_max_deg`. Default 0 (fixed elevation).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch_rate_max: Option<f64>,
    /// Greatest pitch rate (deg/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch_rate_max_deg: Option<f64>,
    /// Greatest |pitch| (rad); or `pitch_max_deg`. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch_max: Option<f64>,
    /// Greatest |pitch| (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch_max_deg: Option<f64>,
}

/// A command `(speed, yaw, pitch)`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct CommandInput {
    /// Speed (m/s).
    pub speed: f64,
    /// Yaw (rad); or `yaw_deg`. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw: Option<f64>,
    /// Yaw (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_deg: Option<f64>,
    /// Pitch (rad); or `pitch_deg`. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch: Option<f64>,
    /// Pitch (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch_deg: Option<f64>,
}

/// Settings of the decision.
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct ConfigInput {
    /// Step (s). Default 0.125.
    pub dt: f64,
    /// Look-ahead (s), at least `dt`. Default: `dt`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub horizon: Option<f64>,
    /// What the primary does over `[dt, horizon]`: `hold` its command or `brake`. Default `hold`.
    #[serde(deserialize_with = "by_name")]
    pub continuation: Continuation,
    /// Extra distance added to the sum of radii (m). Default 0.
    pub margin: f64,
    /// Collision-set method. Default: the core's, bisect with `Method::DEFAULT_STEPS` (8 per dimension).
    pub method: MethodInput,
    /// Choice among proved-free commands. Default `goal_directed`.
    pub strategy: Strategy,
    /// Choice when none is proved free. Default `max_clearance`.
    pub fallback: Fallback,
    /// Time slices per inclusion test, 1..=`MAX_SLICES` (32). Default: the core's (16).
    pub time_slices: usize,
    /// Candidates per dimension of the grid over U (seed, bisect), 1..=16. Default 5.
    pub grid: usize,
    /// Bisect: test a candidate inside collision boxes on its own against those secondaries.
    /// Default true.
    pub refine: bool,
    /// The primary's declared execution error (`{"delay", "speed", "heading", "position",
    /// "position_rate"}`, each default 0): proofs hold for every execution within it.
    #[serde(skip_serializing_if = "ExecutionError::is_zero")]
    pub execution: ExecutionError,
}

/// A unit enum from its name. serde_json reports any non-string where an enum is expected as
/// a syntax error, which loses the field path; read a string first, so that a wrong type is
/// an `invalid type` error at the field and an unknown name an `unknown variant` one.
fn by_name<'de, D, T>(d: D) -> Result<T, D::Error>
where
    D: serde::Deserializer<'de>,
    T: serde::de::DeserializeOwned,
{
    let name = String::deserialize(d)?;
    serde_json::from_value(serde_json::Value::String(name)).map_err(serde::de::Error::custom)
}

impl Default for ConfigInput {
    fn default() -> Self {
        let c = intervade::Config::default();
        Self {
            dt: c.dt,
            horizon: None,
            continuation: c.continuation,
            margin: c.margin,
            method: MethodInput::default(),
            strategy: c.strategy,
            fallback: c.fallback,
            time_slices: c.time.max_slices,
            grid: c.grid,
            refine: c.refine,
            execution: c.execution,
        }
    }
}

/// `{"kind": "seed" | "bisect" | "paving", ...}`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct MethodInput {
    /// Which method.
    pub kind: MethodKind,
    /// Seed, bisect: bisections per dimension (speed, yaw, pitch), each <= 64. Default
    /// `Method::DEFAULT_STEPS` ([8, 8, 8]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<[usize; 3]>,
    /// Paving: smallest box width relative to U's. Default `Method::DEFAULT_EPS` (0.05).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub eps: Option<f64>,
    /// Paving: most boxes tested. Default `Method::DEFAULT_MAX_BOXES` (256).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_boxes: Option<usize>,
}

impl Default for MethodInput {
    fn default() -> Self {
        Self { kind: MethodKind::Bisect, steps: None, eps: None, max_boxes: None }
    }
}

/// The three collision-set methods (docs/design.md §5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MethodKind {
    /// Algorithm 1 of the report, as written.
    Seed,
    /// Sound per-dimension bisection.
    Bisect,
    /// SIVIA paving.
    Paving,
}
