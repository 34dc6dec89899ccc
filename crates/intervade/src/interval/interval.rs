//! Closed intervals of [`Real`] with outward rounding.
//!
//! Semantics: `docs/intervals.md`. Every operation returns an interval that contains the
//! exact result of the operation on every pair of real numbers of its operands.
//! IEEE `+ - * / sqrt` are correctly rounded to nearest, so moving the rounded result one
//! step outward (`next_down` / `next_up`) encloses the exact value.

use crate::real::{sqrt, Real};
use core::ops::{Add, Mul, Neg, Sub};

/// A non-empty closed interval `[lo, hi]`, `lo <= hi`, both finite.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Interval {
    /// Lower bound.
    pub lo: Real,
    /// Upper bound.
    pub hi: Real,
}

/// A value `<=` `next_down(x)`: `|x|·ε >= ulp(x)` (`ε = Real::EPSILON`: 2^-52 in `f64`,
/// 2^-23 in `f32`; `MIN_POSITIVE` covers zero and subnormals), so the subtraction moves at
/// least one ulp down. Branch-free, unlike `next_down`, and at most two ulps wide.
#[inline]
pub(crate) fn down(x: Real) -> Real {
    let x = if x > Real::MAX { Real::MAX } else { x }; // +∞ (overflow) would give ∞ - ∞ = NaN: start from MAX; NaN stays NaN.
    x - (x.abs() * Real::EPSILON + Real::MIN_POSITIVE)
}

/// A value `>=` `next_up(x)` (see [`down`]).
#[inline]
pub(crate) fn up(x: Real) -> Real {
    let x = if x < Real::MIN { Real::MIN } else { x }; // -∞ (overflow) would give -∞ + ∞ = NaN: start from -MAX; NaN stays NaN.
    x + (x.abs() * Real::EPSILON + Real::MIN_POSITIVE)
}

impl Interval {
    /// `[lo, hi]` without checks: for bounds the caller has already validated.
    #[inline]
    pub const fn new_unchecked(lo: Real, hi: Real) -> Self {
        Self { lo, hi }
    }

    /// `[lo, hi]`, or `None` if a bound is not finite or `lo > hi`.
    pub fn new(lo: Real, hi: Real) -> Option<Self> {
        (lo.is_finite() && hi.is_finite() && lo <= hi).then_some(Self { lo, hi })
    }

    /// The degenerate interval `[x, x]`.
    #[inline]
    pub const fn point(x: Real) -> Self {
        Self { lo: x, hi: x }
    }

    /// `[c - r, c + r]` rounded outward.
    #[inline]
    pub fn centered(c: Real, r: Real) -> Self {
        Self { lo: down(c - r), hi: up(c + r) }
    }

    /// Width `hi - lo`, rounded up; exactly 0 for a point.
    #[inline]
    pub fn width(self) -> Real {
        if self.is_point() {
            0.0
        } else {
            up(self.hi - self.lo)
        }
    }

    /// Whether the interval is a single number.
    #[inline]
    pub fn is_point(self) -> bool {
        self.lo == self.hi
    }

    /// Midpoint (rounded to nearest; always inside the interval).
    #[inline]
    pub fn mid(self) -> Real {
        let m = 0.5 * self.lo + 0.5 * self.hi;
        crate::real::clamp(m, self.lo, self.hi)
    }

    /// Whether `x` lies in the interval.
    #[inline]
    pub fn contains(self, x: Real) -> bool {
        self.lo <= x && x <= self.hi
    }

    /// Smallest interval containing both.
    #[inline]
    pub fn hull(self, other: Self) -> Self {
        Self { lo: self.lo.min(other.lo), hi: self.hi.max(other.hi) }
    }

    /// Intersection, `None` when empty.
    #[inline]
    pub fn intersect(self, other: Self) -> Option<Self> {
        let lo = self.lo.max(other.lo);
        let hi = self.hi.min(other.hi);
        (lo <= hi).then_some(Self { lo, hi })
    }

    /// Whether [`Interval::bisect`] makes progress: the midpoint lies strictly inside, so
    /// both halves are narrower. False for a point and for an interval one ulp wide (its
    /// midpoint rounds to an end); every loop that halves stops there.
    #[inline]
    pub(crate) fn halvable(self) -> bool {
        let m = self.mid();
        self.lo < m && m < self.hi
    }

    /// The two halves `[lo, mid]` and `[mid, hi]`.
    #[inline]
    pub fn bisect(self) -> (Self, Self) {
        let m = self.mid();
        (Self { lo: self.lo, hi: m }, Self { lo: m, hi: self.hi })
    }

    /// Smallest absolute value (mignitude).
    #[inline]
    pub fn mig(self) -> Real {
        if self.lo > 0.0 {
            self.lo
        } else if self.hi < 0.0 {
            -self.hi
        } else {
            0.0
        }
    }

    /// Largest absolute value (magnitude).
    #[inline]
    pub fn mag(self) -> Real {
        self.lo.abs().max(self.hi.abs())
    }

    /// `{x² : x in self}`.
    #[inline]
    pub fn sqr(self) -> Self {
        // Squaring is monotone on each side of 0: the range is [mig², mag²].
        let m = self.mig();
        let mm = self.mag();
        Self { lo: down(m * m).max(0.0), hi: up(mm * mm) }
    }

    /// `{√x : x in self, x >= 0}`; negative parts are clipped to 0.
    #[inline]
    pub fn sqrt(self) -> Self {
        Self { lo: down(sqrt(self.lo.max(0.0))).max(0.0), hi: up(sqrt(self.hi.max(0.0))) }
    }

    /// `{x / y}` for a divisor interval that excludes 0, `None` otherwise.
    pub fn checked_div(self, rhs: Self) -> Option<Self> {
        if rhs.contains(0.0) {
            return None;
        }
        // Division by an interval of one sign is monotone in each operand: the range is
        // spanned by the four corner quotients.
        let q = [self.lo / rhs.lo, self.lo / rhs.hi, self.hi / rhs.lo, self.hi / rhs.hi];
        Some(Self { lo: down(min4(q)), hi: up(max4(q)) })
    }

    /// `self * k` for a finite `k` with `k.lo >= 0`, bit for bit, in two products: with `k >= 0`
    /// the least corner product is `lo·k.lo` if `lo >= 0`, else `lo·k.hi`, and the greatest
    /// `hi·k.hi` if `hi >= 0`, else `hi·k.lo` (rounding is monotone, so the same holds of the
    /// rounded products). A non-finite `self` (a product could be `0·∞`) takes `*`.
    #[inline]
    pub(crate) fn mul_nonnegative(self, k: Interval) -> Self {
        debug_assert!(k.lo >= 0.0 && k.hi <= Real::MAX);
        if !(self.lo >= -Real::MAX && self.hi <= Real::MAX) {
            return self * k;
        }
        let lo = if self.lo >= 0.0 { self.lo * k.lo } else { self.lo * k.hi };
        let hi = if self.hi >= 0.0 { self.hi * k.hi } else { self.hi * k.lo };
        Self { lo: down(lo), hi: up(hi) }
    }

    /// Multiply by a non-negative scalar known exactly.
    #[inline]
    pub fn scale(self, k: Real) -> Self {
        debug_assert!(k >= 0.0);
        Self { lo: down(self.lo * k), hi: up(self.hi * k) }
    }
}

#[inline]
fn min4(q: [Real; 4]) -> Real {
    q[0].min(q[1]).min(q[2].min(q[3]))
}

#[inline]
fn max4(q: [Real; 4]) -> Real {
    q[0].max(q[1]).max(q[2].max(q[3]))
}

impl Add for Interval {
    type Output = Self;
    #[inline]
    fn add(self, rhs: Self) -> Self {
        Self { lo: down(self.lo + rhs.lo), hi: up(self.hi + rhs.hi) }
    }
}

impl Sub for Interval {
    type Output = Self;
    #[inline]
    fn sub(self, rhs: Self) -> Self {
        Self { lo: down(self.lo - rhs.hi), hi: up(self.hi - rhs.lo) }
    }
}

impl Neg for Interval {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self { lo: -self.hi, hi: -self.lo }
    }
}

impl Mul for Interval {
    type Output = Self;
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        // Bilinear in (x, y): extremes are at the corners.
        let q = [self.lo * rhs.lo, self.lo * rhs.hi, self.hi * rhs.lo, self.hi * rhs.hi];
        Self { lo: down(min4(q)), hi: up(max4(q)) }
    }
}
