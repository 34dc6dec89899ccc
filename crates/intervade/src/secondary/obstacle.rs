//! Static secondaries: a sphere (or a point with a radius) and an axis-aligned box.

use super::Affine;
use crate::error::Error;
use crate::interval::{IBox3, Interval};
use crate::model::Vec3;

/// A static obstacle. Its size is part of the shape; the secondary's `radius` adds to it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Obstacle {
    /// A point (give the sphere radius as the secondary's radius).
    Point(Vec3),
    /// An axis-aligned box `[min, max]`.
    Aabb {
        /// Lower corner.
        min: Vec3,
        /// Upper corner.
        max: Vec3,
    },
}

impl Obstacle {
    /// Checks finiteness and `min <= max`.
    pub fn validate(&self) -> Result<(), Error> {
        match self {
            Obstacle::Point(p) if !p.is_finite() => {
                Err(Error::new("obstacle.position", "must be finite (not NaN or infinite)"))
            }
            Obstacle::Aabb { min, max } => {
                if !min.is_finite() || !max.is_finite() {
                    return Err(Error::new("obstacle.aabb", "corners must be finite (not NaN or infinite)"));
                }
                if min.x > max.x || min.y > max.y || min.z > max.z {
                    return Err(Error::new("obstacle.aabb", "is empty (min > max on some axis)"));
                }
                Ok(())
            }
            Obstacle::Point(_) => Ok(()),
        }
    }

    /// The occupied box.
    pub fn bounds(&self) -> IBox3 {
        match *self {
            Obstacle::Point(p) => IBox3::point(p),
            Obstacle::Aabb { min, max } => IBox3::new(
                Interval::new_unchecked(min.x, max.x),
                Interval::new_unchecked(min.y, max.y),
                Interval::new_unchecked(min.z, max.z),
            ),
        }
    }

    /// Positions over any slice: the shape itself, not moving.
    #[inline]
    pub fn enclose(&self) -> Affine {
        Affine::fixed(self.bounds())
    }
}
