//! From a parsed file to a `Scenario`: explicit checks (NaN, negative radius, unknown kinds,
//! parameters a layout does not use, ...) naming the file and the field.

use super::file::{AgentSource, Body, Entry, ObstacleEntry, ScenarioFile};
use super::layout::{apply_mix, generate, Problem};
use super::Scenario;
use crate::config::SimConfig;
use crate::error::ScenarioError;
use crate::spec::{AgentSpec, TimedPoint};
use intervade::{Limits, Vec3};
use intervade_swarm::holonomic;

fn v3(a: [f64; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

fn check(field: &str, x: f64, non_negative: bool) -> Result<f64, Problem> {
    if !x.is_finite() {
        return Err((field.into(), "must be finite (not NaN or infinite)".into()));
    }
    if non_negative && x < 0.0 {
        return Err((field.into(), "must be non-negative".into()));
    }
    Ok(x)
}

/// The limits of `[agents]`.
fn limits(b: &Body, dt: f64) -> Result<Limits, Problem> {
    check("agents.radius", b.radius, true)?;
    check("agents.speed_min", b.speed_min, true)?;
    check("agents.speed_max", b.speed_max, true)?;
    let optional = [
        ("accel_max", b.accel_max),
        ("yaw_rate_max", b.yaw_rate_max),
        ("pitch_rate_max", b.pitch_rate_max),
        ("pitch_max", b.pitch_max),
    ];
    for (name, v) in optional {
        if let Some(x) = v {
            check(&format!("agents.{name}"), x, true)?;
            if b.holonomic {
                return Err((format!("agents.{name}"), "must be left out when agents.holonomic = true".into()));
            }
        }
    }
    let mut l = if b.holonomic {
        holonomic(b.speed_max, dt)
    } else {
        Limits {
            speed_min: 0.0,
            speed_max: b.speed_max,
            accel_max: b.accel_max.unwrap_or(b.speed_max),
            yaw_rate_max: b.yaw_rate_max.unwrap_or(1.5),
            pitch_rate_max: b.pitch_rate_max.unwrap_or(0.5),
            pitch_max: b.pitch_max.unwrap_or(0.5),
        }
    };
    l.speed_min = b.speed_min;
    if b.planar {
        if b.pitch_max.is_some_and(|p| p != 0.0) {
            return Err(("agents.pitch_max".into(), "must be 0 (or left out) when agents.planar = true".into()));
        }
        l.pitch_max = 0.0;
        l.pitch_rate_max = 0.0;
    }
    l.validate().map_err(|e| (e.field.replace("limits.", "agents."), e.reason.to_string()))?;
    Ok(l)
}

fn entry(k: usize, e: &Entry, radius: f64, limits: Limits) -> Result<AgentSpec, Problem> {
    let at = |f: &str| format!("agent[{k}].{f}");
    let radius = match e.radius {
        Some(r) => check(&at("radius"), r, true)?,
        None => radius,
    };
    let position = e.position.map(v3);
    let need = |v: Option<Vec3>, f: &str| v.ok_or_else(|| (at(f), format!("is required for kind `{}`", e.kind)));
    let mut spec = match e.kind.as_str() {
        "cooperative" => {
            AgentSpec::cooperative(need(position, "position")?, need(e.goal.map(v3), "goal")?, radius, limits)
        }
        "random" => AgentSpec::random(need(position, "position")?, e.yaw.unwrap_or(0.0), radius, limits),
        "constant_velocity" => {
            AgentSpec::constant_velocity(need(position, "position")?, need(e.velocity.map(v3), "velocity")?, radius)
        }
        "waypoints" => {
            let points =
                e.waypoints.as_ref().ok_or_else(|| (at("waypoints"), "is required for kind `waypoints`".into()))?;
            AgentSpec::waypoints(
                points.iter().map(|w| TimedPoint { t: w.t, position: v3(w.position) }).collect(),
                radius,
            )
        }
        other => {
            return Err((
                at("kind"),
                format!("unknown agent kind `{other}` (cooperative, random, constant_velocity, waypoints)"),
            ))
        }
    };
    if let Some(s) = e.speed {
        spec.speed = check(&at("speed"), s, true)?;
    }
    if let Some(y) = e.yaw {
        spec.yaw = check(&at("yaw"), y, false)?;
    }
    Ok(spec)
}

fn obstacle(k: usize, o: &ObstacleEntry) -> Result<AgentSpec, Problem> {
    let at = |f: &str| format!("obstacle[{k}].{f}");
    let need =
        |v: Option<[f64; 3]>, f: &str| v.map(v3).ok_or_else(|| (at(f), format!("is required for kind `{}`", o.kind)));
    match o.kind.as_str() {
        "sphere" => {
            let r = o.radius.ok_or_else(|| (at("radius"), "is required for kind `sphere`".to_string()))?;
            Ok(AgentSpec::sphere(need(o.center, "center")?, check(&at("radius"), r, true)?))
        }
        "aabb" => Ok(AgentSpec::aabb(need(o.min, "min")?, need(o.max, "max")?)),
        other => Err((at("kind"), format!("unknown obstacle kind `{other}` (sphere, aabb)"))),
    }
}

/// Builds and checks the scenario read from `file`.
pub(crate) fn build(file: &str, raw: ScenarioFile) -> Result<Scenario, ScenarioError> {
    if raw.name.trim().is_empty() {
        return Err(ScenarioError::new(file, "name", "must not be empty"));
    }
    raw.config.validate().map_err(|e| ScenarioError::new(file, e.field, e.reason))?;
    let source =
        AgentSource { body: raw.agents, layout: raw.layout, mix: raw.mix, agent: raw.agent, obstacle: raw.obstacle };
    let agents = agents(file, &source, &raw.config)?;
    Ok(Scenario {
        name: raw.name,
        description: raw.description,
        file: file.to_string(),
        config: raw.config,
        agents,
        max_steps: raw.steps,
        source: Some(source),
    })
}

/// The checked agents of `source` under `config` (a validated one): the layout's, mixed,
/// then the listed agents, then the obstacles.
pub(crate) fn agents(file: &str, source: &AgentSource, config: &SimConfig) -> Result<Vec<AgentSpec>, ScenarioError> {
    let err = |(field, reason): Problem| ScenarioError::new(file, field, reason);
    let dt = config.dt;
    let body = &source.body;
    let lim = limits(body, dt).map_err(err)?;
    let mut agents = match &source.layout {
        Some(l) => generate(l, body.radius, lim, dt).map_err(err)?,
        None => Vec::new(),
    };
    let mix_seed = source.layout.as_ref().map_or(0, |l| l.seed);
    apply_mix(&mut agents, &source.mix, mix_seed, body.speed_max, dt).map_err(err)?;
    for (k, e) in source.agent.iter().enumerate() {
        agents.push(entry(k, e, body.radius, lim).map_err(err)?);
    }
    for (k, o) in source.obstacle.iter().enumerate() {
        agents.push(obstacle(k, o).map_err(err)?);
    }
    if agents.is_empty() {
        return Err(ScenarioError::new(file, "layout", "the scenario has no agents (give [layout] or [[agent]])"));
    }
    // Every agent must be admissible as the simulation will check it.
    for (i, spec) in agents.iter().enumerate() {
        crate::admit::admit(config, i, spec.clone()).map_err(|e| ScenarioError::new(file, e.field, e.reason))?;
    }
    Ok(agents)
}
