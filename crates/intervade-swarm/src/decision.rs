//! What a decision returns: the command, its proof status, and against what it was proved.

use crate::entity::Id;
use intervade::Command;
use serde::{Deserialize, Serialize};

/// How a decision modelled one neighbour (`docs/swarm.md`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Model {
    /// A cooperative neighbour that had decided: its shared command over the step.
    Shared,
    /// A cooperative neighbour of lower priority, not decided yet: taken to brake. Its own
    /// decision, which knows this one's command, covers the pair; this proof does not.
    Yielding,
    /// A cooperative neighbour not decided yet, taken as random within its limits.
    Undecided,
    /// A cooperative neighbour whose last message is late: a random mover from its last
    /// known state, widened by the message's age.
    Stale,
    /// A cooperative neighbour heard on its own clock (the asynchronous protocol,
    /// `docs/decentralised.md`): on the command of its last message while that command holds,
    /// random from there.
    Committed,
    /// A non-cooperative mover, random within its declared limits.
    Random,
    /// A non-cooperative mover at a constant velocity (within a box).
    ConstantVelocity,
    /// A non-cooperative mover on timed waypoints.
    Waypoints,
    /// A static obstacle.
    Obstacle,
}

/// One secondary a decision was given, and how it was modelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Against {
    /// The neighbour, mover or obstacle.
    pub id: Id,
    /// How the proof took it.
    pub model: Model,
}

/// One agent's decision.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AgentDecision {
    /// The agent.
    pub id: Id,
    /// The command to apply for the next step.
    pub command: Command,
    /// Whether `command` is proved free against every secondary of `against` (bisect and
    /// paving; never for ORCA, the potential field or straight) but those modelled as
    /// [`Model::Yielding`], whose own decisions cover the pair.
    pub proved_free: bool,
    /// Nothing was proved free: the fallback chose (an empty free set).
    pub fallback: bool,
    /// Priority round of the façade in which it decided (1 for a robot deciding alone).
    pub round: usize,
    /// The secondaries given to the decision, nearest first, then the obstacles.
    pub against: Vec<Against>,
    /// The neighbour list was cut to `max_neighbours`, dropping a mover within the
    /// interaction range: the proof does not cover that mover.
    pub capped: bool,
    /// Inclusion tests run.
    pub tests: usize,
    /// Wall time of the decision (µs): the method's work on the robot's neighbourhood (the
    /// façade's broad phase, shared by all, is in [`crate::PhaseCpu`]; the per-robot
    /// decision counts its checks and neighbourhood too).
    pub micros: f32,
}

impl AgentDecision {
    /// Whether the proof covers the pair with `other`: it was proved free and `other` was not
    /// taken as yielding (then `other`'s own decision covers the pair).
    pub fn covers(&self, other: Id) -> bool {
        self.proved_free && !self.against.iter().any(|a| a.id == other && a.model == Model::Yielding)
    }
}
