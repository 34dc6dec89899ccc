//! Interval sine and cosine with quadrant handling.
//!
//! `libm`'s `sin`/`cos` are within one ulp of the exact value; two steps outward therefore
//! enclose it. Extremes inside the interval are found from the critical points
//! `π/2 + kπ`; when float error makes a critical point's membership uncertain it is
//! counted in, which only widens the result (still an enclosure).

use super::Interval;
use crate::real::{cos, floor, sin, sincos, Real, FRAC_PI_2, PI, TAU};

#[inline]
fn down2(x: Real) -> Real {
    x.next_down().next_down().max(-1.0)
}

#[inline]
fn up2(x: Real) -> Real {
    x.next_up().next_up().min(1.0)
}

/// Whether some `c + 2kπ` may lie in `[lo, hi]` (conservative: true when in doubt).
fn may_contain_periodic(lo: Real, hi: Real, c: Real) -> bool {
    // The first k with c + 2kπ >= lo, computed with a relative slack of 1e-12.
    let slack = 1e-12 * (1.0 + lo.abs().max(hi.abs()));
    let k = floor((lo - slack - c) / TAU) + 1.0;
    let candidate = c + k * TAU;
    candidate <= hi + slack || (c + (k - 1.0) * TAU) >= lo - slack
}

impl Interval {
    /// `{sin x : x in self}`.
    pub fn sin(self) -> Interval {
        // sin = cos(x - π/2); reuse the cosine's critical points.
        let (a, b) = (sin(self.lo), sin(self.hi));
        self.trig_range(a, b, FRAC_PI_2, -FRAC_PI_2)
    }

    /// `{cos x : x in self}`.
    pub fn cos(self) -> Interval {
        let (a, b) = (cos(self.lo), cos(self.hi));
        self.trig_range(a, b, 0.0, PI)
    }

    /// `({sin x}, {cos x})` over the interval, sharing the range reduction.
    pub fn sin_cos(self) -> (Interval, Interval) {
        let (sa, ca) = sincos(self.lo);
        if self.lo == self.hi {
            return (Interval::new_unchecked(down2(sa), up2(sa)), Interval::new_unchecked(down2(ca), up2(ca)));
        }
        let (sb, cb) = sincos(self.hi);
        // Every extreme of sin and cos is a multiple of π/2: strictly between two of them
        // both are monotone and the range is spanned by the end values.
        let slack = 1e-12 * (1.0 + self.lo.abs().max(self.hi.abs()));
        let q = floor(self.lo / FRAC_PI_2);
        if self.lo > q * FRAC_PI_2 + slack && self.hi < (q + 1.0) * FRAC_PI_2 - slack {
            let span = |a: Real, b: Real| Interval::new_unchecked(down2(a.min(b)), up2(a.max(b)));
            return (span(sa, sb), span(ca, cb));
        }
        (self.trig_range(sa, sb, FRAC_PI_2, -FRAC_PI_2), self.trig_range(ca, cb, 0.0, PI))
    }

    /// Range of a 2π-periodic function with value `a` at `lo`, `b` at `hi`, maxima 1 at
    /// `max_at + 2kπ` and minima -1 at `min_at + 2kπ`, monotone in between.
    fn trig_range(self, a: Real, b: Real, max_at: Real, min_at: Real) -> Interval {
        if self.lo == self.hi {
            // A point: no extreme can lie strictly inside.
            return Interval::new_unchecked(down2(a), up2(a));
        }
        if self.width() >= TAU {
            return Interval::new_unchecked(-1.0, 1.0);
        }
        let hi = if may_contain_periodic(self.lo, self.hi, max_at) { 1.0 } else { up2(a.max(b)) };
        let lo = if may_contain_periodic(self.lo, self.hi, min_at) { -1.0 } else { down2(a.min(b)) };
        Interval::new_unchecked(lo, hi)
    }
}
