//! The primary's braking path along its direction per time slice, remembered across the tests
//! of one decision (`Continuation::Brake`).
//!
//! [`BrakingPath::along`] is a function of the path's speeds, its step, deceleration and
//! `speed_min` and the slice's ends. Within one decision the last three are fixed (the agent's
//! limits and `dt`) and a dyadic node of the horizon always spans the same `[t0, t1]`, so the
//! value for a node holds for every command box of the same speed interval: the bisections
//! along yaw and pitch, and the tests of one box against several secondaries, read it again.

use crate::interval::Interval;
use crate::model::{Along, BrakingPath};
use crate::real::Real;

/// Where a test reads the primary's braking path along its direction over a slice (dyadic
/// node `node`, which spans `[t0, t1]`).
pub(crate) trait BrakingSlices {
    fn along(&mut self, path: &BrakingPath, node: usize, t0: Real, t1: Real) -> Along;
}

/// Computed for every slice: a test on its own.
pub(crate) struct Direct;

impl BrakingSlices for Direct {
    #[inline]
    fn along(&mut self, path: &BrakingPath, _: usize, t0: Real, t1: Real) -> Along {
        path.along(t0, t1)
    }
}

/// Dyadic slices remembered: depths 0 to 4 (a test of 16 slices rarely goes deeper).
const REMEMBERED: usize = 31;

/// Per node of the horizon's dyadic tree, the braking path along its direction for the last
/// speed interval asked about. For one decision only: one `dt`, one set of limits, one
/// horizon.
pub(crate) struct BrakingMemo {
    speed: Interval,
    /// Bit `i`: node `i` is known for `speed`.
    known: u32,
    along: [Along; REMEMBERED],
}

impl BrakingMemo {
    /// Nothing remembered.
    pub(crate) fn new() -> Self {
        let zero = Interval::point(0.0);
        Self { speed: zero, known: 0, along: [Along { length: zero, speeds: zero }; REMEMBERED] }
    }
}

impl BrakingSlices for BrakingMemo {
    /// `path.along(t0, t1)`, remembered for the first nodes.
    #[inline]
    fn along(&mut self, path: &BrakingPath, node: usize, t0: Real, t1: Real) -> Along {
        if node >= REMEMBERED {
            return path.along(t0, t1);
        }
        if path.speed != self.speed {
            (self.speed, self.known) = (path.speed, 0);
        }
        let bit = 1 << node;
        if self.known & bit == 0 {
            self.along[node] = path.along(t0, t1);
            self.known |= bit;
        }
        self.along[node]
    }
}
