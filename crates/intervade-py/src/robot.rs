//! The per-robot decision (`intervade_swarm::Robot`): one robot decides on board from its own
//! state and the messages, movers and obstacles it knows of.

use crate::agent_decision::PyAgentDecision;
use crate::convert::vec3;
use crate::errors::wrong_type;
use crate::message::{PyMeasured, PyMessage};
use crate::model::{PyCommand, PyLimits};
use crate::mover::{PyMover, PyObstacle};
use crate::swarm_config::{config_arg, id_arg, swarm_err, target_arg, PySwarmConfig};
use intervade_swarm::{Message, Mover, Obstacle, Robot, Surroundings, Target};
use pyo3::prelude::*;

/// Every item of an optional list, each of class `T`, as its Rust value.
fn list_of<T, R>(obj: Option<&Bound<'_, PyAny>>, field: &str, class: &str, get: impl Fn(&T) -> R) -> PyResult<Vec<R>>
where
    T: pyo3::PyClass<Frozen = pyo3::pyclass::boolean_struct::True> + Sync,
{
    let Some(obj) = obj else { return Ok(Vec::new()) };
    let iter = obj.try_iter().map_err(|_| wrong_type(field, &format!("a sequence of {class}"), obj))?;
    let mut out = Vec::new();
    for (i, item) in iter.enumerate() {
        let item = item?;
        let v = item.cast::<T>().map_err(|_| wrong_type(&format!("{field}[{i}]"), class, &item))?;
        out.push(get(v.get()));
    }
    Ok(out)
}

/// What a robot was given: messages, movers and obstacles.
pub struct Around {
    messages: Vec<Message>,
    movers: Vec<Mover>,
    obstacles: Vec<Obstacle>,
}

impl Around {
    fn new(
        messages: Option<&Bound<'_, PyAny>>,
        movers: Option<&Bound<'_, PyAny>>,
        obstacles: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        Ok(Self {
            messages: list_of::<PyMessage, _>(messages, "messages", "Message", |m| m.0)?,
            movers: list_of::<PyMover, _>(movers, "movers", "Mover", |m| m.0.clone())?,
            obstacles: list_of::<PyObstacle, _>(obstacles, "obstacles", "Obstacle", |o| o.0)?,
        })
    }

    fn surroundings(&self) -> Surroundings<'_> {
        Surroundings { messages: &self.messages, movers: &self.movers, obstacles: &self.obstacles }
    }
}

/// A cooperative robot deciding on board (`intervade_swarm::Robot`): its id (unique among
/// the robots that talk to each other), body radius, declared limits, target (at most one
/// of `goal`, `preferred_velocity`, `preferred_command`; none: a zero preferred velocity)
/// and the swarm's settings. `decide(own, messages, movers, obstacles, now=...)` returns its
/// decision and the message to send; the `Swarm` façade's rounds are the special case where
/// every message arrives at once.
#[pyclass(name = "Robot", module = "intervade")]
pub struct PyRobot(pub Robot);

#[pymethods]
impl PyRobot {
    #[new]
    #[pyo3(signature = (id, radius, limits, *, goal=None, preferred_velocity=None, preferred_command=None, config=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        id: i64,
        radius: f64,
        limits: PyRef<'_, PyLimits>,
        goal: Option<&Bound<'_, PyAny>>,
        preferred_velocity: Option<&Bound<'_, PyAny>>,
        preferred_command: Option<&Bound<'_, PyAny>>,
        config: Option<PyRef<'_, PySwarmConfig>>,
    ) -> PyResult<Self> {
        let target = target_arg(goal, preferred_velocity, preferred_command)?;
        Robot::new(id_arg(id, "id")?, radius, limits.0, target, config_arg(config)).map(Self).map_err(swarm_err)
    }

    /// Its id (unique among the robots, movers and obstacles that meet).
    #[getter]
    fn id(&self) -> u64 {
        self.0.id
    }
    /// Body radius (m).
    #[getter]
    fn radius(&self) -> f64 {
        self.0.radius
    }
    /// Declared limits.
    #[getter]
    fn limits(&self) -> PyLimits {
        PyLimits(self.0.limits)
    }
    /// The settings.
    #[getter]
    fn config(&self) -> PySwarmConfig {
        PySwarmConfig(*self.0.config())
    }
    /// Its goal (x, y, z), if its target is a goal.
    #[getter]
    fn goal(&self) -> Option<(f64, f64, f64)> {
        match self.0.target {
            Target::Goal(g) => Some(crate::convert::tuple3(g)),
            _ => None,
        }
    }
    /// Its preferred velocity (m/s), if its target is one.
    #[getter]
    fn preferred_velocity(&self) -> Option<(f64, f64, f64)> {
        match self.0.target {
            Target::Velocity(v) => Some(crate::convert::tuple3(v)),
            _ => None,
        }
    }
    /// Its preferred command, if its target is one.
    #[getter]
    fn preferred_command(&self) -> Option<PyCommand> {
        match self.0.target {
            Target::Command(c) => Some(PyCommand(c)),
            _ => None,
        }
    }

    /// Sets its target to a goal (x, y, z).
    fn set_goal(&mut self, goal: &Bound<'_, PyAny>) -> PyResult<()> {
        self.set_target(Target::Goal(vec3(goal, "goal")?))
    }
    /// Sets its target to a preferred velocity (m/s); zero brakes on the current heading.
    fn set_preferred_velocity(&mut self, velocity: &Bound<'_, PyAny>) -> PyResult<()> {
        self.set_target(Target::Velocity(vec3(velocity, "preferred_velocity")?))
    }
    /// Sets its target to a preferred command (a `Command` or 3 numbers).
    fn set_preferred_command(&mut self, command: &Bound<'_, PyAny>) -> PyResult<()> {
        self.set_target(Target::Command(crate::swarm_config::command_arg(command, "preferred_command")?))
    }

    /// Its priority for the decision at `now`: a hash of (seed, id, step), so nobody always
    /// yields.
    fn priority(&self, now: f64) -> u64 {
        self.0.priority(now)
    }

    /// The message before deciding: its state `own` at `own.time`, no command.
    fn announce(&self, own: PyRef<'_, PyMeasured>) -> PyMessage {
        PyMessage(self.0.announce(&own.0))
    }

    /// The ids of the cooperative neighbours of higher priority it waits for before deciding
    /// at `now`: within the interaction range, with a message of now and no command.
    #[pyo3(signature = (own, messages=None, movers=None, obstacles=None, *, now))]
    fn waiting_for(
        &self,
        py: Python<'_>,
        own: PyRef<'_, PyMeasured>,
        messages: Option<&Bound<'_, PyAny>>,
        movers: Option<&Bound<'_, PyAny>>,
        obstacles: Option<&Bound<'_, PyAny>>,
        now: f64,
    ) -> PyResult<Vec<u64>> {
        let (robot, own, around) = (self.0.clone(), own.0, Around::new(messages, movers, obstacles)?);
        py.detach(|| robot.waiting_for(&own, &around.surroundings(), now)).map_err(swarm_err)
    }

    /// Decides at `now` from its own measured state and what it has received: its decision
    /// and the message to send. Anything may be listed, near or far, its own message
    /// included. Lower-priority neighbours that have not decided are taken as yielding when
    /// `config.undecided` is "yield".
    #[pyo3(signature = (own, messages=None, movers=None, obstacles=None, *, now))]
    fn decide(
        &self,
        py: Python<'_>,
        own: PyRef<'_, PyMeasured>,
        messages: Option<&Bound<'_, PyAny>>,
        movers: Option<&Bound<'_, PyAny>>,
        obstacles: Option<&Bound<'_, PyAny>>,
        now: f64,
    ) -> PyResult<(PyAgentDecision, PyMessage)> {
        let (robot, own, around) = (self.0.clone(), own.0, Around::new(messages, movers, obstacles)?);
        let (d, m) = py.detach(|| robot.decide(&own, &around.surroundings(), now)).map_err(swarm_err)?;
        Ok((PyAgentDecision(d), PyMessage(m)))
    }

    /// As `decide`, saying whether undecided lower-priority neighbours yield (the façade's
    /// last round, where everyone left decides at once, says no).
    #[pyo3(signature = (own, messages=None, movers=None, obstacles=None, *, now, assume_yield))]
    #[allow(clippy::too_many_arguments)]
    fn decide_in_round(
        &self,
        py: Python<'_>,
        own: PyRef<'_, PyMeasured>,
        messages: Option<&Bound<'_, PyAny>>,
        movers: Option<&Bound<'_, PyAny>>,
        obstacles: Option<&Bound<'_, PyAny>>,
        now: f64,
        assume_yield: bool,
    ) -> PyResult<(PyAgentDecision, PyMessage)> {
        let (robot, own, around) = (self.0.clone(), own.0, Around::new(messages, movers, obstacles)?);
        let out = py.detach(|| robot.decide_in_round(&own, &around.surroundings(), now, assume_yield));
        let (d, m) = out.map_err(swarm_err)?;
        Ok((PyAgentDecision(d), PyMessage(m)))
    }

    /// Decides at `now` (its own clock) by the asynchronous protocol (`docs/decentralised.md`):
    /// from the last message heard of each neighbour, however late, on clocks that differ
    /// from its own by at most `clock_offset` (s). Each message is taken as "committed" or
    /// "stale"; nobody is waited for or taken as yielding.
    #[pyo3(signature = (own, messages=None, movers=None, obstacles=None, *, now, clock_offset))]
    #[allow(clippy::too_many_arguments)]
    fn decide_asynchronous(
        &self,
        py: Python<'_>,
        own: PyRef<'_, PyMeasured>,
        messages: Option<&Bound<'_, PyAny>>,
        movers: Option<&Bound<'_, PyAny>>,
        obstacles: Option<&Bound<'_, PyAny>>,
        now: f64,
        clock_offset: f64,
    ) -> PyResult<(PyAgentDecision, PyMessage)> {
        let (robot, own, around) = (self.0.clone(), own.0, Around::new(messages, movers, obstacles)?);
        let out = py.detach(|| robot.decide_asynchronous(&own, &around.surroundings(), now, clock_offset));
        let (d, m) = out.map_err(swarm_err)?;
        Ok((PyAgentDecision(d), PyMessage(m)))
    }

    fn __repr__(&self) -> String {
        format!("Robot(id={}, radius={:?}, {})", self.0.id, self.0.radius, PyLimits(self.0.limits).__repr__())
    }
}

impl PyRobot {
    fn set_target(&mut self, target: Target) -> PyResult<()> {
        // The robot's own checks (finiteness), through a robot with that target.
        let r = &self.0;
        self.0 = Robot::new(r.id, r.radius, r.limits, target, *r.config()).map_err(swarm_err)?;
        Ok(())
    }
}
