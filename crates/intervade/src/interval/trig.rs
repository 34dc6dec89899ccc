//! Interval sine and cosine with quadrant handling.
//!
//! `libm`'s `sincos` (musl's kernels, as its `sin` and `cos`) is within one ulp of the exact
//! values; two steps outward therefore enclose them. The same holds for the `f32` build's
//! `sincosf`: musl evaluates it in double precision (argument reduction with 25 + 53 bits of
//! π/2, Payne–Hanek beyond 2^28·π/2; kernels within 2^-34 of sin and cos) and rounds once to
//! `f32`, so its error is below 0.501 ulp (`docs/intervals.md`: measured on every `f32` of magnitude below 2^28·π/2).
//! Extremes inside the interval are found from the critical points `kπ/2`; when float error
//! makes a critical point's membership uncertain it is counted in, which only widens the
//! result (still an enclosure).

use super::Interval;
use crate::real::{sincos, Real, FRAC_PI_2, TAU};

/// Slack of the critical-point search, relative to `1 + max |x|`: `1e-12` in `f64`, the same
/// multiple (about 4504) of `Real::EPSILON` in `f32`, about `5.4e-4`. The index computation
/// below errs by a few `ε·|x|` (`FRAC_PI_2` is within `ε/2` of π/2, two roundings), far less.
const CRITICAL_SLACK: Real = SLACK_IN_EPSILONS * Real::EPSILON;
/// `1e-12 / f64::EPSILON` (exact: a power-of-two scaling), so the `f64` slack is `1e-12`.
const SLACK_IN_EPSILONS: Real = (1e-12 / f64::EPSILON) as Real;

/// `x.next_down().next_down()`, clamped to `-1`: for a normal `x` of magnitude at most 1 (a
/// sine or cosine away from 0) the two steps are two units off its bit pattern, towards -∞
/// (down for a positive `x`, up in magnitude for a negative one); `next_down` otherwise.
#[inline]
fn down2(x: Real) -> Real {
    let steps = if x > 0.0 { x.to_bits().wrapping_sub(2) } else { x.to_bits().wrapping_add(2) };
    let stepped = if x.abs() >= Real::MIN_POSITIVE && x.abs() <= 1.0 {
        Real::from_bits(steps)
    } else {
        x.next_down().next_down()
    };
    stepped.max(-1.0)
}

/// `x.next_up().next_up()`, clamped to `1`: `next_up(x) = -next_down(-x)` (see [`down2`]).
#[inline]
fn up2(x: Real) -> Real {
    -down2(-x)
}

/// `floor(x) as i64` (saturating), without a call: truncation, one down for a negative
/// non-integer.
#[inline]
fn floor_index(x: Real) -> i64 {
    let t = x as i64;
    if (t as Real) > x {
        t.saturating_sub(1)
    } else {
        t
    }
}

impl Interval {
    /// `{sin x : x in self}`.
    pub fn sin(self) -> Interval {
        self.sin_cos().0
    }

    /// `{cos x : x in self}`.
    pub fn cos(self) -> Interval {
        self.sin_cos().1
    }

    /// `({sin x}, {cos x})` over the interval, sharing the range reduction.
    pub fn sin_cos(self) -> (Interval, Interval) {
        self.sin_cos_with(sincos)
    }

    /// [`Interval::sin_cos`] with the values at the ends from `ends`, which must return
    /// `sincos(x)` exactly (e.g. remembered from an earlier call).
    pub(crate) fn sin_cos_with(self, mut ends: impl FnMut(Real) -> (Real, Real)) -> (Interval, Interval) {
        let (sa, ca) = ends(self.lo);
        if self.lo == self.hi {
            return (Interval::new_unchecked(down2(sa), up2(sa)), Interval::new_unchecked(down2(ca), up2(ca)));
        }
        if self.width() >= TAU {
            return (Interval::new_unchecked(-1.0, 1.0), Interval::new_unchecked(-1.0, 1.0));
        }
        let (sb, cb) = ends(self.hi);
        // Every extreme of sin and cos is at a multiple k·π/2: cos max (k ≡ 0 mod 4), sin max
        // (1), cos min (2), sin min (3). The multiples inside are those with index in
        // (q_lo, q_hi]; the slack counts in any that float error leaves in doubt.
        let slack = CRITICAL_SLACK * (1.0 + self.lo.abs().max(self.hi.abs()));
        // Width < 2π here, so |x| < 2^(MANTISSA_DIGITS + 3) (wider ulps would make any
        // non-point interval at least 2π wide): the indices fit an i64 exactly.
        let q_lo = floor_index((self.lo - slack) / FRAC_PI_2);
        let q_hi = floor_index((self.hi + slack) / FRAC_PI_2);
        // The indices in (q_lo, q_hi] are q_lo + 1 + i, i < count: residue r mod 4 is among
        // them when its offset (r − q_lo − 1) mod 4 (a mask: two's complement) is below count.
        let count = q_hi - q_lo;
        let has = |r: i64| (r - q_lo - 1) & 3 < count;
        let range = |a: Real, b: Real, max_at: i64, min_at: i64| {
            let hi = if has(max_at) { 1.0 } else { up2(a.max(b)) };
            let lo = if has(min_at) { -1.0 } else { down2(a.min(b)) };
            Interval::new_unchecked(lo, hi)
        };
        (range(sa, sb, 1, 3), range(ca, cb, 0, 2))
    }
}
