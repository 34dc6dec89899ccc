//! Plain C structs of the model (docs/design.md §2) and their conversions to the core's types.
//!
//! Conversions copy fields only; the core validates (and the error names the field).

use intervade_core::{Agent, AgentState, Command, CommandBox, ExecutionError, IBox3, Interval, Limits, Sector, Vec3};

/// A point or vector (m, or m/s): x, y horizontal, z up.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_vec3 {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
    /// z (m), up.
    pub z: f64,
}

/// A closed interval `[lo, hi]` (finite, `lo <= hi`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_interval {
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

/// An axis-aligned box of points or vectors: `[x] × [y] × [z]` (sensing uncertainty).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_ibox3 {
    /// x interval.
    pub x: intervade_interval,
    /// y interval.
    pub y: intervade_interval,
    /// z interval.
    pub z: intervade_interval,
}

/// Kinematic limits of a 3D unicycle; rates per second, angles in radians.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_limits {
    /// Least speed (m/s), `>= 0`.
    pub speed_min: f64,
    /// Greatest speed (m/s), `>= speed_min`.
    pub speed_max: f64,
    /// Greatest speed change per second (m/s²).
    pub accel_max: f64,
    /// Greatest yaw rate (rad/s).
    pub yaw_rate_max: f64,
    /// Greatest pitch rate (rad/s); 0 keeps the elevation fixed.
    pub pitch_rate_max: f64,
    /// Greatest |pitch| (rad), at most π/2.
    pub pitch_max: f64,
}

/// A robot's declared execution error (`docs/guarantee.md`, "Execution error"): every bound
/// `>= 0`, all 0 (the default) for exact execution.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_execution_error {
    /// A command reaches the body up to this late (s); until then it keeps its velocity.
    pub delay: f64,
    /// |actual − commanded speed| at every instant (m/s).
    pub speed: f64,
    /// Actual yaw and pitch each within ± this of the commanded ones (rad).
    pub heading: f64,
    /// Tracking tube (m): an extra deviation of length at most `position + position_rate·t`.
    pub position: f64,
    /// Growth of the tracking tube (m/s).
    pub position_rate: f64,
}

/// Position, speed, yaw (from +x toward +y) and pitch (from the xy-plane toward +z).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_agent_state {
    /// Position (m).
    pub position: intervade_vec3,
    /// Speed (m/s), `>= 0`.
    pub speed: f64,
    /// Yaw (rad).
    pub yaw: f64,
    /// Pitch (rad), `|pitch| <= π/2`.
    pub pitch: f64,
}

/// The agent that decides: state, limits and body radius.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_agent {
    /// Current state.
    pub state: intervade_agent_state,
    /// Kinematic limits.
    pub limits: intervade_limits,
    /// Body radius (m), `>= 0`.
    pub radius: f64,
}

/// A command held over one step: speed (m/s), yaw and pitch (rad).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_command {
    /// Speed (m/s).
    pub speed: f64,
    /// Yaw (rad).
    pub yaw: f64,
    /// Pitch (rad).
    pub pitch: f64,
}

/// A box of commands `[speed] × [yaw] × [pitch]` (yaw unwrapped, span at most 2π).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_command_box {
    /// Speeds (m/s).
    pub speed: intervade_interval,
    /// Yaws (rad).
    pub yaw: intervade_interval,
    /// Pitches (rad).
    pub pitch: intervade_interval,
}

/// A spherical sector `{ origin + r·d(yaw, pitch) }`: the seed report's interval in space.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_sector {
    /// Apex (m).
    pub origin: intervade_vec3,
    /// Ranges (m), `>= 0`.
    pub range: intervade_interval,
    /// Yaws (rad).
    pub yaw: intervade_interval,
    /// Pitches (rad).
    pub pitch: intervade_interval,
}

impl From<intervade_vec3> for Vec3 {
    fn from(v: intervade_vec3) -> Self {
        Vec3::new(v.x, v.y, v.z)
    }
}

impl From<Vec3> for intervade_vec3 {
    fn from(v: Vec3) -> Self {
        Self { x: v.x, y: v.y, z: v.z }
    }
}

impl From<intervade_interval> for Interval {
    fn from(i: intervade_interval) -> Self {
        // Unchecked on purpose: the core's validation reports the field.
        Interval::new_unchecked(i.lo, i.hi)
    }
}

impl From<Interval> for intervade_interval {
    fn from(i: Interval) -> Self {
        Self { lo: i.lo, hi: i.hi }
    }
}

impl From<intervade_ibox3> for IBox3 {
    fn from(b: intervade_ibox3) -> Self {
        IBox3::new(b.x.into(), b.y.into(), b.z.into())
    }
}

impl From<intervade_limits> for Limits {
    fn from(l: intervade_limits) -> Self {
        Limits {
            speed_min: l.speed_min,
            speed_max: l.speed_max,
            accel_max: l.accel_max,
            yaw_rate_max: l.yaw_rate_max,
            pitch_rate_max: l.pitch_rate_max,
            pitch_max: l.pitch_max,
        }
    }
}

impl From<intervade_execution_error> for ExecutionError {
    fn from(e: intervade_execution_error) -> Self {
        let intervade_execution_error { delay, speed, heading, position, position_rate } = e;
        ExecutionError { delay, speed, heading, position, position_rate }
    }
}

impl From<ExecutionError> for intervade_execution_error {
    fn from(e: ExecutionError) -> Self {
        let ExecutionError { delay, speed, heading, position, position_rate } = e;
        intervade_execution_error { delay, speed, heading, position, position_rate }
    }
}

impl From<intervade_agent_state> for AgentState {
    fn from(s: intervade_agent_state) -> Self {
        AgentState { position: s.position.into(), speed: s.speed, yaw: s.yaw, pitch: s.pitch }
    }
}

impl From<intervade_agent> for Agent {
    fn from(a: intervade_agent) -> Self {
        Agent { state: a.state.into(), limits: a.limits.into(), radius: a.radius }
    }
}

impl From<intervade_command> for Command {
    fn from(c: intervade_command) -> Self {
        Command::new(c.speed, c.yaw, c.pitch)
    }
}

impl From<Command> for intervade_command {
    fn from(c: Command) -> Self {
        Self { speed: c.speed, yaw: c.yaw, pitch: c.pitch }
    }
}

impl From<intervade_command_box> for CommandBox {
    fn from(b: intervade_command_box) -> Self {
        CommandBox { speed: b.speed.into(), yaw: b.yaw.into(), pitch: b.pitch.into() }
    }
}

impl From<CommandBox> for intervade_command_box {
    fn from(b: CommandBox) -> Self {
        Self { speed: b.speed.into(), yaw: b.yaw.into(), pitch: b.pitch.into() }
    }
}

impl intervade_sector {
    /// The core's validated sector.
    pub(crate) fn to_core(self) -> Result<Sector, intervade_core::Error> {
        Sector::new(self.origin.into(), self.range.into(), self.yaw.into(), self.pitch.into())
    }
}
