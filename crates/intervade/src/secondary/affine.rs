//! Enclosure of a secondary's positions over a time slice, as an affine form.

use crate::interval::IBox3;
use crate::real::Real;

/// `q(t) ∈ base + (t - t0) · rate` for every `t` of the slice `[t0, t1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Affine {
    /// Positions at the slice start.
    pub base: IBox3,
    /// Velocities over the slice (a convex box, so any velocity profile inside it is covered).
    pub rate: IBox3,
}

impl Affine {
    /// A set that does not move.
    #[inline]
    pub const fn fixed(base: IBox3) -> Self {
        Self { base, rate: IBox3::ZERO }
    }

    /// The positions over a slice of length `dt`, as one box (drops the linear structure).
    #[inline]
    pub fn hull_over(&self, dt: Real) -> IBox3 {
        let tau = crate::interval::Interval::new_unchecked(0.0, dt);
        self.base + self.rate.mul_interval(tau)
    }
}
