//! The simulator: configuration, agents, the simulation façade, metrics and scenarios.

use crate::convert::{items, name_of, number, tuple3, vec3};
use crate::errors::{scenario as scenario_err, sim as sim_err};
use crate::json::{to_json, to_py};
use crate::model::{PyAgentState, PyCommand, PyLimits};
use crate::swarm_config::merge;
use intervade_sim::{
    AgentKind, AgentSpec, Metrics, Scenario, Shape, SimAgent, SimConfig, Simulation, StepReport, TimedPoint,
};
use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{IntoPyArray, PyArray2, PyArray3};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use serde_json::Value;

/// A `SimConfig` from JSON: the simulator's own schema and checks.
fn sim_config(mut value: Value) -> PyResult<SimConfig> {
    // `potential_field` is accepted for the scenario files' `potential-field`.
    if let Some(Value::String(m)) = value.get_mut("method") {
        *m = m.replace('_', "-");
    }
    let config: SimConfig = crate::swarm_config::from_value(value, "config")?;
    config.validate().map_err(sim_err)?;
    Ok(config)
}

/// Settings of a simulation run, keyword arguments with the scenario files' names (see
/// crates/intervade-sim/docs/scenarios.md): dt, horizon, margin, method ("seed", "bisect", "paving", "orca",
/// "potential-field", "straight"), strategy, seed, max_rounds, max_neighbours,
/// goal_tolerance, record_trajectories, and the tables interval={steps, eps, max_boxes,
/// grid, fallback, time_slices}, potential={range, gain}, noise={position, velocity,
/// delay_steps}, actual_execution={speed, heading} (the error the simulator applies to the
/// controlled agents' commands) as dicts (missing keys keep their defaults). Unknown names
/// are rejected.
#[pyclass(name = "SimConfig", module = "intervade", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PySimConfig(pub SimConfig);

#[pymethods]
impl PySimConfig {
    #[new]
    #[pyo3(signature = (**fields))]
    fn new(fields: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let value = match fields {
            Some(d) => to_json(d.as_any(), "config")?,
            None => Value::Object(Default::default()),
        };
        sim_config(value).map(Self)
    }

    /// Step (s).
    #[getter]
    fn dt(&self) -> f64 {
        self.0.dt
    }
    /// Look-ahead of the interval methods, time horizon of ORCA (s).
    #[getter]
    fn horizon(&self) -> f64 {
        self.0.horizon
    }
    /// Extra distance added to the sum of radii by the interval methods (m).
    #[getter]
    fn margin(&self) -> f64 {
        self.0.margin
    }
    /// Method of the controlled agents.
    #[getter]
    fn method(&self) -> &'static str {
        self.0.method.name()
    }
    /// Choice among proved-free commands (interval methods).
    #[getter]
    fn strategy(&self) -> String {
        name_of(&self.0.strategy)
    }
    /// Seed of every random stream.
    #[getter]
    fn seed(&self) -> u64 {
        self.0.seed
    }
    /// Cap on priority rounds of the cooperative protocol per step.
    #[getter]
    fn max_rounds(&self) -> usize {
        self.0.max_rounds
    }
    /// Most neighbours given to one decision.
    #[getter]
    fn max_neighbours(&self) -> usize {
        self.0.max_neighbours
    }
    /// Distance (m) within which a goal counts as reached.
    #[getter]
    fn goal_tolerance(&self) -> f64 {
        self.0.goal_tolerance
    }
    /// Whether every position of every step is recorded.
    #[getter]
    fn record_trajectories(&self) -> bool {
        self.0.record_trajectories
    }
    /// Interval-method parameters as a dict.
    #[getter]
    fn interval<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::to_value(self.0.interval).unwrap_or_default())
    }
    /// Potential-field parameters as a dict.
    #[getter]
    fn potential<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::to_value(self.0.potential).unwrap_or_default())
    }
    /// Sensing noise as a dict.
    #[getter]
    fn noise<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::to_value(self.0.noise).unwrap_or_default())
    }

    /// Every setting as a dict (the keyword arguments of `SimConfig`).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::to_value(&self.0).unwrap_or_default())
    }

    /// A copy with some settings changed; nested dicts (interval, potential, noise) are
    /// merged key by key.
    #[pyo3(signature = (**changes))]
    fn replace(&self, changes: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut value = serde_json::to_value(&self.0).unwrap_or_default();
        if let Some(c) = changes {
            merge(&mut value, to_json(c.as_any(), "config")?);
        }
        sim_config(value).map(Self)
    }

    fn __repr__(&self) -> String {
        format!("SimConfig({})", serde_json::to_string(&self.0).unwrap_or_default())
    }
}

/// Corners (min, max) of a box, as Python tuples.
type Corners = ((f64, f64, f64), (f64, f64, f64));

/// The corners of a box obstacle.
fn aabb_of(kind: &AgentKind) -> Option<Corners> {
    match kind {
        AgentKind::Static(Shape::Aabb { min, max }) => Some((tuple3(*min), tuple3(*max))),
        _ => None,
    }
}

/// What is added to a simulation. Build one with a static method: `cooperative` (runs the
/// run's method toward its goal), `random`, `constant_velocity`, `waypoints`, `sphere`,
/// `aabb`. Its kind is one word: "cooperative", "random", "walker" (a scenario's
/// pedestrian: walks to an end and back, sensed as a random mover), "constant_velocity",
/// "waypoints", "sphere" or "aabb".
#[pyclass(name = "AgentSpec", module = "intervade", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyAgentSpec(pub AgentSpec);

#[pymethods]
impl PyAgentSpec {
    /// A cooperative agent at rest at `position` heading toward `goal`.
    #[staticmethod]
    fn cooperative(
        position: &Bound<'_, PyAny>,
        goal: &Bound<'_, PyAny>,
        radius: f64,
        limits: PyRef<'_, PyLimits>,
    ) -> PyResult<Self> {
        Ok(Self(AgentSpec::cooperative(vec3(position, "position")?, vec3(goal, "goal")?, radius, limits.0)))
    }

    /// A random mover starting at `position` with speed `limits.speed_min`, yaw `yaw`.
    #[staticmethod]
    fn random(position: &Bound<'_, PyAny>, yaw: f64, radius: f64, limits: PyRef<'_, PyLimits>) -> PyResult<Self> {
        Ok(Self(AgentSpec::random(vec3(position, "position")?, yaw, radius, limits.0)))
    }

    /// A mover at constant `velocity` from `position`.
    #[staticmethod]
    fn constant_velocity(position: &Bound<'_, PyAny>, velocity: &Bound<'_, PyAny>, radius: f64) -> PyResult<Self> {
        Ok(Self(AgentSpec::constant_velocity(vec3(position, "position")?, vec3(velocity, "velocity")?, radius)))
    }

    /// A mover along timed waypoints `[(t, (x, y, z)), ...]` (absolute simulation times,
    /// multiples of dt); it starts at the first.
    #[staticmethod]
    fn waypoints(points: &Bound<'_, PyAny>, radius: f64) -> PyResult<Self> {
        let iter = points
            .try_iter()
            .map_err(|_| crate::errors::wrong_type("waypoints", "a sequence of (t, (x, y, z))", points))?;
        let mut out = Vec::new();
        for (i, p) in iter.enumerate() {
            let field = format!("waypoints[{i}]");
            let pair = items(&p?, 2, &field, "a pair (t, (x, y, z))")?;
            let t = number(&pair[0], &format!("{field}.t"))?;
            out.push(TimedPoint { t, position: vec3(&pair[1], &format!("{field}.position"))? });
        }
        Ok(Self(AgentSpec::waypoints(out, radius)))
    }

    /// A static sphere obstacle.
    #[staticmethod]
    fn sphere(center: &Bound<'_, PyAny>, radius: f64) -> PyResult<Self> {
        Ok(Self(AgentSpec::sphere(vec3(center, "center")?, radius)))
    }

    /// A static axis-aligned box obstacle between corners `min` and `max`.
    #[staticmethod]
    fn aabb(min: &Bound<'_, PyAny>, max: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Self(AgentSpec::aabb(vec3(min, "min")?, vec3(max, "max")?)))
    }

    /// "cooperative", "random", "walker", "constant_velocity", "waypoints", "sphere" or "aabb".
    #[getter]
    fn kind(&self) -> &'static str {
        self.0.kind.name()
    }
    /// Start position (x, y, z); a box obstacle's centre.
    #[getter]
    fn position(&self) -> (f64, f64, f64) {
        tuple3(self.0.position)
    }
    /// Start speed (m/s).
    #[getter]
    fn speed(&self) -> f64 {
        self.0.speed
    }
    /// Start yaw (rad).
    #[getter]
    fn yaw(&self) -> f64 {
        self.0.yaw
    }
    /// Start pitch (rad).
    #[getter]
    fn pitch(&self) -> f64 {
        self.0.pitch
    }
    /// Body radius (m).
    #[getter]
    fn radius(&self) -> f64 {
        self.0.radius
    }
    /// Kinematic limits.
    #[getter]
    fn limits(&self) -> PyLimits {
        PyLimits(self.0.limits)
    }
    /// Goal (x, y, z) of a cooperative agent, else None.
    #[getter]
    fn goal(&self) -> Option<(f64, f64, f64)> {
        self.0.goal.map(tuple3)
    }
    /// Corners (min, max) of a box obstacle, else None.
    #[getter]
    fn aabb_corners(&self) -> Option<Corners> {
        aabb_of(&self.0.kind)
    }

    /// Every field as a dict (the simulator's serde form).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::to_value(&self.0).unwrap_or_default())
    }

    fn __repr__(&self) -> String {
        let s = &self.0;
        format!(
            "AgentSpec.{}(position={:?}, radius={:?}, goal={:?})",
            self.kind(),
            tuple3(s.position),
            s.radius,
            self.goal()
        )
    }
}

/// An agent as the simulation holds it (a snapshot; read with `Simulation.agents`).
#[pyclass(name = "SimAgent", module = "intervade", frozen, get_all)]
#[derive(Clone)]
pub struct PySimAgent {
    /// Its id (index, in order of `add_agent`).
    id: usize,
    /// "cooperative", "random", "walker", "constant_velocity", "waypoints", "sphere" or
    /// "aabb".
    kind: &'static str,
    /// State now: position, and the speed, yaw and pitch of the last command.
    state: PyAgentState,
    /// Body radius (m).
    radius: f64,
    /// Kinematic limits.
    limits: PyLimits,
    /// Goal (cooperative agents), else None.
    goal: Option<(f64, f64, f64)>,
    /// Start position.
    start: (f64, f64, f64),
    /// Time (s) at which it first reached its goal, else None.
    reached_at: Option<f64>,
    /// Path length travelled so far (m).
    path_length: f64,
    /// Path length when it reached its goal (m), else None.
    path_length_at_reach: Option<f64>,
    /// Command applied during the last step, else None.
    last_command: Option<PyCommand>,
    /// Whether that command was proved free (interval methods).
    last_proved_free: bool,
    /// Corners (min, max) of a box obstacle, else None.
    aabb_corners: Option<Corners>,
}

impl From<&SimAgent> for PySimAgent {
    fn from(a: &SimAgent) -> Self {
        // Exhaustive: a field added to the simulator's agent fails to compile here.
        let SimAgent {
            id,
            kind,
            state,
            radius,
            limits,
            goal,
            start,
            reached_at,
            path_length,
            path_length_at_reach,
            last_command,
            last_proved_free,
        } = a;
        Self {
            id: *id,
            kind: kind.name(),
            state: PyAgentState(*state),
            radius: *radius,
            limits: PyLimits(*limits),
            goal: goal.map(tuple3),
            start: tuple3(*start),
            reached_at: *reached_at,
            path_length: *path_length,
            path_length_at_reach: *path_length_at_reach,
            last_command: last_command.map(PyCommand),
            last_proved_free: *last_proved_free,
            aabb_corners: aabb_of(kind),
        }
    }
}

#[pymethods]
impl PySimAgent {
    fn __repr__(&self) -> String {
        format!("SimAgent(id={}, kind={:?}, {})", self.id, self.kind, self.state.__repr__())
    }
}

/// What one step did: its index, the time at its end (s), priority rounds used, new
/// collision episodes, guarantee violations (0 expected for bisect and paving), the
/// verdicts at fault and not at fault on the new episodes, least separation ratio (None if
/// no pair was within range), fallbacks, neighbour-cap hits and wall time (s).
#[pyclass(name = "StepReport", module = "intervade", frozen, get_all)]
#[derive(Clone)]
pub struct PyStepReport {
    /// Index of the step just done (0-based).
    step: usize,
    /// Simulation time at its end (s).
    time: f64,
    /// Priority rounds of the cooperative protocol used.
    rounds: usize,
    /// New collision episodes.
    collisions: usize,
    /// Pair-steps in collision that a cooperative agent's proof in force covered.
    guarantee_violations: usize,
    /// Verdicts on the cooperative agents of the new episodes: moving, at fault.
    at_fault_contacts: usize,
    /// At rest, not at fault.
    not_at_fault_contacts: usize,
    /// Least separation ratio during the step, else None.
    min_separation_ratio: Option<f64>,
    /// Decisions that used the fallback.
    fallbacks: usize,
    /// Decisions whose neighbour list was capped.
    neighbour_cap_hits: usize,
    /// Wall time of the step (s).
    wall_time_s: f64,
}

impl From<StepReport> for PyStepReport {
    fn from(r: StepReport) -> Self {
        let StepReport {
            step,
            time,
            rounds,
            collisions,
            guarantee_violations,
            at_fault_contacts,
            not_at_fault_contacts,
            min_separation_ratio,
            fallbacks,
            neighbour_cap_hits,
            wall_time_s,
        } = r;
        Self {
            step,
            time,
            rounds,
            collisions,
            guarantee_violations,
            at_fault_contacts,
            not_at_fault_contacts,
            min_separation_ratio,
            fallbacks,
            neighbour_cap_hits,
            wall_time_s,
        }
    }
}

#[pymethods]
impl PyStepReport {
    fn __repr__(&self) -> String {
        format!(
            "StepReport(step={}, time={:?}, collisions={}, guarantee_violations={}, min_separation_ratio={:?})",
            self.step, self.time, self.collisions, self.guarantee_violations, self.min_separation_ratio
        )
    }
}

/// Summary of a run (docs/design.md §7); `to_dict()` gives the simulator's JSON form.
#[pyclass(name = "Metrics", module = "intervade", frozen)]
#[derive(Clone)]
pub struct PyMetrics {
    inner: Metrics,
    /// Method of the controlled agents.
    #[pyo3(get)]
    method: String,
    /// Scenario name (empty for a simulation built by hand).
    #[pyo3(get)]
    scenario: String,
    /// Moving agents (obstacles excluded).
    #[pyo3(get)]
    agents: usize,
    /// Steps run.
    #[pyo3(get)]
    steps: usize,
    /// Collision episodes (a pair with a cooperative agent closer than the sum of radii).
    #[pyo3(get)]
    collisions: usize,
    /// Pair-steps in collision that a proof in force covered: a proved-free command, or under
    /// continuation "stop" the last one while braking on fallbacks to rest (0 expected for
    /// bisect and paving).
    #[pyo3(get)]
    guarantee_violations: usize,
    /// Verdicts on the cooperative agents of each collision episode (two for a robot–robot
    /// one): at fault, it was moving during the step the episode began.
    #[pyo3(get)]
    at_fault_contacts: usize,
    /// Not at fault: it was at rest during that step (hit while stopped).
    #[pyo3(get)]
    not_at_fault_contacts: usize,
    /// Least distance / (rho_i + rho_j) over pairs and time, else None.
    #[pyo3(get)]
    min_separation_ratio: Option<f64>,
    /// Fraction of cooperative agents that reached their goal.
    #[pyo3(get)]
    reached_fraction: f64,
    /// Cooperative agents that reached their goal.
    #[pyo3(get)]
    reached: usize,
    /// Time (s) at which the last agent that reached its goal reached it.
    #[pyo3(get)]
    makespan_s: f64,
    /// Mean path length / straight-line length over agents that reached, else None.
    #[pyo3(get)]
    path_ratio: Option<f64>,
    /// Agent-steps whose decision used the fallback (empty free set).
    #[pyo3(get)]
    empty_free_set_steps: usize,
    /// Median time of one agent's decision (µs).
    #[pyo3(get)]
    us_per_agent_step_median: f64,
    /// 99th percentile of one agent's decision time (µs).
    #[pyo3(get)]
    us_per_agent_step_p99: f64,
    /// Wall time of the run's steps (s).
    #[pyo3(get)]
    wall_time_s: f64,
    /// What a user pays: the process's CPU time (all threads) per decision made (µs), the whole step but the accounting.
    #[pyo3(get)]
    cpu_us_per_agent_step: f64,
    /// CPU µs per decision in the façade's broad phase.
    #[pyo3(get)]
    cpu_us_broad_phase: f64,
    /// CPU µs per decision in the priority rounds' bookkeeping.
    #[pyo3(get)]
    cpu_us_protocol: f64,
    /// CPU µs per decision in the decisions themselves.
    #[pyo3(get)]
    cpu_us_decisions: f64,
    /// CPU µs per decision in the simulator's own work (sensing, moving, recording).
    #[pyo3(get)]
    cpu_us_simulator: f64,
    /// CPU µs per decision in the collision accounting (apart: a deployment does not pay it).
    #[pyo3(get)]
    cpu_us_accounting: f64,
    /// Agent-steps whose neighbour list was capped.
    #[pyo3(get)]
    neighbour_cap_hits: usize,
    /// Most priority rounds used in one step.
    #[pyo3(get)]
    rounds_max: usize,
    /// Mean priority rounds per step.
    #[pyo3(get)]
    rounds_mean: f64,
}

impl From<Metrics> for PyMetrics {
    fn from(m: Metrics) -> Self {
        let inner = m.clone();
        // Exhaustive: a field added to the simulator's metrics fails to compile here.
        let Metrics {
            method,
            scenario,
            agents,
            steps,
            collisions,
            guarantee_violations,
            at_fault_contacts,
            not_at_fault_contacts,
            min_separation_ratio,
            reached_fraction,
            reached,
            makespan_s,
            path_ratio,
            empty_free_set_steps,
            us_per_agent_step_median,
            us_per_agent_step_p99,
            wall_time_s,
            cpu_us_per_agent_step,
            cpu_us_broad_phase,
            cpu_us_protocol,
            cpu_us_decisions,
            cpu_us_simulator,
            cpu_us_accounting,
            neighbour_cap_hits,
            rounds_max,
            rounds_mean,
        } = m;
        Self {
            inner,
            method,
            scenario,
            agents,
            steps,
            collisions,
            guarantee_violations,
            at_fault_contacts,
            not_at_fault_contacts,
            min_separation_ratio,
            reached_fraction,
            reached,
            makespan_s,
            path_ratio,
            empty_free_set_steps,
            us_per_agent_step_median,
            us_per_agent_step_p99,
            wall_time_s,
            cpu_us_per_agent_step,
            cpu_us_broad_phase,
            cpu_us_protocol,
            cpu_us_decisions,
            cpu_us_simulator,
            cpu_us_accounting,
            neighbour_cap_hits,
            rounds_max,
            rounds_mean,
        }
    }
}

#[pymethods]
impl PyMetrics {
    /// Every field as a dict (the simulator's JSON keys).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::to_value(&self.inner).unwrap_or_default())
    }

    /// The metrics with the timing fields (median, p99, wall time, CPU) zeroed: what determinism
    /// checks compare.
    fn without_timings(&self) -> Self {
        self.inner.without_timings().into()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<PyMetrics>().is_ok_and(|o| o.get().inner == self.inner)
    }

    fn __repr__(&self) -> String {
        format!("Metrics({})", serde_json::to_string(&self.inner).unwrap_or_default())
    }
}

/// A simulation in the RVO2 style: add agents, then step (or run), and read back states,
/// trajectories, per-step series and metrics. Steps release the GIL and decide in parallel.
#[pyclass(name = "Simulation", module = "intervade")]
pub struct PySimulation {
    inner: Simulation,
}

#[pymethods]
impl PySimulation {
    #[new]
    #[pyo3(signature = (config=None))]
    fn new(config: Option<PyRef<'_, PySimConfig>>) -> PyResult<Self> {
        let config = config.map_or_else(SimConfig::default, |c| c.0.clone());
        Simulation::new(config).map(|inner| Self { inner }).map_err(sim_err)
    }

    /// Adds an agent (validated) before the first step; returns its id.
    fn add_agent(&mut self, spec: PyRef<'_, PyAgentSpec>) -> PyResult<usize> {
        self.inner.add_agent(spec.0.clone()).map_err(sim_err)
    }

    /// Sets the goal of a cooperative agent.
    fn set_goal(&mut self, id: usize, goal: &Bound<'_, PyAny>) -> PyResult<()> {
        let goal = vec3(goal, &format!("agents[{id}].goal"))?;
        self.inner.set_goal(id, goal).map_err(sim_err)
    }

    /// Name reported as `Metrics.scenario`.
    fn set_scenario_name(&mut self, name: &str) {
        self.inner.set_scenario_name(name);
    }

    /// Records the run into a replay file at `path` (gzip-compressed JSON lines, created
    /// now; read it with `intervade.replay.load`, format in docs/replay.md), one line per step
    /// from the first. Call it before the first step, then `finish_replay` after the last.
    fn record_replay(&mut self, path: std::path::PathBuf) -> PyResult<()> {
        self.inner.record_replay(path).map_err(sim_err)
    }

    /// Completes the replay file (its header alone if no step was taken) and returns its
    /// path; None if none was being recorded.
    fn finish_replay(&mut self) -> PyResult<Option<String>> {
        let path = self.inner.finish_replay().map_err(sim_err)?;
        Ok(path.map(|p| p.display().to_string()))
    }

    /// One step: sense, decide (in parallel rounds), move, account.
    fn step(&mut self, py: Python<'_>) -> PyResult<PyStepReport> {
        let inner = &mut self.inner;
        py.detach(|| inner.step()).map(PyStepReport::from).map_err(sim_err)
    }

    /// Steps until every cooperative agent has reached its goal, or `max_steps` steps;
    /// returns the metrics.
    fn run(&mut self, py: Python<'_>, max_steps: usize) -> PyResult<PyMetrics> {
        let inner = &mut self.inner;
        py.detach(|| inner.run(max_steps)).map(PyMetrics::from).map_err(sim_err)
    }

    /// Whether every cooperative agent has reached its goal (False if there is none).
    fn all_reached(&self) -> bool {
        self.inner.all_reached()
    }

    /// Every agent (snapshots), by id.
    #[getter]
    fn agents(&self) -> Vec<PySimAgent> {
        self.inner.agents().iter().map(PySimAgent::from).collect()
    }

    /// The configuration.
    #[getter]
    fn config(&self) -> PySimConfig {
        PySimConfig(self.inner.config().clone())
    }

    /// Simulation time (s).
    #[getter]
    fn time(&self) -> f64 {
        self.inner.time()
    }

    /// Steps done.
    #[getter]
    fn steps_done(&self) -> usize {
        self.inner.steps_done()
    }

    /// States as an (agents, 6) array: x, y, z, speed, yaw, pitch (the first columns of
    /// `decide_batch`'s states).
    fn states<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let agents = self.inner.agents();
        let mut a = Array2::<f64>::zeros((agents.len(), 6));
        for (mut row, g) in a.outer_iter_mut().zip(agents) {
            let s = &g.state;
            for (k, v) in [s.position.x, s.position.y, s.position.z, s.speed, s.yaw, s.pitch].into_iter().enumerate() {
                row[k] = v;
            }
        }
        a.into_pyarray(py)
    }

    /// Positions as an (agents, 3) array.
    fn positions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let agents = self.inner.agents();
        let mut a = Array2::<f64>::zeros((agents.len(), 3));
        for (mut row, g) in a.outer_iter_mut().zip(agents) {
            let p = g.state.position;
            (row[0], row[1], row[2]) = (p.x, p.y, p.z);
        }
        a.into_pyarray(py)
    }

    /// Radii as an (agents,) array.
    fn radii<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray1<f64>> {
        self.inner.agents().iter().map(|a| a.radius).collect::<Array1<f64>>().into_pyarray(py)
    }

    /// Positions at the start and after each step, as a (steps + 1, agents, 3) array (only
    /// the start if trajectories are not recorded).
    fn trajectories<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<f64>> {
        let t = self.inner.trajectories();
        let steps = t.iter().map(Vec::len).min().unwrap_or(0);
        let mut a = Array3::<f64>::zeros((steps, t.len(), 3));
        for (j, path) in t.iter().enumerate() {
            for (i, p) in path.iter().take(steps).enumerate() {
                (a[(i, j, 0)], a[(i, j, 1)], a[(i, j, 2)]) = (p.x, p.y, p.z);
            }
        }
        a.into_pyarray(py)
    }

    /// Per-step series as a dict of (steps,) arrays: min_separation_ratio (NaN where no pair
    /// was within range), mean_decision_us, wall_time_s, rounds, collisions, fallbacks.
    fn series<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.inner.series();
        let d = PyDict::new(py);
        let floats = |v: Vec<f64>| Array1::from(v).into_pyarray(py);
        let ints = |v: &[usize]| v.iter().map(|&x| x as i64).collect::<Array1<i64>>().into_pyarray(py);
        d.set_item(
            "min_separation_ratio",
            floats(s.min_separation_ratio.iter().map(|x| x.unwrap_or(f64::NAN)).collect()),
        )?;
        d.set_item("mean_decision_us", floats(s.mean_decision_us.clone()))?;
        d.set_item("wall_time_s", floats(s.wall_time_s.clone()))?;
        d.set_item("rounds", ints(&s.rounds))?;
        d.set_item("collisions", ints(&s.collisions))?;
        d.set_item("fallbacks", ints(&s.fallbacks))?;
        Ok(d)
    }

    /// The summary so far.
    fn metrics(&self) -> PyMetrics {
        self.inner.metrics().into()
    }

    fn __repr__(&self) -> String {
        format!(
            "Simulation(agents={}, steps_done={}, method={:?})",
            self.inner.agents().len(),
            self.inner.steps_done(),
            self.inner.config().method.name()
        )
    }
}

impl PyScenario {
    /// The scenario, its warnings issued.
    fn warned(py: Python<'_>, s: Scenario) -> PyResult<Self> {
        for w in s.warnings() {
            crate::errors::warn(py, &w.to_string())?;
        }
        Ok(Self(s))
    }
}

/// A scenario: settings, agents and a step budget, from a standard name (`Scenario.BUILTIN`)
/// or a TOML file (fields in crates/intervade-sim/docs/scenarios.md), validated on load.
#[pyclass(name = "Scenario", module = "intervade", frozen)]
#[derive(Clone)]
pub struct PyScenario(pub Scenario);

#[pymethods]
impl PyScenario {
    /// A standard scenario by name, else a TOML file at that path. Its `warnings` are
    /// issued as `IntervadeWarning`s.
    #[staticmethod]
    fn load(py: Python<'_>, name_or_path: std::path::PathBuf) -> PyResult<Self> {
        let s = name_or_path.to_string_lossy();
        Scenario::load(&s).map_err(scenario_err).and_then(|s| Self::warned(py, s))
    }

    /// Parses and validates TOML text; `file` names it in errors. Its `warnings` are issued
    /// as `IntervadeWarning`s.
    #[staticmethod]
    #[pyo3(signature = (text, file="<string>"))]
    fn parse(py: Python<'_>, text: &str, file: &str) -> PyResult<Self> {
        Scenario::parse(file, text).map_err(scenario_err).and_then(|s| Self::warned(py, s))
    }

    /// What the load found suspect but not invalid ("file: field: reason" each): agents
    /// that start in contact with each other or with an obstacle.
    #[getter]
    fn warnings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, self.0.warnings().iter().map(|w| w.to_string()))
    }

    /// The embedded TOML text of a standard scenario, else None.
    #[staticmethod]
    fn builtin_text(name: &str) -> Option<&'static str> {
        Scenario::builtin_text(name)
    }

    /// Names of the standard scenarios.
    #[classattr]
    #[pyo3(name = "BUILTIN")]
    fn builtin(py: Python<'_>) -> PyResult<Py<PyTuple>> {
        Ok(PyTuple::new(py, Scenario::BUILTIN)?.unbind())
    }

    /// Most agents a scenario holds, obstacles included.
    #[classattr]
    #[pyo3(name = "MAX_AGENTS")]
    fn max_agents() -> usize {
        Scenario::MAX_AGENTS
    }

    /// Largest step budget of a scenario file.
    #[classattr]
    #[pyo3(name = "MAX_STEPS")]
    fn max_steps_bound() -> usize {
        Scenario::MAX_STEPS
    }

    /// Short name, reported in the metrics.
    #[getter]
    fn name(&self) -> &str {
        &self.0.name
    }
    /// One line on what it shows.
    #[getter]
    fn description(&self) -> &str {
        &self.0.description
    }
    /// Where it was read from.
    #[getter]
    fn file(&self) -> &str {
        &self.0.file
    }
    /// Run settings.
    #[getter]
    fn config(&self) -> PySimConfig {
        PySimConfig(self.0.config.clone())
    }
    /// Agents, obstacles included, in id order.
    #[getter]
    fn agents(&self) -> Vec<PyAgentSpec> {
        self.0.agents.iter().cloned().map(PyAgentSpec).collect()
    }
    /// Step budget of a run.
    #[getter]
    fn max_steps(&self) -> usize {
        self.0.max_steps
    }

    /// A copy with its settings, agents, step budget or name replaced.
    #[pyo3(signature = (*, config=None, agents=None, max_steps=None, name=None))]
    fn replace(
        &self,
        config: Option<PyRef<'_, PySimConfig>>,
        agents: Option<Vec<PyRef<'_, PyAgentSpec>>>,
        max_steps: Option<usize>,
        name: Option<String>,
    ) -> Self {
        let mut s = self.0.clone();
        if let Some(c) = config {
            s.config = c.0.clone();
        }
        if let Some(a) = agents {
            s.agents = a.iter().map(|a| a.0.clone()).collect();
        }
        if let Some(m) = max_steps {
            s.max_steps = m;
        }
        if let Some(n) = name {
            s.name = n;
        }
        Self(s)
    }

    /// A simulation with this scenario's settings and agents, not yet stepped.
    fn simulation(&self) -> PyResult<PySimulation> {
        self.0.simulation().map(|inner| PySimulation { inner }).map_err(scenario_err)
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario(name={:?}, file={:?}, agents={}, max_steps={})",
            self.0.name,
            self.0.file,
            self.0.agents.len(),
            self.0.max_steps
        )
    }
}
