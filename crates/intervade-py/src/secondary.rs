//! Secondaries: every type the report names, positions and velocities possibly intervals.

use crate::convert::{interval_box, items, number, tuple3, vec3};
use crate::errors::{core, invalid};
use crate::model::{PyAgentState, PyCommand, PyInterval, PyLimits, PySensedState};
use intervade::secondary::{ConstantVelocity, Cooperative, Obstacle, RandomMover, SensedState, Waypoint, Waypoints};
use intervade::{Motion, Secondary};
use pyo3::prelude::*;

/// A secondary's motion with its data owned (the core borrows waypoints).
#[derive(Clone, Debug, PartialEq)]
pub enum OwnedMotion {
    /// Any motion that borrows nothing (everything but waypoints).
    Plain(Motion<'static>),
    /// Timed waypoints.
    Waypoints {
        /// By increasing time.
        points: Vec<Waypoint>,
        /// Per-axis bound on the deviation from the path (m).
        tolerance: f64,
    },
}

/// A validated secondary that owns its data.
#[derive(Clone, Debug, PartialEq)]
pub struct OwnedSecondary {
    /// How it may move.
    pub motion: OwnedMotion,
    /// Its radius (m).
    pub radius: f64,
}

impl OwnedSecondary {
    /// Validated through the core's constructor.
    pub fn new(motion: OwnedMotion, radius: f64) -> PyResult<Self> {
        let s = Self { motion, radius };
        s.core()?;
        Ok(s)
    }

    /// The core's view (borrowing the waypoints).
    pub fn core(&self) -> PyResult<Secondary<'_>> {
        let motion = match &self.motion {
            OwnedMotion::Plain(m) => *m,
            OwnedMotion::Waypoints { points, tolerance } => {
                Motion::Waypoints(Waypoints::new(points, *tolerance).map_err(core)?)
            }
        };
        Secondary::new(motion, self.radius).map_err(core)
    }

    /// The core's view of an already validated secondary (no checks, no allocation).
    pub fn core_unchecked(&self) -> Secondary<'_> {
        let motion = match &self.motion {
            OwnedMotion::Plain(m) => *m,
            OwnedMotion::Waypoints { points, tolerance } => {
                Motion::Waypoints(Waypoints { points, tolerance: *tolerance })
            }
        };
        Secondary { motion, radius: self.radius }
    }

    /// Short name of the type.
    pub fn kind(&self) -> &'static str {
        match &self.motion {
            OwnedMotion::Plain(Motion::Static(Obstacle::Point(_))) => "sphere",
            OwnedMotion::Plain(Motion::Static(Obstacle::Aabb { .. })) => "aabb",
            OwnedMotion::Plain(Motion::ConstantVelocity(_)) => "constant_velocity",
            OwnedMotion::Plain(Motion::Random(_)) => "random",
            OwnedMotion::Plain(Motion::Cooperative(_)) => "cooperative",
            OwnedMotion::Waypoints { .. } | OwnedMotion::Plain(Motion::Waypoints(_)) => "waypoints",
        }
    }
}

/// A state given as an `AgentState` (known exactly) or a `SensedState` (intervals).
fn sensed(state: &Bound<'_, PyAny>, field: &str) -> PyResult<SensedState> {
    if let Ok(s) = state.cast::<PyAgentState>() {
        return Ok(SensedState::exact(&s.get().0));
    }
    if let Ok(s) = state.cast::<PySensedState>() {
        return Ok(s.get().0);
    }
    Err(crate::errors::wrong_type(field, "an AgentState or a SensedState", state))
}

/// Another agent or obstacle the primary must avoid. Build one with a static method:
/// `sphere`, `aabb`, `constant_velocity`, `waypoints`, `random`, `cooperative`.
#[pyclass(name = "Secondary", module = "intervade", frozen)]
pub struct PySecondary(pub OwnedSecondary);

#[pymethods]
impl PySecondary {
    /// A static sphere: centre (x, y, z) and radius (m).
    #[staticmethod]
    fn sphere(center: &Bound<'_, PyAny>, radius: f64) -> PyResult<Self> {
        let motion = Motion::Static(Obstacle::Point(vec3(center, "obstacle.position")?));
        OwnedSecondary::new(OwnedMotion::Plain(motion), radius).map(Self)
    }

    /// A static axis-aligned box between corners `min` and `max`.
    #[staticmethod]
    fn aabb(min: &Bound<'_, PyAny>, max: &Bound<'_, PyAny>) -> PyResult<Self> {
        let motion =
            Motion::Static(Obstacle::Aabb { min: vec3(min, "obstacle.aabb")?, max: vec3(max, "obstacle.aabb")? });
        OwnedSecondary::new(OwnedMotion::Plain(motion), 0.0).map(Self)
    }

    /// A mover with constant velocity. `position` and `velocity` are each 3 numbers or 3
    /// intervals (sensing bounds): q(t) in [q0] + t·[v].
    #[staticmethod]
    fn constant_velocity(position: &Bound<'_, PyAny>, velocity: &Bound<'_, PyAny>, radius: f64) -> PyResult<Self> {
        let cv = ConstantVelocity {
            position: interval_box(position, "constant_velocity.position")?,
            velocity: interval_box(velocity, "constant_velocity.velocity")?,
        };
        OwnedSecondary::new(OwnedMotion::Plain(Motion::ConstantVelocity(cv)), radius).map(Self)
    }

    /// A mover along timed waypoints `[(t, (x, y, z)), ...]` (t in s from now, strictly
    /// increasing), each position known within `tolerance` (m, per axis). It stays put
    /// before the first and after the last.
    #[staticmethod]
    #[pyo3(signature = (points, radius, tolerance=0.0))]
    fn waypoints(points: &Bound<'_, PyAny>, radius: f64, tolerance: f64) -> PyResult<Self> {
        let iter = points
            .try_iter()
            .map_err(|_| crate::errors::wrong_type("waypoints", "a sequence of (t, (x, y, z))", points))?;
        let mut out = Vec::new();
        for (i, p) in iter.enumerate() {
            let field = format!("waypoints[{i}]");
            let pair = items(&p?, 2, &field, "a pair (t, (x, y, z))")?;
            let t = number(&pair[0], &format!("{field}.t"))?;
            out.push(Waypoint { t, position: vec3(&pair[1], &format!("{field}.position"))? });
        }
        if out.is_empty() {
            return Err(invalid("waypoints", "must not be empty"));
        }
        OwnedSecondary::new(OwnedMotion::Waypoints { points: out, tolerance }, radius).map(Self)
    }

    /// A random mover: anything its `limits` allow from `state` (an AgentState, or a
    /// SensedState with intervals), changing command every `dt` (s).
    #[staticmethod]
    fn random(state: &Bound<'_, PyAny>, limits: PyRef<'_, PyLimits>, dt: f64, radius: f64) -> PyResult<Self> {
        let mover = RandomMover { state: sensed(state, "state")?, limits: limits.0, dt };
        OwnedSecondary::new(OwnedMotion::Plain(Motion::Random(mover)), radius).map(Self)
    }

    /// A cooperative neighbour: a random mover that may have shared the command it chose
    /// for this step (`shared`); it is then predictable over the first step, and random
    /// after it, or with `brakes_after=True` braking after it (heading held, speed down by
    /// accel_max·dt a step to speed_min: the protocol's contingency when every agent decides
    /// with `continuation="brake"`; no effect without `shared`). `execution`: its declared
    /// execution error, a dict like `Config`'s (None: exact).
    #[staticmethod]
    #[pyo3(signature = (state, limits, dt, radius, shared=None, *, brakes_after=false, execution=None))]
    fn cooperative(
        state: &Bound<'_, PyAny>,
        limits: PyRef<'_, PyLimits>,
        dt: f64,
        radius: f64,
        shared: Option<PyRef<'_, PyCommand>>,
        brakes_after: bool,
        execution: Option<Bound<'_, pyo3::types::PyDict>>,
    ) -> PyResult<Self> {
        let mover = RandomMover { state: sensed(state, "state")?, limits: limits.0, dt };
        let execution = crate::execution::from_dict("cooperative.execution", execution.as_ref())?;
        let c = Cooperative { mover, shared: shared.map(|c| c.0), brakes_after, execution };
        OwnedSecondary::new(OwnedMotion::Plain(Motion::Cooperative(c)), radius).map(Self)
    }

    /// The type: "sphere", "aabb", "constant_velocity", "waypoints", "random" or
    /// "cooperative".
    #[getter]
    fn kind(&self) -> &'static str {
        self.0.kind()
    }

    /// Radius (m), added to the primary's.
    #[getter]
    fn radius(&self) -> f64 {
        self.0.radius
    }

    /// A cooperative neighbour's `brakes_after`; None for every other type.
    #[getter]
    fn brakes_after(&self) -> Option<bool> {
        match &self.0.motion {
            OwnedMotion::Plain(Motion::Cooperative(c)) => Some(c.brakes_after),
            _ => None,
        }
    }

    /// A box (3 intervals) holding every position over [0, horizon]: the secondary's
    /// space-time bound (radius not included).
    fn bounds(&self, horizon: f64) -> PyResult<(PyInterval, PyInterval, PyInterval)> {
        if !(horizon.is_finite() && horizon > 0.0) {
            return Err(invalid("horizon", "must be positive"));
        }
        let b = self.0.core()?.prepare(horizon).map_err(core)?.bounds(horizon);
        Ok((PyInterval(b.x), PyInterval(b.y), PyInterval(b.z)))
    }

    fn __repr__(&self) -> String {
        let detail = match &self.0.motion {
            OwnedMotion::Plain(Motion::Static(Obstacle::Point(c))) => format!("center={:?}", tuple3(*c)),
            OwnedMotion::Plain(Motion::Static(Obstacle::Aabb { min, max })) => {
                format!("min={:?}, max={:?}", tuple3(*min), tuple3(*max))
            }
            OwnedMotion::Waypoints { points, tolerance } => {
                format!("{} points, tolerance={tolerance:?}", points.len())
            }
            OwnedMotion::Plain(m) => format!("{m:?}"),
        };
        format!("Secondary.{}({detail}, radius={:?})", self.0.kind(), self.0.radius)
    }
}
