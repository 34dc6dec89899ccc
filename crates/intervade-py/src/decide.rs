//! The decision: configuration, one decision, its result, and the geometric test.

use crate::convert::{name_of, parse_name};
use crate::errors::{core, invalid};
use crate::model::{PyAgent, PyCommand, PyCommandBox, PyInclusion, PyLimits, PySector};
use crate::secondary::PySecondary;
use intervade::decide::{Buffers, PavingCounts, Pending, SecondaryResult};
use intervade::inclusion::TimeBisection;
use intervade::{Command, CommandBox, Config, Continuation, Fallback, Method, Secondary, Strategy};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyInt};
use std::cell::RefCell;

/// Names accepted for `strategy`.
pub const STRATEGIES: &str = "goal_directed, fastest, least_change, most_clearance";
/// Names accepted for `fallback`.
pub const FALLBACKS: &str = "max_clearance, brake";
/// Names accepted for `continuation`.
pub const CONTINUATIONS: &str = "hold, brake, stop";

/// A count argument: any Python int, however large. The conversion never fails on the
/// value (an `OverflowError`): [`count`] refuses a negative one naming the field, and a huge
/// one saturates, for the core's check of the field's bound to refuse it.
#[derive(Clone, Copy)]
pub enum CountArg {
    /// An int that fits in `i64`.
    Value(i64),
    /// Above `i64::MAX`.
    Huge,
    /// Below `i64::MIN`.
    Negative,
}

impl From<usize> for CountArg {
    fn from(n: usize) -> Self {
        i64::try_from(n).map_or(Self::Huge, Self::Value)
    }
}

impl<'a, 'py> FromPyObject<'a, 'py> for CountArg {
    type Error = PyErr;
    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        match obj.extract::<i64>() {
            Ok(v) => Ok(Self::Value(v)),
            Err(_) if obj.is_instance_of::<PyInt>() => Ok(if obj.lt(0)? { Self::Negative } else { Self::Huge }),
            Err(e) => Err(e),
        }
    }
}

/// A count (`>= 0`) from a Python int, as a `ValueError` naming `field` if negative; one
/// beyond `usize` is `usize::MAX` (above every bound the core checks).
pub fn count(field: &str, v: CountArg) -> PyResult<usize> {
    match v {
        CountArg::Value(v) => usize::try_from(v).map_err(|_| invalid(field, "must be non-negative")),
        CountArg::Huge => Ok(usize::MAX),
        CountArg::Negative => Err(invalid(field, "must be non-negative")),
    }
}

/// Settings of a decision (keyword-only): method "seed" | "bisect" | "paving" with its
/// parameters (`steps` per dimension for seed and bisect; `eps` and `max_boxes` for paving),
/// `strategy` ("goal_directed", "fastest", "least_change", "most_clearance"), `fallback`
/// ("max_clearance", "brake") when nothing is proved free, step `dt` (s), look-ahead
/// `horizon` >= dt (s; None: dt), `continuation` over [dt, horizon] ("hold" the command,
/// "brake": heading held, speed down by accel_max·dt a step to speed_min, or "stop": braking
/// to rest, each test ending once at rest, passive safety: needs speed_min 0, fallback
/// "brake" and `horizon >= stop_horizon(limits)`), `margin` (m)
/// added to the radii, `time_slices` per inclusion test, candidate `grid` per dimension,
/// `refine` (bisect: test a candidate inside collision boxes on its own against those
/// secondaries; False: the free set is U minus the boxes, fewer tests), `execution` (the
/// declared execution error, a dict of `delay`, `speed`, `heading`, `position`,
/// `position_rate`, each absent key 0; None: exact execution).
#[pyclass(name = "Config", module = "intervade", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyConfig {
    /// The core's configuration.
    pub core: Config,
    steps: [usize; 3],
    eps: f64,
    max_boxes: usize,
}

impl PyConfig {
    /// The method's name.
    pub fn method_name(&self) -> &'static str {
        method_name(&self.core.method)
    }

    /// Paving boxes a decision with this configuration needs.
    pub fn paving_boxes(&self) -> usize {
        match self.core.method {
            Method::Paving { max_boxes, .. } => max_boxes,
            _ => 0,
        }
    }
}

impl Default for PyConfig {
    fn default() -> Self {
        let core = Config::default();
        Self { core, steps: Method::DEFAULT_STEPS, eps: Method::DEFAULT_EPS, max_boxes: Method::DEFAULT_MAX_BOXES }
    }
}

/// The name of a method.
fn method_name(m: &Method) -> &'static str {
    match m {
        Method::Seed { .. } => "seed",
        Method::Bisect { .. } => "bisect",
        Method::Paving { .. } => "paving",
    }
}

// The keyword defaults of `Config`: the core's (`Config::default()`, `Method::DEFAULT_*`),
// converted, never written here.
fn default_method() -> String {
    method_name(&Config::default().method).to_string()
}
fn default_steps() -> (CountArg, CountArg, CountArg) {
    let [r, y, p] = Method::DEFAULT_STEPS.map(CountArg::from);
    (r, y, p)
}
fn default_max_boxes() -> CountArg {
    Method::DEFAULT_MAX_BOXES.into()
}
fn default_time_slices() -> CountArg {
    Config::default().time.max_slices.into()
}
fn default_grid() -> CountArg {
    Config::default().grid.into()
}

#[pymethods]
impl PyConfig {
    #[new]
    #[pyo3(signature = (*, method=default_method(), steps=default_steps(), eps=Method::DEFAULT_EPS,
        max_boxes=default_max_boxes(), strategy=name_of(&Config::default().strategy),
        fallback=name_of(&Config::default().fallback), dt=Config::default().dt, horizon=None,
        continuation=name_of(&Config::default().continuation), margin=Config::default().margin,
        time_slices=default_time_slices(), grid=default_grid(), refine=Config::default().refine,
        execution=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        method: String,
        steps: (CountArg, CountArg, CountArg),
        eps: f64,
        max_boxes: CountArg,
        strategy: String,
        fallback: String,
        dt: f64,
        horizon: Option<f64>,
        continuation: String,
        margin: f64,
        time_slices: CountArg,
        grid: CountArg,
        refine: bool,
        execution: Option<Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let (method, strategy, fallback, continuation) =
            (method.as_str(), strategy.as_str(), fallback.as_str(), continuation.as_str());
        let steps = [count("config.steps", steps.0)?, count("config.steps", steps.1)?, count("config.steps", steps.2)?];
        let max_boxes = count("config.max_boxes", max_boxes)?;
        let method = match method {
            "seed" => Method::Seed { steps },
            "bisect" => Method::Bisect { steps },
            "paving" => Method::Paving { eps, max_boxes },
            other => {
                return Err(invalid(
                    "config.method",
                    &format!("unknown value `{other}` (expected one of: seed, bisect, paving)"),
                ))
            }
        };
        let core = Config {
            dt,
            horizon: horizon.unwrap_or(dt),
            continuation: parse_name::<Continuation>("config.continuation", continuation, CONTINUATIONS)?,
            margin,
            method,
            strategy: parse_name::<Strategy>("config.strategy", strategy, STRATEGIES)?,
            fallback: parse_name::<Fallback>("config.fallback", fallback, FALLBACKS)?,
            time: TimeBisection { max_slices: count("config.time_slices", time_slices)? },
            grid: count("config.grid", grid)?,
            refine,
            execution: crate::execution::from_dict("config.execution", execution.as_ref())?,
        };
        core.validate().map_err(crate::errors::core)?;
        Ok(Self { core, steps, eps, max_boxes })
    }

    /// "seed", "bisect" or "paving".
    #[getter]
    fn method(&self) -> &'static str {
        self.method_name()
    }
    /// Bisections per dimension (speed, yaw, pitch) for seed and bisect.
    #[getter]
    fn steps(&self) -> (usize, usize, usize) {
        (self.steps[0], self.steps[1], self.steps[2])
    }
    /// Smallest paving box width relative to U's.
    #[getter]
    fn eps(&self) -> f64 {
        self.eps
    }
    /// Most boxes a paving tests.
    #[getter]
    fn max_boxes(&self) -> usize {
        self.max_boxes
    }
    /// Choice among proved-free commands.
    #[getter]
    fn strategy(&self) -> String {
        name_of(&self.core.strategy)
    }
    /// Choice when nothing is proved free.
    #[getter]
    fn fallback(&self) -> String {
        name_of(&self.core.fallback)
    }
    /// Step (s).
    #[getter]
    fn dt(&self) -> f64 {
        self.core.dt
    }
    /// Look-ahead (s).
    #[getter]
    fn horizon(&self) -> f64 {
        self.core.horizon
    }
    /// What the primary does over [dt, horizon]: "hold", "brake" or "stop".
    #[getter]
    fn continuation(&self) -> String {
        name_of(&self.core.continuation)
    }
    /// The longest stop (s) of an agent with `limits` under this step and execution error:
    /// `execution.delay + dt + (speed_max + execution.speed)/accel_max`, rounded up (the
    /// least horizon of `continuation="stop"`).
    fn stop_horizon(&self, limits: &PyLimits) -> f64 {
        intervade::stop_horizon(&limits.0, self.core.dt, &self.core.execution)
    }
    /// Raises ValueError naming the field unless an agent with `limits` can decide under
    /// `continuation="stop"` with these settings (speed_min 0, accel_max > 0, the horizon
    /// holding its longest stop); does nothing under another continuation.
    fn check_stop(&self, limits: &PyLimits) -> PyResult<()> {
        self.core.check_stop(&limits.0).map_err(core)
    }
    /// Extra distance added to the sum of radii (m).
    #[getter]
    fn margin(&self) -> f64 {
        self.core.margin
    }
    /// Time slices per inclusion test.
    #[getter]
    fn time_slices(&self) -> usize {
        self.core.time.max_slices
    }
    /// Candidates per dimension of the grid over U (seed, bisect).
    #[getter]
    fn grid(&self) -> usize {
        self.core.grid
    }
    /// Bisect: whether candidates inside collision boxes are tested on their own.
    #[getter]
    fn refine(&self) -> bool {
        self.core.refine
    }
    /// The declared execution error, as a dict.
    #[getter]
    fn execution<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        crate::execution::to_dict(py, &self.core.execution)
    }

    /// The settings as keyword arguments of `Config`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("method", self.method_name())?;
        d.set_item("steps", self.steps())?;
        d.set_item("eps", self.eps)?;
        d.set_item("max_boxes", self.max_boxes)?;
        d.set_item("strategy", self.strategy())?;
        d.set_item("fallback", self.fallback())?;
        d.set_item("dt", self.core.dt)?;
        d.set_item("horizon", self.core.horizon)?;
        d.set_item("continuation", self.continuation())?;
        d.set_item("margin", self.core.margin)?;
        d.set_item("time_slices", self.core.time.max_slices)?;
        d.set_item("grid", self.core.grid)?;
        d.set_item("refine", self.core.refine)?;
        // None when exact: the keyword's default.
        if self.core.execution.is_zero() {
            d.set_item("execution", py.None())?;
        } else {
            d.set_item("execution", self.execution(py)?)?;
        }
        Ok(d)
    }

    /// A copy with some settings changed (same keywords as `Config`).
    #[pyo3(signature = (**changes))]
    fn replace<'py>(slf: &Bound<'py, Self>, changes: Option<&Bound<'py, PyDict>>) -> PyResult<Bound<'py, PyAny>> {
        let d = slf.get().to_dict(slf.py())?;
        if let Some(c) = changes {
            d.update(c.as_mapping())?;
        }
        slf.get_type().call((), Some(&d))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let d = self.to_dict(py)?;
        let parts: PyResult<Vec<String>> = d.iter().map(|(k, v)| Ok(format!("{}={}", k.str()?, v.repr()?))).collect();
        Ok(format!("Config({})", parts?.join(", ")))
    }
}

/// The outcome for one secondary: `test` of the whole admissible box U (of the preferred
/// command on the fast path), the collision box J (seed, bisect): commands outside it are
/// free of this secondary; None means all of U is; and `pieces`, up to 4 boxes inside J
/// (bisect splits a large J): commands in none of them are free of this secondary.
#[pyclass(name = "SecondaryResult", module = "intervade", frozen)]
#[derive(Clone)]
pub struct PySecondaryResult {
    test: PyInclusion,
    collision_box: Option<PyCommandBox>,
    pieces: Vec<PyCommandBox>,
}

#[pymethods]
impl PySecondaryResult {
    /// Inclusion test of U (or of the preferred command on the fast path).
    #[getter]
    fn test(&self) -> PyInclusion {
        self.test
    }
    /// Collision box J, or None.
    #[getter]
    fn collision_box(&self) -> Option<PyCommandBox> {
        self.collision_box
    }
    /// The collision set as boxes inside J (the one box J for seed and the fast path, none
    /// for paving): commands in none of them are free of this secondary.
    #[getter]
    fn pieces(&self) -> Vec<PyCommandBox> {
        self.pieces.clone()
    }
    fn __repr__(&self) -> String {
        let b = self.collision_box.map_or("None".to_string(), |b| b.__repr__());
        format!("SecondaryResult(test={}, collision_box={b}, pieces={})", self.test.__repr__(), self.pieces.len())
    }
}

/// Counts of a paving: proved-free boxes kept (`free`) and lost for lack of room
/// (`free_dropped`), boxes where every command collides, boxes left undecided, boxes tested.
#[pyclass(name = "PavingCounts", module = "intervade", frozen, get_all)]
#[derive(Clone)]
pub struct PyPavingCounts {
    /// Proved-free boxes kept.
    free: usize,
    /// Proved-free boxes that did not fit (lost, never unsound).
    free_dropped: usize,
    /// Boxes where every command collides.
    colliding: usize,
    /// Boxes left undecided.
    undecided: usize,
    /// Boxes tested.
    tested: usize,
}

impl From<PavingCounts> for PyPavingCounts {
    fn from(c: PavingCounts) -> Self {
        let PavingCounts { free, free_dropped, colliding, undecided, tested } = c;
        Self { free, free_dropped, colliding, undecided, tested }
    }
}

#[pymethods]
impl PyPavingCounts {
    fn __repr__(&self) -> String {
        format!(
            "PavingCounts(free={}, free_dropped={}, colliding={}, undecided={}, tested={})",
            self.free, self.free_dropped, self.colliding, self.undecided, self.tested
        )
    }
}

/// The chosen command and how it was chosen.
///
/// `command` is in the method's free set when `proved_free` (a proof for bisect and paving);
/// `fallback` names the fallback ("max_clearance" or "brake") when nothing was proved free,
/// else None; `preferred_free` says the preferred command itself was proved free (the fast
/// path: no free set computed). `results` has one entry per secondary; `free_boxes` lists
/// the paving's proved-free boxes (empty for other methods).
#[pyclass(name = "Decision", module = "intervade", frozen)]
pub struct PyDecision {
    command: PyCommand,
    proved_free: bool,
    fallback: Option<String>,
    admissible: PyCommandBox,
    tests: usize,
    preferred_free: bool,
    results: Vec<PySecondaryResult>,
    free_boxes: Vec<PyCommandBox>,
    paving: Option<PyPavingCounts>,
}

#[pymethods]
impl PyDecision {
    /// The command to apply for the next step.
    #[getter]
    fn command(&self) -> PyCommand {
        self.command
    }
    /// Whether `command` lies in the method's free set.
    #[getter]
    fn proved_free(&self) -> bool {
        self.proved_free
    }
    /// The fallback used ("max_clearance" or "brake"), or None.
    #[getter]
    fn fallback(&self) -> Option<String> {
        self.fallback.clone()
    }
    /// The admissible box U.
    #[getter]
    fn admissible(&self) -> PyCommandBox {
        self.admissible
    }
    /// Inclusion tests run.
    #[getter]
    fn tests(&self) -> usize {
        self.tests
    }
    /// Whether the preferred command was proved free outright (fast path).
    #[getter]
    fn preferred_free(&self) -> bool {
        self.preferred_free
    }
    /// One result per secondary, in order.
    #[getter]
    fn results(&self) -> Vec<PySecondaryResult> {
        self.results.clone()
    }
    /// Proved-free boxes of the paving (empty for seed and bisect).
    #[getter]
    fn free_boxes(&self) -> Vec<PyCommandBox> {
        self.free_boxes.clone()
    }
    /// Paving counts (None for seed and bisect).
    #[getter]
    fn paving(&self) -> Option<PyPavingCounts> {
        self.paving.clone()
    }
    fn __repr__(&self) -> String {
        format!(
            "Decision(command={}, proved_free={}, fallback={}, preferred_free={}, tests={}, results={}, free_boxes={})",
            self.command.__repr__(),
            if self.proved_free { "True" } else { "False" },
            self.fallback.as_ref().map_or("None".to_string(), |f| format!("'{f}'")),
            if self.preferred_free { "True" } else { "False" },
            self.tests,
            self.results.len(),
            self.free_boxes.len()
        )
    }
}

/// The secondaries of a call, borrowed from their Python objects.
pub fn secondaries_arg<'py>(obj: &Bound<'py, PyAny>, field: &str) -> PyResult<Vec<Bound<'py, PySecondary>>> {
    let iter = obj.try_iter().map_err(|_| crate::errors::wrong_type(field, "a sequence of Secondary", obj))?;
    let mut out = Vec::new();
    for (i, item) in iter.enumerate() {
        let item = item?;
        let s = item
            .cast_into::<PySecondary>()
            .map_err(|e| crate::errors::wrong_type(&format!("{field}[{i}]"), "a Secondary", &e.into_inner()))?;
        out.push(s);
    }
    Ok(out)
}

/// Chooses the next command of `agent` (the core's `decide`, or `decide_with` when `cost`
/// is given).
///
/// `preferred` is the command it would take with nobody around (e.g. `Command.toward` its
/// goal); `secondaries` are the agents and obstacles around it; `config` defaults to
/// `Config()`. `cost`, if given, is a callable `cost(command: Command) -> float` scoring
/// candidate commands of the free set (lower is better) in place of `config.strategy`; it is
/// called with the GIL held and exceptions it raises propagate.
#[pyfunction]
#[pyo3(signature = (agent, preferred, secondaries, config=None, *, cost=None))]
pub fn decide(
    py: Python<'_>,
    agent: PyRef<'_, PyAgent>,
    preferred: PyRef<'_, PyCommand>,
    secondaries: &Bound<'_, PyAny>,
    config: Option<PyRef<'_, PyConfig>>,
    cost: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyDecision> {
    let owners = secondaries_arg(secondaries, "secondaries")?;
    let around: Vec<Secondary> = owners.iter().map(|s| s.get().0.core_unchecked()).collect();
    let config = config.map_or_else(PyConfig::default, |c| c.clone());
    let (agent, preferred) = (agent.0, preferred.0);
    let n = around.len();
    let boxes = config.paving_boxes();
    let empty = CommandBox::point(Command::new(0.0, 0.0, 0.0));
    let (mut prepared, mut results) = (vec![None; n], vec![SecondaryResult::default(); n]);
    let (mut free, mut stack) = (vec![empty; boxes], vec![Pending::EMPTY; boxes]);
    let buffers = Buffers { prepared: &mut prepared, results: &mut results, free: &mut free, stack: &mut stack };
    let decision = match cost {
        None => py.detach(|| intervade::decide(&agent, &preferred, &around, &config.core, buffers)),
        Some(f) => {
            if !f.is_callable() {
                return Err(PyTypeError::new_err(format!(
                    "cost: expected a callable cost(command) -> float, got {}",
                    f.get_type().name()?
                )));
            }
            let failure: RefCell<Option<PyErr>> = RefCell::new(None);
            let score = |c: &Command| -> f64 {
                if failure.borrow().is_some() {
                    return f64::INFINITY;
                }
                let value = f.call1((PyCommand(*c),)).and_then(|v| {
                    v.extract::<f64>().map_err(|_| crate::errors::wrong_type("cost", "a float from the callable", &v))
                });
                match value {
                    Ok(v) if !v.is_nan() => v,
                    Ok(_) => {
                        *failure.borrow_mut() = Some(invalid("cost", "the callable returned NaN"));
                        f64::INFINITY
                    }
                    Err(e) => {
                        *failure.borrow_mut() = Some(e);
                        f64::INFINITY
                    }
                }
            };
            let d = intervade::decide_with(&agent, &preferred, &around, &config.core, buffers, Some(&score));
            if let Some(e) = failure.into_inner() {
                return Err(e);
            }
            d
        }
    }
    .map_err(core)?;
    let results = results[..n]
        .iter()
        .map(|r| PySecondaryResult {
            test: r.test.into(),
            collision_box: r.collision_box.map(PyCommandBox),
            pieces: r.pieces.as_slice().iter().copied().map(PyCommandBox).collect(),
        })
        .collect();
    Ok(PyDecision {
        command: PyCommand(decision.command),
        proved_free: decision.proved_free,
        fallback: decision.fallback.map(|f| name_of(&f)),
        admissible: PyCommandBox(decision.admissible),
        tests: decision.tests,
        preferred_free: decision.preferred_free,
        results,
        free_boxes: free[..decision.free_boxes].iter().copied().map(PyCommandBox).collect(),
        paving: decision.paving.map(PyPavingCounts::from),
    })
}

/// The seed report's geometric inclusion test between two sectors (Table 1): FREE (no
/// overlap), UNDECIDED (partial) or COLLIDING (one inside the other). Only for sectors in a
/// common horizontal plane (pitch 0, same origin height), else ValueError on sector.pitch;
/// end positions only, no radii: not claimed sound (use `decide` for guarantees).
#[pyfunction]
pub fn test_sector_sector(primary: PyRef<'_, PySector>, secondary: PyRef<'_, PySector>) -> PyResult<PyInclusion> {
    intervade::inclusion::test_sector_sector(&primary.0, &secondary.0).map(PyInclusion::from).map_err(core)
}
