//! From a parsed file to a `Scenario`: explicit checks (NaN, negative radius, unknown kinds,
//! parameters a layout does not use, fields of another kind, counts beyond their bound, ...)
//! naming the file and the field; then every agent admitted as the simulation will admit it
//! (the swarm's checks included), goals inside obstacles refused and starts in contact
//! reported (`start.rs`).

use super::file::{AgentSource, Body, Entry, ObstacleEntry, ScenarioFile};
use super::layout::{apply_mix, generate, Bodies, BodyLimits, Problem};
use super::Scenario;
use crate::config::SimConfig;
use crate::error::ScenarioError;
use crate::spec::{AgentSpec, TimedPoint};
use intervade::{Limits, Vec3};
use intervade_swarm::holonomic;

fn v3(a: [f64; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

/// The swarm's error as a located problem.
fn problem(e: intervade_swarm::SwarmError) -> Problem {
    (e.field, e.reason)
}

/// A count of agents at most [`Scenario::MAX_AGENTS`].
pub(crate) fn bounded_count(field: &str, n: usize) -> Result<usize, Problem> {
    if n > Scenario::MAX_AGENTS {
        return Err((field.into(), format!("must be at most {}, got {n}", Scenario::MAX_AGENTS)));
    }
    Ok(n)
}

/// Rejects the fields given in `given` that `kind` does not take: `(name, set)` pairs.
fn only_fields(
    at: impl Fn(&str) -> String,
    what: &str,
    kind: &str,
    given: &[(&str, bool)],
    allowed: &[&str],
) -> Result<(), Problem> {
    match given.iter().find(|(name, set)| *set && !allowed.contains(name)) {
        Some((name, _)) => {
            Err((at(name), format!("is not a field of {what} kind `{kind}` (it takes: {})", allowed.join(", "))))
        }
        None => Ok(()),
    }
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

/// The limits of `[agents]`, or of `[movers]` (`table` names the one in errors).
fn limits(b: &Body, dt: f64, table: &str) -> Result<Limits, Problem> {
    let at = |name: &str| format!("{table}.{name}");
    check(&at("radius"), b.radius, true)?;
    intervade_swarm::length(&at("radius"), b.radius).map_err(problem)?;
    check(&at("speed_min"), b.speed_min, true)?;
    check(&at("speed_max"), b.speed_max, true)?;
    intervade_swarm::speed(&at("speed_max"), b.speed_max).map_err(problem)?;
    let optional = [
        ("accel_max", b.accel_max),
        ("yaw_rate_max", b.yaw_rate_max),
        ("pitch_rate_max", b.pitch_rate_max),
        ("pitch_max", b.pitch_max),
    ];
    for (name, v) in optional {
        if let Some(x) = v {
            check(&at(name), x, true)?;
            if b.holonomic {
                return Err((at(name), "must be left out when agents.holonomic = true".into()));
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
            return Err((at("pitch_max"), "must be 0 (or left out) when agents.planar = true".into()));
        }
        l.pitch_max = 0.0;
        l.pitch_rate_max = 0.0;
    }
    l.validate().map_err(|e| (e.field.replace("limits.", &at("")), e.reason.to_string()))?;
    Ok(l)
}

fn entry(k: usize, e: &Entry, bodies: &Bodies) -> Result<AgentSpec, Problem> {
    let at = |f: &str| format!("agent[{k}].{f}");
    let given = [
        ("position", e.position.is_some()),
        ("goal", e.goal.is_some()),
        ("velocity", e.velocity.is_some()),
        ("waypoints", e.waypoints.is_some()),
        ("speed", e.speed.is_some()),
        ("yaw", e.yaw.is_some()),
    ];
    let allowed: &[&str] = match e.kind.as_str() {
        "cooperative" | "walker" => &["position", "goal", "radius", "speed", "yaw"],
        "random" => &["position", "radius", "speed", "yaw"],
        "constant_velocity" => &["position", "velocity", "radius"],
        "waypoints" => &["waypoints", "radius"],
        _ => &["position", "goal", "velocity", "waypoints", "radius", "speed", "yaw"],
    };
    only_fields(at, "agent", &e.kind, &given, allowed)?;
    let own = if matches!(e.kind.as_str(), "random" | "walker") { bodies.movers } else { bodies.robots };
    let (radius, limits) = (own.radius, own.limits);
    let radius = match e.radius {
        Some(r) => {
            check(&at("radius"), r, true)?;
            intervade_swarm::length(&at("radius"), r).map_err(problem)?;
            r
        }
        None => radius,
    };
    if let Some(v) = e.velocity {
        intervade_swarm::velocity(&at("velocity"), v3(v)).map_err(problem)?;
    }
    let position = e.position.map(v3);
    let need = |v: Option<Vec3>, f: &str| v.ok_or_else(|| (at(f), format!("is required for kind `{}`", e.kind)));
    let mut spec = match e.kind.as_str() {
        "cooperative" => {
            AgentSpec::cooperative(need(position, "position")?, need(e.goal.map(v3), "goal")?, radius, limits)
        }
        "random" => AgentSpec::random(need(position, "position")?, e.yaw.unwrap_or(0.0), radius, limits),
        "walker" => AgentSpec::walker(need(position, "position")?, need(e.goal.map(v3), "goal")?, radius, limits),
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
                format!("unknown agent kind `{other}` (cooperative, random, walker, constant_velocity, waypoints)"),
            ))
        }
    };
    if let Some(s) = e.speed {
        spec.speed = check(&at("speed"), s, true)?;
        intervade_swarm::speed(&at("speed"), s).map_err(problem)?;
    }
    if let Some(y) = e.yaw {
        spec.yaw = check(&at("yaw"), y, false)?;
    }
    Ok(spec)
}

fn obstacle(k: usize, o: &ObstacleEntry) -> Result<AgentSpec, Problem> {
    let at = |f: &str| format!("obstacle[{k}].{f}");
    let given = [
        ("center", o.center.is_some()),
        ("radius", o.radius.is_some()),
        ("min", o.min.is_some()),
        ("max", o.max.is_some()),
    ];
    let allowed: &[&str] = match o.kind.as_str() {
        "sphere" => &["center", "radius"],
        "aabb" => &["min", "max"],
        _ => &["center", "radius", "min", "max"],
    };
    only_fields(at, "obstacle", &o.kind, &given, allowed)?;
    let need =
        |v: Option<[f64; 3]>, f: &str| v.map(v3).ok_or_else(|| (at(f), format!("is required for kind `{}`", o.kind)));
    match o.kind.as_str() {
        "sphere" => {
            let r = o.radius.ok_or_else(|| (at("radius"), "is required for kind `sphere`".to_string()))?;
            check(&at("radius"), r, true)?;
            intervade_swarm::length(&at("radius"), r).map_err(problem)?;
            Ok(AgentSpec::sphere(need(o.center, "center")?, r))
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
    if raw.steps > Scenario::MAX_STEPS {
        return Err(ScenarioError::new(
            file,
            "steps",
            format!("must be at most {}, got {}", Scenario::MAX_STEPS, raw.steps),
        ));
    }
    raw.config.validate().map_err(|e| ScenarioError::new(file, e.field, e.reason))?;
    let source = AgentSource {
        body: raw.agents,
        movers: raw.movers,
        layout: raw.layout,
        mix: raw.mix,
        agent: raw.agent,
        obstacle: raw.obstacle,
    };
    let (agents, warnings) = agents(file, &source, &raw.config)?;
    Ok(Scenario {
        name: raw.name,
        description: raw.description,
        file: file.to_string(),
        config: raw.config,
        agents,
        max_steps: raw.steps,
        source: Some(source),
        warnings,
    })
}

/// The checked agents of `source` under `config` (a validated one): the layout's, mixed,
/// then the listed agents, then the obstacles; and the warnings of their start.
pub(crate) fn agents(
    file: &str,
    source: &AgentSource,
    config: &SimConfig,
) -> Result<(Vec<AgentSpec>, Vec<ScenarioError>), ScenarioError> {
    let err = |(field, reason): Problem| ScenarioError::new(file, field, reason);
    // The listed ones are in memory already (parsed); each list is bounded all the same.
    bounded_count("agent", source.agent.len()).map_err(err)?;
    bounded_count("obstacle", source.obstacle.len()).map_err(err)?;
    let dt = config.dt;
    let body = &source.body;
    let movers = source.movers.body(body);
    let bodies = Bodies {
        robots: BodyLimits { radius: body.radius, limits: limits(body, dt, "agents").map_err(err)? },
        movers: BodyLimits { radius: movers.radius, limits: limits(&movers, dt, "movers").map_err(err)? },
    };
    let mut agents = match &source.layout {
        Some(l) => generate(l, &bodies, dt).map_err(err)?,
        None => Vec::new(),
    };
    let mix_seed = source.layout.as_ref().map_or(0, |l| l.seed);
    apply_mix(&mut agents, &source.mix, mix_seed, body.speed_max, bodies.movers, dt).map_err(err)?;
    for (k, e) in source.agent.iter().enumerate() {
        agents.push(entry(k, e, &bodies).map_err(err)?);
    }
    for (k, o) in source.obstacle.iter().enumerate() {
        agents.push(obstacle(k, o).map_err(err)?);
    }
    if agents.is_empty() {
        return Err(ScenarioError::new(file, "layout", "the scenario has no agents (give [layout] or [[agent]])"));
    }
    if agents.len() > Scenario::MAX_AGENTS {
        let field = if !source.obstacle.is_empty() { "obstacle" } else { "agent" };
        return Err(ScenarioError::new(
            file,
            field,
            format!("the scenario holds {} agents and obstacles, at most {}", agents.len(), Scenario::MAX_AGENTS),
        ));
    }
    // Every agent must be admissible as the simulation will check it: its own checks, then
    // the swarm's (the bounds on what reaches ORCA, a mover's speed against its limits).
    let sim_err = |e: crate::SimError| ScenarioError::new(file, e.field, e.reason);
    let mut swarm = intervade_swarm::Swarm::new(config.swarm()).map_err(sim_err)?;
    for (i, spec) in agents.iter().enumerate() {
        let agent = crate::admit::admit(config, i, spec.clone()).map_err(sim_err)?;
        crate::members::join(&mut swarm, &agent).map_err(sim_err)?;
    }
    drop(swarm);
    super::start::goals_clear_of_obstacles(&agents, config).map_err(err)?;
    let warnings = start_warnings(file, &agents, config);
    Ok((agents, warnings))
}

/// The warnings of the start of `agents` (checked ones), located in `file`.
pub(crate) fn start_warnings(file: &str, agents: &[AgentSpec], config: &SimConfig) -> Vec<ScenarioError> {
    super::start::contacts(agents, config).into_iter().map(|(f, r)| ScenarioError::new(file, f, r)).collect()
}
