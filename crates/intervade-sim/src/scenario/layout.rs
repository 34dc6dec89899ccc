//! Generators: a `[layout]` table turned into agents (and obstacles), then `[mix]` applied.

use super::file::{Layout, Mix};
use super::generators::{circle, crossing, fibonacci_sphere, shuffle, swarm};
use crate::rng::{stream, Purpose};
use crate::spec::{AgentSpec, TimedPoint};
use intervade::{Limits, Vec3};
use rand::RngExt;

/// A located problem: (field, reason).
pub(crate) type Problem = (String, String);

/// A body radius and its limits.
#[derive(Clone, Copy)]
pub(crate) struct BodyLimits {
    pub(crate) radius: f64,
    pub(crate) limits: Limits,
}

/// The bodies of the generated agents: robots (`[agents]`) and non-cooperative movers with
/// limits (`[movers]`).
pub(crate) struct Bodies {
    pub(crate) robots: BodyLimits,
    pub(crate) movers: BodyLimits,
}

fn need<T: Copy>(v: Option<T>, field: &str) -> Result<T, Problem> {
    v.ok_or_else(|| (format!("layout.{field}"), "is required by this layout kind".to_string()))
}

/// A count of the layout (`layout.{field}`), at most [`crate::Scenario::MAX_AGENTS`].
fn count(v: Option<usize>, field: &str) -> Result<usize, Problem> {
    super::validate::bounded_count(&format!("layout.{field}"), need(v, field)?)
}

fn positive(x: f64, field: &str) -> Result<f64, Problem> {
    if !x.is_finite() {
        return Err((format!("layout.{field}"), "must be finite (not NaN or infinite)".into()));
    }
    if x <= 0.0 {
        return Err((format!("layout.{field}"), "must be positive".into()));
    }
    Ok(x)
}

/// Rejects parameters the kind does not use (a typo would otherwise be ignored).
fn only(l: &Layout, allowed: &[&str]) -> Result<(), Problem> {
    let given = [
        ("count", l.count.is_some()),
        ("radius", l.radius.is_some()),
        ("flows", l.flows.is_some()),
        ("spacing", l.spacing.is_some()),
        ("width", l.width.is_some()),
        ("length", l.length.is_some()),
        ("obstacles", l.obstacles.is_some()),
        ("obstacle_radius", l.obstacle_radius.is_some()),
        ("box_fraction", l.box_fraction.is_some()),
        ("density", l.density.is_some()),
        ("walker_fraction", l.walker_fraction.is_some()),
    ];
    match given.iter().find(|(name, set)| *set && !allowed.contains(name)) {
        Some((name, _)) => Err((format!("layout.{name}"), format!("is not a parameter of layout kind `{}`", l.kind))),
        None => Ok(()),
    }
}

/// The agents of a layout: robots with `[agents]`'s body, walkers with `[movers]`'s.
pub(crate) fn generate(l: &Layout, bodies: &Bodies, dt: f64) -> Result<Vec<AgentSpec>, Problem> {
    let BodyLimits { radius, limits } = bodies.robots;
    let coop = |(s, g): (Vec3, Vec3)| AgentSpec::cooperative(s, g, radius, limits);
    let pairs = |points: Vec<Vec3>| points.into_iter().map(|p| (p, p * -1.0)).map(coop).collect();
    match l.kind.as_str() {
        "sphere" => {
            only(l, &["count", "radius"])?;
            Ok(pairs(fibonacci_sphere(count(l.count, "count")?, positive(need(l.radius, "radius")?, "radius")?)))
        }
        "circle" => {
            only(l, &["count", "radius"])?;
            Ok(pairs(circle(count(l.count, "count")?, positive(need(l.radius, "radius")?, "radius")?)))
        }
        "crossing" => {
            only(l, &["count", "flows", "spacing", "radius"])?;
            let flows = need(l.flows, "flows")?;
            if !(2..=8).contains(&flows) {
                return Err(("layout.flows".into(), "must be within 2..=8".into()));
            }
            let spacing = positive(need(l.spacing, "spacing")?, "spacing")?;
            if spacing <= 2.0 * radius {
                return Err((
                    "layout.spacing".into(),
                    "must exceed 2 · agents.radius (agents would start in contact)".into(),
                ));
            }
            let d = positive(need(l.radius, "radius")?, "radius")?;
            let per_flow = count(l.count, "count")?;
            let total = per_flow * flows; // at most 8·10^6: no overflow
            if total > crate::Scenario::MAX_AGENTS {
                return Err((
                    "layout.count".into(),
                    format!(
                        "count × flows must be at most {}, got {per_flow} × {flows} = {total}",
                        crate::Scenario::MAX_AGENTS
                    ),
                ));
            }
            Ok(crossing(per_flow, flows, spacing, d).into_iter().map(coop).collect())
        }
        "swarm" => {
            only(l, &["count", "density"])?;
            let (n, density) = (count(l.count, "count")?, positive(need(l.density, "density")?, "density")?);
            let pitch = (1.0 / density).cbrt();
            if pitch <= 2.0 * radius * 1.2 {
                return Err((
                    "layout.density".into(),
                    "is too high for agents.radius (agents would start in contact)".into(),
                ));
            }
            Ok(swarm(n, density, radius, l.seed).into_iter().map(coop).collect())
        }
        "obstacle_field" => {
            only(l, &["count", "width", "length", "obstacles", "obstacle_radius", "box_fraction"])?;
            obstacle_field(l, radius, limits)
        }
        "corridor" => {
            only(l, &["count", "length", "width", "walker_fraction"])?;
            corridor(l, bodies)
        }
        "table1" => {
            only(l, &[])?;
            Ok(super::builtin::table1(dt))
        }
        other => Err((
            "layout.kind".into(),
            format!("unknown layout `{other}` (sphere, circle, crossing, swarm, obstacle_field, corridor, table1)"),
        )),
    }
}

/// `count` agents from x = −length/2 to +length/2, spread over `width` in y, through a field
/// of seeded obstacles (spheres, or boxes for `box_fraction` of them) kept off the start and
/// goal lines.
fn obstacle_field(l: &Layout, radius: f64, limits: Limits) -> Result<Vec<AgentSpec>, Problem> {
    let n = count(l.count, "count")?;
    let (w, len) = (positive(need(l.width, "width")?, "width")?, positive(need(l.length, "length")?, "length")?);
    let r_obs = positive(need(l.obstacle_radius, "obstacle_radius")?, "obstacle_radius")?;
    let boxes = l.box_fraction.unwrap_or(0.0);
    if !(0.0..=1.0).contains(&boxes) {
        return Err(("layout.box_fraction".into(), "must be within [0, 1]".into()));
    }
    if n > 1 && w / (n - 1) as f64 <= 2.0 * radius {
        return Err(("layout.width".into(), "is too small for count agents of agents.radius".into()));
    }
    let y = |k: usize| if n == 1 { 0.0 } else { -w / 2.0 + w * k as f64 / (n - 1) as f64 };
    let mut out: Vec<AgentSpec> = (0..n)
        .map(|k| {
            AgentSpec::cooperative(Vec3::new(-len / 2.0, y(k), 0.0), Vec3::new(len / 2.0, y(k), 0.0), radius, limits)
        })
        .collect();
    let mut rng = stream(l.seed, Purpose::Layout.key(), 1, 0, 0);
    let keep_off = len / 2.0 - 2.0 * r_obs - 4.0 * radius;
    if keep_off <= 0.0 {
        return Err(("layout.length".into(), "leaves no room for obstacles between start and goal lines".into()));
    }
    let obstacles = super::validate::bounded_count("layout.obstacles", l.obstacles.unwrap_or(0))?;
    for _ in 0..obstacles {
        let c = Vec3::new(rng.random_range(-keep_off..=keep_off), rng.random_range(-w / 2.0..=w / 2.0), 0.0);
        if rng.random_bool(boxes) {
            let h = Vec3::new(r_obs, r_obs, r_obs);
            out.push(AgentSpec::aabb(c - h, c + h));
        } else {
            out.push(AgentSpec::sphere(c, r_obs));
        }
    }
    Ok(out)
}

/// The distance between neighbouring lanes, and rows, of a corridor's robots, in robot
/// radii: neighbours start clear of each other.
const CORRIDOR_PITCH_RADII: f64 = 3.0;

/// `count` agents in a corridor along x (from −length/2 to +length/2, `width` wide in y):
/// `walker_fraction` of them walkers crossing it along y back and forth, at spread x (seeded
/// jitter), from just outside one side to just outside the other, alternating sides; the
/// rest robots, alternately at the west end heading east and at the east end heading west,
/// in lanes across the width and rows queued behind their end, each bound for the mirror
/// place behind the other end.
fn corridor(l: &Layout, bodies: &Bodies) -> Result<Vec<AgentSpec>, Problem> {
    let n = count(l.count, "count")?;
    let (len, w) = (positive(need(l.length, "length")?, "length")?, positive(need(l.width, "width")?, "width")?);
    let fraction = l.walker_fraction.unwrap_or(0.0);
    if !(0.0..=1.0).contains(&fraction) {
        return Err(("layout.walker_fraction".into(), "must be within [0, 1]".into()));
    }
    let walkers = (fraction * n as f64).round() as usize;
    let (robot, walker) = (bodies.robots, bodies.movers);
    let pitch = CORRIDOR_PITCH_RADII * robot.radius;
    let lanes = (w / pitch).floor();
    if lanes < 1.0 {
        return Err((
            "layout.width".into(),
            format!("must hold one lane: at least {CORRIDOR_PITCH_RADII} · agents.radius"),
        ));
    }
    if len <= pitch {
        return Err(("layout.length".into(), format!("must exceed {CORRIDOR_PITCH_RADII} · agents.radius")));
    }
    // Walkers start `gap` apart in x, each jittered by a quarter of it at most.
    let gap = len / walkers.max(1) as f64;
    if walkers > 1 && gap / 2.0 <= 2.0 * walker.radius {
        return Err(("layout.length".into(), "is too short for its walkers: they would start in contact".into()));
    }
    let lanes = lanes as usize;
    let mut out = Vec::with_capacity(n);
    for m in 0..n - walkers {
        let (j, eastbound) = (m / 2, m % 2 == 0);
        let (lane, row) = (j % lanes, j / lanes);
        let y = (lane as f64 - (lanes - 1) as f64 / 2.0) * pitch;
        let x = len / 2.0 + row as f64 * pitch;
        let (start, goal) = if eastbound { (-x, x) } else { (x, -x) };
        out.push(AgentSpec::cooperative(Vec3::new(start, y, 0.0), Vec3::new(goal, y, 0.0), robot.radius, robot.limits));
    }
    let mut rng = stream(l.seed, Purpose::Layout.key(), 3, 0, 0);
    // Off the corridor by the walker's radius: clear of the outer lanes' robots.
    let side = w / 2.0 + walker.radius;
    for k in 0..walkers {
        let x = -len / 2.0 + gap * (k as f64 + 0.5) + rng.random_range(-gap / 4.0..=gap / 4.0);
        let y = if k % 2 == 0 { -side } else { side };
        out.push(AgentSpec::walker(Vec3::new(x, y, 0.0), Vec3::new(x, -y, 0.0), walker.radius, walker.limits));
    }
    Ok(out)
}

/// Turns `[mix]` fractions of the cooperative agents into random and predictable movers
/// (chosen by a seeded shuffle); the random ones take `movers`' body.
pub(crate) fn apply_mix(
    specs: &mut [AgentSpec],
    mix: &Mix,
    seed: u64,
    speed_max: f64,
    movers: BodyLimits,
    dt: f64,
) -> Result<(), Problem> {
    for (name, f) in [("random_fraction", mix.random_fraction), ("predictable_fraction", mix.predictable_fraction)] {
        if !(0.0..=1.0).contains(&f) {
            return Err((format!("mix.{name}"), "must be within [0, 1]".into()));
        }
    }
    if mix.random_fraction + mix.predictable_fraction > 1.0 {
        return Err((
            "mix.predictable_fraction".into(),
            "random_fraction + predictable_fraction must be at most 1".into(),
        ));
    }
    let speed = mix.predictable_speed.unwrap_or(speed_max / 2.0);
    if !speed.is_finite() || speed <= 0.0 {
        return Err(("mix.predictable_speed".into(), "must be positive and finite".into()));
    }
    intervade_swarm::speed("mix.predictable_speed", speed).map_err(|e| (e.field, e.reason))?;
    let waypoints = match mix.predictable_path.as_deref() {
        None | Some("waypoints") => true,
        Some("constant_velocity") => false,
        Some(other) => {
            return Err((
                "mix.predictable_path".into(),
                format!("unknown path `{other}` (waypoints, constant_velocity)"),
            ))
        }
    };
    let mut coop: Vec<usize> = (0..specs.len()).filter(|&i| specs[i].goal.is_some()).collect();
    shuffle(&mut coop, &mut stream(seed, Purpose::Layout.key(), 2, 0, 0));
    let n_random = (mix.random_fraction * coop.len() as f64).round() as usize;
    let n_pred = ((mix.predictable_fraction * coop.len() as f64).round() as usize).min(coop.len() - n_random);
    for &i in &coop[..n_random] {
        let s = &specs[i];
        specs[i] = AgentSpec::random(s.position, s.yaw, movers.radius, movers.limits);
    }
    for &i in &coop[n_random..n_random + n_pred] {
        let s = &specs[i];
        let goal = s.goal.unwrap_or(s.position);
        let d = goal - s.position;
        specs[i] = if waypoints {
            // Arrive on a step boundary: the segment ends at a multiple of dt.
            let steps = (d.norm() / (speed * dt)).ceil().max(1.0);
            let points =
                vec![TimedPoint { t: 0.0, position: s.position }, TimedPoint { t: steps * dt, position: goal }];
            AgentSpec::waypoints(points, s.radius)
        } else {
            let v = if d.norm() > 0.0 { d * (speed / d.norm()) } else { Vec3::ZERO };
            AgentSpec::constant_velocity(s.position, v, s.radius)
        };
    }
    Ok(())
}
