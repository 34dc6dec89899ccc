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
use intervade::{IBox3, Vec3};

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
    /// Seen (within the interaction or the sensing range), nearest first, at most
    /// `max_neighbours`.
    pub(crate) seen: Vec<Seen>,
    /// The interacting ones (indices into `seen`): those a proof must cover.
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
/// order: the result is the same).
pub(crate) fn neighbourhood<'s>(
    c: &SwarmConfig,
    me: &Me,
    candidates: impl IntoIterator<Item = &'s Seen>,
    obstacles: &[Obstacle],
) -> Near {
    let mut gather = Gather::new(c, me);
    candidates.into_iter().for_each(|s| gather.offer(s));
    gather.finish(obstacles)
}

/// A neighbourhood being gathered from candidates offered nearest-first in rough order (a
/// grid's rings), which can say when the rest cannot change it.
pub(crate) struct Gather<'a, 's> {
    c: &'a SwarmConfig,
    me: &'a Me,
    centre: Vec3,
    /// |centre|: the magnitude the rounding of the estimates' distances scales with.
    scale: f64,
    /// (distance of the estimates, id, interacting, seen): references, copied once kept.
    found: Vec<(f64, u64, bool, &'s Seen)>,
}

impl<'a, 's> Gather<'a, 's> {
    pub(crate) fn new(c: &'a SwarmConfig, me: &'a Me) -> Self {
        let centre = me.position_box.mid();
        Self { c, me, centre, scale: centre.norm(), found: Vec::new() }
    }

    /// Takes `s` if it is interacting or within the sensing range.
    pub(crate) fn offer(&mut self, s: &'s Seen) {
        let (c, me) = (self.c, self.me);
        let d = (s.position_box.mid() - self.centre).norm();
        let reach = pair_reach(c, me, s.radius, s.speed_bound);
        // A cheap test first (most candidates are far): the boxes are at least d − spreads
        // apart, up to the rounding of d and of the centres (relative 1e-12 covers it).
        let tolerance = SLACK + 1e-12 * (self.scale + d);
        let interacting =
            d - me.spread - s.spread <= reach + tolerance && box_distance(&me.position_box, &s.position_box) <= reach;
        if interacting || d <= c.sensing_range {
            self.found.push((d, s.id, interacting, s));
        }
    }

    /// Whether candidates whose estimates are farther than `bound` cannot change the
    /// neighbourhood, when none is interacting beyond `interaction` (m): `bound` is past
    /// `interaction`, and past the sensing range or the farthest of the nearest
    /// `max_neighbours` found.
    pub(crate) fn is_complete_beyond(&self, bound: f64, interaction: f64) -> bool {
        // (A NaN bound is never complete.)
        if bound.partial_cmp(&interaction) != Some(core::cmp::Ordering::Greater) {
            return false;
        }
        let k = self.c.max_neighbours;
        if bound > self.c.sensing_range || k == 0 {
            return true;
        }
        if self.found.len() < k {
            return false;
        }
        let mut d: Vec<f64> = self.found.iter().map(|f| f.0).collect();
        let (_, kth, _) = d.select_nth_unstable_by(k - 1, f64::total_cmp);
        *kth < bound
    }

    /// The nearest `max_neighbours` by (distance, id), and the obstacles near.
    pub(crate) fn finish(mut self, obstacles: &[Obstacle]) -> Near {
        let (c, me, centre) = (self.c, self.me, self.centre);
        let found = &mut self.found;
        // (distance, id) is a total order (ids are unique): the nearest `max_neighbours` are
        // selected in linear time, then only they are sorted.
        let order = |x: &(f64, u64, bool, &Seen), y: &(f64, u64, bool, &Seen)| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1));
        let mut capped = false;
        if found.len() > c.max_neighbours {
            found.select_nth_unstable_by(c.max_neighbours, order);
            capped = found[c.max_neighbours..].iter().any(|f| f.2);
            found.truncate(c.max_neighbours);
        }
        found.sort_unstable_by(order);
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
            interacting: found.iter().enumerate().filter(|(_, f)| f.2).map(|(k, _)| k).collect(),
            seen: self.found.into_iter().map(|f| *f.3).collect(),
            obstacles: near_obstacles.into_iter().map(|o| o.2).collect(),
            capped,
        }
    }
}
