//! Inclusion tests: the seed report's geometric sector test (Table 1) and the sound
//! interval test of a command box against one secondary.

use crate::config::intervade_config;
use crate::error::{intervade_error, Failure};
use crate::model::{intervade_agent, intervade_command_box, intervade_sector};
use crate::secondary::intervade_secondary;
use crate::status::intervade_status;
use core::ffi::c_char;
use intervade_core::decide::{primary_motion, primary_reach};
use intervade_core::inclusion::{test_motion_secondary, test_sector_sector};
use intervade_core::{Agent, CommandBox, Inclusion};

/// Three-valued result of an inclusion test (docs/design.md §3), numbered as the report writes it.
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_inclusion {
    /// `0`: complete overlap (geometric) or every command of the box collides (interval).
    INTERVADE_INCLUSION_COLLIDING = 0,
    /// `1`: no command of the box can collide (a proof under the model).
    INTERVADE_INCLUSION_FREE = 1,
    /// `[0,1]`: undecided / partial overlap.
    INTERVADE_INCLUSION_UNDECIDED = 2,
}

pub(crate) fn inclusion_code(i: Inclusion) -> intervade_inclusion {
    match i {
        Inclusion::Free => intervade_inclusion::INTERVADE_INCLUSION_FREE,
        Inclusion::Undecided => intervade_inclusion::INTERVADE_INCLUSION_UNDECIDED,
        Inclusion::Colliding => intervade_inclusion::INTERVADE_INCLUSION_COLLIDING,
    }
}

/// The report's notation of an inclusion value: `"1"`, `"[0,1]"` or `"0"`; `"?"` for a
/// value that is none of them. Static, NUL-terminated, never NULL.
#[no_mangle]
pub extern "C" fn intervade_inclusion_name(value: i32) -> *const c_char {
    let name = match value {
        0 => c"0",
        1 => c"1",
        2 => c"[0,1]",
        _ => c"?",
    };
    name.as_ptr()
}

/// The seed report's geometric test of two sectors (Table 1): `1` disjoint, `[0,1]` partial
/// overlap, `0` one inside the other. Only for coplanar sectors (both pitches 0, same
/// origin height): anything else is `INTERVADE_STATUS_INVALID_ARGUMENT` on `*.pitch`.
/// Plain floating point, end positions only: not a proof (use `intervade_test_box_secondary`).
#[no_mangle]
pub extern "C" fn intervade_test_sector_sector(
    primary: *const intervade_sector,
    secondary: *const intervade_sector,
    out: *mut intervade_inclusion,
    error: *mut intervade_error,
) -> intervade_status {
    crate::guard::guard(error, || {
        // The core names the fields `sector.range`, ...: here `primary.range`, ...
        let p = crate::ptr::read(primary, "primary")?
            .to_core()
            .map_err(|e| Failure::core("primary", e).without("sector."))?;
        let s = crate::ptr::read(secondary, "secondary")?
            .to_core()
            .map_err(|e| Failure::core("secondary", e).without("sector."))?;
        crate::ptr::check_out(out, "out")?;
        let r = test_sector_sector(&p, &s).map_err(|e| Failure::core("", e))?;
        crate::ptr::write(out, "out", inclusion_code(r))
    })
}

/// The sound interval test (docs/design.md §3) of the commands `box` of `agent` against one
/// secondary over `[0, config.horizon]`, with `config.margin`, `config.max_slices` and
/// `config.continuation` (the agent holds the command, or brakes after `config.dt`, as in
/// `intervade_decide`): `INTERVADE_INCLUSION_FREE` is a proof that no command of the box
/// comes closer than the sum of radii plus margin. A degenerate box tests one command. No broad phase: the test
/// always runs. Uses no workspace.
#[no_mangle]
pub extern "C" fn intervade_test_box_secondary(
    agent: *const intervade_agent,
    commands: *const intervade_command_box,
    secondary: *const intervade_secondary,
    config: *const intervade_config,
    out: *mut intervade_inclusion,
    error: *mut intervade_error,
) -> intervade_status {
    crate::guard::guard(error, || {
        let agent: Agent = crate::ptr::read(agent, "agent")?.into();
        agent.validate().map_err(Failure::agent)?;
        let b = crate::ptr::read(commands, "commands")?;
        // The core names the fields `command_box.speed`, ...: here `commands.speed`, ...
        let b = CommandBox::new(b.speed.into(), b.yaw.into(), b.pitch.into())
            .map_err(|e| Failure::core("commands", e).without("command_box."))?;
        let description = crate::ptr::read(secondary, "secondary")?;
        let s = description.as_core(0).map_err(|f| Failure { prefix: "secondary", index: None, ..f })?;
        let config = crate::ptr::read(config, "config")?.to_core()?;
        crate::ptr::check_out(out, "out")?;
        let prepared = s.prepare(config.horizon).map_err(|e| Failure::core("secondary", e))?;
        // The core's contact distance, as its decision uses it (execution error included):
        // never underestimated.
        let reach = primary_reach(&agent, &b, &config, prepared.radius);
        let motion = primary_motion(&agent, &b, &config);
        let r = test_motion_secondary(&motion, &prepared, reach, config.horizon, config.time);
        crate::ptr::write(out, "out", inclusion_code(r))
    })
}
