//! Predictable secondaries: constant velocity, or timed waypoints (docs/design.md §4).

use super::Affine;
use crate::error::{non_negative, Error};
use crate::interval::{IBox3, Interval};
use crate::model::Vec3;
use crate::real::Real;

/// Position and velocity known up to sensing bounds: `q(t) ∈ [q0] + t · [v]`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ConstantVelocity {
    /// Sensed position box at `t = 0`.
    pub position: IBox3,
    /// Sensed velocity box.
    pub velocity: IBox3,
}

impl ConstantVelocity {
    /// Positions over `[t0, t1]`: `[q0] + t0 [v] + (t - t0) [v]`.
    #[inline]
    pub fn enclose(&self, t0: Real) -> Affine {
        Affine { base: self.position + self.velocity.mul_interval(Interval::point(t0)), rate: self.velocity }
    }
}

/// One timed waypoint: where the mover is at time `t` (s, from now).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Waypoint {
    /// Time from now (s).
    pub t: Real,
    /// Position at that time.
    pub position: Vec3,
}

/// Straight segments between timed waypoints, each position known within `tolerance`
/// (m, on every axis). Before the first waypoint and after the last the mover stays put.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Waypoints<'a> {
    /// Waypoints by increasing time (at least one).
    pub points: &'a [Waypoint],
    /// Bound on the deviation from the piecewise-linear path, per axis.
    pub tolerance: Real,
}

impl<'a> Waypoints<'a> {
    /// Validated waypoints: non-empty, finite, strictly increasing times.
    pub fn new(points: &'a [Waypoint], tolerance: Real) -> Result<Self, Error> {
        non_negative("waypoints.tolerance", tolerance)?;
        let first = points.first().ok_or(Error::new("waypoints", "must not be empty"))?;
        let mut last_t = first.t;
        for (i, w) in points.iter().enumerate() {
            if !w.t.is_finite() || !w.position.is_finite() {
                return Err(Error::new("waypoints", "times and positions must be finite"));
            }
            if i > 0 && w.t <= last_t {
                return Err(Error::new("waypoints.t", "must be strictly increasing"));
            }
            last_t = w.t;
        }
        Ok(Self { points, tolerance })
    }

    /// Position at time `t` on the piecewise-linear path (point estimate).
    pub fn position_at(&self, t: Real) -> Vec3 {
        let p = self.points;
        let i = p.partition_point(|w| w.t <= t);
        if i == 0 {
            return p[0].position;
        }
        if i == p.len() {
            return p[i - 1].position;
        }
        let (a, b) = (p[i - 1], p[i]);
        a.position + (b.position - a.position) * ((t - a.t) / (b.t - a.t))
    }

    /// Positions over `[t0, t1]`: exact affine form inside one segment, else the hull of
    /// the slice's end points and the waypoints inside it (the path is piecewise linear).
    pub fn enclose(&self, t0: Real, t1: Real) -> Affine {
        let p = self.points;
        let i = p.partition_point(|w| w.t <= t0);
        let inside_one_piece = i == p.len() || p[i].t >= t1;
        if inside_one_piece {
            let rate = if i == 0 || i == p.len() {
                IBox3::ZERO
            } else {
                // Segment velocity; the division's rounding is covered by interval arithmetic.
                let (a, b) = (p[i - 1], p[i]);
                let dt = Interval::point(b.t) - Interval::point(a.t);
                let Some(inv) = Interval::point(1.0).checked_div(dt) else {
                    // A segment too short for its duration's enclosure to exclude 0: the
                    // positions still lie on it, between its ends.
                    return Affine::fixed(
                        self.around(IBox3::point(a.position)).hull(self.around(IBox3::point(b.position))),
                    );
                };
                let d = IBox3::point(b.position) - IBox3::point(a.position);
                d.mul_interval(inv)
            };
            let base = self.around(self.path_box(t0));
            return Affine { base, rate };
        }
        let mut hull = self.around(self.path_box(t0)).hull(self.around(self.path_box(t1)));
        for w in &p[i..] {
            if w.t >= t1 {
                break;
            }
            hull = hull.hull(self.around(IBox3::point(w.position)));
        }
        Affine::fixed(hull)
    }

    /// Enclosure of the path's point at time `t`: [`Waypoints::position_at`] in interval
    /// arithmetic, so its rounding is covered whatever the magnitudes of times and positions.
    fn path_box(&self, t: Real) -> IBox3 {
        let p = self.points;
        let i = p.partition_point(|w| w.t <= t);
        if i == 0 {
            return IBox3::point(p[0].position);
        }
        if i == p.len() {
            return IBox3::point(p[i - 1].position);
        }
        let (a, b) = (p[i - 1], p[i]);
        // The fraction of the segment, (t − a.t) / (b.t − a.t), lies in [0, 1] exactly.
        let unit = Interval::new_unchecked(0.0, 1.0);
        let fraction = (Interval::point(t) - Interval::point(a.t))
            .checked_div(Interval::point(b.t) - Interval::point(a.t))
            .and_then(|f| f.intersect(unit))
            .unwrap_or(unit);
        let (from, to) = (IBox3::point(a.position), IBox3::point(b.position));
        from + (to - from).mul_interval(fraction)
    }

    /// The tolerance box around an enclosure of a path point.
    fn around(&self, b: IBox3) -> IBox3 {
        let off = Interval::new_unchecked(-self.tolerance, self.tolerance);
        b + IBox3::new(off, off, off)
    }
}
