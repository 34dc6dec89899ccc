//! What a robot knows of its non-cooperative surroundings (`intervade_swarm::{Mover,
//! Obstacle}`), and the movers' motions shared with the swarm façade.

use crate::convert::{interval_box, vec3};
use crate::errors::core;
use crate::message::PyMeasured;
use crate::model::PyLimits;
use crate::swarm_config::{id_arg, swarm_err, timed_points};
use intervade::secondary::Obstacle as Shape;
use intervade_swarm::{Id, Mover, MoverMotion, Obstacle};
use pyo3::prelude::*;

/// A non-cooperative mover as a robot knows it: id, body radius and how it may move. Build
/// one with a static method: `random`, `constant_velocity`, `waypoints`.
#[pyclass(name = "Mover", module = "intervade", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyMover(pub Mover);

/// The mover, checked as the swarm checks its movers (errors name `mover.<field>`).
fn checked_mover(id: i64, radius: f64, motion: MoverMotion) -> PyResult<PyMover> {
    let id = id_arg(id, "mover.id")?;
    let mover = Mover { id, radius, motion };
    mover.validate("mover").map_err(swarm_err)?;
    Ok(PyMover(mover))
}

/// The motion of a random mover, a constant-velocity mover or a waypoint mover.
pub fn random_motion(state: &PyMeasured, limits: &PyLimits) -> MoverMotion {
    MoverMotion::Random { state: state.0, limits: limits.0 }
}

/// A constant velocity within the box `velocity` from the box `position` measured at `time`.
pub fn constant_velocity_motion(
    time: f64,
    position: &Bound<'_, PyAny>,
    velocity: &Bound<'_, PyAny>,
) -> PyResult<MoverMotion> {
    Ok(MoverMotion::ConstantVelocity {
        time,
        position: interval_box(position, "position")?,
        velocity: interval_box(velocity, "velocity")?,
    })
}

/// Timed waypoints (absolute times) followed within `tolerance`.
pub fn waypoint_motion(points: &Bound<'_, PyAny>, tolerance: f64) -> PyResult<MoverMotion> {
    Ok(MoverMotion::Waypoints { points: timed_points(points, "waypoints")?, tolerance })
}

#[pymethods]
impl PyMover {
    /// Anything its declared `limits` allow, from its measured `state` (a `Measured`).
    #[staticmethod]
    fn random(id: i64, radius: f64, state: PyRef<'_, PyMeasured>, limits: PyRef<'_, PyLimits>) -> PyResult<Self> {
        checked_mover(id, radius, random_motion(&state, &limits))
    }

    /// A constant velocity within the box `velocity` (m/s), from the box `position` measured
    /// at `time` (s); each 3 numbers or 3 intervals.
    #[staticmethod]
    fn constant_velocity(
        id: i64,
        radius: f64,
        time: f64,
        position: &Bound<'_, PyAny>,
        velocity: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        checked_mover(id, radius, constant_velocity_motion(time, position, velocity)?)
    }

    /// Straight segments between timed waypoints `[(t, (x, y, z)), ...]` (absolute times, s,
    /// increasing), followed within `tolerance` (m); still before the first and after the
    /// last.
    #[staticmethod]
    #[pyo3(signature = (id, radius, points, tolerance=0.0))]
    fn waypoints(id: i64, radius: f64, points: &Bound<'_, PyAny>, tolerance: f64) -> PyResult<Self> {
        checked_mover(id, radius, waypoint_motion(points, tolerance)?)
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
    /// "random", "constant_velocity" or "waypoints".
    #[getter]
    fn kind(&self) -> &'static str {
        match self.0.motion {
            MoverMotion::Random { .. } => "random",
            MoverMotion::ConstantVelocity { .. } => "constant_velocity",
            MoverMotion::Waypoints { .. } => "waypoints",
        }
    }

    fn __repr__(&self) -> String {
        format!("Mover.{}(id={}, radius={:?})", self.kind(), self.0.id, self.0.radius)
    }
}

/// A static obstacle as a robot knows it: `Obstacle.sphere(id, center, radius)` or
/// `Obstacle.box(id, min, max)`.
#[pyclass(name = "Obstacle", module = "intervade", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PyObstacle(pub Obstacle);

/// The obstacle, checked (errors name `obstacle.<field>`).
pub fn checked_obstacle(id: Id, shape: Shape, radius: f64) -> PyResult<Obstacle> {
    intervade_swarm::non_negative("obstacle.radius", radius).map_err(swarm_err)?;
    shape.validate().map_err(core)?;
    Ok(Obstacle { id, shape, radius })
}

#[pymethods]
impl PyObstacle {
    /// A sphere: centre (x, y, z) and radius (m).
    #[staticmethod]
    fn sphere(id: i64, center: &Bound<'_, PyAny>, radius: f64) -> PyResult<Self> {
        let shape = Shape::Point(vec3(center, "obstacle.position")?);
        checked_obstacle(id_arg(id, "obstacle.id")?, shape, radius).map(Self)
    }

    /// An axis-aligned box between corners `min` and `max`.
    #[staticmethod]
    #[pyo3(name = "box")]
    fn aabb(id: i64, min: &Bound<'_, PyAny>, max: &Bound<'_, PyAny>) -> PyResult<Self> {
        let shape = Shape::Aabb { min: vec3(min, "obstacle.min")?, max: vec3(max, "obstacle.max")? };
        checked_obstacle(id_arg(id, "obstacle.id")?, shape, 0.0).map(Self)
    }

    /// Its id (unique among the robots, movers and obstacles that meet).
    #[getter]
    fn id(&self) -> u64 {
        self.0.id
    }
    /// Added to the shape (m): a sphere's radius; 0 for a box.
    #[getter]
    fn radius(&self) -> f64 {
        self.0.radius
    }
    /// "sphere" or "box".
    #[getter]
    fn kind(&self) -> &'static str {
        match self.0.shape {
            Shape::Point(_) => "sphere",
            Shape::Aabb { .. } => "box",
        }
    }

    fn __repr__(&self) -> String {
        format!("Obstacle.{}(id={}, radius={:?})", self.kind(), self.0.id, self.0.radius)
    }
}
