//! Boxes of three intervals: enclosures of sets of points or vectors in space.

use super::{down, up, Interval};
use crate::model::Vec3;
use crate::real::Real;
use core::ops::{Add, Sub};

/// An axis-aligned box `[x] × [y] × [z]`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct IBox3 {
    /// The x interval.
    pub x: Interval,
    /// The y interval.
    pub y: Interval,
    /// The z interval.
    pub z: Interval,
}

impl IBox3 {
    /// The box of three intervals.
    #[inline]
    pub const fn new(x: Interval, y: Interval, z: Interval) -> Self {
        Self { x, y, z }
    }

    /// The degenerate box of one point.
    #[inline]
    pub const fn point(p: Vec3) -> Self {
        Self { x: Interval::point(p.x), y: Interval::point(p.y), z: Interval::point(p.z) }
    }

    /// The box `p ± r` on every axis.
    #[inline]
    pub fn centered(p: Vec3, r: Real) -> Self {
        Self { x: Interval::centered(p.x, r), y: Interval::centered(p.y, r), z: Interval::centered(p.z, r) }
    }

    /// The box `[0, 0]³`.
    pub const ZERO: IBox3 = IBox3::point(Vec3::ZERO);

    /// Componentwise product by an interval scalar.
    #[inline]
    pub fn mul_interval(self, k: Interval) -> Self {
        if k.lo >= 0.0 && k.hi <= Real::MAX {
            // Speeds and times: a finite `k >= 0`, the common case, takes two products a side.
            let m = |i: Interval| i.mul_nonnegative(k);
            return Self { x: m(self.x), y: m(self.y), z: m(self.z) };
        }
        Self { x: self.x * k, y: self.y * k, z: self.z * k }
    }

    /// Smallest box containing both.
    #[inline]
    pub fn hull(self, o: Self) -> Self {
        Self { x: self.x.hull(o.x), y: self.y.hull(o.y), z: self.z.hull(o.z) }
    }

    /// Midpoint.
    #[inline]
    pub fn mid(self) -> Vec3 {
        Vec3::new(self.x.mid(), self.y.mid(), self.z.mid())
    }

    /// The common part of both boxes, `None` if they are disjoint (exact: no rounding).
    #[inline]
    pub fn intersect(self, o: Self) -> Option<Self> {
        Some(Self { x: self.x.intersect(o.x)?, y: self.y.intersect(o.y)?, z: self.z.intersect(o.z)? })
    }

    /// Whether the point lies in the box.
    #[inline]
    pub fn contains(self, p: Vec3) -> bool {
        self.x.contains(p.x) && self.y.contains(p.y) && self.z.contains(p.z)
    }

    /// Lower bound of `|v|²` over the box.
    #[inline]
    pub fn norm2_lower(self) -> Real {
        let sq = |m: Real| down(m * m).max(0.0);
        down(down(sq(self.x.mig()) + sq(self.y.mig())) + sq(self.z.mig())).max(0.0)
    }

    /// Upper bound of `|v|²` over the box.
    #[inline]
    pub fn norm2_upper(self) -> Real {
        let sq = |m: Real| up(m * m);
        up(up(sq(self.x.mag()) + sq(self.y.mag())) + sq(self.z.mag()))
    }

    /// Lower bound of `n · v` over the box, for a point direction `n`.
    #[inline]
    pub fn support_min(self, n: Vec3) -> Real {
        let t = |i: Interval, k: Real| down((i.lo * k).min(i.hi * k));
        down(down(t(self.x, n.x) + t(self.y, n.y)) + t(self.z, n.z))
    }

    /// Upper bound of `n · v` over the box, for a point direction `n`.
    #[inline]
    pub fn support_max(self, n: Vec3) -> Real {
        -(-self).support_min(n)
    }
}

impl core::ops::Neg for IBox3 {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self { x: -self.x, y: -self.y, z: -self.z }
    }
}

impl Add for IBox3 {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self { x: self.x + o.x, y: self.y + o.y, z: self.z + o.z }
    }
}

impl Sub for IBox3 {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self { x: self.x - o.x, y: self.y - o.y, z: self.z - o.z }
    }
}
