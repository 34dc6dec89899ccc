//! Each mover's closest neighbour during a step: the mover or obstacle of least separation
//! ratio, the least distance over the step over the sum of radii, measured as the contact
//! accounting measures it ([`crate::accounting::pair_distance`]), so that a pair in contact
//! has a ratio below 1.

use crate::accounting::{obstacle_closest, pair_distance};
use crate::simulation::SimAgent;
use intervade::Vec3;
use intervade_swarm::grid::Grid;
use rayon::prelude::*;

/// One mover's closest neighbour: its id and separation ratio.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Closest {
    pub(crate) id: usize,
    pub(crate) ratio: f64,
}

/// Keeps the least (ratio, id): ties go to the lower id, whatever the order of the visits.
/// An infinite ratio (a distance beyond f64) is no neighbour.
fn offer(best: &mut Option<Closest>, id: usize, ratio: f64) {
    let better = match best {
        _ if !ratio.is_finite() => false,
        None => true,
        Some(b) => ratio < b.ratio || (ratio == b.ratio && id < b.id),
    };
    if better {
        *best = Some(Closest { id, ratio });
    }
}

/// Per agent (by id), its closest neighbour over the step about to be taken (`velocity[i]`
/// held for `dt` from the agents' positions now); `None` for static obstacles, and for a
/// mover with no neighbour of positive sum of radii.
pub(crate) fn closest_neighbours(agents: &[SimAgent], velocity: &[Vec3], dt: f64) -> Vec<Option<Closest>> {
    let movers = || agents.iter().filter(|a| !a.is_static());
    let r_max = movers().map(|a| a.radius).fold(0.0, f64::max);
    let v_max = movers().map(|a| velocity[a.id].norm()).fold(0.0, f64::max);
    let positions: Vec<Vec3> = agents.iter().map(|a| a.state.position).collect();
    // The accounting's cell: a ring of it holds the pairs near contact.
    let grid = Grid::build(&positions, movers().map(|a| a.id), 2.0 * r_max + 2.0 * v_max * dt + 1.0);
    let obstacles: Vec<&SimAgent> = agents.iter().filter(|a| a.is_static()).collect();
    agents
        .par_iter()
        .map(|a| {
            if a.is_static() {
                return None;
            }
            let mut best = None;
            let visit = |best: &mut Option<Closest>, b: &SimAgent| {
                let sum = a.radius + b.radius;
                if b.id != a.id && sum > 0.0 {
                    offer(best, b.id, pair_distance(a, velocity[a.id], b, velocity[b.id], dt) / sum);
                }
            };
            // A mover whose centre starts `bound` away comes no nearer than `bound - reach`.
            let (reach, widest) = ((velocity[a.id].norm() + v_max) * dt, a.radius + r_max);
            if widest > 0.0 {
                grid.for_each_by_rings(
                    a.state.position,
                    &mut best,
                    |best, j, _| visit(best, &agents[j]),
                    |best, bound| best.is_none_or(|b| (bound - reach) / widest <= b.ratio),
                );
            }
            for o in &obstacles {
                // Obstacles are few: the nearest surface first rules most of them out.
                let (q, r) = obstacle_closest(o, a.state.position);
                let sum = a.radius + o.radius;
                let lower = (q - a.state.position).norm() - r - velocity[a.id].norm() * dt;
                if best.is_none_or(|b| sum > 0.0 && lower / sum <= b.ratio) {
                    visit(&mut best, o);
                }
            }
            best
        })
        .collect()
}
