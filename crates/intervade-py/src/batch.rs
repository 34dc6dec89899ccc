//! Batch decisions: one row per agent, decided in parallel (rayon) without the GIL.
//!
//! This module converts rows into the core's agents and secondaries and calls
//! `intervade::decide` once per row; the decision logic (broad phase included) is the core's.

use crate::decide::{secondaries_arg, PyConfig};
use crate::model::PyLimits;
use crate::secondary::OwnedSecondary;
use intervade::decide::{Buffers, SecondaryResult};
use intervade::secondary::{Motion, RandomMover, SensedState};
use intervade::{Agent, AgentState, Command, CommandBox, Config, Limits, Secondary, Vec3};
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

/// Everything a batch reads, owned by Rust (no Python object): rows and settings.
pub struct BatchInput {
    rows: Array2<f64>,
    preferred: Option<Array2<f64>>,
    limits: Limits,
    radius: f64,
    extra: Vec<OwnedSecondary>,
    config: Config,
    paving_boxes: usize,
    mutual: bool,
}

/// One row converted: the agent, its preferred command, and itself as a random mover.
type Row = (Agent, Command, Option<Secondary<'static>>);

/// A batch ready to run: agents, preferred commands, secondaries.
struct Batch<'a> {
    agents: Vec<Agent>,
    preferred: Vec<Command>,
    /// Each row as a random mover, for the other rows (empty unless mutual).
    movers: Vec<Secondary<'static>>,
    extra: &'a [OwnedSecondary],
    config: Config,
    paving_boxes: usize,
}

/// One row's outcome: command, proved free, fallback used.
pub type Outcome = (Command, bool, bool);

impl BatchInput {
    /// Row `i` as the core's agent, preferred command and (if mutual) random mover.
    fn row(&self, i: usize) -> Result<Row, BatchError> {
        let r = self.rows.row(i);
        let k = r.len();
        let at = |e| BatchError::at(i, e);
        let dt = self.config.dt;
        let position = Vec3::new(r[0], r[1], r[2]);
        let state = AgentState::new(position, r[3], r[4], r[5]).map_err(at)?;
        let agent = Agent::new(state, self.limits, if k >= 7 { r[6] } else { self.radius }).map_err(at)?;
        let c = match (k, &self.preferred) {
            (10, _) => {
                let goal = Vec3::new(r[7], r[8], r[9]);
                if !goal.is_finite() {
                    return Err(at(intervade::Error::new("goal", "must be finite (not NaN or infinite)")));
                }
                Command::toward(position, goal, self.limits.speed_max, dt)
            }
            (_, Some(p)) => Command::new(p[(i, 0)], p[(i, 1)], p[(i, 2)]),
            _ => Command::new(state.speed, state.yaw, state.pitch),
        };
        let mover = if self.mutual {
            let mover = RandomMover { state: SensedState::exact(&state), limits: self.limits, dt };
            Some(Secondary::new(Motion::Random(mover), agent.radius).map_err(at)?)
        } else {
            None
        };
        Ok((agent, c, mover))
    }

    /// Converts the rows and decides every row (in parallel): the whole batch,
    /// from Rust-owned rows to commands.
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
        let mut batch = Batch {
            agents: Vec::with_capacity(n),
            preferred: Vec::with_capacity(n),
            movers: Vec::with_capacity(if self.mutual { n } else { 0 }),
            extra: &self.extra,
            config: self.config,
            paving_boxes: self.paving_boxes,
        };
        for i in 0..n {
            let (agent, c, mover) = self.row(i)?;
            batch.agents.push(agent);
            batch.preferred.push(c);
            batch.movers.extend(mover);
        }
        batch.run().map_err(|(i, e)| BatchError::new(format!("states[{i}].decision.{}", e.field), e.reason))
    }
}

impl Batch<'_> {
    /// Decides every row in parallel: row `i` against the shared secondaries and, if mutual,
    /// every other row as a random mover (the core's broad phase skips the far ones).
    fn run(&self) -> Result<Vec<Outcome>, (usize, intervade::Error)> {
        let n = self.agents.len();
        let capacity = self.extra.len() + self.movers.len();
        let empty = CommandBox::point(Command::new(0.0, 0.0, 0.0));
        let extra = self.extra.len();
        (0..n)
            .into_par_iter()
            .map_init(
                || {
                    // Per-job buffers, reused by every row the job decides. `around` holds the
                    // shared secondaries, then every mover but the one of row `excluded`, in
                    // row order (moving the gap costs one copy per row between two rows).
                    let mut around: Vec<Secondary> = Vec::with_capacity(capacity);
                    around.extend(self.extra.iter().map(OwnedSecondary::core_unchecked));
                    around.extend(self.movers.iter().skip(1).copied());
                    let prepared = vec![None; capacity];
                    let results = vec![SecondaryResult::default(); capacity];
                    let boxes = (vec![empty; self.paving_boxes], vec![empty; self.paving_boxes]);
                    (around, 0usize, prepared, results, boxes)
                },
                |(around, excluded, prepared, results, (free, stack)), i| {
                    if !self.movers.is_empty() {
                        // Slot `extra + j` holds mover j below the gap, mover j + 1 from it on.
                        for j in i.min(*excluded)..i.max(*excluded) {
                            around[extra + j] = if i > *excluded { self.movers[j] } else { self.movers[j + 1] };
                        }
                        *excluded = i;
                    }
                    let buffers = Buffers { prepared, results, free, stack };
                    let d = intervade::decide(&self.agents[i], &self.preferred[i], around, &self.config, buffers)
                        .map_err(|e| (i, e))?;
                    Ok((d.command, d.proved_free, d.fallback.is_some()))
                },
            )
            .collect()
    }
}

/// An (N, k) float64 array from anything NumPy converts (float32, ints, nested lists); a
/// failed conversion is a wrong type, named by `field`.
fn array2<'py>(obj: &Bound<'py, PyAny>, field: &str) -> PyResult<PyArrayLike2<'py, f64, AllowTypeChange>> {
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
    Ok(BatchInput {
        rows,
        preferred,
        limits: limits.0,
        radius,
        extra,
        config: config.core,
        paving_boxes: config.paving_boxes(),
        mutual,
    })
}

/// Decides the next command of N agents at once, in parallel, with the GIL released.
///
/// `states` is an (N, k) array (float64; float32, ints or nested lists are converted), one
/// row per agent, columns:
///
/// - k = 6: x, y, z (m), speed (m/s), yaw, pitch (rad); radius is `radius`, preferred
///   command is `preferred` if given, else the current (speed, yaw, pitch);
/// - k = 7: the same and the agent's radius (m);
/// - k = 10: the same and its goal x, y, z: the preferred command is `Command.toward` the
///   goal at `limits.speed_max`.
///
/// Every agent has `limits`. Each row decides against `secondaries` (shared obstacles or
/// movers) and, if `mutual`, against every other row as a random mover (anything its limits
/// allow: sound whatever the others do). `config` defaults to `Config()`; a user-defined
/// cost is not available here (it would need the GIL): use `decide(..., cost=...)`.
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
/// runs the batch `repeats` times in Rust only (row conversion and decisions, the same code as
/// `decide_batch`) and returns each run's wall time (s): no Python object is touched in the
/// timed part. Same arguments as `decide_batch`.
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
