//! The protocol's message (`intervade_swarm::Message`) as a plain C struct: fixed size, no
//! pointer, only doubles and integers, so it can be copied into any middleware's payload as
//! is (same architecture on both sides) or field by field.

use super::config::{continuation, continuation_to_c, flag};
use super::error::Fail;
use super::state::{intervade_measured, limits_to_c};
use crate::model::{intervade_command, intervade_execution_error, intervade_limits};
use intervade_swarm::Message;

/// One robot's message to its neighbours: sent before it decides (`has_command == 0`) and
/// once it has decided (with the command it took at `state.time`, held for one step).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_message {
    /// The sender's id.
    pub id: u64,
    /// Its priority for the decision at `state.time` (greater decides first; ties: lower id).
    pub priority: u64,
    /// Its body radius (m).
    pub radius: f64,
    /// Its declared limits.
    pub limits: intervade_limits,
    /// Its state, measured at `state.time` (the message's time stamp).
    pub state: intervade_measured,
    /// 1 if `command` is set (it has decided), 0 before it decided.
    pub has_command: i32,
    /// The command it took at `state.time`, if `has_command`.
    pub command: intervade_command,
    /// An `intervade_continuation` value: what it does after that step.
    pub continuation: i32,
    /// Its declared execution error (all 0: it executes its commands exactly).
    pub execution: intervade_execution_error,
}

impl intervade_message {
    /// The C form of a message (a missing command is written as zeros).
    pub(crate) fn from_rust(m: &Message) -> Self {
        let Message { id, priority, radius, limits, state, command, continuation, execution } = *m;
        Self {
            id,
            priority,
            radius,
            limits: limits_to_c(&limits),
            state: intervade_measured::from_rust(&state),
            has_command: i32::from(command.is_some()),
            command: command.map(Into::into).unwrap_or_default(),
            continuation: continuation_to_c(continuation),
            execution: execution.into(),
        }
    }

    /// The message, every field checked (errors name `field.<member>`, e.g.
    /// `messages[2].state.time`).
    pub(crate) fn to_rust(self, field: &str) -> Result<Message, Fail> {
        let has_command = flag(&format!("{field}.has_command"), self.has_command)?;
        let m = Message {
            id: self.id,
            priority: self.priority,
            radius: self.radius,
            limits: self.limits.into(),
            state: self.state.to_rust(),
            command: has_command.then(|| self.command.into()),
            continuation: continuation(&format!("{field}.continuation"), self.continuation)?,
            execution: self.execution.into(),
        };
        m.validate(field)?;
        Ok(m)
    }
}
