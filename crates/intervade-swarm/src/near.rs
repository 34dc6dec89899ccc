//! The robot's broad phase (docs/design.md §6): who can matter to it within the horizon. A
//! mover is *interacting* when the boxes of the two positions come within
//! `rho_i + rho_j + margin + (s_i + s_j)·H` (beyond, the core would prove it free anyway);
//! movers within `sensing_range` of the estimates are seen too (by ORCA and the choice of a
//! command). The nearest `max_neighbours` are kept; a cut of an interacting one is
//! reported, never silent. The order (distance of the estimates, then id) does not depend
//! on the order of the surroundings, so a superset of them gives the same neighbourhood.

use crate::config::{MethodKind, SwarmConfig};
use crate::entity::Obstacle;
use crate::seen::Seen;
use intervade::IBox3;

/// Slack for rounding in the distance filters (m).
pub(crate) const SLACK: f64 = 1e-6;

/// The robot as its own broad phase sees it.
pub(crate) struct Me {
    pub(crate) radius: f64,
    pub(crate) speed_bound: f64,
    pub(crate) position_box: IBox3,
    /// Half-diagonal of the position box (how far the estimate may be from the truth).
    pub(crate) spread: f64,
}

/// The neighbourhood: indices into the seen entries and the obstacles, nearest first.
#[derive(Default)]
pub(crate) struct Near {
    /// Seen (within the interaction or the sensing range), nearest first.
    pub(crate) movers: Vec<usize>,
    /// The interacting ones: those a proof must cover.
    pub(crate) interacting: Vec<usize>,
    pub(crate) obstacles: Vec<usize>,
    /// The list was cut to `max_neighbours`, dropping an interacting mover.
    pub(crate) capped: bool,
}

/// Interaction range of the robot with a mover of radius `r` and speed bound `s`.
pub(crate) fn pair_reach(c: &SwarmConfig, me: &Me, r: f64, s: f64) -> f64 {
    let reach = me.radius + r + c.margin + (me.speed_bound + s) * c.horizon + SLACK;
    if c.method == MethodKind::PotentialField {
        reach.max(me.radius + r + c.potential.range)
    } else {
        reach
    }
}

/// Lower bound of the distance between two position boxes.
pub(crate) fn box_distance(a: &IBox3, b: &IBox3) -> f64 {
    (*a - *b).norm2_lower().sqrt()
}

pub(crate) fn neighbourhood(c: &SwarmConfig, me: &Me, seen: &[Seen], obstacles: &[Obstacle]) -> Near {
    let centre = me.position_box.mid();
    // (distance of the estimates, id, index, interacting)
    let mut found: Vec<(f64, u64, usize, bool)> = Vec::new();
    for (k, s) in seen.iter().enumerate() {
        let interacting = box_distance(&me.position_box, &s.position_box) <= pair_reach(c, me, s.radius, s.speed_bound);
        let d = (s.position_box.mid() - centre).norm();
        if interacting || d <= c.sensing_range {
            found.push((d, s.id, k, interacting));
        }
    }
    found.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    let capped = found.iter().skip(c.max_neighbours).any(|f| f.3);
    found.truncate(c.max_neighbours);
    let reach = (me.radius + c.margin + me.speed_bound * c.horizon + SLACK).max(c.sensing_range);
    let extra = if c.method == MethodKind::PotentialField { c.potential.range } else { 0.0 };
    let mut near_obstacles: Vec<(f64, u64, usize)> = obstacles
        .iter()
        .enumerate()
        .filter_map(|(k, o)| {
            let d = o.surface_distance(centre) - me.spread;
            (d <= reach.max(me.radius + extra)).then_some((d, o.id, k))
        })
        .collect();
    near_obstacles.sort_by_key(|x| x.1);
    Near {
        movers: found.iter().map(|f| f.2).collect(),
        interacting: found.iter().filter(|f| f.3).map(|f| f.2).collect(),
        obstacles: near_obstacles.into_iter().map(|o| o.2).collect(),
        capped,
    }
}
