//! Points of the common plane and ranges of angles modulo 2π.

use crate::real::{atan2, cos, floor, per_precision, sin, sqrt, Real, TAU};
use core::ops::{Add, Mul, Sub};

/// Points closer than this (m) count as touching: 1e-9 in `f64`, 2e-5 in `f32` (about 40
/// ulps at 8 m, above the rounding of the pieces' intersections there).
pub(super) const LENGTH_TOLERANCE: Real = per_precision(1e-9, 2e-5);
/// Angles closer than this (rad) count as equal: 1e-9 in `f64`, 2e-5 in `f32`.
pub(super) const ANGLE_TOLERANCE: Real = per_precision(1e-9, 2e-5);

/// A point or vector of the plane `z = const` (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Point2 {
    pub(super) x: Real,
    pub(super) y: Real,
}

impl Point2 {
    pub(super) const fn new(x: Real, y: Real) -> Self {
        Self { x, y }
    }

    /// `center + radius·(cos angle, sin angle)`.
    pub(super) fn polar(center: Point2, radius: Real, angle: Real) -> Self {
        center + Point2::new(cos(angle), sin(angle)) * radius
    }

    pub(super) fn dot(self, o: Self) -> Real {
        self.x * o.x + self.y * o.y
    }

    /// z of the 3D cross product: positive when `o` is counter-clockwise of `self`.
    pub(super) fn cross(self, o: Self) -> Real {
        self.x * o.y - self.y * o.x
    }

    pub(super) fn norm(self) -> Real {
        sqrt(self.dot(self))
    }

    /// The vector turned by +90°.
    pub(super) fn perp(self) -> Self {
        Point2::new(-self.y, self.x)
    }

    /// Polar angle in `(-π, π]`.
    pub(super) fn angle(self) -> Real {
        atan2(self.y, self.x)
    }
}

impl Add for Point2 {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Point2::new(self.x + o.x, self.y + o.y)
    }
}

impl Sub for Point2 {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Point2::new(self.x - o.x, self.y - o.y)
    }
}

impl Mul<Real> for Point2 {
    type Output = Self;
    fn mul(self, k: Real) -> Self {
        Point2::new(self.x * k, self.y * k)
    }
}

/// The angles `start + [0, span]`, `0 <= span <= 2π`, any turn of them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct AngleRange {
    pub(super) start: Real,
    pub(super) span: Real,
}

impl AngleRange {
    /// `[lo, hi]` as unwrapped angles (`lo <= hi`).
    pub(super) fn new(lo: Real, hi: Real) -> Self {
        Self { start: lo, span: hi - lo }
    }

    pub(super) fn end(self) -> Real {
        self.start + self.span
    }

    /// Whether the range is a whole turn (within [`ANGLE_TOLERANCE`]).
    pub(super) fn is_full(self) -> bool {
        self.span >= TAU - ANGLE_TOLERANCE
    }

    /// Whether `angle` (any turn) is in the range, within [`ANGLE_TOLERANCE`].
    pub(super) fn contains(self, angle: Real) -> bool {
        let past_start = turn_remainder(angle - self.start);
        // Within the span after the start, or just before the start (the remainder wraps).
        self.is_full() || past_start <= self.span + ANGLE_TOLERANCE || past_start >= TAU - ANGLE_TOLERANCE
    }

    /// Whether the ranges share an angle: two arcs of a circle meet iff one holds the other's start.
    pub(super) fn overlaps(self, other: Self) -> bool {
        self.contains(other.start) || other.contains(self.start)
    }

    /// The range with `cut` (at most a quarter of the span) removed at both ends; a full turn
    /// has no ends and is kept.
    pub(super) fn shrunk(self, cut: Real) -> Self {
        if self.is_full() {
            return self;
        }
        let cut = cut.min(self.span / 4.0);
        Self { start: self.start + cut, span: self.span - 2.0 * cut }
    }
}

/// `x` modulo 2π, in `[0, 2π]`.
fn turn_remainder(x: Real) -> Real {
    // x − 2π·⌊x/2π⌋ is the Euclidean remainder (2π itself only through rounding).
    x - TAU * floor(x / TAU)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::real::PI;

    #[test]
    fn angle_range_compares_modulo_two_pi() {
        let range = AngleRange::new(3.0, 3.5);
        assert!(range.contains(3.2 - TAU));
        assert!(range.contains(3.2 + 2.0 * TAU));
        assert!(range.contains(-PI)); // -π ≡ π ≈ 3.1416
        assert!(!range.contains(0.0));
        assert!(!range.contains(3.6 - TAU));
    }

    #[test]
    fn angle_range_ends_are_inclusive() {
        let range = AngleRange::new(0.0, PI / 2.0);
        assert!(range.contains(0.0));
        assert!(range.contains(-1e-12));
        assert!(range.contains(PI / 2.0));
        assert!(!range.contains(-per_precision(1e-6, 1e-3)));
    }

    #[test]
    fn angle_ranges_overlap_across_the_wrap() {
        let late = AngleRange::new(6.0, 6.5); // reaches 0.217 rad past a turn
        assert!(late.overlaps(AngleRange::new(0.1, 0.2)));
        assert!(!late.overlaps(AngleRange::new(0.3, 0.4)));
    }

    #[test]
    fn full_turn_contains_everything_and_is_not_shrunk() {
        let full = AngleRange::new(-PI, PI);
        assert!(full.is_full() && full.contains(123.0));
        assert_eq!(full.shrunk(0.1), full);
        let part = AngleRange::new(0.0, 1.0).shrunk(0.1);
        let close = per_precision(1e-15, 1e-6);
        assert!((part.start - 0.1).abs() < close && (part.end() - 0.9).abs() < close);
    }
}
