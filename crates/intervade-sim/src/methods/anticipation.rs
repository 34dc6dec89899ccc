//! A look-ahead for the choice, never for the proof: among proved-free commands, prefer those
//! whose straight-line extrapolation keeps clear of the neighbours' predicted motion over
//! `interval.anticipation` seconds (ORCA's time horizon, without its assumptions). Without
//! it, goal-directed robots only slow down head-on and meet at contact distance.

use super::Context;
use intervade::model::min_distance_linear;
use intervade::{Command, Vec3};

/// Predicted neighbours of one agent and its preferred velocity.
pub(crate) struct Anticipation {
    me: Vec3,
    preferred: Vec3,
    /// (position, predicted velocity, distance to keep) per neighbour.
    others: Vec<(Vec3, Vec3, f64)>,
    horizon: f64,
    weight: f64,
}

impl Anticipation {
    pub(crate) fn new(ctx: &Context, i: usize, shared: &[Option<Command>]) -> Self {
        let a = &ctx.agents[i];
        let keep = |r: f64| a.radius + r + ctx.config.interval.buffer;
        let mut others = Vec::new();
        for &j in &ctx.near[i].movers {
            let s = ctx.sense(i, j);
            let v = shared[j].map_or(s.velocity, |c| c.velocity());
            others.push((s.position, v, keep(ctx.agents[j].radius)));
        }
        for &j in &ctx.near[i].obstacles {
            let (q, r) = super::obstacle_closest(&ctx.agents[j], a.state.position);
            others.push((q, Vec3::ZERO, keep(r)));
        }
        let top = a.limits.speed_max;
        Self {
            me: a.state.position,
            preferred: ctx.preferred(i).velocity(),
            others,
            horizon: ctx.config.interval.anticipation,
            // A predicted full intrusion weighs as much as the largest change of velocity.
            weight: 4.0 * top * top,
        }
    }

    /// Distance to the preferred velocity, plus the predicted intrusions (relative depth).
    pub(crate) fn cost(&self, c: &Command) -> f64 {
        let v = c.velocity();
        let d = v - self.preferred;
        let intrusion: f64 = self
            .others
            .iter()
            .map(|(p, w, keep)| {
                let closest = min_distance_linear(self.me - *p, v - *w, self.horizon);
                ((keep - closest) / keep).max(0.0)
            })
            .sum();
        d.dot(d) + self.weight * intrusion
    }
}
