//! What a decision loop needs around `intervade_decide`: the admissible box, the preferred
//! command toward a goal, and the velocity of a command (to move the agent).

use crate::error::{intervade_error, Failure};
use crate::model::{intervade_agent, intervade_command, intervade_command_box, intervade_vec3};
use crate::status::intervade_status;
use intervade_core::{Agent, Command, Vec3};

/// The admissible command box `U` of `agent` over one step `dt` (docs/design.md §2):
/// `[s ± a_max dt] ∩ [s_min, s_max] × [yaw ± w_yaw dt] × [pitch ± w_pitch dt] ∩ [±pitch_max]`.
#[no_mangle]
pub extern "C" fn intervade_admissible(
    agent: *const intervade_agent,
    dt: f64,
    out: *mut intervade_command_box,
    error: *mut intervade_error,
) -> intervade_status {
    crate::guard::guard(error, || {
        let agent: Agent = crate::ptr::read(agent, "agent")?.into();
        agent.validate().map_err(Failure::agent)?;
        crate::ptr::check_out(out, "out")?;
        let u = agent.admissible(dt).map_err(|e| Failure::core("", e))?;
        crate::ptr::write(out, "out", u.into())
    })
}

/// The command that goes from `from` straight to `goal` at up to `speed_max`, arriving
/// (not overshooting) within one step `dt`: the usual preferred command.
#[no_mangle]
pub extern "C" fn intervade_command_toward(
    from: intervade_vec3,
    goal: intervade_vec3,
    speed_max: f64,
    dt: f64,
    out: *mut intervade_command,
    error: *mut intervade_error,
) -> intervade_status {
    crate::guard::guard(error, || {
        let from = Vec3::checked("from", from.x, from.y, from.z).map_err(|e| Failure::core("", e))?;
        let goal = Vec3::checked("goal", goal.x, goal.y, goal.z).map_err(|e| Failure::core("", e))?;
        if !(speed_max.is_finite() && speed_max >= 0.0) {
            return Err(Failure::invalid("speed_max", "must be finite and non-negative"));
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(Failure::invalid("dt", "must be finite and positive"));
        }
        crate::ptr::write(out, "out", Command::toward(from, goal, speed_max, dt).into())
    })
}

/// The velocity `speed · d(yaw, pitch)` of a command (m/s): the agent moves by
/// `velocity · dt` over a step.
#[no_mangle]
pub extern "C" fn intervade_command_velocity(
    command: *const intervade_command,
    out: *mut intervade_vec3,
    error: *mut intervade_error,
) -> intervade_status {
    crate::guard::guard(error, || {
        let c = crate::ptr::read(command, "command")?;
        let c = Command::checked(c.speed, c.yaw, c.pitch).map_err(|e| Failure::core("", e))?;
        crate::ptr::write(out, "out", c.velocity().into())
    })
}
