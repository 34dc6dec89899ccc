//! Broad phase of the decisions (docs/design.md §6): who can matter to a cooperative agent within
//! the horizon. A mover j is a neighbour of i when their distance is at most
//! `rho_i + rho_j + margin + (s_i + s_j)·H` plus the sensing bounds (position noise, the
//! motion over a delay, velocity noise over H): beyond it the core would prove it free anyway.
//! Movers within `sensing_range` are seen too (by ORCA and the choice of a command); the
//! nearest `max_neighbours` are kept, and a cut of a mover within the interaction range is
//! counted, never silent.

use crate::broad_phase::Grid;
use crate::config::{MethodKind, SimConfig};
use crate::methods::{obstacle_closest, Near};
use crate::simulation::SimAgent;
use rayon::prelude::*;

/// Slack for rounding in the distance filters (m).
const SLACK: f64 = 1e-6;

/// Sensing allowance (m) for a target of speed bound `s`: a box of half-width b holds a
/// ball of radius b, so √3 b covers it in every direction.
fn sensing_reach(c: &SimConfig, s: f64) -> f64 {
    let n = &c.noise;
    3f64.sqrt() * (n.position + s * n.delay_steps as f64 * c.dt + n.velocity * c.horizon)
}

/// Interaction range of a pair of movers.
fn pair_reach(c: &SimConfig, a: &SimAgent, b: &SimAgent) -> f64 {
    let base = a.radius + b.radius + c.margin + (a.speed_bound + b.speed_bound) * c.horizon;
    let reach = base + sensing_reach(c, b.speed_bound) + SLACK;
    if c.method == MethodKind::PotentialField {
        reach.max(a.radius + b.radius + c.potential.range)
    } else {
        reach
    }
}

/// Neighbourhoods of every agent by id (empty for agents that are not cooperative).
pub(crate) fn neighbourhoods(c: &SimConfig, agents: &[SimAgent]) -> Vec<Near> {
    let positions: Vec<_> = agents.iter().map(|a| a.state.position).collect();
    let movers = || agents.iter().filter(|a| !a.is_static());
    let r_max = movers().map(|a| a.radius).fold(0.0, f64::max);
    let s_max = movers().map(|a| a.speed_bound).fold(0.0, f64::max);
    let widest = |a: &SimAgent| {
        let probe = SimAgent { radius: r_max, speed_bound: s_max, ..a.clone() };
        pair_reach(c, a, &probe)
    };
    let query = movers().filter(|a| a.is_cooperative()).map(widest).fold(c.sensing_range, f64::max);
    let grid = Grid::build(&positions, movers().map(|a| a.id), query);
    let obstacles: Vec<&SimAgent> = agents.iter().filter(|a| a.is_static()).collect();
    agents
        .par_iter()
        .map(|a| {
            if !a.is_cooperative() {
                return Near::default();
            }
            let p = a.state.position;
            // (distance, id, within the interaction range)
            let mut found: Vec<(f64, usize, bool)> = Vec::new();
            grid.for_each_near(p, query, |j| {
                let b = &agents[j];
                let d = (b.state.position - p).norm();
                let interacting = d <= pair_reach(c, a, b);
                if j != a.id && (interacting || d <= c.sensing_range) {
                    found.push((d, j, interacting));
                }
            });
            found.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
            let capped = found.iter().skip(c.max_neighbours).any(|f| f.2);
            found.truncate(c.max_neighbours);
            let reach = (a.radius + c.margin + a.speed_bound * c.horizon + SLACK).max(c.sensing_range);
            let extra = if c.method == MethodKind::PotentialField { c.potential.range } else { 0.0 };
            let near_obstacles = obstacles
                .iter()
                .filter(|o| {
                    let (q, r) = obstacle_closest(o, p);
                    (q - p).norm() - r <= reach.max(a.radius + extra)
                })
                .map(|o| o.id)
                .collect();
            let interacting = found.iter().filter(|f| f.2).map(|f| f.1).collect();
            Near { movers: found.into_iter().map(|f| f.1).collect(), interacting, obstacles: near_obstacles, capped }
        })
        .collect()
}
