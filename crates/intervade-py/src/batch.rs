//! Batch decisions: one row per agent, decided by the swarm façade (`intervade_swarm`) with
//! the GIL released.
//!
//! This module converts rows into the swarm's agents and `secondaries` into its movers and
//! obstacles, with settings that reproduce the report's parallel reading, and calls
//! `Swarm::decide` (or, with `mutual=False`, `Robot::decide` per row); the decision logic,
//! the broad phase (a grid: O(N)) included, is the swarm's and the core's.

use crate::decide::{secondaries_arg, PyConfig};
use crate::model::PyLimits;
use crate::secondary::{OwnedMotion, OwnedSecondary};
use intervade::secondary::{Motion, Obstacle as Shape, Waypoint};
use intervade::{Agent, AgentState, Command, Config, Limits, Method, Vec3};
use intervade_swarm::{
    IntervalParams, Measured, MethodKind, Mover, MoverMotion, Obstacle, Preference, Robot, Surroundings, Swarm,
    SwarmConfig, SwarmError, Target, TimedPoint, UndecidedModel,
};
use numpy::ndarray::{Array1, Array2};
use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArray2, PyArrayLike2};
use pyo3::prelude::*;
use rayon::prelude::*;

/// An invalid row or setting, reported after the GIL is taken back.
pub struct BatchError {
    field: String,
    reason: String,
}

impl BatchError {
    fn new(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self { field: field.into(), reason: reason.into() }
    }

    fn at(row: usize, e: intervade::Error) -> Self {
        Self::new(format!("states[{row}].{}", e.field), e.reason)
    }
}

impl From<BatchError> for PyErr {
    fn from(e: BatchError) -> PyErr {
        crate::errors::invalid(&e.field, &e.reason)
    }
}

/// The swarm's error with its ids named as the caller's arguments: agent `k < rows` is
/// `states[k]`, entity `rows + j` is `secondaries[j]`.
fn renamed(rows: usize) -> impl Fn(SwarmError) -> BatchError {
    move |e| {
        let named = e.field.strip_prefix("agents[").and_then(|rest| {
            let (k, tail) = rest.split_once(']')?;
            let k: usize = k.parse().ok()?;
            Some(if k < rows { format!("states[{k}]{tail}") } else { format!("secondaries[{}]{tail}", k - rows) })
        });
        BatchError::new(named.unwrap_or(e.field), e.reason)
    }
}

/// Everything a batch reads, owned by Rust (no Python object): rows and settings.
pub struct BatchInput {
    rows: Array2<f64>,
    preferred: Option<Array2<f64>>,
    limits: Limits,
    radius: f64,
    extra: Vec<OwnedSecondary>,
    config: Config,
    mutual: bool,
}

/// One row's outcome: command, proved free, fallback used.
pub type Outcome = (Command, bool, bool);

/// One row converted: radius, state, target.
struct Row {
    radius: f64,
    state: AgentState,
    target: Target,
}

/// What a secondary is in the swarm.
enum Entity {
    Mover(f64, MoverMotion),
    Obstacle(Shape, f64),
}

/// The swarm's settings that reproduce the report's parallel reading with the core's
/// `config`: one round where everyone decides at once (`max_rounds = 1`), undecided
/// neighbours random within their limits, the preferred command given to the strategy
/// (`preference = "goal"`), no look-ahead in the choice (`anticipation = 0`), no buffer, no
/// sensing beyond the interaction range, and `max_neighbours` = every other entity of the
/// batch (rows + secondaries), so the neighbour list is never cut.
fn swarm_config(config: &Config, entities: usize) -> Result<SwarmConfig, BatchError> {
    let mut interval = IntervalParams {
        grid: config.grid,
        fallback: config.fallback,
        time_slices: config.time.max_slices,
        buffer: 0.0,
        refine: config.refine,
        anticipation: 0.0,
        preference: Preference::Goal,
        continuation: config.continuation,
        ..IntervalParams::default()
    };
    let method = match config.method {
        Method::Seed { steps } => {
            interval.steps = steps;
            MethodKind::Seed
        }
        Method::Bisect { steps } => {
            interval.steps = steps;
            MethodKind::Bisect
        }
        Method::Paving { eps, max_boxes } => {
            (interval.eps, interval.max_boxes) = (eps, max_boxes);
            MethodKind::Paving
        }
    };
    let c = SwarmConfig {
        dt: config.dt,
        horizon: config.horizon,
        margin: config.margin,
        method,
        strategy: config.strategy,
        interval,
        seed: 0,
        max_rounds: 1,
        undecided: UndecidedModel::Random,
        max_neighbours: entities.max(1),
        sensing_range: 0.0,
        ..SwarmConfig::default()
    };
    // Each decision runs the core with exactly the configuration given.
    if c.core() != *config {
        return Err(BatchError::new("config", "has a setting the swarm cannot take (a bug of the bindings)"));
    }
    Ok(c)
}

/// A secondary as a swarm mover or obstacle, at time 0 (the batch's now); `dt` is the
/// step every random mover of the swarm changes command at.
fn entity(s: &OwnedSecondary, j: usize, dt: f64) -> Result<Entity, BatchError> {
    let field = format!("secondaries[{j}]");
    let random = |r: &intervade::secondary::RandomMover| {
        if r.dt != dt {
            let reason = format!("a random mover's dt ({}) must equal config.dt ({dt}): the swarm models random movers changing command every config.dt", r.dt);
            return Err(BatchError::new(format!("{field}.dt"), reason));
        }
        Ok(Entity::Mover(
            s.radius,
            MoverMotion::Random { state: Measured { time: 0.0, state: r.state }, limits: r.limits },
        ))
    };
    let path = |points: &[Waypoint], tolerance: f64| {
        let points = points.iter().map(|w| TimedPoint { t: w.t, position: w.position }).collect();
        Entity::Mover(s.radius, MoverMotion::Waypoints { points, tolerance })
    };
    match &s.motion {
        OwnedMotion::Plain(Motion::Static(shape)) => Ok(Entity::Obstacle(*shape, s.radius)),
        OwnedMotion::Plain(Motion::ConstantVelocity(cv)) => Ok(Entity::Mover(
            s.radius,
            MoverMotion::ConstantVelocity { time: 0.0, position: cv.position, velocity: cv.velocity },
        )),
        OwnedMotion::Plain(Motion::Random(r)) => random(r),
        OwnedMotion::Plain(Motion::Cooperative(c)) if c.shared.is_none() => random(&c.mover),
        OwnedMotion::Plain(Motion::Cooperative(_)) => Err(BatchError::new(
            format!("{field}.shared"),
            "a cooperative neighbour with a shared command cannot be a batch secondary (the swarm shares commands among its own rows only): use decide(), or Secondary.random",
        )),
        OwnedMotion::Plain(Motion::Waypoints(w)) => Ok(path(w.points, w.tolerance)),
        OwnedMotion::Waypoints { points, tolerance } => Ok(path(points, *tolerance)),
    }
}

impl BatchInput {
    /// Row `i`: radius, state and target.
    fn row(&self, i: usize) -> Result<Row, BatchError> {
        let r = self.rows.row(i);
        let k = r.len();
        let at = |e| BatchError::at(i, e);
        let position = Vec3::new(r[0], r[1], r[2]);
        let state = AgentState::new(position, r[3], r[4], r[5]).map_err(at)?;
        let agent = Agent::new(state, self.limits, if k >= 7 { r[6] } else { self.radius }).map_err(at)?;
        let target = match (k, &self.preferred) {
            (10, _) => {
                let goal = Vec3::new(r[7], r[8], r[9]);
                if !goal.is_finite() {
                    return Err(at(intervade::Error::new("goal", "must be finite (not NaN or infinite)")));
                }
                Target::Goal(goal)
            }
            (_, Some(p)) => Target::Command(Command::new(p[(i, 0)], p[(i, 1)], p[(i, 2)])),
            _ => Target::Command(Command::new(state.speed, state.yaw, state.pitch)),
        };
        Ok(Row { radius: agent.radius, state, target })
    }

    /// Converts the rows and decides every row (in parallel): the whole batch, from
    /// Rust-owned rows to commands.
    pub fn decide(&self) -> Result<Vec<Outcome>, BatchError> {
        let (n, k) = self.rows.dim();
        if !matches!(k, 6 | 7 | 10) {
            let layouts = "6 (x, y, z, speed, yaw, pitch), 7 (+ radius) or 10 (+ radius, goal_x, goal_y, goal_z)";
            return Err(BatchError::new("states", format!("must have {layouts} columns, got {k}")));
        }
        if let Some(p) = &self.preferred {
            if p.dim() != (n, 3) {
                let (a, b) = p.dim();
                let reason = format!("must have shape ({n}, 3) (speed, yaw, pitch per row), got ({a}, {b})");
                return Err(BatchError::new("preferred", reason));
            }
            if k == 10 {
                return Err(BatchError::new("preferred", "give either goal columns in states or preferred"));
            }
        }
        self.config.validate().map_err(|e| BatchError::new(e.field, e.reason))?;
        let rows = (0..n).map(|i| self.row(i)).collect::<Result<Vec<Row>, _>>()?;
        let extra =
            self.extra.iter().enumerate().map(|(j, s)| entity(s, j, self.config.dt)).collect::<Result<Vec<_>, _>>()?;
        let config = swarm_config(&self.config, n + extra.len())?;
        // The swarm checks every entity as it joins and gives the ids: the rows (if mutual),
        // then the secondaries. Alone, rows are robots 0..n and the secondaries n.. .
        let rename = renamed(n);
        let rename_extra = renamed(if self.mutual { n } else { 0 });
        let mut swarm = Swarm::new(config).map_err(&rename)?;
        if self.mutual {
            for r in &rows {
                swarm.add_agent(r.radius, self.limits, Measured::exact(0.0, &r.state), r.target).map_err(&rename)?;
            }
        }
        let (mut movers, mut obstacles) = (Vec::new(), Vec::new());
        for (j, e) in extra.into_iter().enumerate() {
            let id = (n + j) as u64;
            match e {
                Entity::Mover(radius, motion) => {
                    swarm.add_mover(radius, motion.clone()).map_err(&rename_extra)?;
                    movers.push(Mover { id, radius, motion });
                }
                Entity::Obstacle(shape, radius) => {
                    swarm.add_obstacle(shape, radius).map_err(&rename_extra)?;
                    obstacles.push(Obstacle { id, shape, radius });
                }
            }
        }
        if self.mutual {
            let out = swarm.decide(0.0).map_err(&rename)?;
            return Ok(out.decisions.iter().map(|d| (d.command, d.proved_free, d.fallback)).collect());
        }
        // Each row alone against the secondaries: one robot's decision per row.
        let around = Surroundings { messages: &[], movers: &movers, obstacles: &obstacles };
        rows.par_iter()
            .enumerate()
            .map(|(i, r)| {
                let at = |e: SwarmError| BatchError::new(format!("states[{i}].{}", e.field), e.reason);
                let robot = Robot::new(i as u64, r.radius, self.limits, r.target, config).map_err(at)?;
                let (d, _) = robot.decide(&Measured::exact(0.0, &r.state), &around, 0.0).map_err(&rename)?;
                Ok((d.command, d.proved_free, d.fallback))
            })
            .collect()
    }
}

/// An (N, k) float64 array from anything NumPy converts (float32, ints, nested lists); a
/// failed conversion is a wrong type, named by `field`.
pub fn array2<'py>(obj: &Bound<'py, PyAny>, field: &str) -> PyResult<PyArrayLike2<'py, f64, AllowTypeChange>> {
    if obj.is_instance_of::<pyo3::types::PyString>() {
        return Err(crate::errors::wrong_type(field, "a 2-D array of numbers", obj));
    }
    obj.extract::<PyArrayLike2<'py, f64, AllowTypeChange>>().map_err(|e| {
        pyo3::exceptions::PyTypeError::new_err(format!(
            "{field}: expected a 2-D array of numbers: {}",
            e.value(obj.py())
        ))
    })
}

/// Converts the arguments shared by `decide_batch` and the timing entry point (with the GIL:
/// Python objects are read here, and the arrays copied so nothing changes while it is released).
#[allow(clippy::too_many_arguments)]
fn batch_arg(
    states: &Bound<'_, PyAny>,
    limits: &PyLimits,
    config: Option<PyRef<'_, PyConfig>>,
    radius: f64,
    secondaries: Option<&Bound<'_, PyAny>>,
    preferred: Option<&Bound<'_, PyAny>>,
    mutual: bool,
) -> PyResult<BatchInput> {
    let rows = array2(states, "states")?.as_array().to_owned();
    let preferred = match preferred {
        Some(p) => Some(array2(p, "preferred")?.as_array().to_owned()),
        None => None,
    };
    let extra = match secondaries {
        Some(s) => secondaries_arg(s, "secondaries")?.iter().map(|s| s.get().0.clone()).collect(),
        None => Vec::new(),
    };
    let config = config.map_or_else(PyConfig::default, |c| c.clone());
    Ok(BatchInput { rows, preferred, limits: limits.0, radius, extra, config: config.core, mutual })
}

/// Decides the next command of N agents at once, in parallel, with the GIL released, through
/// the swarm façade (`Swarm`; its grid broad phase makes a batch O(N)).
///
/// `states` is an (N, k) array (float64; float32, ints or nested lists are converted), one
/// row per agent, columns:
///
/// - k = 6: x, y, z (m), speed (m/s), yaw, pitch (rad); radius is `radius`, preferred
///   command is `preferred` if given, else the current (speed, yaw, pitch);
/// - k = 7: the same and the agent's radius (m);
/// - k = 10: the same and its goal x, y, z: the preferred command heads to the goal at up to
///   `limits.speed_max`, slowing near it so its turning circle fits (at most
///   `limits.yaw_rate_max · distance / 2`), as `Swarm` agents with a goal do.
///
/// Every agent has `limits`. Each row decides against `secondaries` (shared obstacles or
/// movers: spheres and boxes become the swarm's obstacles; constant-velocity, waypoint and
/// random movers its movers, a random mover's dt must be config.dt; a cooperative neighbour
/// with a shared command is refused) and, if `mutual`, against every other row as a random
/// mover (anything its limits allow: sound whatever the others do), all deciding at once.
/// `config` defaults to `Config()`; a user-defined cost is not available here (it would need
/// the GIL): use `decide(..., cost=...)`.
///
/// Returns an (N, 3) float64 array of commands (speed, yaw, pitch); with `return_flags`,
/// a tuple (commands, proved_free (N,) bool, fallback (N,) bool).
#[pyfunction]
#[pyo3(signature = (states, limits, config=None, *, radius=0.5, secondaries=None, preferred=None, mutual=true,
    return_flags=false))]
#[allow(clippy::too_many_arguments)]
pub fn decide_batch<'py>(
    py: Python<'py>,
    states: &Bound<'py, PyAny>,
    limits: PyRef<'py, PyLimits>,
    config: Option<PyRef<'py, PyConfig>>,
    radius: f64,
    secondaries: Option<&Bound<'py, PyAny>>,
    preferred: Option<&Bound<'py, PyAny>>,
    mutual: bool,
    return_flags: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let input = batch_arg(states, &limits, config, radius, secondaries, preferred, mutual)?;
    let outcomes = py.detach(|| input.decide())?;
    let n = outcomes.len();
    let mut commands = Array2::<f64>::zeros((n, 3));
    for (mut row, (c, _, _)) in commands.outer_iter_mut().zip(&outcomes) {
        row[0] = c.speed;
        row[1] = c.yaw;
        row[2] = c.pitch;
    }
    let commands: Bound<'py, PyArray2<f64>> = commands.into_pyarray(py);
    if !return_flags {
        return Ok(commands.into_any());
    }
    let proved: Bound<'py, PyArray1<bool>> = outcomes.iter().map(|o| o.1).collect::<Array1<bool>>().into_pyarray(py);
    let fallback: Bound<'py, PyArray1<bool>> = outcomes.iter().map(|o| o.2).collect::<Array1<bool>>().into_pyarray(py);
    Ok((commands, proved, fallback).into_pyobject(py)?.into_any())
}

/// Benchmark entry point: reads and copies the arguments once (as `decide_batch` does), then
/// runs the batch `repeats` times in Rust only (row conversion, the swarm and its decisions,
/// the same code as `decide_batch`) and returns each run's wall time (s): no Python object
/// is touched in the timed part. Same arguments as `decide_batch`.
#[pyfunction]
#[pyo3(signature = (states, limits, config=None, *, radius=0.5, secondaries=None, preferred=None, mutual=true,
    repeats=5))]
#[allow(clippy::too_many_arguments)]
pub fn _batch_rust_seconds<'py>(
    py: Python<'py>,
    states: &Bound<'py, PyAny>,
    limits: PyRef<'py, PyLimits>,
    config: Option<PyRef<'py, PyConfig>>,
    radius: f64,
    secondaries: Option<&Bound<'py, PyAny>>,
    preferred: Option<&Bound<'py, PyAny>>,
    mutual: bool,
    repeats: usize,
) -> PyResult<Vec<f64>> {
    let input = batch_arg(states, &limits, config, radius, secondaries, preferred, mutual)?;
    let times = py.detach(|| {
        (0..repeats)
            .map(|_| {
                let start = std::time::Instant::now();
                let out = input.decide()?;
                std::hint::black_box(out);
                Ok(start.elapsed().as_secs_f64())
            })
            .collect::<Result<Vec<f64>, BatchError>>()
    })?;
    Ok(times)
}
