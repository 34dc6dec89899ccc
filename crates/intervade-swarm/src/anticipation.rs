//! A look-ahead for the choice, never for the proof: among proved-free commands, prefer those
//! whose straight-line extrapolation keeps clear of the neighbours' predicted motion over
//! `interval.anticipation` seconds (ORCA's time horizon, without its assumptions). Without
//! it, goal-directed robots only slow down head-on and meet at contact distance.

use crate::view::View;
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
    pub(crate) fn new(view: &View) -> Self {
        let keep = |r: f64| view.radius + r + view.config.interval.buffer;
        let mut others = Vec::new();
        for (k, s) in view.kept_movers().enumerate() {
            let v = view.shared(k).map_or(s.velocity, |c| c.velocity());
            others.push((s.position, v, keep(s.radius)));
        }
        for &k in &view.near.obstacles {
            let o = &view.obstacles[k];
            others.push((o.closest(view.centre), Vec3::ZERO, keep(o.radius)));
        }
        let top = view.limits.speed_max;
        Self {
            me: view.centre,
            preferred: view.preferred.velocity(),
            others,
            horizon: view.config.interval.anticipation,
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
