//! A sector of the common plane: membership, its boundary sub-intervals and their samples.

use super::pieces::{intersects_arc_arc, intersects_segment_arc, intersects_segment_segment, Arc, Segment};
use super::plane::{AngleRange, Point2, LENGTH_TOLERANCE};
use crate::interval::Interval;
use crate::model::Sector;
use crate::real::Real;

/// `{ center + r·(cos θ, sin θ) : r in range, θ in yaw }`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct PlanarSector {
    pub(super) center: Point2,
    pub(super) range: Interval,
    pub(super) yaw: AngleRange,
}

/// The sub-intervals of a boundary: at most two arcs and two segments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Boundary {
    arcs: [Option<Arc>; 2],
    segments: [Option<Segment>; 2],
}

impl PlanarSector {
    /// The sector in its plane; the caller has checked that its pitch is 0.
    pub(super) fn of(s: &Sector) -> Self {
        Self { center: Point2::new(s.origin.x, s.origin.y), range: s.range, yaw: AngleRange::new(s.yaw.lo, s.yaw.hi) }
    }

    fn point_at(&self, range: Real, yaw: Real) -> Point2 {
        Point2::polar(self.center, range, yaw)
    }

    /// Whether `p` lies in the sector, within the tolerances.
    pub(super) fn contains(&self, p: Point2) -> bool {
        let offset = p - self.center;
        let range = offset.norm();
        let in_range = self.range.lo - LENGTH_TOLERANCE <= range && range <= self.range.hi + LENGTH_TOLERANCE;
        // At the apex every yaw reaches p.
        in_range && (range <= LENGTH_TOLERANCE || self.yaw.contains(offset.angle()))
    }

    /// The sector with `cut` (at most a quarter of each width) removed from every side.
    pub(super) fn shrunk(&self, cut: Real) -> Self {
        let range_cut = cut.min((self.range.hi - self.range.lo) / 4.0);
        let range = Interval::new_unchecked(self.range.lo + range_cut, self.range.hi - range_cut);
        Self { center: self.center, range, yaw: self.yaw.shrunk(cut) }
    }

    /// Inner arc, outer arc and bounding segments, without the ones that collapse: a degenerate
    /// range keeps one arc, a degenerate yaw one segment, a point one degenerate segment, a
    /// full turn no segment, a zero inner range no inner arc.
    pub(super) fn boundary(&self) -> Boundary {
        let has_arcs = self.yaw.span > 0.0;
        let arc = |radius: Real| Arc { center: self.center, radius, angles: self.yaw };
        let outer = (has_arcs && self.range.hi > 0.0).then(|| arc(self.range.hi));
        let inner = (has_arcs && self.range.lo > 0.0 && self.range.lo < self.range.hi).then(|| arc(self.range.lo));
        let radial =
            |yaw: Real| Segment { start: self.point_at(self.range.lo, yaw), end: self.point_at(self.range.hi, yaw) };
        let segments = if !has_arcs || self.range.hi == 0.0 {
            [Some(radial(self.yaw.start)), None]
        } else if !self.yaw.is_full() && self.range.lo < self.range.hi {
            [Some(radial(self.yaw.start)), Some(radial(self.yaw.end()))]
        } else {
            [None, None]
        };
        Boundary { arcs: [outer, inner], segments }
    }

    /// One point on each connected piece of the boundary: the outer one, and the inner circle
    /// of a full annulus (for other sectors the second sample lies on the same piece).
    pub(super) fn boundary_samples(&self) -> [Option<Point2>; 2] {
        let outer = self.point_at(self.range.hi, self.yaw.start);
        let inner = (self.range.lo > 0.0).then(|| self.point_at(self.range.lo, self.yaw.start));
        [Some(outer), inner]
    }
}

/// Whether a sub-interval of one boundary meets a sub-interval of the other (all 4 × 4 pairs).
pub(super) fn intersects_boundary_boundary(a: &Boundary, b: &Boundary) -> bool {
    let arcs = |x: &Boundary| x.arcs.into_iter().flatten();
    let segments = |x: &Boundary| x.segments.into_iter().flatten();
    let segment_arc =
        |x: &Boundary, y: &Boundary| segments(x).any(|s| arcs(y).any(|arc| intersects_segment_arc(&s, &arc)));
    arcs(a).any(|p| arcs(b).any(|q| intersects_arc_arc(&p, &q)))
        || segment_arc(a, b)
        || segment_arc(b, a)
        || segments(a).any(|p| segments(b).any(|q| intersects_segment_segment(&p, &q)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::real::{PI, TAU};

    fn sector(x: Real, y: Real, r: (Real, Real), yaw: (Real, Real)) -> PlanarSector {
        PlanarSector {
            center: Point2::new(x, y),
            range: Interval::new_unchecked(r.0, r.1),
            yaw: AngleRange::new(yaw.0, yaw.1),
        }
    }

    fn count(b: &Boundary) -> (usize, usize) {
        (b.arcs.iter().flatten().count(), b.segments.iter().flatten().count())
    }

    #[test]
    fn boundary_pieces_follow_the_degenerate_cases() {
        assert_eq!(count(&sector(0.0, 0.0, (0.5, 1.0), (0.0, 1.0)).boundary()), (2, 2));
        assert_eq!(count(&sector(0.0, 0.0, (0.0, 1.0), (0.0, 1.0)).boundary()), (1, 2));
        assert_eq!(count(&sector(0.0, 0.0, (0.5, 1.0), (0.0, TAU)).boundary()), (2, 0));
        assert_eq!(count(&sector(0.0, 0.0, (0.0, 1.0), (-PI, PI)).boundary()), (1, 0));
        assert_eq!(count(&sector(0.0, 0.0, (1.0, 1.0), (0.0, 1.0)).boundary()), (1, 0));
        assert_eq!(count(&sector(0.0, 0.0, (0.5, 1.0), (1.0, 1.0)).boundary()), (0, 1));
        assert_eq!(count(&sector(0.0, 0.0, (1.0, 1.0), (1.0, 1.0)).boundary()), (0, 1));
        assert_eq!(count(&sector(0.0, 0.0, (0.0, 0.0), (0.0, 1.0)).boundary()), (0, 1));
    }

    #[test]
    fn membership_uses_range_and_yaw_modulo_two_pi() {
        let s = sector(1.0, 1.0, (0.5, 1.0), (3.0, 3.5));
        assert!(s.contains(Point2::polar(Point2::new(1.0, 1.0), 0.75, 3.2 - TAU)));
        assert!(!s.contains(Point2::polar(Point2::new(1.0, 1.0), 1.2, 3.2)));
        assert!(!s.contains(Point2::polar(Point2::new(1.0, 1.0), 0.75, 0.0)));
        assert!(sector(0.0, 0.0, (0.0, 1.0), (0.0, 0.1)).contains(Point2::new(0.0, 0.0)));
    }

    #[test]
    fn shrinking_keeps_degenerate_widths() {
        let arc = sector(0.0, 0.0, (1.0, 1.0), (0.0, 1.0)).shrunk(0.1);
        assert_eq!(arc.range, Interval::point(1.0));
        let close = crate::real::per_precision(1e-15, 1e-6);
        assert!((arc.yaw.start - 0.1).abs() < close && (arc.yaw.span - 0.8).abs() < close);
    }
}
