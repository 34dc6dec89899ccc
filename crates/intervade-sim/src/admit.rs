//! Admitting an agent: validation of its spec (naming the field) and the simulation's record.

use crate::config::SimConfig;
use crate::error::SimError;
use crate::simulation::SimAgent;
use crate::spec::{AgentKind, AgentSpec, Path, Shape, TimedPoint};
use intervade::{Agent, AgentState, Vec3};

fn finite_vec(field: &str, v: Vec3) -> Result<(), SimError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(SimError::new(field, "must be finite (not NaN or infinite)"))
    }
}

/// Checks `spec` and makes the agent `id`.
pub(crate) fn admit(c: &SimConfig, id: usize, spec: AgentSpec) -> Result<SimAgent, SimError> {
    let at = |f: &str| format!("agents[{id}].{f}");
    finite_vec(&at("position"), spec.position)?;
    if !spec.radius.is_finite() {
        return Err(SimError::new(at("radius"), "must be finite (not NaN or infinite)"));
    }
    if spec.radius < 0.0 {
        return Err(SimError::new(at("radius"), "must be non-negative"));
    }
    let state = AgentState { position: spec.position, speed: spec.speed, yaw: spec.yaw, pitch: spec.pitch };
    let mut agent = SimAgent {
        id,
        kind: spec.kind.clone(),
        state,
        radius: spec.radius,
        limits: spec.limits,
        goal: spec.goal,
        start: spec.position,
        reached_at: None,
        path_length: 0.0,
        path_length_at_reach: None,
        last_command: None,
        last_proved_free: false,
    };
    match &spec.kind {
        AgentKind::Cooperative | AgentKind::Random | AgentKind::Walker(_) => {
            if matches!(spec.kind, AgentKind::Cooperative) {
                let goal = spec.goal.ok_or_else(|| SimError::new(at("goal"), "a cooperative agent needs a goal"))?;
                finite_vec(&at("goal"), goal)?;
            }
            if let AgentKind::Walker(walk) = &spec.kind {
                finite_vec(&at("walk.from"), walk.from)?;
                finite_vec(&at("walk.to"), walk.to)?;
            }
            let core = Agent { state, limits: spec.limits, radius: spec.radius };
            core.validate().map_err(|e| SimError::core(&format!("agents[{id}]"), e))?;
            core.admissible(c.dt).map_err(|e| SimError::core(&format!("agents[{id}]"), e))?;
        }
        AgentKind::Predictable(Path::ConstantVelocity(v)) => {
            finite_vec(&at("velocity"), *v)?;
        }
        AgentKind::Predictable(Path::Waypoints(points)) => {
            check_waypoints(&at("waypoints"), points, c.dt)?;
            agent.state.position = intervade_swarm::path_position(points, 0.0);
            agent.start = agent.state.position;
        }
        AgentKind::Static(Shape::Aabb { min, max }) => {
            finite_vec(&at("min"), *min)?;
            finite_vec(&at("max"), *max)?;
            if min.x > max.x || min.y > max.y || min.z > max.z {
                return Err(SimError::new(at("max"), "must be at least min on every axis"));
            }
        }
        AgentKind::Static(Shape::Sphere) => {}
    }
    if !matches!(spec.kind, AgentKind::Cooperative | AgentKind::Random | AgentKind::Walker(_)) {
        // Scripted movers and obstacles are not limited; keep a state the core accepts.
        agent.state.speed = 0.0;
        agent.state.pitch = 0.0;
    }
    Ok(agent)
}

/// Checks timed waypoints (non-empty, finite, increasing, times multiples of `dt` so that a
/// step is one straight segment).
fn check_waypoints(field: &str, points: &[TimedPoint], dt: f64) -> Result<(), SimError> {
    let first = points.first().ok_or_else(|| SimError::new(field, "must not be empty"))?;
    let mut last = first;
    for (k, w) in points.iter().enumerate() {
        let f = format!("{field}[{k}]");
        finite_vec(&format!("{f}.position"), w.position)?;
        if !w.t.is_finite() || w.t < 0.0 {
            return Err(SimError::new(format!("{f}.t"), "must be finite and non-negative"));
        }
        let steps = w.t / dt;
        if (steps - steps.round()).abs() > 1e-9 * steps.max(1.0) {
            return Err(SimError::new(format!("{f}.t"), "must be a multiple of dt (a step is one segment)"));
        }
        if k > 0 && w.t <= last.t {
            return Err(SimError::new(format!("{f}.t"), "must be strictly increasing"));
        }
        last = w;
    }
    Ok(())
}
