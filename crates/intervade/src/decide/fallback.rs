//! The `MaxClearance` fallback: what a decision does when no command is proved free.

use super::candidates::{braking, for_each_box_candidate};
use super::problem::Problem;
use crate::model::{Command, CommandBox};
use crate::real::Real;

/// Candidates per dimension of the fallback's search (its cost grows with the cube).
const FALLBACK_GRID: usize = 3;

/// Clearances (m) closer than this compare equal.
const TIE: Real = 1e-9;

/// How clear a candidate keeps, in the order the fallback compares.
#[derive(Clone, Copy)]
struct Clearance {
    /// Lower bound of the clearance from the known secondaries (static obstacles, movers on
    /// a known path), capped at 0: below 0 the candidate runs into something that will not
    /// get out of its way.
    known: Real,
    /// Lower bound of the clearance from every secondary.
    all: Real,
    /// The strategy's cost (lower is better).
    cost: Real,
}

impl Clearance {
    fn better_than(&self, o: &Clearance) -> bool {
        let by = |a: Real, b: Real| {
            if a > b + TIE {
                Some(true)
            } else if a < b - TIE {
                Some(false)
            } else {
                None
            }
        };
        by(self.known, o.known).or_else(|| by(self.all, o.all)).unwrap_or(self.cost < o.cost)
    }
}

/// The candidate that keeps clearest of the secondaries `known(j)` (static obstacles and
/// movers on a known path), then of every secondary (lower bounds over the horizon), then
/// the one the strategy prefers.
///
/// Known ones first: their bound is near exact, a random or cooperative mover's holds for
/// every motion it may make, so a candidate that trades a certain contact with a wall for
/// more room from a neighbour's worst case is the worse one. The strategy last: a robot already in contact
/// keeps the present distance whatever it does, every candidate ties, and braking on the
/// current heading would keep it there for good; braking while turning as the strategy
/// wants lets it face a way out.
pub(crate) fn most_clear(
    problem: &Problem,
    u: &CommandBox,
    target: &Command,
    current: &Command,
    grid: usize,
    known: impl Fn(usize) -> bool,
    cost: impl Fn(&Command) -> Real,
) -> Command {
    let measure = |c: &Command| Clearance {
        known: problem.clearance_among(c, Real::NEG_INFINITY, &known).min(0.0),
        all: problem.clearance(c, Real::NEG_INFINITY),
        cost: cost(c),
    };
    let brake = braking(u, current);
    let turn = Command::new(u.speed.lo, target.yaw, target.pitch);
    let mut best = (measure(&brake), brake);
    let mut consider = |c: Command| {
        let m = measure(&c);
        if m.better_than(&best.0) {
            best = (m, c);
        }
    };
    consider(turn);
    for_each_box_candidate(u, target, current, &[], grid.min(FALLBACK_GRID), consider);
    best.1
}
