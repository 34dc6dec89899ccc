//! Points and vectors of the world frame (x, y horizontal, z up; docs/design.md §1).

use crate::error::{finite, Error};
use crate::real::{cos, sin, sqrt, Real};
use core::ops::{Add, Mul, Sub};

/// A point or vector in metres (or metres per second).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Vec3 {
    /// x (east / forward).
    pub x: Real,
    /// y (north / left).
    pub y: Real,
    /// z (up).
    pub z: Real,
}

impl Vec3 {
    /// The origin.
    pub const ZERO: Vec3 = Vec3::new(0.0, 0.0, 0.0);

    /// `(x, y, z)`.
    #[inline]
    pub const fn new(x: Real, y: Real, z: Real) -> Self {
        Self { x, y, z }
    }

    /// `(x, y, z)` if all are finite, else an error naming `field`.
    pub fn checked(field: &'static str, x: Real, y: Real, z: Real) -> Result<Self, Error> {
        Ok(Self::new(finite(field, x)?, finite(field, y)?, finite(field, z)?))
    }

    /// Unit direction `d(psi, gamma) = (cos g cos p, cos g sin p, sin g)` (docs/design.md §1).
    #[inline]
    pub fn direction(yaw: Real, pitch: Real) -> Self {
        let cg = cos(pitch);
        Self::new(cg * cos(yaw), cg * sin(yaw), sin(pitch))
    }

    /// Dot product.
    #[inline]
    pub fn dot(self, o: Self) -> Real {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Euclidean norm, without overflow or underflow: `sqrt(v·v)` where `v·v` is finite and
    /// normal (bit for bit), else scaled by the largest magnitude, so that a vector beyond
    /// about 1e154 (1e19 in `f32`) is not infinitely long and one below 1e-154 is not 0.
    #[inline]
    pub fn norm(self) -> Real {
        let d = self.dot(self);
        // Above this, squares that underflowed weigh less than an ulp of the sum.
        if d.is_finite() && d >= Real::MIN_POSITIVE / Real::EPSILON {
            return sqrt(d);
        }
        self.scaled_norm(d)
    }

    #[cold]
    fn scaled_norm(self, d: Real) -> Real {
        if !self.is_finite() {
            return sqrt(d); // ∞ (an infinite coordinate) or NaN
        }
        let m = self.x.abs().max(self.y.abs()).max(self.z.abs());
        if m == 0.0 {
            return 0.0;
        }
        let s = Self::new(self.x / m, self.y / m, self.z / m);
        m * sqrt(s.dot(s))
    }

    /// Whether every coordinate is finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }
}

impl Add for Vec3 {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl Sub for Vec3 {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl Mul<Real> for Vec3 {
    type Output = Self;
    #[inline]
    fn mul(self, k: Real) -> Self {
        Self::new(self.x * k, self.y * k, self.z * k)
    }
}
