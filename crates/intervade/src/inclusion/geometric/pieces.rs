//! The report's sub-intervals of a sector boundary, arcs and line segments, and whether two
//! of them meet (within the tolerances of [`super::plane`]).

use super::plane::{AngleRange, Point2, LENGTH_TOLERANCE};
use crate::real::{sqrt, Real};

/// The arc `center + radius·(cos θ, sin θ)`, θ in `angles`; `radius > 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Arc {
    pub(super) center: Point2,
    pub(super) radius: Real,
    pub(super) angles: AngleRange,
}

impl Arc {
    /// Whether `p`, a point of the arc's circle, lies on the arc.
    fn holds(&self, p: Point2) -> bool {
        self.angles.contains((p - self.center).angle())
    }
}

/// The segment from `start` to `end` (a point when they coincide).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Segment {
    pub(super) start: Point2,
    pub(super) end: Point2,
}

/// Whether two arcs meet: their circles cut in the report's circle (a chord in 2D), and a cut
/// point lies on both arcs.
pub(super) fn intersects_arc_arc(a: &Arc, b: &Arc) -> bool {
    let axis = b.center - a.center;
    let distance = axis.norm();
    if distance <= LENGTH_TOLERANCE {
        // Concentric: only the same circle is met, where the angle ranges overlap.
        return (a.radius - b.radius).abs() <= LENGTH_TOLERANCE && a.angles.overlaps(b.angles);
    }
    let too_far = distance > a.radius + b.radius + LENGTH_TOLERANCE;
    let nested = distance < (a.radius - b.radius).abs() - LENGTH_TOLERANCE;
    if too_far || nested {
        return false;
    }
    // x = (d² − r² + R²)/(2d): subtracting |q − a|² = R² and |q − b|² = r² leaves a line at x.
    let along = (distance * distance - b.radius * b.radius + a.radius * a.radius) / (2.0 * distance);
    // Half-chord y² = R² − x² (the report's y² + z², in the plane); < 0 only for a near-tangency.
    let half_chord = sqrt((a.radius * a.radius - along * along).max(0.0));
    let unit = axis * (1.0 / distance);
    let foot = a.center + unit * along;
    [half_chord, -half_chord].iter().any(|&side| {
        let cut = foot + unit.perp() * side;
        a.holds(cut) && b.holds(cut)
    })
}

/// Whether a segment meets an arc: a point of the segment on the arc's circle lies on the arc.
pub(super) fn intersects_segment_arc(s: &Segment, a: &Arc) -> bool {
    let step = s.end - s.start;
    let from_center = s.start - a.center;
    // |from_center + t·step|² = R² is q t² + 2 k t + m = 0.
    let q = step.dot(step);
    let k = from_center.dot(step);
    let m = from_center.dot(from_center) - a.radius * a.radius;
    let roots = if q > 0.0 {
        // t = (−k ± √(k² − q m)) / q; a negative discriminant (near-tangency) gives the foot −k/q.
        let root = sqrt((k * k - q * m).max(0.0));
        [(-k - root) / q, (-k + root) / q]
    } else {
        [0.0, 0.0]
    };
    roots.iter().any(|&t| {
        let p = s.start + step * crate::real::clamp(t, 0.0, 1.0);
        ((p - a.center).norm() - a.radius).abs() <= LENGTH_TOLERANCE && a.holds(p)
    })
}

/// Whether two segments meet: they cross, or an end of one is on the other.
pub(super) fn intersects_segment_segment(s: &Segment, t: &Segment) -> bool {
    let nearest_end = distance_point_segment(s.start, t)
        .min(distance_point_segment(s.end, t))
        .min(distance_point_segment(t.start, s))
        .min(distance_point_segment(t.end, s));
    crosses_segment_segment(s, t) || nearest_end <= LENGTH_TOLERANCE
}

/// Whether each segment has its ends strictly on opposite sides of the other's line.
fn crosses_segment_segment(s: &Segment, t: &Segment) -> bool {
    // The sign of (end − start) × (p − start) tells the side of p.
    let side = |seg: &Segment, p: Point2| (seg.end - seg.start).cross(p - seg.start);
    let opposite = |u: Real, v: Real| (u < 0.0 && v > 0.0) || (u > 0.0 && v < 0.0);
    opposite(side(s, t.start), side(s, t.end)) && opposite(side(t, s.start), side(t, s.end))
}

/// Distance from `p` to the segment `s`.
pub(super) fn distance_point_segment(p: Point2, s: &Segment) -> Real {
    let step = s.end - s.start;
    let q = step.dot(step);
    // Foot of the perpendicular at t = (p − start)·step / |step|², clamped to the segment.
    let t = if q > 0.0 { crate::real::clamp((p - s.start).dot(step) / q, 0.0, 1.0) } else { 0.0 };
    (p - (s.start + step * t)).norm()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::real::{PI, TAU};

    fn arc(x: Real, y: Real, radius: Real, lo: Real, hi: Real) -> Arc {
        Arc { center: Point2::new(x, y), radius, angles: AngleRange::new(lo, hi) }
    }

    fn segment(x0: Real, y0: Real, x1: Real, y1: Real) -> Segment {
        Segment { start: Point2::new(x0, y0), end: Point2::new(x1, y1) }
    }

    #[test]
    fn arcs_meet_where_both_hold_a_cut_point() {
        // Unit circles at (0,0) and (1,0) cut at (0.5, ±0.866): angles ±60° and ±120°.
        let upper = arc(0.0, 0.0, 1.0, 0.0, PI / 2.0);
        assert!(intersects_arc_arc(&upper, &arc(1.0, 0.0, 1.0, PI / 2.0, PI)));
        assert!(intersects_arc_arc(&arc(1.0, 0.0, 1.0, PI / 2.0, PI), &upper));
        // The second arc holds only the lower cut point (−120°).
        assert!(!intersects_arc_arc(&upper, &arc(1.0, 0.0, 1.0, PI, 1.5 * PI)));
    }

    #[test]
    fn arcs_of_separate_or_nested_circles_do_not_meet() {
        assert!(!intersects_arc_arc(&arc(0.0, 0.0, 1.0, 0.0, TAU), &arc(3.0, 0.0, 1.0, 0.0, TAU)));
        assert!(!intersects_arc_arc(&arc(0.0, 0.0, 3.0, 0.0, TAU), &arc(0.5, 0.0, 1.0, 0.0, TAU)));
    }

    #[test]
    fn tangent_circles_meet() {
        assert!(intersects_arc_arc(&arc(0.0, 0.0, 1.0, -0.1, 0.1), &arc(2.0, 0.0, 1.0, 3.0, 3.3)));
        assert!(intersects_arc_arc(&arc(0.0, 0.0, 2.0, -0.1, 0.1), &arc(1.0, 0.0, 1.0, -0.1, 0.1)));
    }

    #[test]
    fn arcs_of_one_circle_meet_iff_their_angles_overlap() {
        let first = arc(1.0, 1.0, 2.0, 0.0, 1.0);
        assert!(intersects_arc_arc(&first, &arc(1.0, 1.0, 2.0, 0.5 - TAU, 2.0 - TAU)));
        assert!(!intersects_arc_arc(&first, &arc(1.0, 1.0, 2.0, 1.5, 2.0)));
        assert!(!intersects_arc_arc(&first, &arc(1.0, 1.0, 2.5, 0.0, 1.0)));
    }

    #[test]
    fn segment_meets_arc_only_within_its_angles() {
        let quarter = arc(0.0, 0.0, 1.0, 0.0, PI / 2.0);
        assert!(intersects_segment_arc(&segment(0.5, -1.0, 0.5, 2.0), &quarter));
        assert!(!intersects_segment_arc(&segment(-0.5, -1.0, -0.5, 2.0), &quarter));
        // Inside the circle without reaching it.
        assert!(!intersects_segment_arc(&segment(0.1, 0.1, 0.5, 0.5), &quarter));
    }

    #[test]
    fn segment_touching_or_ending_on_an_arc_meets_it() {
        let quarter = arc(0.0, 0.0, 1.0, 0.0, PI / 2.0);
        assert!(intersects_segment_arc(&segment(1.0, -1.0, 1.0, 1.0), &quarter));
        assert!(intersects_segment_arc(&segment(0.0, 0.0, 0.6, 0.8), &quarter));
        let off = 1.0 + crate::real::per_precision(1e-6, 1e-3);
        assert!(!intersects_segment_arc(&segment(off, -1.0, off, 1.0), &quarter));
    }

    #[test]
    fn point_meets_arc_when_on_it() {
        let quarter = arc(0.0, 0.0, 1.0, 0.0, PI / 2.0);
        assert!(intersects_segment_arc(&segment(0.6, 0.8, 0.6, 0.8), &quarter));
        assert!(!intersects_segment_arc(&segment(0.6, -0.8, 0.6, -0.8), &quarter));
    }

    #[test]
    fn segments_meet_when_crossing_touching_or_overlapping() {
        let base = segment(0.0, 0.0, 2.0, 0.0);
        assert!(intersects_segment_segment(&base, &segment(1.0, -1.0, 1.0, 1.0)));
        assert!(intersects_segment_segment(&base, &segment(1.0, 0.0, 1.0, 1.0)));
        assert!(intersects_segment_segment(&base, &segment(1.5, 0.0, 3.0, 0.0)));
        assert!(!intersects_segment_segment(&base, &segment(2.5, 0.0, 3.0, 0.0)));
        assert!(!intersects_segment_segment(&base, &segment(0.0, 1.0, 2.0, 1.0)));
        assert!(!intersects_segment_segment(&base, &segment(3.0, -1.0, 3.0, 1.0)));
    }

    #[test]
    fn point_segments_meet_only_when_on_the_other() {
        let base = segment(0.0, 0.0, 2.0, 2.0);
        assert!(intersects_segment_segment(&base, &segment(1.0, 1.0, 1.0, 1.0)));
        assert!(!intersects_segment_segment(&base, &segment(1.0, 1.1, 1.0, 1.1)));
    }
}
