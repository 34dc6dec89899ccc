//! Admitting an agent: validation of its spec (naming the field) and the simulation's record.

use crate::config::SimConfig;
use crate::error::SimError;
use crate::simulation::SimAgent;
use crate::spec::{AgentKind, AgentSpec, Path, Shape, TimedPoint};
use intervade::secondary::Waypoint;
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
        speed_bound: 0.0,
        reached_at: None,
        path_length: 0.0,
        path_length_at_reach: None,
        last_command: None,
        last_proved_free: false,
    };
    match &spec.kind {
        AgentKind::Cooperative | AgentKind::Random => {
            if matches!(spec.kind, AgentKind::Cooperative) {
                let goal = spec.goal.ok_or_else(|| SimError::new(at("goal"), "a cooperative agent needs a goal"))?;
                finite_vec(&at("goal"), goal)?;
            }
            let core = Agent { state, limits: spec.limits, radius: spec.radius };
            core.validate().map_err(|e| SimError::core(&format!("agents[{id}]"), e))?;
            core.admissible(c.dt).map_err(|e| SimError::core(&format!("agents[{id}]"), e))?;
            agent.speed_bound = spec.limits.speed_max;
        }
        AgentKind::Predictable(Path::ConstantVelocity(v)) => {
            finite_vec(&at("velocity"), *v)?;
            agent.speed_bound = v.norm();
        }
        AgentKind::Predictable(Path::Waypoints(points)) => {
            agent.speed_bound = check_waypoints(&at("waypoints"), points, c.dt)?;
            agent.state.position = position_at(points, 0.0);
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
    if !matches!(spec.kind, AgentKind::Cooperative | AgentKind::Random) {
        // Scripted movers and obstacles are not limited; keep a state the core accepts.
        agent.state.speed = 0.0;
        agent.state.pitch = 0.0;
    }
    Ok(agent)
}

/// Checks timed waypoints (non-empty, finite, increasing, times multiples of `dt` so that a
/// step is one straight segment); returns the greatest segment speed.
fn check_waypoints(field: &str, points: &[TimedPoint], dt: f64) -> Result<f64, SimError> {
    let first = points.first().ok_or_else(|| SimError::new(field, "must not be empty"))?;
    let mut top: f64 = 0.0;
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
        if k > 0 {
            if w.t <= last.t {
                return Err(SimError::new(format!("{f}.t"), "must be strictly increasing"));
            }
            top = top.max((w.position - last.position).norm() / (w.t - last.t));
        }
        last = w;
    }
    Ok(top)
}

/// Position on the piecewise-linear path at time `t` (still before the first waypoint and
/// after the last).
pub(crate) fn position_at(points: &[TimedPoint], t: f64) -> Vec3 {
    let i = points.partition_point(|w| w.t <= t);
    if i == 0 {
        return points[0].position;
    }
    if i == points.len() {
        return points[i - 1].position;
    }
    let (a, b) = (points[i - 1], points[i]);
    a.position + (b.position - a.position) * ((t - a.t) / (b.t - a.t))
}

/// A waypoint mover's path from now on, in the core's time (0 = now), up to the first
/// waypoint at or past the horizon. Empty for other agents.
pub(crate) fn relative_waypoints(a: &SimAgent, now: f64, horizon: f64) -> Vec<Waypoint> {
    let AgentKind::Predictable(Path::Waypoints(points)) = &a.kind else { return Vec::new() };
    let mut out = vec![Waypoint { t: 0.0, position: position_at(points, now) }];
    for w in points.iter().filter(|w| w.t > now) {
        out.push(Waypoint { t: w.t - now, position: w.position });
        if w.t - now >= horizon {
            break;
        }
    }
    out
}
