//! The primary agent and commands as written to the core's [`Agent`] and [`Command`].

use super::checks::{angle, core_error, join, non_negative, pitch, yaw};
use super::limits_build::build_limits;
use super::schema::{CommandInput, PrimaryInput};
use crate::cli_error::CliResult;
use crate::input::Scalar;
use intervade::{Agent, AgentState, Command, Vec3};

/// Builds and checks the primary at `path` (`primary`).
pub fn build_primary(path: &str, p: &PrimaryInput) -> CliResult<Agent> {
    let speed = non_negative(&join(path, "speed"), p.speed)?;
    let yaw = exact(yaw(path, p.yaw, p.yaw_deg)?);
    let pitch_value =
        exact(Some(pitch(&join(path, "pitch"), angle(path, "pitch", p.pitch, p.pitch_deg)?.unwrap_or(0.0.into()))?));
    let radius = non_negative(&join(path, "radius"), p.radius)?;
    let limits = build_limits(&join(path, "limits"), &p.limits)?;
    let position = Vec3::new(p.position[0], p.position[1], p.position[2]);
    let state = AgentState { position, speed, yaw, pitch: pitch_value };
    let agent = Agent { state, limits, radius };
    agent.validate().map_err(|e| core_error(path, e))?;
    // The admissible box needs the state within one step of the limits; checked with the
    // decision's dt by the caller.
    Ok(agent)
}

/// Builds and checks a command at `path`.
pub fn build_command(path: &str, c: &CommandInput) -> CliResult<Command> {
    let speed = non_negative(&join(path, "speed"), c.speed)?;
    let yaw = exact(yaw(path, c.yaw, c.yaw_deg)?);
    let pitch_value =
        exact(Some(pitch(&join(path, "pitch"), angle(path, "pitch", c.pitch, c.pitch_deg)?.unwrap_or(0.0.into()))?));
    Command::checked(speed, yaw, pitch_value).map_err(|e| core_error(path, e))
}

fn exact(s: Option<Scalar>) -> f64 {
    s.and_then(Scalar::exact).unwrap_or(0.0)
}
