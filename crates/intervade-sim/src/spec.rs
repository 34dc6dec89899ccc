//! What is added to a simulation: controlled agents, random movers, predictable movers and
//! static obstacles.

use intervade::{Limits, Vec3};
use serde::{Deserialize, Serialize};

/// Index of an agent in its simulation, in order of `Simulation::add_agent`.
pub type AgentId = usize;

pub use intervade_swarm::TimedPoint;

/// A predictable mover's known trajectory, followed exactly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Path {
    /// Constant velocity from the start position.
    ConstantVelocity(Vec3),
    /// Straight segments between timed waypoints; it stays put before the first and after the
    /// last (the core's `Waypoints` semantics).
    Waypoints(Vec<TimedPoint>),
}

/// A walker's two ends: it walks toward `to`, and on reaching it (within the run's
/// `goal_tolerance`) the two are swapped.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Walk {
    /// The end it walked from.
    pub from: Vec3,
    /// The end it walks to now.
    pub to: Vec3,
}

/// Shape of a static obstacle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Shape {
    /// A sphere centred at the agent's position, of the agent's radius.
    Sphere,
    /// An axis-aligned box `[min, max]` (the spec's radius must be 0).
    Aabb {
        /// Lower corner.
        min: Vec3,
        /// Upper corner.
        max: Vec3,
    },
}

/// How an agent moves.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum AgentKind {
    /// Controlled by the run's method (intervade, ORCA, potential field or straight) toward
    /// its goal; under the interval methods it runs the cooperative protocol.
    Cooperative,
    /// Non-cooperative: a uniformly random admissible command each step (seeded stream).
    Random,
    /// Non-cooperative: walks toward one end within its limits, turns back on reaching it,
    /// for the whole run, ignoring everyone (a pedestrian). The robots are not told where
    /// it walks: they sense it as a random mover with its limits.
    Walker(Walk),
    /// Follows a known trajectory exactly.
    Predictable(Path),
    /// Does not move.
    Static(Shape),
}

impl AgentKind {
    /// The kind as one word: "cooperative", "random", "walker", "constant_velocity",
    /// "waypoints", "sphere" or "aabb" (Python's `AgentSpec.kind`, the replay file's `kind`).
    pub fn name(&self) -> &'static str {
        match self {
            AgentKind::Cooperative => "cooperative",
            AgentKind::Random => "random",
            AgentKind::Walker(_) => "walker",
            AgentKind::Predictable(Path::ConstantVelocity(_)) => "constant_velocity",
            AgentKind::Predictable(Path::Waypoints(_)) => "waypoints",
            AgentKind::Static(Shape::Sphere) => "sphere",
            AgentKind::Static(Shape::Aabb { .. }) => "aabb",
        }
    }
}

/// Everything needed to add an agent.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AgentSpec {
    /// How it moves.
    pub kind: AgentKind,
    /// Start position (for a box obstacle: its centre, informative only).
    pub position: Vec3,
    /// Start speed (m/s), yaw and pitch (rad).
    pub speed: f64,
    /// Start yaw (rad).
    pub yaw: f64,
    /// Start pitch (rad).
    pub pitch: f64,
    /// Body radius `rho` (m).
    pub radius: f64,
    /// Kinematic limits (ignored for predictable movers and obstacles).
    pub limits: Limits,
    /// Goal of a cooperative agent.
    pub goal: Option<Vec3>,
}

impl AgentSpec {
    /// A cooperative agent at rest at `position`, heading toward `goal`.
    pub fn cooperative(position: Vec3, goal: Vec3, radius: f64, limits: Limits) -> Self {
        let c = intervade::Command::toward(position, goal, 1.0, 1.0);
        let pitch = c.pitch.clamp(-limits.pitch_max, limits.pitch_max);
        Self {
            kind: AgentKind::Cooperative,
            position,
            speed: limits.speed_min,
            yaw: c.yaw,
            pitch,
            radius,
            limits,
            goal: Some(goal),
        }
    }

    /// A random mover starting at `position` with speed `speed_min`, yaw `yaw`, pitch 0.
    pub fn random(position: Vec3, yaw: f64, radius: f64, limits: Limits) -> Self {
        Self { kind: AgentKind::Random, position, speed: limits.speed_min, yaw, pitch: 0.0, radius, limits, goal: None }
    }

    /// A walker at rest at `position`, heading toward `goal`, walking there and back.
    pub fn walker(position: Vec3, goal: Vec3, radius: f64, limits: Limits) -> Self {
        let kind = AgentKind::Walker(Walk { from: position, to: goal });
        Self { kind, goal: None, ..Self::cooperative(position, goal, radius, limits) }
    }

    /// A mover at constant `velocity`.
    pub fn constant_velocity(position: Vec3, velocity: Vec3, radius: f64) -> Self {
        let c = intervade::Command::from_velocity(velocity);
        Self {
            kind: AgentKind::Predictable(Path::ConstantVelocity(velocity)),
            speed: c.speed,
            yaw: c.yaw,
            pitch: c.pitch,
            ..Self::still(position, radius)
        }
    }

    /// A mover along timed waypoints (at least one; its position is the first waypoint's).
    pub fn waypoints(points: Vec<TimedPoint>, radius: f64) -> Self {
        let position = points.first().map_or(Vec3::ZERO, |p| p.position);
        Self { kind: AgentKind::Predictable(Path::Waypoints(points)), ..Self::still(position, radius) }
    }

    /// A static sphere obstacle.
    pub fn sphere(center: Vec3, radius: f64) -> Self {
        Self { kind: AgentKind::Static(Shape::Sphere), ..Self::still(center, radius) }
    }

    /// A static axis-aligned box obstacle.
    pub fn aabb(min: Vec3, max: Vec3) -> Self {
        let center = (min + max) * 0.5;
        Self { kind: AgentKind::Static(Shape::Aabb { min, max }), ..Self::still(center, 0.0) }
    }

    fn still(position: Vec3, radius: f64) -> Self {
        Self {
            kind: AgentKind::Static(Shape::Sphere),
            position,
            speed: 0.0,
            yaw: 0.0,
            pitch: 0.0,
            radius,
            limits: intervade_swarm::holonomic(0.0, 1.0),
            goal: None,
        }
    }
}
