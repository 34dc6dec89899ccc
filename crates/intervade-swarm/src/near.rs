//! The robot's broad phase (docs/design.md §6): who can matter to it within the horizon. A
//! mover is *interacting* when the boxes of the two positions come within
//! `rho_i + rho_j + margin + (s_i + s_j)·H` (beyond, the core would prove it free anyway);
//! movers within `sensing_range` of the estimates are seen too (by ORCA and the choice of a
//! command). The nearest `max_neighbours` are kept; a cut of an interacting one is
//! reported, never silent. The order (distance of the estimates, then id) does not depend
//! on the order of the surroundings, so a superset of them gives the same neighbourhood.

use crate::config::{MethodKind, SwarmConfig};
use crate::entity::Obstacle;
use crate::gather::Gather;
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

/// The neighbourhood: the movers kept, nearest first, and the obstacles near.
#[derive(Default)]
pub(crate) struct Near {
    /// The movers kept (within the interaction or the sensing range), nearest first, at most
    /// `max_neighbours`: indices into the seen entries it was gathered from.
    pub(crate) kept: Vec<usize>,
    /// The interacting ones (positions in `kept`): those a proof must cover.
    pub(crate) interacting: Vec<usize>,
    /// Indices into the obstacles, by id.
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

/// The neighbourhood among `candidates` (any superset of the movers that matter, in any
/// order: the same movers are kept).
pub(crate) fn neighbourhood(c: &SwarmConfig, me: &Me, candidates: &[Seen], obstacles: &[Obstacle]) -> Near {
    let mut gather = Gather::new(c, me, f64::INFINITY);
    candidates.iter().enumerate().for_each(|(k, s)| gather.offer(k, s));
    gather.finish(obstacles)
}
