//! `intervade_swarm_decide`: every agent's command for the step starting at `now`; then the
//! decisions, read one by one from the handle into the caller's structs.

use super::decision::{against, intervade_agent_decision};
use super::error::{guard, Fail};
use super::facade::{intervade_swarm, with, Facade};
use crate::error::intervade_error;
use crate::status::intervade_status;
use ::intervade_swarm::AgentDecision;

/// Decides every agent's command for the step starting at `now` (s, the swarm's clock),
/// from the states and targets last set. The priority rounds used go to `*rounds_out`
/// (NULL: not reported). The decisions, one per agent by increasing id, stay in the handle
/// until the next call of `intervade_swarm_decide` (a failed call leaves none). The agents
/// decide in parallel on the library's thread pool (rayon's global pool), within the call.
#[no_mangle]
pub extern "C" fn intervade_swarm_decide(
    swarm: *mut intervade_swarm,
    now: f64,
    rounds_out: *mut usize,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        if !rounds_out.is_null() {
            crate::ptr::check_out(rounds_out, "rounds_out")?;
        }
        let rounds = with(swarm, |s| {
            s.decided = false;
            let rounds = s.swarm.decide(now)?.rounds;
            s.decided = true;
            Ok(rounds)
        })?;
        if !rounds_out.is_null() {
            crate::ptr::write(rounds_out, "rounds_out", rounds)?;
        }
        Ok(())
    })
}

/// The decisions of the last successful `intervade_swarm_decide` (none before it or after a
/// failed one).
fn decisions(s: &Facade) -> &[AgentDecision] {
    if s.decided {
        &s.swarm.outcome().decisions
    } else {
        &[]
    }
}

fn decision(s: &Facade, index: usize) -> Result<&AgentDecision, Fail> {
    let all = decisions(s);
    all.get(index).ok_or_else(|| {
        Fail::new(
            intervade_status::INTERVADE_STATUS_OUT_OF_RANGE,
            "index",
            format!("is past the last decision's {} agents (intervade_swarm_decision_count)", all.len()),
        )
    })
}

/// The number of decisions of the last `intervade_swarm_decide` (its number of agents; 0
/// before the first call and after a failed one) into `*count_out`.
#[no_mangle]
pub extern "C" fn intervade_swarm_decision_count(
    swarm: *const intervade_swarm,
    count_out: *mut usize,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        crate::ptr::check_out(count_out, "count_out")?;
        let n = with(swarm, |s| Ok(decisions(s).len()))?;
        Ok(crate::ptr::write(count_out, "count_out", n)?)
    })
}

/// Decision `index` (0-based, by increasing agent id) of the last `intervade_swarm_decide`
/// into `*out`; `INTERVADE_STATUS_OUT_OF_RANGE` past the last one.
#[no_mangle]
pub extern "C" fn intervade_swarm_decision(
    swarm: *const intervade_swarm,
    index: usize,
    out: *mut intervade_agent_decision,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        crate::ptr::check_out(out, "out")?;
        let d = with(swarm, |s| Ok(intervade_agent_decision::from_rust(decision(s, index)?)))?;
        Ok(crate::ptr::write(out, "out", d)?)
    })
}

/// Secondary `k` (0-based, `< against_count`) of decision `index`: the neighbour's, mover's
/// or obstacle's id into `*id_out` and how the proof modelled it (an `intervade_model`
/// value) into `*model_out`. `INTERVADE_STATUS_OUT_OF_RANGE` on `index` or `k` past the end.
#[no_mangle]
pub extern "C" fn intervade_swarm_decision_against(
    swarm: *const intervade_swarm,
    index: usize,
    k: usize,
    id_out: *mut u64,
    model_out: *mut i32,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        crate::ptr::check_out(id_out, "id_out")?;
        crate::ptr::check_out(model_out, "model_out")?;
        let (id, model) = with(swarm, |s| against(decision(s, index)?, k, "k"))?;
        crate::ptr::write(id_out, "id_out", id)?;
        Ok(crate::ptr::write(model_out, "model_out", model)?)
    })
}
