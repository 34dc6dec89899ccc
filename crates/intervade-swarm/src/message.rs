//! The message of the protocol: what a neighbour needs to know of a cooperative agent
//! (`docs/swarm.md`). A robot sends one when its state is known (no command yet) and one
//! once it has decided (with the command it took, held from `state.time` for one step).

use crate::entity::Id;
use crate::measured::Measured;
use intervade::{Command, Continuation, ExecutionError, Limits};
use serde::{Deserialize, Serialize};

/// One robot's message to its neighbours.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Message {
    /// The sender.
    pub id: Id,
    /// Its priority for the decision at `state.time` (greater decides first; ties: lower id).
    pub priority: u64,
    /// Its body radius (m).
    pub radius: f64,
    /// Its declared limits.
    pub limits: Limits,
    /// Its state, measured at `state.time`: the message's time stamp.
    pub state: Measured,
    /// The command it took at `state.time`, held for one step; `None` before it decided.
    pub command: Option<Command>,
    /// What it does after that step (`Brake`: the protocol's braking contingency).
    pub continuation: Continuation,
    /// Its declared execution error: its body may deviate this far from its command
    /// (absent in older messages: zero; left out when zero, so exact senders' messages keep
    /// their form).
    #[serde(default, skip_serializing_if = "ExecutionError::is_zero")]
    pub execution: ExecutionError,
}

impl Message {
    /// The time stamp.
    pub fn stamp(&self) -> f64 {
        self.state.time
    }

    /// Whether it was sent for a decision at `now`.
    pub fn is_fresh(&self, now: f64) -> bool {
        self.state.is_fresh(now)
    }

    /// Whether its sender decides before an agent of `priority` and `id` (same order on
    /// both sides: both compare the same two numbers).
    pub fn outranks(&self, priority: u64, id: Id) -> bool {
        (self.priority, core::cmp::Reverse(self.id)) > (priority, core::cmp::Reverse(id))
    }

    /// Checks every field (`field` names it in errors).
    pub fn validate(&self, field: &str) -> Result<(), crate::SwarmError> {
        crate::config_check::body(field, self.radius, Some(&self.limits))?;
        self.state.validate("state").map_err(|e| e.under(field))?;
        crate::config_check::execution(&self.execution).map_err(|e| e.under(field))?;
        if let Some(c) = self.command {
            Command::checked(c.speed, c.yaw, c.pitch)
                .map_err(|e| crate::SwarmError::new("command", e.reason).under(field))?;
        }
        Ok(())
    }
}
