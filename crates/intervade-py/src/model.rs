//! The model: intervals, the three-valued inclusion result, limits, states, agents, commands,
//! command boxes, sectors and sensed states (the core's `model` and `interval` modules).

use crate::convert::{interval, tuple3, vec3};
use crate::errors::{core, invalid};
use intervade::secondary::SensedState;
use intervade::{Agent, AgentState, Command, CommandBox, Inclusion, Interval, Limits, Sector};
use pyo3::prelude::*;
use pyo3::types::{PyIterator, PyTuple};

/// A closed interval [lo, hi] of finite floats, lo <= hi. `Interval(x)` is the point [x, x].
///
/// Wherever the API takes an interval it also accepts a number (a point) or a pair (lo, hi).
/// Unpacks as `lo, hi = interval`.
#[pyclass(name = "Interval", module = "intervade", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PyInterval(pub Interval);

#[pymethods]
impl PyInterval {
    #[new]
    #[pyo3(signature = (lo, hi=None))]
    fn new(lo: &Bound<'_, PyAny>, hi: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let lo = crate::convert::number(lo, "interval.lo")?;
        let hi = match hi {
            Some(h) => crate::convert::number(h, "interval.hi")?,
            None => lo,
        };
        Ok(Self(crate::convert::checked_interval(lo, hi, "interval")?))
    }

    /// Lower bound.
    #[getter]
    fn lo(&self) -> f64 {
        self.0.lo
    }

    /// Upper bound.
    #[getter]
    fn hi(&self) -> f64 {
        self.0.hi
    }

    /// Width hi - lo (rounded up; exactly 0 for a point).
    #[getter]
    fn width(&self) -> f64 {
        self.0.width()
    }

    /// Midpoint (always inside the interval).
    #[getter]
    fn mid(&self) -> f64 {
        self.0.mid()
    }

    /// Whether `x` lies in [lo, hi].
    fn contains(&self, x: f64) -> bool {
        self.0.contains(x)
    }

    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyIterator>> {
        PyTuple::new(py, [self.0.lo, self.0.hi])?.try_iter()
    }

    pub fn __repr__(&self) -> String {
        format!("Interval({:?}, {:?})", self.0.lo, self.0.hi)
    }
}

/// The three-valued result of an inclusion test (the report's notation as `str()`):
/// `FREE` is "1" (no command of the box can collide: a proof), `COLLIDING` is "0" (complete
/// overlap / every command collides), `UNDECIDED` is "[0,1]" (partial, or not decided).
#[pyclass(name = "Inclusion", module = "intervade", frozen, eq, eq_int, hash)]
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub enum PyInclusion {
    /// "1": proved free.
    #[pyo3(name = "FREE")]
    Free,
    /// "[0,1]": undecided / partial overlap.
    #[pyo3(name = "UNDECIDED")]
    Undecided,
    /// "0": complete overlap / certain collision.
    #[pyo3(name = "COLLIDING")]
    Colliding,
}

impl From<Inclusion> for PyInclusion {
    fn from(i: Inclusion) -> Self {
        match i {
            Inclusion::Free => Self::Free,
            Inclusion::Undecided => Self::Undecided,
            Inclusion::Colliding => Self::Colliding,
        }
    }
}

impl PyInclusion {
    fn core(self) -> Inclusion {
        match self {
            Self::Free => Inclusion::Free,
            Self::Undecided => Inclusion::Undecided,
            Self::Colliding => Inclusion::Colliding,
        }
    }
}

#[pymethods]
impl PyInclusion {
    /// The value written in the report's notation: "1", "[0,1]" or "0".
    #[staticmethod]
    fn parse(text: &str) -> PyResult<Self> {
        [Inclusion::Free, Inclusion::Undecided, Inclusion::Colliding]
            .into_iter()
            .find(|i| i.as_str() == text.trim())
            .map(Self::from)
            .ok_or_else(|| {
                invalid("inclusion", &format!("unknown value `{text}` (expected \"1\", \"[0,1]\" or \"0\")"))
            })
    }

    /// Whether this is the proof "1".
    #[getter]
    fn is_free(&self) -> bool {
        self.core().is_free()
    }

    /// Conjunction over several secondaries: FREE only if both are, COLLIDING if either is.
    fn and_(&self, other: PyRef<'_, PyInclusion>) -> Self {
        self.core().and(other.core()).into()
    }

    fn __str__(&self) -> &'static str {
        self.core().as_str()
    }

    pub fn __repr__(&self) -> &'static str {
        match self {
            Self::Free => "Inclusion.FREE",
            Self::Undecided => "Inclusion.UNDECIDED",
            Self::Colliding => "Inclusion.COLLIDING",
        }
    }
}

/// Kinematic limits of a 3D unicycle: speed range (m/s), acceleration (m/s²), yaw and pitch
/// rates (rad/s), greatest |pitch| (rad). pitch_rate_max = 0 keeps the elevation fixed (the
/// report's case); a rate with rate·dt >= pi makes the yaw range a full turn (holonomic).
#[pyclass(name = "Limits", module = "intervade", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PyLimits(pub Limits);

#[pymethods]
impl PyLimits {
    #[new]
    #[pyo3(signature = (speed_min, speed_max, accel_max, yaw_rate_max, pitch_rate_max=0.0, pitch_max=0.0))]
    fn new(
        speed_min: f64,
        speed_max: f64,
        accel_max: f64,
        yaw_rate_max: f64,
        pitch_rate_max: f64,
        pitch_max: f64,
    ) -> PyResult<Self> {
        Limits::new(speed_min, speed_max, accel_max, yaw_rate_max, pitch_rate_max, pitch_max).map(Self).map_err(core)
    }

    /// Limits of a holonomic robot (like ORCA's) in the unicycle model: any speed in
    /// [0, speed_max] and any heading one step `dt` away.
    #[staticmethod]
    fn holonomic(speed_max: f64, dt: f64) -> PyResult<Self> {
        crate::convert::checked_interval(dt, dt, "dt")?;
        if dt <= 0.0 {
            return Err(invalid("dt", "must be positive"));
        }
        let l = intervade_sim::holonomic(speed_max, dt);
        l.validate().map_err(core)?;
        Ok(Self(l))
    }

    /// Least speed (m/s).
    #[getter]
    fn speed_min(&self) -> f64 {
        self.0.speed_min
    }
    /// Greatest speed (m/s).
    #[getter]
    fn speed_max(&self) -> f64 {
        self.0.speed_max
    }
    /// Greatest speed change per second (m/s²).
    #[getter]
    fn accel_max(&self) -> f64 {
        self.0.accel_max
    }
    /// Greatest yaw rate (rad/s).
    #[getter]
    fn yaw_rate_max(&self) -> f64 {
        self.0.yaw_rate_max
    }
    /// Greatest pitch rate (rad/s).
    #[getter]
    fn pitch_rate_max(&self) -> f64 {
        self.0.pitch_rate_max
    }
    /// Greatest |pitch| (rad).
    #[getter]
    fn pitch_max(&self) -> f64 {
        self.0.pitch_max
    }

    pub fn __repr__(&self) -> String {
        let l = &self.0;
        format!(
            "Limits(speed_min={:?}, speed_max={:?}, accel_max={:?}, yaw_rate_max={:?}, pitch_rate_max={:?}, pitch_max={:?})",
            l.speed_min, l.speed_max, l.accel_max, l.yaw_rate_max, l.pitch_rate_max, l.pitch_max
        )
    }
}

/// The state of an agent: position (m), speed (m/s, >= 0), yaw and pitch (rad).
#[pyclass(name = "AgentState", module = "intervade", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PyAgentState(pub AgentState);

#[pymethods]
impl PyAgentState {
    #[new]
    #[pyo3(signature = (position, speed=0.0, yaw=0.0, pitch=0.0))]
    fn new(position: &Bound<'_, PyAny>, speed: f64, yaw: f64, pitch: f64) -> PyResult<Self> {
        AgentState::new(vec3(position, "state.position")?, speed, yaw, pitch).map(Self).map_err(core)
    }

    /// Position (x, y, z) in metres.
    #[getter]
    fn position(&self) -> (f64, f64, f64) {
        tuple3(self.0.position)
    }
    /// Speed (m/s).
    #[getter]
    fn speed(&self) -> f64 {
        self.0.speed
    }
    /// Yaw (rad) from +x toward +y.
    #[getter]
    fn yaw(&self) -> f64 {
        self.0.yaw
    }
    /// Pitch (rad) from the xy-plane toward +z.
    #[getter]
    fn pitch(&self) -> f64 {
        self.0.pitch
    }

    pub fn __repr__(&self) -> String {
        let s = &self.0;
        format!(
            "AgentState(position={:?}, speed={:?}, yaw={:?}, pitch={:?})",
            tuple3(s.position),
            s.speed,
            s.yaw,
            s.pitch
        )
    }
}

/// The agent that decides (the primary): its state, limits and body radius (m).
#[pyclass(name = "Agent", module = "intervade", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PyAgent(pub Agent);

#[pymethods]
impl PyAgent {
    #[new]
    fn new(state: PyRef<'_, PyAgentState>, limits: PyRef<'_, PyLimits>, radius: f64) -> PyResult<Self> {
        Agent::new(state.0, limits.0, radius).map(Self).map_err(core)
    }

    /// Current state.
    #[getter]
    fn state(&self) -> PyAgentState {
        PyAgentState(self.0.state)
    }
    /// Kinematic limits.
    #[getter]
    fn limits(&self) -> PyLimits {
        PyLimits(self.0.limits)
    }
    /// Body radius (m).
    #[getter]
    fn radius(&self) -> f64 {
        self.0.radius
    }

    /// The admissible command box U over one step `dt` (s).
    fn admissible(&self, dt: f64) -> PyResult<PyCommandBox> {
        self.0.admissible(dt).map(PyCommandBox).map_err(core)
    }

    pub fn __repr__(&self) -> String {
        format!(
            "Agent({}, {}, radius={:?})",
            PyAgentState(self.0.state).__repr__(),
            PyLimits(self.0.limits).__repr__(),
            self.0.radius
        )
    }
}

/// A command (speed m/s, yaw rad, pitch rad) held over a step. Unpacks as
/// `speed, yaw, pitch = command`.
#[pyclass(name = "Command", module = "intervade", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PyCommand(pub Command);

#[pymethods]
impl PyCommand {
    #[new]
    #[pyo3(signature = (speed, yaw, pitch=0.0))]
    fn new(speed: f64, yaw: f64, pitch: f64) -> PyResult<Self> {
        Command::checked(speed, yaw, pitch).map(Self).map_err(core)
    }

    /// The command that reaches `goal` from `start` in a straight line at up to `speed_max`,
    /// arriving (not overshooting) within a step `dt`.
    #[staticmethod]
    fn toward(start: &Bound<'_, PyAny>, goal: &Bound<'_, PyAny>, speed_max: f64, dt: f64) -> PyResult<Self> {
        let (start, goal) = (vec3(start, "start")?, vec3(goal, "goal")?);
        for (field, v) in [("start", start), ("goal", goal)] {
            if !v.is_finite() {
                return Err(invalid(field, "must be finite (not NaN or infinite)"));
            }
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(invalid("dt", "must be positive"));
        }
        if !(speed_max.is_finite() && speed_max >= 0.0) {
            return Err(invalid("speed_max", "must be non-negative"));
        }
        Ok(Self(Command::toward(start, goal, speed_max, dt)))
    }

    /// The command whose velocity is `velocity` (yaw 0 for a vertical or null velocity).
    #[staticmethod]
    fn from_velocity(velocity: &Bound<'_, PyAny>) -> PyResult<Self> {
        let v = vec3(velocity, "velocity")?;
        if !v.is_finite() {
            return Err(invalid("velocity", "must be finite (not NaN or infinite)"));
        }
        Ok(Self(Command::from_velocity(v)))
    }

    /// Speed (m/s).
    #[getter]
    fn speed(&self) -> f64 {
        self.0.speed
    }
    /// Yaw (rad).
    #[getter]
    fn yaw(&self) -> f64 {
        self.0.yaw
    }
    /// Pitch (rad).
    #[getter]
    fn pitch(&self) -> f64 {
        self.0.pitch
    }

    /// Velocity speed · d(yaw, pitch) as (vx, vy, vz).
    fn velocity(&self) -> (f64, f64, f64) {
        tuple3(self.0.velocity())
    }

    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyIterator>> {
        PyTuple::new(py, [self.0.speed, self.0.yaw, self.0.pitch])?.try_iter()
    }

    pub fn __repr__(&self) -> String {
        format!("Command(speed={:?}, yaw={:?}, pitch={:?})", self.0.speed, self.0.yaw, self.0.pitch)
    }
}

/// A box of commands [speed] x [yaw] x [pitch]: the admissible box U and its sub-boxes. Yaw
/// is unwrapped (span at most 2 pi); pitch within [-pi/2, pi/2]; speed >= 0.
#[pyclass(name = "CommandBox", module = "intervade", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PyCommandBox(pub CommandBox);

#[pymethods]
impl PyCommandBox {
    #[new]
    #[pyo3(signature = (speed, yaw, pitch=None))]
    fn new(speed: &Bound<'_, PyAny>, yaw: &Bound<'_, PyAny>, pitch: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let pitch = match pitch {
            Some(p) => interval(p, "command_box.pitch")?,
            None => Interval::point(0.0),
        };
        CommandBox::new(interval(speed, "command_box.speed")?, interval(yaw, "command_box.yaw")?, pitch)
            .map(Self)
            .map_err(core)
    }

    /// The admissible box U of an agent in `state` with `limits` over one step `dt`.
    #[staticmethod]
    fn admissible(state: PyRef<'_, PyAgentState>, limits: PyRef<'_, PyLimits>, dt: f64) -> PyResult<Self> {
        CommandBox::admissible(&state.0, &limits.0, dt).map(Self).map_err(core)
    }

    /// The degenerate box of one command.
    #[staticmethod]
    fn point(command: PyRef<'_, PyCommand>) -> Self {
        Self(CommandBox::point(command.0))
    }

    /// Speeds (m/s).
    #[getter]
    fn speed(&self) -> PyInterval {
        PyInterval(self.0.speed)
    }
    /// Yaws (rad).
    #[getter]
    fn yaw(&self) -> PyInterval {
        PyInterval(self.0.yaw)
    }
    /// Pitches (rad).
    #[getter]
    fn pitch(&self) -> PyInterval {
        PyInterval(self.0.pitch)
    }

    /// Whether `command` lies in the box (yaw compared modulo 2 pi).
    fn contains(&self, command: PyRef<'_, PyCommand>) -> bool {
        self.0.contains(&command.0)
    }

    /// The command of the box closest to `command`, dimension by dimension.
    fn clamp(&self, command: PyRef<'_, PyCommand>) -> PyCommand {
        PyCommand(self.0.clamp(&command.0))
    }

    /// The command at the box's centre.
    fn center(&self) -> PyCommand {
        PyCommand(self.0.center())
    }

    pub fn __repr__(&self) -> String {
        format!(
            "CommandBox(speed={}, yaw={}, pitch={})",
            PyInterval(self.0.speed).__repr__(),
            PyInterval(self.0.yaw).__repr__(),
            PyInterval(self.0.pitch).__repr__()
        )
    }
}

/// A spherical sector { origin + r·d(yaw, pitch) : r in [range], yaw in [yaw], pitch in
/// [pitch] }: the seed report's interval in space (end positions of a command box).
#[pyclass(name = "Sector", module = "intervade", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PySector(pub Sector);

#[pymethods]
impl PySector {
    #[new]
    #[pyo3(signature = (origin, range, yaw, pitch=None))]
    fn new(
        origin: &Bound<'_, PyAny>,
        range: &Bound<'_, PyAny>,
        yaw: &Bound<'_, PyAny>,
        pitch: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let pitch = match pitch {
            Some(p) => interval(p, "sector.pitch")?,
            None => Interval::point(0.0),
        };
        let (range, yaw) = (interval(range, "sector.range")?, interval(yaw, "sector.yaw")?);
        Sector::new(vec3(origin, "sector.origin")?, range, yaw, pitch).map(Self).map_err(core)
    }

    /// End positions after `dt` of the commands of `box` from `origin` (range = speed·dt).
    #[staticmethod]
    #[pyo3(name = "of_commands")]
    fn of_commands(origin: &Bound<'_, PyAny>, r#box: PyRef<'_, PyCommandBox>, dt: f64) -> PyResult<Self> {
        Sector::of_commands(vec3(origin, "sector.origin")?, &r#box.0, dt).map(Self).map_err(core)
    }

    /// Apex (x, y, z).
    #[getter]
    fn origin(&self) -> (f64, f64, f64) {
        tuple3(self.0.origin)
    }
    /// Ranges (m).
    #[getter]
    fn range(&self) -> PyInterval {
        PyInterval(self.0.range)
    }
    /// Yaws (rad).
    #[getter]
    fn yaw(&self) -> PyInterval {
        PyInterval(self.0.yaw)
    }
    /// Pitches (rad).
    #[getter]
    fn pitch(&self) -> PyInterval {
        PyInterval(self.0.pitch)
    }

    pub fn __repr__(&self) -> String {
        let s = &self.0;
        format!(
            "Sector(origin={:?}, range={}, yaw={}, pitch={})",
            tuple3(s.origin),
            PyInterval(s.range).__repr__(),
            PyInterval(s.yaw).__repr__(),
            PyInterval(s.pitch).__repr__()
        )
    }
}

/// What is known of another agent's state: every quantity may be an interval (bounded
/// sensing error). `position` is 3 intervals or numbers; speed, yaw and pitch are intervals
/// or numbers.
#[pyclass(name = "SensedState", module = "intervade", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PySensedState(pub SensedState);

#[pymethods]
impl PySensedState {
    #[new]
    #[pyo3(signature = (position, speed, yaw, pitch=None))]
    fn new(
        position: &Bound<'_, PyAny>,
        speed: &Bound<'_, PyAny>,
        yaw: &Bound<'_, PyAny>,
        pitch: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let pitch = match pitch {
            Some(p) => interval(p, "sensed.pitch")?,
            None => Interval::point(0.0),
        };
        let s = SensedState {
            position: crate::convert::interval_box(position, "sensed.position")?,
            speed: interval(speed, "sensed.speed")?,
            yaw: interval(yaw, "sensed.yaw")?,
            pitch,
        };
        s.validate().map_err(core)?;
        Ok(Self(s))
    }

    /// The state known exactly (degenerate intervals).
    #[staticmethod]
    fn exact(state: PyRef<'_, PyAgentState>) -> Self {
        Self(SensedState::exact(&state.0))
    }

    /// Position box (x, y, z intervals).
    #[getter]
    fn position(&self) -> (PyInterval, PyInterval, PyInterval) {
        let p = self.0.position;
        (PyInterval(p.x), PyInterval(p.y), PyInterval(p.z))
    }
    /// Speed interval.
    #[getter]
    fn speed(&self) -> PyInterval {
        PyInterval(self.0.speed)
    }
    /// Yaw interval.
    #[getter]
    fn yaw(&self) -> PyInterval {
        PyInterval(self.0.yaw)
    }
    /// Pitch interval.
    #[getter]
    fn pitch(&self) -> PyInterval {
        PyInterval(self.0.pitch)
    }

    pub fn __repr__(&self) -> String {
        let s = &self.0;
        let i = |v: Interval| PyInterval(v).__repr__();
        format!(
            "SensedState(position=({}, {}, {}), speed={}, yaw={}, pitch={})",
            i(s.position.x),
            i(s.position.y),
            i(s.position.z),
            i(s.speed),
            i(s.yaw),
            i(s.pitch)
        )
    }
}
