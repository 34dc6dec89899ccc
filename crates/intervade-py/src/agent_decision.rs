//! The swarm's decisions (`intervade_swarm::AgentDecision`) and against what they were proved.

use crate::convert::name_of;
use crate::model::PyCommand;
use intervade_swarm::{Against, AgentDecision};
use pyo3::prelude::*;

/// One secondary a decision was given, and how the proof modelled it: `model` is
/// "shared", "yielding", "undecided", "stale", "committed", "random", "constant_velocity", "waypoints"
/// or "obstacle".
#[pyclass(name = "Against", module = "intervade", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PyAgainst(pub Against);

#[pymethods]
impl PyAgainst {
    /// The neighbour, mover or obstacle.
    #[getter]
    fn id(&self) -> u64 {
        self.0.id
    }
    /// How the proof took it.
    #[getter]
    fn model(&self) -> String {
        name_of(&self.0.model)
    }

    fn __repr__(&self) -> String {
        format!("Against(id={}, model={:?})", self.0.id, name_of(&self.0.model))
    }
}

/// One agent's decision (`intervade_swarm::AgentDecision`).
#[pyclass(name = "AgentDecision", module = "intervade", frozen)]
#[derive(Clone)]
pub struct PyAgentDecision(pub AgentDecision);

#[pymethods]
impl PyAgentDecision {
    /// The agent.
    #[getter]
    fn id(&self) -> u64 {
        self.0.id
    }
    /// The command to apply for the next step.
    #[getter]
    fn command(&self) -> PyCommand {
        PyCommand(self.0.command)
    }
    /// Whether `command` is proved free against every secondary of `against` but those
    /// modelled as "yielding" (whose own decisions cover the pair); never for ORCA, the
    /// potential field or straight.
    #[getter]
    fn proved_free(&self) -> bool {
        self.0.proved_free
    }
    /// Nothing was proved free: the fallback chose.
    #[getter]
    fn fallback(&self) -> bool {
        self.0.fallback
    }
    /// Priority round of the façade in which it decided (1 for a robot deciding alone).
    #[getter]
    fn round(&self) -> usize {
        self.0.round
    }
    /// The secondaries given to the decision, nearest first, then the obstacles.
    #[getter]
    fn against(&self) -> Vec<PyAgainst> {
        self.0.against.iter().copied().map(PyAgainst).collect()
    }
    /// The neighbour list was cut to max_neighbours, dropping a mover within the interaction
    /// range: the proof does not cover that mover.
    #[getter]
    fn capped(&self) -> bool {
        self.0.capped
    }
    /// Inclusion tests run.
    #[getter]
    fn tests(&self) -> usize {
        self.0.tests
    }
    /// Wall time of the decision (µs).
    #[getter]
    fn micros(&self) -> f64 {
        f64::from(self.0.micros)
    }

    /// Whether the proof covers the pair with `other`: it was proved free and `other` was not
    /// taken as yielding (then `other`'s own decision covers the pair).
    fn covers(&self, other: u64) -> bool {
        self.0.covers(other)
    }

    fn __repr__(&self) -> String {
        let d = &self.0;
        format!(
            "AgentDecision(id={}, command={}, proved_free={}, fallback={}, round={}, against={} secondaries)",
            d.id,
            PyCommand(d.command).__repr__(),
            if d.proved_free { "True" } else { "False" },
            if d.fallback { "True" } else { "False" },
            d.round,
            d.against.len()
        )
    }
}
