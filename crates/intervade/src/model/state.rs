//! The state of one agent and the primary agent as the decision sees it (docs/design.md §2).

use super::{CommandBox, Limits, Vec3};
use crate::error::{finite, non_negative, yaw, Error};
use crate::real::{Real, FRAC_PI_2};

/// Position, speed, yaw and pitch.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AgentState {
    /// Position (m).
    pub position: Vec3,
    /// Speed (m/s), `>= 0`.
    pub speed: Real,
    /// Yaw (rad) from +x toward +y, unwrapped, `|yaw| <= MAX_YAW` (2^20).
    pub yaw: Real,
    /// Pitch (rad) from the xy-plane toward +z, `|pitch| <= π/2`.
    pub pitch: Real,
}

impl AgentState {
    /// A validated state.
    pub fn new(position: Vec3, speed: Real, yaw: Real, pitch: Real) -> Result<Self, Error> {
        let s = Self { position, speed, yaw, pitch };
        s.validate()?;
        Ok(s)
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), Error> {
        if !self.position.is_finite() {
            return Err(Error::new("state.position", "must be finite (not NaN or infinite)"));
        }
        non_negative("state.speed", self.speed)?;
        yaw("state.yaw", self.yaw)?;
        if finite("state.pitch", self.pitch)?.abs() > FRAC_PI_2 {
            return Err(Error::new("state.pitch", "must be within [-pi/2, pi/2]"));
        }
        Ok(())
    }
}

/// The agent that decides: its state, limits and body radius.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Agent {
    /// Current state.
    pub state: AgentState,
    /// Kinematic limits.
    pub limits: Limits,
    /// Body radius `rho` (m), `>= 0`.
    pub radius: Real,
}

impl Agent {
    /// A validated agent.
    pub fn new(state: AgentState, limits: Limits, radius: Real) -> Result<Self, Error> {
        let a = Self { state, limits, radius };
        a.validate()?;
        Ok(a)
    }

    /// Checks state, limits and radius.
    pub fn validate(&self) -> Result<(), Error> {
        self.state.validate()?;
        self.limits.validate()?;
        non_negative("agent.radius", self.radius)?;
        Ok(())
    }

    /// The admissible command box `U` over one step `dt` (docs/design.md §2).
    pub fn admissible(&self, dt: Real) -> Result<CommandBox, Error> {
        CommandBox::admissible(&self.state, &self.limits, dt)
    }
}
