//! The start of a scenario, checked on load: goals inside obstacles (an error: no method can
//! reach them) and agents that start in contact with each other or with an obstacle (a
//! warning: the run is well defined, e.g. agents that start at one point, but nothing can be
//! proved for such a pair until it separates, so under the interval methods it may stay
//! still for the whole run).
//!
//! "In contact" is the proof's: centres within `contact_distance(rho_i, rho_j, margin)`
//! (`intervade::model::contact_distance`), for the pairs the accounting watches (those with a
//! cooperative agent). The pairs are found on a grid, so the check costs what the
//! neighbourhoods hold, and it stops after [`MOST_PAIRS`] pairs in contact.

use super::layout::Problem;
use crate::config::SimConfig;
use crate::spec::{AgentKind, AgentSpec, Path, Shape};
use intervade::model::contact_distance;
use intervade::Vec3;
use intervade_swarm::grid::Grid;

/// Pairs in contact counted before the check stops (the warning then says "at least").
pub(crate) const MOST_PAIRS: usize = 1000;

/// Where an agent starts (a waypoint mover at its path's position at time 0).
fn start(a: &AgentSpec) -> Vec3 {
    match &a.kind {
        AgentKind::Predictable(Path::Waypoints(points)) => intervade_swarm::path_position(points, 0.0),
        _ => a.position,
    }
}

fn is_static(a: &AgentSpec) -> bool {
    matches!(a.kind, AgentKind::Static(_))
}

fn is_cooperative(a: &AgentSpec) -> bool {
    matches!(a.kind, AgentKind::Cooperative)
}

/// An obstacle: its description, a ball holding it (centre, radius) and the distance from a
/// point to it (to a sphere's centre, or to the box).
struct Body {
    index: usize,
    what: String,
    centre: Vec3,
    /// Radius of the sphere, 0 for a box (the box itself is `min..max`).
    radius: f64,
    bounds: Option<(Vec3, Vec3)>,
}

impl Body {
    fn of(index: usize, a: &AgentSpec) -> Option<Self> {
        match a.kind {
            AgentKind::Static(Shape::Sphere) => Some(Self {
                index,
                what: format!("sphere at {} of radius {}", point(a.position), a.radius),
                centre: a.position,
                radius: a.radius,
                bounds: None,
            }),
            AgentKind::Static(Shape::Aabb { min, max }) => Some(Self {
                index,
                what: format!("box from {} to {}", point(min), point(max)),
                centre: (min + max) * 0.5,
                radius: 0.0,
                bounds: Some((min, max)),
            }),
            _ => None,
        }
    }

    /// Distance from `p` to the shape the radius is added to (a sphere's centre, or the box;
    /// 0 inside the box).
    fn distance(&self, p: Vec3) -> f64 {
        match self.bounds {
            None => (p - self.centre).norm(),
            Some((min, max)) => {
                let q = Vec3::new(p.x.clamp(min.x, max.x), p.y.clamp(min.y, max.y), p.z.clamp(min.z, max.z));
                (p - q).norm()
            }
        }
    }

    /// Greatest distance to the shape of a point within `r` of `p` (for a convex shape:
    /// `distance + r` outside it; inside a box, `r` less the depth of `p`, out through the
    /// nearest face).
    fn farthest_within(&self, p: Vec3, r: f64) -> f64 {
        match self.bounds {
            Some((min, max)) if self.distance(p) == 0.0 => {
                let depth = [p.x - min.x, max.x - p.x, p.y - min.y, max.y - p.y, p.z - min.z, max.z - p.z]
                    .into_iter()
                    .fold(f64::INFINITY, f64::min);
                (r - depth).max(0.0)
            }
            _ => self.distance(p) + r,
        }
    }

    /// Radius of a ball around `centre` holding the shape.
    fn extent(&self) -> f64 {
        match self.bounds {
            None => self.radius,
            Some((min, max)) => (max - min).norm() * 0.5,
        }
    }
}

fn point(p: Vec3) -> String {
    format!("({}, {}, {})", p.x, p.y, p.z)
}

/// A grid over `points[i]` for `i` in `members`: cells of about the contact distance, and
/// not smaller than the points' spread over a cell per point (so that neither many tiny
/// bodies nor far-apart ones make the cells too many or too full).
fn grid(points: &[Vec3], members: &[usize], radii: impl Iterator<Item = f64>, margin: f64) -> Grid {
    let mut r: Vec<f64> = radii.collect();
    r.sort_by(f64::total_cmp);
    let median = r.get(r.len() / 2).copied().unwrap_or(0.0);
    let (mut lo, mut hi) = (Vec3::new(f64::MAX, f64::MAX, f64::MAX), Vec3::new(f64::MIN, f64::MIN, f64::MIN));
    for &i in members {
        let p = points[i];
        lo = Vec3::new(lo.x.min(p.x), lo.y.min(p.y), lo.z.min(p.z));
        hi = Vec3::new(hi.x.max(p.x), hi.y.max(p.y), hi.z.max(p.z));
    }
    let side = (hi.x - lo.x).max(hi.y - lo.y).max(hi.z - lo.z);
    let spread = if members.is_empty() { 0.0 } else { side / (members.len() as f64).cbrt() };
    Grid::build(points, members.iter().copied(), (2.0 * median + margin).max(spread))
}

/// The goals of cooperative agents that no point within `config.goal_tolerance` of leaves
/// clear of an obstacle: an error naming the first (by obstacle, then agent).
pub(crate) fn goals_clear_of_obstacles(agents: &[AgentSpec], config: &SimConfig) -> Result<(), Problem> {
    let goals: Vec<Vec3> = agents.iter().map(|a| a.goal.filter(|_| is_cooperative(a)).unwrap_or(a.position)).collect();
    let members: Vec<usize> = (0..agents.len()).filter(|&i| is_cooperative(&agents[i])).collect();
    if members.is_empty() {
        return Ok(());
    }
    let r_max = members.iter().map(|&i| agents[i].radius).fold(0.0, f64::max);
    let tol = config.goal_tolerance;
    let grid = grid(&goals, &members, members.iter().map(|&i| agents[i].radius), config.margin);
    for body in agents.iter().enumerate().filter_map(|(k, a)| Body::of(k, a)) {
        let reach = body.extent() + contact_distance(r_max, body.radius, config.margin) + tol;
        let mut first: Option<usize> = None;
        grid.for_each_near(body.centre, reach, |i| {
            let contact = contact_distance(agents[i].radius, body.radius, config.margin);
            if body.farthest_within(goals[i], tol) <= contact && first.is_none_or(|f| i < f) {
                first = Some(i);
            }
        });
        if let Some(i) = first {
            let contact = contact_distance(agents[i].radius, body.radius, config.margin);
            return Err((
                format!("agents[{i}].goal"),
                format!(
                    "is inside obstacle agents[{}] ({}): no point within config.goal_tolerance = {tol} m of it is \
                     clear of the obstacle (contact distance {contact} m: radii and config.margin)",
                    body.index, body.what
                ),
            ));
        }
    }
    Ok(())
}

/// Warnings (field, reason) for the agents that start in contact: one for the pairs of
/// agents, one for agents and obstacles, each naming the first pair and counting the others.
pub(crate) fn contacts(agents: &[AgentSpec], config: &SimConfig) -> Vec<Problem> {
    let margin = config.margin;
    let starts: Vec<Vec3> = agents.iter().map(start).collect();
    let moving: Vec<usize> = (0..agents.len()).filter(|&i| !is_static(&agents[i])).collect();
    if moving.is_empty() {
        return Vec::new();
    }
    let grid = grid(&starts, &moving, moving.iter().map(|&i| agents[i].radius), margin);
    let mut out = Vec::new();
    // Pairs of agents, each found from its larger body (ties: the lower index), whose ball of
    // its own contact distance holds every partner no larger than itself.
    let owns = |i: usize, j: usize| {
        let (ri, rj) = (agents[i].radius, agents[j].radius);
        ri > rj || (ri == rj && i < j)
    };
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    'agents: for &i in &moving {
        let ri = agents[i].radius;
        let mut found: Vec<(usize, usize)> = Vec::new();
        grid.for_each_near(starts[i], contact_distance(ri, ri, margin), |j| {
            let watched = is_cooperative(&agents[i]) || is_cooperative(&agents[j]);
            if j != i && owns(i, j) && watched {
                let d = (starts[j] - starts[i]).norm();
                if d <= contact_distance(ri, agents[j].radius, margin) {
                    found.push((i.min(j), i.max(j)));
                }
            }
        });
        found.sort_unstable();
        for p in found {
            pairs.push(p);
            if pairs.len() >= MOST_PAIRS {
                break 'agents;
            }
        }
    }
    if let Some(&(i, j)) = pairs.iter().min() {
        let (d, contact) =
            ((starts[j] - starts[i]).norm(), contact_distance(agents[i].radius, agents[j].radius, margin));
        out.push((
            format!("agents[{i}].position"),
            format!(
                "starts in contact with agents[{j}] (centres {d} m apart, contact distance {contact} m: radii {} + {} \
                 and config.margin {margin}): nothing can be proved for the pair until it separates, so it may stay \
                 still the whole run{}",
                agents[i].radius,
                agents[j].radius,
                more(pairs.len(), "pairs of agents")
            ),
        ));
    }
    // Cooperative agents and obstacles.
    let coop: Vec<usize> = moving.iter().copied().filter(|&i| is_cooperative(&agents[i])).collect();
    let r_max = coop.iter().map(|&i| agents[i].radius).fold(0.0, f64::max);
    let mut inside: Vec<(usize, usize)> = Vec::new();
    for (k, body) in agents.iter().enumerate().filter_map(|(k, a)| Body::of(k, a).map(|b| (k, b))) {
        let reach = body.extent() + contact_distance(r_max, body.radius, margin);
        let mut found: Vec<usize> = Vec::new();
        grid.for_each_near(body.centre, reach, |i| {
            if is_cooperative(&agents[i])
                && body.distance(starts[i]) <= contact_distance(agents[i].radius, body.radius, margin)
            {
                found.push(i);
            }
        });
        found.sort_unstable();
        inside.extend(found.into_iter().map(|i| (i, k)));
        if inside.len() >= MOST_PAIRS {
            break;
        }
    }
    if let Some(&(i, k)) = inside.iter().min() {
        let body = Body::of(k, &agents[k]).map(|b| b.what).unwrap_or_default();
        out.push((
            format!("agents[{i}].position"),
            format!(
                "starts in contact with obstacle agents[{k}] ({body}; radius {} and config.margin {margin}): nothing \
                 can be proved against it until the agent is clear, so it may stay still the whole run{}",
                agents[i].radius,
                more(inside.len(), "agents in contact with obstacles")
            ),
        ));
    }
    out
}

/// " (and N more ...)" after the first of `n`, "at least" once the count stopped.
fn more(n: usize, what: &str) -> String {
    match n {
        0 | 1 => String::new(),
        n if n >= MOST_PAIRS => format!(" (and at least {} more {what}: the check stops at {MOST_PAIRS})", n - 1),
        n => format!(" (and {} more {what})", n - 1),
    }
}
