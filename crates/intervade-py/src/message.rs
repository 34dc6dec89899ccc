//! What the swarm's decisions read and send (`intervade_swarm`): measured states and the
//! protocol's messages.

use crate::convert::{interval, interval_box, name_of, tuple3, vec3};
use crate::json::{to_json, to_py};
use crate::model::{PyCommand, PyInterval, PyLimits, PySensedState};
use crate::swarm_config::{from_value, swarm_err};
use intervade::secondary::SensedState;
use intervade::{AgentState, IBox3, Interval};
use intervade_swarm::{Measured, Message};
use pyo3::prelude::*;

/// A state measured at `time` (s, the swarm's clock): every quantity may be an interval
/// (sensing bounds). `position` is 3 numbers (a point) or 3 intervals (a box, e.g.
/// ((lo, hi), (lo, hi), (lo, hi))); speed, yaw and pitch are numbers or intervals (lo, hi).
#[pyclass(name = "Measured", module = "intervade", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PyMeasured(pub Measured);

#[pymethods]
impl PyMeasured {
    #[new]
    #[pyo3(signature = (time, position, speed=IntervalArg::ZERO, yaw=IntervalArg::ZERO, pitch=IntervalArg::ZERO))]
    fn new(
        time: f64,
        position: &Bound<'_, PyAny>,
        speed: IntervalArg,
        yaw: IntervalArg,
        pitch: IntervalArg,
    ) -> PyResult<Self> {
        let py = position.py();
        let state = SensedState {
            position: interval_box(position, "measured.position")?,
            speed: speed.interval(py, "measured.speed")?,
            yaw: yaw.interval(py, "measured.yaw")?,
            pitch: pitch.interval(py, "measured.pitch")?,
        };
        let m = Measured { time, state };
        m.validate("measured").map_err(swarm_err)?;
        Ok(Self(m))
    }

    /// A state known exactly at `time`: position (x, y, z), speed, yaw and pitch.
    #[staticmethod]
    #[pyo3(signature = (time, position, speed=0.0, yaw=0.0, pitch=0.0))]
    fn exact(time: f64, position: &Bound<'_, PyAny>, speed: f64, yaw: f64, pitch: f64) -> PyResult<Self> {
        // Checked as a measured state (errors name `measured.<field>`, as the constructor's).
        let state = AgentState { position: vec3(position, "measured.position")?, speed, yaw, pitch };
        let m = Measured::exact(time, &state);
        m.validate("measured").map_err(swarm_err)?;
        Ok(Self(m))
    }

    /// When it was measured (s).
    #[getter]
    fn time(&self) -> f64 {
        self.0.time
    }
    /// Position box (x, y, z intervals).
    #[getter]
    fn position(&self) -> (PyInterval, PyInterval, PyInterval) {
        let p = self.0.state.position;
        (PyInterval(p.x), PyInterval(p.y), PyInterval(p.z))
    }
    /// Speed interval (m/s).
    #[getter]
    fn speed(&self) -> PyInterval {
        PyInterval(self.0.state.speed)
    }
    /// Yaw interval (rad).
    #[getter]
    fn yaw(&self) -> PyInterval {
        PyInterval(self.0.state.yaw)
    }
    /// Pitch interval (rad).
    #[getter]
    fn pitch(&self) -> PyInterval {
        PyInterval(self.0.state.pitch)
    }
    /// The state's intervals as a `SensedState`.
    #[getter]
    fn state(&self) -> PySensedState {
        PySensedState(self.0.state)
    }

    fn __repr__(&self) -> String {
        let s = &self.0.state;
        let i = |v: Interval| PyInterval(v).__repr__();
        format!(
            "Measured(time={:?}, position=({}, {}, {}), speed={}, yaw={}, pitch={})",
            self.0.time,
            i(s.position.x),
            i(s.position.y),
            i(s.position.z),
            i(s.speed),
            i(s.yaw),
            i(s.pitch)
        )
    }
}

/// An interval argument (a number, a pair or an `Interval`), converted once its field is known.
pub enum IntervalArg {
    /// The default, a point.
    Number(f64),
    /// What was given.
    Object(Py<PyAny>),
}

impl IntervalArg {
    /// The point 0.
    pub const ZERO: Self = Self::Number(0.0);

    /// The interval, errors naming `field`.
    pub fn interval(&self, py: Python<'_>, field: &str) -> PyResult<Interval> {
        match self {
            Self::Number(x) => crate::convert::checked_interval(*x, *x, field),
            Self::Object(o) => interval(o.bind(py), field),
        }
    }
}

impl<'a, 'py> FromPyObject<'a, 'py> for IntervalArg {
    type Error = PyErr;
    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        Ok(Self::Object(obj.to_owned().unbind()))
    }
}

/// A box whose corners are `p ± bound` on each axis, rounded outward (it holds every point
/// within `bound` of `p`).
pub fn widened(p: intervade::Vec3, bound: f64) -> IBox3 {
    let axis = |x: f64| {
        if bound == 0.0 {
            Interval::new_unchecked(x, x)
        } else {
            Interval::new_unchecked((x - bound).next_down(), (x + bound).next_up())
        }
    };
    IBox3::new(axis(p.x), axis(p.y), axis(p.z))
}

/// One robot's message to its neighbours (`intervade_swarm::Message`): sender id, its
/// priority for the decision at `state.time`, radius, limits, measured state, the command
/// it took (None before it decided), its continuation and its declared execution error.
/// `to_dict()` and `Message.from_dict()` carry it over any middleware (JSON-compatible values
/// only); `to_json()` and `Message.from_json()` are the wire format of the robot nodes.
#[pyclass(name = "Message", module = "intervade", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyMessage(pub Message);

#[pymethods]
impl PyMessage {
    /// The message of a dict from `to_dict()` (validated).
    #[staticmethod]
    fn from_dict(d: &Bound<'_, PyAny>) -> PyResult<Self> {
        if !d.is_instance_of::<pyo3::types::PyDict>() {
            return Err(crate::errors::wrong_type("message", "a dict (from Message.to_dict())", d));
        }
        let m: Message = from_value(to_json(d, "message")?, "message")?;
        m.validate("message").map_err(swarm_err)?;
        Ok(Self(m))
    }

    /// Every field as a dict of JSON-compatible values (the serde form).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::to_value(self.0).unwrap_or_default())
    }

    /// The message of its JSON (bytes or str: the wire format of `crates/intervade-node`'s
    /// codec), validated; errors name the field. A twentieth of `from_dict(json.loads(..))`'s
    /// time, which a node pays for every message it hears.
    #[staticmethod]
    fn from_json(payload: &Bound<'_, PyAny>) -> PyResult<Self> {
        let bytes: Vec<u8> = match payload.extract::<String>() {
            Ok(text) => text.into_bytes(),
            Err(_) => payload.extract().map_err(|_| crate::errors::wrong_type("message", "bytes or str", payload))?,
        };
        let mut json = serde_json::Deserializer::from_slice(&bytes);
        let m: Message = serde_path_to_error::deserialize(&mut json).map_err(|e| {
            let path = e.path().to_string();
            let field = if path == "." { "message".to_string() } else { format!("message.{path}") };
            crate::errors::invalid(&field, &e.into_inner().to_string())
        })?;
        json.end().map_err(|e| crate::errors::invalid("message", &e.to_string()))?;
        m.validate("message").map_err(swarm_err)?;
        Ok(Self(m))
    }

    /// Its JSON as bytes (compact; byte for byte what `crates/intervade-node`'s codec sends).
    fn to_json<'py>(&self, py: Python<'py>) -> Bound<'py, pyo3::types::PyBytes> {
        let bytes = serde_json::to_vec(&self.0).unwrap_or_else(|e| unreachable!("a message always serialises: {e}"));
        pyo3::types::PyBytes::new(py, &bytes)
    }

    /// The sender's id.
    #[getter]
    fn id(&self) -> u64 {
        self.0.id
    }
    /// Its priority for the decision at `state.time` (greater decides first; ties: lower id).
    #[getter]
    fn priority(&self) -> u64 {
        self.0.priority
    }
    /// Its body radius (m).
    #[getter]
    fn radius(&self) -> f64 {
        self.0.radius
    }
    /// Its declared limits.
    #[getter]
    fn limits(&self) -> PyLimits {
        PyLimits(self.0.limits)
    }
    /// Its state, measured at `state.time` (the message's time stamp).
    #[getter]
    fn state(&self) -> PyMeasured {
        PyMeasured(self.0.state)
    }
    /// The command it took at `state.time`, held for one step; None before it decided.
    #[getter]
    fn command(&self) -> Option<PyCommand> {
        self.0.command.map(PyCommand)
    }
    /// What it does after that step: "hold", "brake" or "stop".
    #[getter]
    fn continuation(&self) -> String {
        name_of(&self.0.continuation)
    }
    /// Its declared execution error, a dict (`delay`, `speed`, `heading`, `position`,
    /// `position_rate`; all 0 when absent from the dict it was read from).
    #[getter]
    fn execution<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        crate::execution::to_dict(py, &self.0.execution)
    }

    fn __repr__(&self) -> String {
        let m = &self.0;
        let c = m.command.map_or_else(|| "None".to_string(), |c| PyCommand(c).__repr__());
        format!(
            "Message(id={}, time={:?}, position={:?}, command={c})",
            m.id,
            m.state.time,
            tuple3(m.state.state.position.mid())
        )
    }
}

/// What `message` proves of its sender's state at `now` (the receiver's clock), when every
/// robot holds its command for `dt` and clocks differ by at most `clock_offset` (s): the
/// state and how it was taken, "committed" or "stale" (`docs/decentralised.md`).
#[pyfunction]
pub fn sender_state(message: PyRef<'_, PyMessage>, now: f64, dt: f64, clock_offset: f64) -> (PySensedState, String) {
    let (state, model) = intervade_swarm::sender_state(&message.0, now, dt, clock_offset);
    (PySensedState(state), crate::convert::name_of(&model))
}
