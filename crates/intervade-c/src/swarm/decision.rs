//! What a swarm or robot decision returns (`AgentDecision`), as plain C structs; its list of
//! secondaries (`against`) is read entry by entry from the handle that decided.

use super::error::Fail;
use crate::model::intervade_command;
use crate::status::intervade_status;
use intervade_swarm::{AgentDecision, Model};

/// How a decision modelled one neighbour, mover or obstacle (`Model`).
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_model {
    /// A cooperative neighbour that had decided: its shared command over the step.
    INTERVADE_MODEL_SHARED = 0,
    /// A cooperative neighbour of lower priority, not decided yet, taken to brake: its own
    /// decision, which knows this one's command, covers the pair; this proof does not.
    INTERVADE_MODEL_YIELDING = 1,
    /// A cooperative neighbour not decided yet, taken as random within its limits.
    INTERVADE_MODEL_UNDECIDED = 2,
    /// A cooperative neighbour whose last message is late: random from its last known
    /// state, widened by the message's age.
    INTERVADE_MODEL_STALE = 3,
    /// A non-cooperative mover, random within its declared limits.
    INTERVADE_MODEL_RANDOM = 4,
    /// A non-cooperative mover at a constant velocity (within a box).
    INTERVADE_MODEL_CONSTANT_VELOCITY = 5,
    /// A non-cooperative mover on timed waypoints.
    INTERVADE_MODEL_WAYPOINTS = 6,
    /// A static obstacle.
    INTERVADE_MODEL_OBSTACLE = 7,
    /// A cooperative neighbour heard on its own clock (the asynchronous protocol): on the
    /// command of its last message while that command holds, random from there.
    INTERVADE_MODEL_COMMITTED = 8,
}

/// One agent's decision (`AgentDecision`). Its secondaries are read with
/// `intervade_swarm_decision_against` / `intervade_robot_decision_against`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_agent_decision {
    /// The agent's id.
    pub id: u64,
    /// The command to apply for the next step.
    pub command: intervade_command,
    /// Whether `command` is proved free against every secondary of the decision but those
    /// modelled as `INTERVADE_MODEL_YIELDING` (whose own decisions cover the pair). Never
    /// for ORCA, the potential field or straight.
    pub proved_free: bool,
    /// Nothing was proved free: the fallback chose.
    pub fallback: bool,
    /// Priority round of the swarm in which it decided (1 for a robot deciding alone).
    pub round: usize,
    /// The neighbour list was cut to `max_neighbours`, dropping a mover within the
    /// interaction range: the proof does not cover that mover.
    pub capped: bool,
    /// Inclusion tests run.
    pub tests: usize,
    /// Number of secondaries given to the decision (nearest first, then the obstacles).
    pub against_count: usize,
    /// Wall time of the decision (µs).
    pub micros: f64,
}

/// The C code of a model.
pub(crate) fn model_code(m: Model) -> intervade_model {
    use intervade_model::*;
    match m {
        Model::Shared => INTERVADE_MODEL_SHARED,
        Model::Yielding => INTERVADE_MODEL_YIELDING,
        Model::Undecided => INTERVADE_MODEL_UNDECIDED,
        Model::Stale => INTERVADE_MODEL_STALE,
        Model::Random => INTERVADE_MODEL_RANDOM,
        Model::ConstantVelocity => INTERVADE_MODEL_CONSTANT_VELOCITY,
        Model::Waypoints => INTERVADE_MODEL_WAYPOINTS,
        Model::Obstacle => INTERVADE_MODEL_OBSTACLE,
        Model::Committed => INTERVADE_MODEL_COMMITTED,
    }
}

impl intervade_agent_decision {
    /// The C form of a decision.
    pub(crate) fn from_rust(d: &AgentDecision) -> Self {
        let AgentDecision { id, command, proved_free, fallback, round, ref against, capped, tests, micros } = *d;
        Self {
            id,
            command: command.into(),
            proved_free,
            fallback,
            round,
            capped,
            tests,
            against_count: against.len(),
            micros: f64::from(micros),
        }
    }
}

/// Entry `k` of `d.against` as (id, model code); `field` names `k` in the error.
pub(crate) fn against(d: &AgentDecision, k: usize, field: &str) -> Result<(u64, i32), Fail> {
    let a = d.against.get(k).ok_or_else(|| {
        Fail::new(
            intervade_status::INTERVADE_STATUS_OUT_OF_RANGE,
            field,
            format!("is past the decision's {} secondaries (against_count)", d.against.len()),
        )
    })?;
    Ok((a.id, model_code(a.model) as i32))
}
