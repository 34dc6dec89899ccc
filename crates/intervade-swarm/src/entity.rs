//! What a swarm holds besides its cooperative agents: non-cooperative movers (with their
//! declared limits or known paths) and static obstacles. Each has an [`Id`], unique in its
//! swarm across agents, movers and obstacles.

use crate::error::SwarmError;
use crate::measured::Measured;
use intervade::secondary::Obstacle as Shape;
use intervade::{Command, IBox3, Limits, Vec3};
use serde::{Deserialize, Serialize};

/// Identifier of an agent, mover or obstacle (unique in a swarm; never reused).
pub type Id = u64;

/// What a cooperative agent wants: a goal (the preferred velocity heads there at top
/// speed, slowing so that its turning circle fits), a preferred velocity, as in RVO2, or a
/// preferred command.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Target {
    /// A position to reach.
    Goal(Vec3),
    /// A velocity to hold (m/s); zero brakes on the current heading.
    Velocity(Vec3),
    /// A command (speed, yaw, pitch) to take.
    Command(Command),
}

/// One timed waypoint of a predictable mover: time (s, the swarm's clock) and position.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimedPoint {
    /// Time (s).
    pub t: f64,
    /// Position at that time.
    pub position: Vec3,
}

/// How a non-cooperative mover may move.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MoverMotion {
    /// Anything its declared limits allow, from its measured state.
    Random {
        /// Its state when measured.
        state: Measured,
        /// Its declared limits.
        limits: Limits,
    },
    /// A constant velocity within a box, from a position box measured at `time`.
    ConstantVelocity {
        /// When the position was measured (s).
        time: f64,
        /// Position box at `time`.
        position: IBox3,
        /// Velocity box (m/s).
        velocity: IBox3,
    },
    /// Straight segments between timed waypoints, followed within `tolerance` (m); still
    /// before the first and after the last.
    Waypoints {
        /// The path, times increasing.
        points: Vec<TimedPoint>,
        /// Greatest distance from the path (m).
        tolerance: f64,
    },
}

/// A non-cooperative mover.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Mover {
    /// Its id.
    pub id: Id,
    /// Body radius (m).
    pub radius: f64,
    /// How it may move.
    pub motion: MoverMotion,
}

/// A static obstacle: a sphere (a point with a radius) or an axis-aligned box.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Obstacle {
    /// Its id.
    pub id: Id,
    /// Point or box.
    pub shape: Shape,
    /// Added to the shape (m): a sphere's radius; 0 for a box.
    pub radius: f64,
}

impl Obstacle {
    /// Closest point of the obstacle's shape to `p`.
    pub fn closest(&self, p: Vec3) -> Vec3 {
        match self.shape {
            Shape::Point(c) => c,
            Shape::Aabb { min, max } => {
                Vec3::new(p.x.clamp(min.x, max.x), p.y.clamp(min.y, max.y), p.z.clamp(min.z, max.z))
            }
        }
    }

    /// Checks its radius and shape (`field` names it in errors).
    pub fn validate(&self, field: &str) -> Result<(), SwarmError> {
        crate::config_check::length("radius", self.radius).map_err(|e| e.under(field))?;
        self.shape.validate().map_err(|e| SwarmError::core(field, e))
    }

    /// Distance from `p` to its surface (negative inside a sphere, 0 inside a box).
    pub fn surface_distance(&self, p: Vec3) -> f64 {
        (self.closest(p) - p).norm() - self.radius
    }
}

impl Mover {
    /// Checks its radius and motion (`field` names it in errors, e.g. `agents[3]`).
    pub fn validate(&self, field: &str) -> Result<(), SwarmError> {
        let m = self;
        let check = || {
            crate::config_check::body("", m.radius, None)?;
            match &m.motion {
                MoverMotion::Random { state, limits } => {
                    state.validate("state")?;
                    crate::config_check::body("", m.radius, Some(limits))
                }
                MoverMotion::ConstantVelocity { time, position, velocity } => {
                    crate::config_check::finite("time", *time)?;
                    check_box("position", position)?;
                    crate::measured::check_spread("position", position)?;
                    check_box("velocity", velocity)?;
                    // A measured velocity: the declared bound with room for sensing errors.
                    let bound = crate::config_check::MEASURED * crate::config_check::MAX_SPEED;
                    let corner = |pick: fn(intervade::Interval) -> f64| {
                        Vec3::new(pick(velocity.x), pick(velocity.y), pick(velocity.z))
                    };
                    crate::config_check::velocity_within("velocity", corner(|i| i.lo), bound)?;
                    crate::config_check::velocity_within("velocity", corner(|i| i.hi), bound)
                }
                MoverMotion::Waypoints { points, tolerance } => {
                    check_waypoints(points, *tolerance).map_err(|e| e.under("waypoints"))
                }
            }
        };
        check().map_err(|e| e.under(field))
    }
}

/// Errors name fields relative to the waypoint list (`tolerance`, `[k].t`, ...).
fn check_waypoints(points: &[TimedPoint], tolerance: f64) -> Result<(), SwarmError> {
    crate::config_check::length("tolerance", tolerance)?;
    if points.is_empty() {
        return Err(SwarmError::new("", "must not be empty"));
    }
    for (k, w) in points.iter().enumerate() {
        if !w.position.is_finite() {
            return Err(SwarmError::new(format!("[{k}].position"), "must be finite (not NaN or infinite)"));
        }
        crate::config_check::finite("t", w.t).map_err(|e| SwarmError::new(format!("[{k}].t"), e.reason))?;
        if k > 0 && w.t <= points[k - 1].t {
            return Err(SwarmError::new(format!("[{k}].t"), "must be strictly increasing"));
        }
    }
    // The velocity a sensor would report (what ORCA sees) is at most the fastest segment's.
    crate::config_check::speed("speed", crate::seen::path_speed(points))
}

fn check_box(field: &str, b: &IBox3) -> Result<(), SwarmError> {
    for (axis, i) in [("x", b.x), ("y", b.y), ("z", b.z)] {
        if !(i.lo.is_finite() && i.hi.is_finite()) {
            return Err(SwarmError::new(format!("{field}.{axis}"), "must be finite (not NaN or infinite)"));
        }
        if i.lo > i.hi {
            return Err(SwarmError::new(format!("{field}.{axis}"), "must not be empty (lo <= hi)"));
        }
    }
    Ok(())
}
