//! A robot's neighbourhood gathered from candidates in any order (`crate::near`): the nearest
//! movers a decision reads (`SwarmConfig::movers_read`) and, for the interval methods, the
//! nearest `max_neighbours` interacting ones (the proof's), each by (distance of the
//! estimates, id) in a bounded heap (`crate::nearest`). Offered nearest-first in rough order
//! (a grid's rings), it can say when the rest cannot change it.

use crate::config::{MethodKind, SwarmConfig};
use crate::entity::Obstacle;
use crate::near::{box_distance, pair_reach, Me, Near, SLACK};
use crate::nearest::{Entry, Nearest};
use crate::seen::Seen;
use alloc::vec::Vec;
use core::cmp::Ordering;
use intervade::Vec3;

/// A neighbourhood being gathered.
pub(crate) struct Gather<'a> {
    c: &'a SwarmConfig,
    me: &'a Me,
    centre: Vec3,
    /// |centre|: the magnitude the rounding of the estimates' distances scales with.
    scale: f64,
    /// No candidate interacts farther than this from the robot (m).
    interaction: f64,
    /// Squared distances within which a candidate may interact, and beyond which one that
    /// does not cannot be kept (out of sensing range, or farther than the farthest of a full
    /// set kept): both with room for rounding.
    near2: f64,
    limit2: f64,
    /// The nearest movers a decision reads, interacting or not.
    nearest: Nearest,
    /// The nearest interacting ones the proof covers (interval methods; else none).
    proof: Nearest,
    proves: bool,
    /// An interacting candidate was left out (the proof will not cover it).
    capped: bool,
}

/// `x` with room for the rounding of a distance and of its square (relative 1e-9, far above
/// both).
fn above(x: f64) -> f64 {
    x * (1.0 + 1e-9)
}

impl<'a> Gather<'a> {
    /// For a robot none of whose candidates interacts farther than `interaction` (m; infinite
    /// when not known).
    pub(crate) fn new(c: &'a SwarmConfig, me: &'a Me, interaction: f64) -> Self {
        let centre = me.position_box.mid();
        let scale = centre.norm();
        let near = above(interaction + SLACK + 1e-12 * scale);
        let sensing = above(c.sensing_range);
        let nearest = Nearest::new(c.movers_read());
        let proves = c.method.is_interval();
        let proof = Nearest::new(if proves { c.max_neighbours } else { 0 });
        // A mover the proof does not cover is kept only if some decision reads it.
        let limit2 = if nearest.is_full() { -1.0 } else { sensing * sensing };
        Self { c, me, centre, scale, interaction, near2: near * near, limit2, nearest, proof, proves, capped: false }
    }

    /// Whether a candidate whose estimate lies `d2` (squared distance) from the robot's may be
    /// taken: a test on the distance alone, before the candidate is read.
    #[inline]
    pub(crate) fn may_take(&self, d2: f64) -> bool {
        d2 <= self.near2 || d2 <= self.limit2
    }

    /// Takes seen entry `index`, `s`, if it is interacting or within the sensing range, and
    /// among the nearest the proof covers or a decision reads.
    pub(crate) fn offer(&mut self, index: usize, s: &Seen) {
        let (c, me) = (self.c, self.me);
        let reach = pair_reach(c, me, s.radius, s.speed_bound);
        // The boxes are at least d − spreads apart, up to the rounding of d and of the
        // centres (relative 1e-12 covers it).
        let interaction = reach + me.spread + s.spread + SLACK + 1e-12 * self.scale;
        let offset = s.centre - self.centre;
        let d2 = offset.dot(offset);
        // Cheap rejections without a root: a candidate that cannot interact is dropped when
        // out of sensing range or surely farther than the farthest kept.
        if d2 > above(interaction) * above(interaction) && d2 > self.limit2 {
            return;
        }
        let d = offset.norm();
        let tolerance = SLACK + 1e-12 * (self.scale + d);
        let interacting =
            d - me.spread - s.spread <= reach + tolerance && box_distance(&me.position_box, &s.position_box) <= reach;
        if !interacting && d > c.sensing_range {
            return;
        }
        let entry = Entry { distance_bits: d.to_bits(), id: s.id, interacting, index };
        if self.proves && interacting {
            // Every interacting one left out of the proof is a cut.
            self.capped |= self.proof.offer(entry).is_some();
        }
        let left = self.nearest.offer(entry);
        if !self.proves {
            self.capped |= left.is_some_and(|e| e.interacting);
        }
        if let Some(farthest) = self.nearest.full_farthest() {
            let farthest = above(farthest);
            self.limit2 = self.limit2.min(farthest * farthest);
        }
    }

    /// Whether candidates whose estimates are farther than `bound` cannot change the
    /// neighbourhood: `bound` is past the interaction range, and past the sensing range or
    /// the farthest of a full set read.
    pub(crate) fn is_complete_beyond(&self, bound: f64) -> bool {
        // (A NaN bound is never complete.)
        if bound.partial_cmp(&self.interaction) != Some(Ordering::Greater) {
            return false;
        }
        // Unvisited candidates are farther than `bound`: none is within a sensing range it
        // reaches, or nearer than the farthest of a full set read.
        bound >= self.c.sensing_range || self.nearest.is_complete_beyond(bound)
    }

    /// The nearest kept, nearest first, and the obstacles near.
    pub(crate) fn finish(self, obstacles: &[Obstacle]) -> Near {
        let (c, me, centre) = (self.c, self.me, self.centre);
        let kept = merge(self.nearest.into_sorted(), self.proof.into_sorted());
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
            interacting: kept.iter().enumerate().filter(|(_, e)| e.interacting).map(|(k, _)| k).collect(),
            kept: kept.iter().map(|e| e.index).collect(),
            obstacles: near_obstacles.into_iter().map(|o| o.2).collect(),
            capped: self.capped,
        }
    }
}

/// The union of two lists sorted by (distance, id), sorted (an entry in both, once).
fn merge(a: Vec<Entry>, b: Vec<Entry>) -> Vec<Entry> {
    if b.is_empty() {
        return a;
    }
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut a, mut b) = (a.into_iter().peekable(), b.into_iter().peekable());
    loop {
        let next = match (a.peek(), b.peek()) {
            (Some(x), Some(y)) if x < y => a.next(),
            (Some(x), Some(y)) if y < x => b.next(),
            (Some(_), Some(_)) => {
                b.next();
                a.next()
            }
            (Some(_), None) => a.next(),
            (None, _) => b.next(),
        };
        match next {
            Some(e) => out.push(e),
            None => return out,
        }
    }
}
