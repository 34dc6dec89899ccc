//! The swarm façade (`intervade_swarm::Swarm`), in RVO2's shape: add agents (→ id), movers and
//! obstacles, set their measured states and targets, `decide(now)` for everyone; and a
//! NumPy path for big swarms (`set_states`, `Outcome.commands()`).

use crate::agent_decision::PyAgentDecision;
use crate::batch::array2;
use crate::convert::vec3;
use crate::errors::invalid;
use crate::message::{widened, PyMeasured};
use crate::model::PyLimits;
use crate::mover::{constant_velocity_motion, random_motion, waypoint_motion};
use crate::robot::PyRobot;
use crate::swarm_config::{command_arg, config_arg, id_arg, swarm_err, target_arg, PySwarmConfig};
use intervade::secondary::Obstacle as Shape;
use intervade::Vec3;
use intervade_swarm::{Id, Measured, MoverMotion, Outcome, Swarm, Target};
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;

/// One decision step of the swarm: the priority rounds used and one `AgentDecision` per
/// agent, by increasing id. `ids()`, `commands()`, `proved_free()` and `fallback()` give the
/// same as NumPy arrays (row k is `decisions[k]`).
#[pyclass(name = "Outcome", module = "intervade", frozen)]
pub struct PyOutcome(pub Outcome);

#[pymethods]
impl PyOutcome {
    /// Priority rounds used.
    #[getter]
    fn rounds(&self) -> usize {
        self.0.rounds
    }
    /// CPU seconds of each phase (the process's, all threads): a dict with `broad_phase_s`,
    /// `protocol_s` and `decisions_s`.
    #[getter]
    fn cpu(&self) -> std::collections::BTreeMap<&'static str, f64> {
        let c = self.0.cpu;
        [("broad_phase_s", c.broad_phase_s), ("protocol_s", c.protocol_s), ("decisions_s", c.decisions_s)].into()
    }
    /// One decision per agent, by increasing id.
    #[getter]
    fn decisions(&self) -> Vec<PyAgentDecision> {
        self.0.decisions.iter().cloned().map(PyAgentDecision).collect()
    }
    /// The agents' ids as an (N,) uint64 array.
    fn ids<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u64>> {
        self.0.decisions.iter().map(|d| d.id).collect::<Array1<u64>>().into_pyarray(py)
    }
    /// The commands as an (N, 3) float64 array: speed, yaw, pitch.
    fn commands<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let mut a = Array2::<f64>::zeros((self.0.decisions.len(), 3));
        for (mut row, d) in a.outer_iter_mut().zip(&self.0.decisions) {
            (row[0], row[1], row[2]) = (d.command.speed, d.command.yaw, d.command.pitch);
        }
        a.into_pyarray(py)
    }
    /// Whether each command is proved free, an (N,) bool array.
    fn proved_free<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        self.0.decisions.iter().map(|d| d.proved_free).collect::<Array1<bool>>().into_pyarray(py)
    }
    /// Whether each decision used the fallback, an (N,) bool array.
    fn fallback<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        self.0.decisions.iter().map(|d| d.fallback).collect::<Array1<bool>>().into_pyarray(py)
    }

    fn __len__(&self) -> usize {
        self.0.decisions.len()
    }

    fn __repr__(&self) -> String {
        format!("Outcome(rounds={}, decisions={})", self.0.rounds, self.0.decisions.len())
    }
}

/// Ids from an int64 / uint64 array or a sequence of ints.
fn ids_arg(obj: &Bound<'_, PyAny>) -> PyResult<Vec<u64>> {
    if let Ok(a) = obj.cast::<PyArray1<u64>>() {
        return Ok(a.to_vec()?);
    }
    let signed: Vec<i64> = if let Ok(a) = obj.cast::<PyArray1<i64>>() {
        a.to_vec()?
    } else {
        obj.extract().map_err(|_| crate::errors::wrong_type("ids", "a sequence of ints", obj))?
    };
    signed.iter().enumerate().map(|(k, &i)| id_arg(i, &format!("ids[{k}]"))).collect()
}

/// A swarm of cooperative agents, with non-cooperative movers and obstacles (the façade of
/// `intervade_swarm`, in RVO2's shape). Add agents, movers and obstacles (each returns its
/// id, unique across the three and never reused), set the agents' measured states and
/// targets, then `decide(now)` for everyone (the GIL released, in parallel). It does not move
/// anything: the caller moves the robots and sets their new states.
#[pyclass(name = "Swarm", module = "intervade")]
pub struct PySwarm(pub Swarm);

#[pymethods]
impl PySwarm {
    #[new]
    #[pyo3(signature = (config=None))]
    fn new(config: Option<PyRef<'_, PySwarmConfig>>) -> PyResult<Self> {
        Swarm::new(config_arg(config)).map(Self).map_err(swarm_err)
    }

    /// The settings.
    #[getter]
    fn config(&self) -> PySwarmConfig {
        PySwarmConfig(*self.0.config())
    }

    /// Adds a cooperative agent: body radius (m), declared limits, measured state (a
    /// `Measured`) and target (at most one of `goal`, `preferred_velocity`,
    /// `preferred_command`; none: a zero preferred velocity). Returns its id.
    #[pyo3(signature = (radius, limits, state, *, goal=None, preferred_velocity=None, preferred_command=None))]
    fn add_agent(
        &mut self,
        radius: f64,
        limits: PyRef<'_, PyLimits>,
        state: PyRef<'_, PyMeasured>,
        goal: Option<&Bound<'_, PyAny>>,
        preferred_velocity: Option<&Bound<'_, PyAny>>,
        preferred_command: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Id> {
        let target = target_arg(goal, preferred_velocity, preferred_command)?;
        self.0.add_agent(radius, limits.0, state.0, target).map_err(swarm_err)
    }

    /// Adds a non-cooperative mover that may do anything its declared `limits` allow from its
    /// measured `state`. Returns its id.
    fn add_random_mover(
        &mut self,
        radius: f64,
        state: PyRef<'_, PyMeasured>,
        limits: PyRef<'_, PyLimits>,
    ) -> PyResult<Id> {
        self.0.add_mover(radius, random_motion(&state, &limits)).map_err(swarm_err)
    }

    /// Adds a mover at a constant velocity within the box `velocity` (m/s), from the box
    /// `position` measured at `time` (s); each 3 numbers or 3 intervals. Returns its id.
    fn add_constant_velocity_mover(
        &mut self,
        radius: f64,
        time: f64,
        position: &Bound<'_, PyAny>,
        velocity: &Bound<'_, PyAny>,
    ) -> PyResult<Id> {
        self.0.add_mover(radius, constant_velocity_motion(time, position, velocity)?).map_err(swarm_err)
    }

    /// Adds a mover along timed waypoints `[(t, (x, y, z)), ...]` (absolute times, s),
    /// followed within `tolerance` (m). Returns its id.
    #[pyo3(signature = (radius, points, tolerance=0.0))]
    fn add_waypoint_mover(&mut self, radius: f64, points: &Bound<'_, PyAny>, tolerance: f64) -> PyResult<Id> {
        self.0.add_mover(radius, waypoint_motion(points, tolerance)?).map_err(swarm_err)
    }

    /// Adds a static sphere: centre (x, y, z) and radius (m). Returns its id.
    fn add_sphere(&mut self, center: &Bound<'_, PyAny>, radius: f64) -> PyResult<Id> {
        let shape = Shape::Point(vec3(center, "center")?);
        self.0.add_obstacle(shape, radius).map_err(swarm_err)
    }

    /// Adds a static axis-aligned box between corners `min` and `max`. Returns its id.
    fn add_box(&mut self, min: &Bound<'_, PyAny>, max: &Bound<'_, PyAny>) -> PyResult<Id> {
        let shape = Shape::Aabb { min: vec3(min, "min")?, max: vec3(max, "max")? };
        self.0.add_obstacle(shape, 0.0).map_err(swarm_err)
    }

    /// Removes an agent, mover or obstacle (its id is not reused).
    fn remove(&mut self, id: i64) -> PyResult<()> {
        self.0.remove(id_arg(id, "id")?).map_err(swarm_err)
    }

    /// Sets an agent's measured state (a `Measured`).
    fn set_state(&mut self, id: i64, state: PyRef<'_, PyMeasured>) -> PyResult<()> {
        self.0.set_state(id_arg(id, "id")?, state.0).map_err(swarm_err)
    }

    /// Sets many agents' states at once: `ids` (N,) and `states` (N, 6) x, y, z, speed, yaw,
    /// pitch (float64, or anything NumPy converts), measured at `time`; each true position is
    /// within `position_bound` (m, per axis) of its row (the box is rounded outward), speed,
    /// yaw and pitch exact. Every row is checked before any is set.
    #[pyo3(signature = (ids, states, time, position_bound=0.0))]
    fn set_states(
        &mut self,
        ids: &Bound<'_, PyAny>,
        states: &Bound<'_, PyAny>,
        time: f64,
        position_bound: f64,
    ) -> PyResult<()> {
        let ids = ids_arg(ids)?;
        let rows = array2(states, "states")?;
        let rows = rows.as_array();
        if rows.dim() != (ids.len(), 6) {
            let (a, b) = rows.dim();
            let reason =
                format!("must have shape ({}, 6) (x, y, z, speed, yaw, pitch per id), got ({a}, {b})", ids.len());
            return Err(invalid("states", &reason));
        }
        intervade_swarm::non_negative("position_bound", position_bound).map_err(swarm_err)?;
        let mut measured = Vec::with_capacity(ids.len());
        for (k, (r, &id)) in rows.outer_iter().zip(&ids).enumerate() {
            let p = Vec3::new(r[0], r[1], r[2]);
            let exact =
                Measured::exact(time, &intervade::AgentState { position: p, speed: r[3], yaw: r[4], pitch: r[5] });
            let m = Measured {
                time,
                state: intervade::secondary::SensedState { position: widened(p, position_bound), ..exact.state },
            };
            m.validate(&format!("states[{k}]")).map_err(swarm_err)?;
            if self.0.agent(id).is_none() {
                return Err(invalid(&format!("ids[{k}]"), &format!("{id} is not a cooperative agent of this swarm")));
            }
            measured.push((id, m));
        }
        for (id, m) in measured {
            self.0.set_state(id, m).map_err(swarm_err)?;
        }
        Ok(())
    }

    /// Sets an agent's target to a goal (x, y, z).
    fn set_goal(&mut self, id: i64, goal: &Bound<'_, PyAny>) -> PyResult<()> {
        let target = Target::Goal(vec3(goal, "goal")?);
        self.0.set_target(id_arg(id, "id")?, target).map_err(swarm_err)
    }

    /// Sets an agent's target to a preferred velocity (m/s); zero brakes on its heading.
    fn set_preferred_velocity(&mut self, id: i64, velocity: &Bound<'_, PyAny>) -> PyResult<()> {
        let target = Target::Velocity(vec3(velocity, "preferred_velocity")?);
        self.0.set_target(id_arg(id, "id")?, target).map_err(swarm_err)
    }

    /// Sets an agent's target to a preferred command (a `Command` or 3 numbers).
    fn set_preferred_command(&mut self, id: i64, command: &Bound<'_, PyAny>) -> PyResult<()> {
        let target = Target::Command(command_arg(command, "preferred_command")?);
        self.0.set_target(id_arg(id, "id")?, target).map_err(swarm_err)
    }

    /// Replaces a mover's motion by a random one (its new measured state and limits).
    fn set_random_mover(&mut self, id: i64, state: PyRef<'_, PyMeasured>, limits: PyRef<'_, PyLimits>) -> PyResult<()> {
        self.set_motion(id, random_motion(&state, &limits))
    }

    /// Replaces a mover's motion by a constant velocity (a new measurement at `time`).
    fn set_constant_velocity_mover(
        &mut self,
        id: i64,
        time: f64,
        position: &Bound<'_, PyAny>,
        velocity: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        self.set_motion(id, constant_velocity_motion(time, position, velocity)?)
    }

    /// Replaces a mover's motion by timed waypoints (a new path).
    #[pyo3(signature = (id, points, tolerance=0.0))]
    fn set_waypoint_mover(&mut self, id: i64, points: &Bound<'_, PyAny>, tolerance: f64) -> PyResult<()> {
        self.set_motion(id, waypoint_motion(points, tolerance)?)
    }

    /// Decides every agent's command for the step starting at `now` (s), in priority
    /// rounds, in parallel, with the GIL released.
    fn decide(&mut self, py: Python<'_>, now: f64) -> PyResult<PyOutcome> {
        let swarm = &mut self.0;
        py.detach(|| swarm.decide(now).cloned()).map(PyOutcome).map_err(swarm_err)
    }

    /// The ids of the cooperative agents, increasing.
    fn agent_ids(&self) -> Vec<Id> {
        self.0.agent_ids().collect()
    }

    /// A copy of an agent's robot (id, radius, limits, target, settings): what decides for it.
    fn robot(&self, id: i64) -> PyResult<PyRobot> {
        let id = id_arg(id, "id")?;
        self.0.agent(id).map(|(r, _)| PyRobot(r.clone())).ok_or_else(|| not_an_agent(id))
    }

    /// An agent's measured state, as last set.
    fn state(&self, id: i64) -> PyResult<PyMeasured> {
        let id = id_arg(id, "id")?;
        self.0.agent(id).map(|(_, s)| PyMeasured(*s)).ok_or_else(|| not_an_agent(id))
    }

    fn __repr__(&self) -> String {
        format!("Swarm(agents={}, method={:?})", self.0.agent_ids().count(), self.0.config().method.name())
    }
}

impl PySwarm {
    fn set_motion(&mut self, id: i64, motion: MoverMotion) -> PyResult<()> {
        self.0.set_mover_motion(id_arg(id, "id")?, motion).map_err(swarm_err)
    }
}

fn not_an_agent(id: Id) -> PyErr {
    invalid(&format!("agents[{id}]"), "no such cooperative agent")
}
