//! What a mover's speed limit alone says of where it can be: a box now, growing by a ball.

use crate::interval::{up, IBox3, Interval};
use crate::real::Real;

/// Every position at time `t >= 0` lies within (Euclidean) distance `speed·t` of a point of
/// `position`: the mover's speed never exceeds `speed` (its path is at most `speed·t` long).
/// Known without reachable sets or trigonometry, so it serves the broad phase and the fast
/// path's first test before anything is prepared.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ReachBall {
    /// Positions now.
    pub(crate) position: IBox3,
    /// Upper bound of the speed over the horizon (m/s).
    pub(crate) speed: Real,
}

impl ReachBall {
    /// A box holding every position over `[0, horizon]`: on each axis at most
    /// `speed·horizon` (rounded up) from `position`.
    pub(crate) fn bounds(&self, horizon: Real) -> IBox3 {
        // The product rounded up: what the interval product of the two points gives.
        let r = up(self.speed * horizon);
        let grow = Interval::new_unchecked(-r, r);
        IBox3::new(self.position.x + grow, self.position.y + grow, self.position.z + grow)
    }
}
