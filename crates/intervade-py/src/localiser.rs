//! `intervade_swarm::Localiser`: a robot's own position estimate from step to step, its
//! measurement intersected with where its last estimate and executed command put it.

use crate::message::PyMeasured;
use crate::model::PyCommand;
use crate::swarm_config::{swarm_err, PySwarmConfig};
use intervade_swarm::Localiser;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Set-membership localisation (docs/guarantee.md, "Localisation") for a robot that holds each
/// command `dt` seconds and executes it within `execution` (a dict of `delay`, `speed`,
/// `heading`, `position`, `position_rate`, each absent key 0; None: exact). `localise(m)`
/// returns the estimate at `m.time`; `executes(c)` records the command it then runs.
#[pyclass(name = "Localiser", module = "intervade")]
pub struct PyLocaliser(Localiser);

#[pymethods]
impl PyLocaliser {
    #[new]
    #[pyo3(signature = (dt, execution=None))]
    fn new(dt: f64, execution: Option<Bound<'_, PyDict>>) -> PyResult<Self> {
        let e = crate::execution::from_dict("execution", execution.as_ref())?;
        Ok(Self(Localiser::new(dt, e).map_err(swarm_err)?))
    }

    /// A localiser for a robot with these settings (their `dt` and declared execution error).
    #[staticmethod]
    fn of(config: &PySwarmConfig) -> PyResult<Self> {
        Ok(Self(Localiser::of(&config.0).map_err(swarm_err)?))
    }

    /// The estimate at the time of `measured`: its position box intersected with the
    /// prediction of the last estimate under the executed command (when that covers the
    /// time since, at most `dt`, and the two meet); `measured` itself otherwise.
    fn localise(&mut self, measured: &PyMeasured) -> PyResult<PyMeasured> {
        self.0.localise(measured.0).map(PyMeasured).map_err(swarm_err)
    }

    /// Records that from the last estimate on the robot executes `command` for one step.
    fn executes(&mut self, command: &PyCommand) -> PyResult<()> {
        self.0.executes(command.0).map_err(swarm_err)
    }
}
