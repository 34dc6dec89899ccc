//! # intervade-py
//!
//! The native module `intervade._native` of the Python package `intervade` (source in
//! `python/intervade/`). It holds no logic, in the style of huggingface/tokenizers'
//! bindings: every function converts its Python arguments, calls `intervade` (the core) or
//! `intervade-sim` (the simulator), and converts the result back. Errors of the core and the
//! simulator become `IntervadeError` (a `ValueError` with `field` and `reason`); wrong types
//! become `TypeError` naming the field. The API and the stubs: `docs/python.md`,
//! `python/intervade/_native.pyi`.

mod agent_decision;
mod batch;
mod compare;
mod convert;
mod decide;
mod errors;
mod execution;
mod json;
mod localiser;
mod message;
mod model;
mod mover;
mod robot;
mod secondary;
mod sim;
mod swarm;
mod swarm_config;

use pyo3::prelude::*;

/// Native part of intervade: guaranteed collision avoidance for groups of 3D robots by
/// interval analysis. Import from `intervade`, not from here.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("IntervadeError", py.get_type::<errors::IntervadeError>())?;
    m.add("IntervadeWarning", py.get_type::<errors::IntervadeWarning>())?;
    m.add_class::<model::PyInterval>()?;
    m.add_class::<model::PyInclusion>()?;
    m.add_class::<model::PyLimits>()?;
    m.add_class::<model::PyAgentState>()?;
    m.add_class::<model::PyAgent>()?;
    m.add_class::<model::PyCommand>()?;
    m.add_class::<model::PyCommandBox>()?;
    m.add_class::<model::PySector>()?;
    m.add_class::<model::PySensedState>()?;
    m.add_class::<secondary::PySecondary>()?;
    m.add_class::<decide::PyConfig>()?;
    m.add_class::<decide::PySecondaryResult>()?;
    m.add_class::<decide::PyPavingCounts>()?;
    m.add_class::<decide::PyDecision>()?;
    m.add_function(wrap_pyfunction!(decide::decide, m)?)?;
    m.add_function(wrap_pyfunction!(message::sender_state, m)?)?;
    m.add_function(wrap_pyfunction!(decide::test_sector_sector, m)?)?;
    m.add_function(wrap_pyfunction!(batch::decide_batch, m)?)?;
    m.add_function(wrap_pyfunction!(batch::_batch_rust_seconds, m)?)?;
    m.add_class::<sim::PySimConfig>()?;
    m.add_class::<sim::PyAgentSpec>()?;
    m.add_class::<sim::PySimAgent>()?;
    m.add_class::<sim::PyStepReport>()?;
    m.add_class::<sim::PyMetrics>()?;
    m.add_class::<sim::PySimulation>()?;
    m.add_class::<sim::PyScenario>()?;
    m.add_class::<swarm_config::PySwarmConfig>()?;
    m.add_class::<message::PyMeasured>()?;
    m.add_class::<message::PyMessage>()?;
    m.add_class::<agent_decision::PyAgainst>()?;
    m.add_class::<agent_decision::PyAgentDecision>()?;
    m.add_class::<mover::PyMover>()?;
    m.add_class::<mover::PyObstacle>()?;
    m.add_class::<robot::PyRobot>()?;
    m.add_class::<localiser::PyLocaliser>()?;
    m.add_class::<swarm::PyOutcome>()?;
    m.add_class::<swarm::PySwarm>()?;
    m.add_function(wrap_pyfunction!(compare::compare, m)?)?;
    m.add_function(wrap_pyfunction!(compare::metrics_table, m)?)?;
    Ok(())
}
