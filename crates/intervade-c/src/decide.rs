//! `intervade_decide`: one primary, its secondaries, a config → one command (docs/design.md §5).

use crate::config::intervade_config;
use crate::decision::intervade_decision;
use crate::error::{intervade_error, Failure};
use crate::model::{intervade_agent, intervade_command};
use crate::secondary::intervade_secondary;
use crate::status::intervade_status;
use crate::workspace::{intervade_workspace, Workspace};
use core::ffi::c_void;
use intervade_core::{Agent, Command, Method};

/// A user-defined strategy: the cost of a candidate command (lower is better), given the
/// `user_data` passed to `intervade_decide_with_cost`. Called only for proved-free
/// candidates, on the calling thread, during the call. It must return (no longjmp, no
/// C++ exception through it) and must not write the inputs of the call in progress
/// (waypoint arrays are read in place). It may call the library, on other workspaces: a call
/// on the workspace of the call in progress fails with `INTERVADE_STATUS_BUSY`.
pub type intervade_cost_fn =
    Option<unsafe extern "C" fn(command: *const intervade_command, user_data: *mut c_void) -> f64>;

/// Chooses the next command of `agent` among its `secondaries_len` secondaries by
/// `config->strategy`; writes it and how it was chosen into `*decision`.
///
/// `preferred` is the command the agent would take with nobody around (e.g. from
/// `intervade_command_toward`). `workspace` must hold `secondaries_len` secondaries (and,
/// for the paving method, at least one box); afterwards it holds the per-secondary results
/// (`intervade_workspace_result`) and the paving's free boxes (`intervade_workspace_free_box`).
/// The workspace is held for the whole call: another call on it meanwhile (from a cost
/// callback or another thread) fails with `INTERVADE_STATUS_BUSY`. Waypoint arrays are read
/// during the call only. Nothing is allocated.
#[no_mangle]
pub extern "C" fn intervade_decide(
    agent: *const intervade_agent,
    preferred: *const intervade_command,
    secondaries: *const intervade_secondary,
    secondaries_len: usize,
    config: *const intervade_config,
    workspace: *mut intervade_workspace,
    decision: *mut intervade_decision,
    error: *mut intervade_error,
) -> intervade_status {
    crate::guard::guard(error, || {
        run(agent, preferred, secondaries, secondaries_len, config, workspace, decision, None)
    })
}

/// As `intervade_decide`, with the user-defined cost `cost` (called with `user_data`)
/// replacing `config->strategy`. A NULL `cost` is `intervade_decide`.
// `user_data` is never dereferenced here, only handed back to the caller's own `cost`.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
#[no_mangle]
pub extern "C" fn intervade_decide_with_cost(
    agent: *const intervade_agent,
    preferred: *const intervade_command,
    secondaries: *const intervade_secondary,
    secondaries_len: usize,
    config: *const intervade_config,
    workspace: *mut intervade_workspace,
    cost: intervade_cost_fn,
    user_data: *mut c_void,
    decision: *mut intervade_decision,
    error: *mut intervade_error,
) -> intervade_status {
    crate::guard::guard(error, || {
        let cost = cost.map(|f| {
            move |c: &Command| {
                let c: intervade_command = (*c).into();
                // SAFETY: the caller vouches for `f` and `user_data` (API contract); `&c` is
                // a valid pointer for the duration of the call.
                unsafe { f(&c, user_data) }
            }
        });
        let cost = cost.as_ref().map(|f| f as &dyn Fn(&Command) -> f64);
        run(agent, preferred, secondaries, secondaries_len, config, workspace, decision, cost)
    })
}

#[allow(clippy::too_many_arguments)]
fn run(
    agent: *const intervade_agent,
    preferred: *const intervade_command,
    secondaries: *const intervade_secondary,
    secondaries_len: usize,
    config: *const intervade_config,
    workspace: *mut intervade_workspace,
    decision: *mut intervade_decision,
    cost: Option<&dyn Fn(&Command) -> f64>,
) -> Result<(), Failure> {
    let agent: Agent = crate::ptr::read(agent, "agent")?.into();
    let preferred: Command = crate::ptr::read(preferred, "preferred")?.into();
    let config = crate::ptr::read(config, "config")?.to_core()?;
    crate::ptr::check_out(decision, "decision")?;
    // Taken for the whole call (released when `ws` drops): a re-entrant call from `cost`
    // or another thread's call on this workspace is refused with INTERVADE_STATUS_BUSY.
    let mut ws = Workspace::open(workspace, "workspace")?;
    ws.set_last(0, 0);
    // Before the array is touched: its length is within the workspace's capacity (itself
    // at most INTERVADE_MAX_SECONDARIES).
    if secondaries_len > ws.max_secondaries() {
        return Err(Failure::capacity(
            "secondaries_len",
            "is {value}, more secondaries than the workspace's max_secondaries ({bound})",
        )
        .with_numbers(ws.max_secondaries(), secondaries_len));
    }
    let descriptions = crate::ptr::slice(secondaries, secondaries_len, "secondaries")?;
    if matches!(config.method, Method::Paving { .. }) && ws.max_boxes() == 0 {
        return Err(Failure::capacity("workspace", "the paving method needs a workspace with max_boxes >= 1"));
    }
    agent.validate().map_err(Failure::agent)?;
    let (secondaries, buffers) = ws.split(descriptions)?;
    let d = intervade_core::decide_with(&agent, &preferred, secondaries, &config, buffers, cost)
        .map_err(|e| Failure::core("", e))?;
    ws.finish(secondaries_len, d.free_boxes);
    crate::ptr::write(decision, "decision", (&d).into())
}
