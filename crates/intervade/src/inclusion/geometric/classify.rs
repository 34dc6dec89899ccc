//! The three-valued geometric test of two coplanar sectors.

use super::planar_sector::{intersects_boundary_boundary, PlanarSector};
use crate::error::Error;
use crate::interval::Inclusion;
use crate::model::Sector;
use crate::real::{per_precision, Real};

/// Largest pitch and height difference (rad, m) still taken as the common plane: 1e-12 in
/// `f64`, 1e-6 in `f32`.
const COPLANAR_TOLERANCE: Real = per_precision(1e-12, 1e-6);
/// Cut (m and rad) from the inner sector before testing containment: touching from inside
/// still counts as inside. 1e-6 in `f64`, 1e-3 in `f32` (far above the touching tolerance
/// of [`super::plane`] in both, so a shrunk sector does not touch what holds it).
const CONTAINMENT_MARGIN: Real = per_precision(1e-6, 1e-3);

/// The report's geometric test (§3.2, Table 1) of sector `secondary` against sector `primary`:
/// [`Inclusion::Free`] (`1`) if they are disjoint, [`Inclusion::Colliding`] (`0`) if one lies
/// inside the other, [`Inclusion::Undecided`] (`[0,1]`) if they overlap in part. Touching
/// counts as overlap; containment allows 1e-6 (m, rad) of slack (1e-3 in the `f32` build).
///
/// Built from the sub-interval interactions of the two boundaries (inner arc, outer arc, two
/// bounding segments: arc–arc, segment–arc, segment–segment) and a containment check.
/// End positions only, no radii, floating point: **not** claimed sound; the sound test is
/// [`test_motion_secondary`](crate::inclusion::test_motion_secondary).
///
/// # Errors
/// An invalid sector (its field). `sector.pitch` unless both sectors lie in a common plane
/// (pitch 0 and equal origin z, within 1e-12; 1e-6 in the `f32` build): the report's head-on
/// restriction.
pub fn test_sector_sector(primary: &Sector, secondary: &Sector) -> Result<Inclusion, Error> {
    let primary = validated(primary)?;
    let secondary = validated(secondary)?;
    let flat = |s: &Sector| s.pitch.lo.abs() <= COPLANAR_TOLERANCE && s.pitch.hi.abs() <= COPLANAR_TOLERANCE;
    let same_height = (primary.origin.z - secondary.origin.z).abs() <= COPLANAR_TOLERANCE;
    if !(flat(&primary) && flat(&secondary) && same_height) {
        return Err(Error::new(
            "sector.pitch",
            "geometric test supports only coplanar sectors (pitch 0, same z): the report's head-on restriction; use the interval test",
        ));
    }
    Ok(classify(&PlanarSector::of(&primary), &PlanarSector::of(&secondary)))
}

/// `s` if it is a valid sector (its fields are public, so it may not be).
fn validated(s: &Sector) -> Result<Sector, Error> {
    Sector::new(s.origin, s.range, s.yaw, s.pitch)
}

/// `0` if one holds the other, `[0,1]` if they overlap otherwise, `1` if disjoint.
fn classify(a: &PlanarSector, b: &PlanarSector) -> Inclusion {
    if contains_sector_sector(a, b) || contains_sector_sector(b, a) {
        Inclusion::Colliding
    } else if intersects_boundary_boundary(&a.boundary(), &b.boundary())
        || contains_boundary_sample(a, b)
        || contains_boundary_sample(b, a)
    {
        // Boundaries meet, or (boundaries apart, no containment) a boundary piece of one
        // lies inside the other: the sets overlap in part.
        Inclusion::Undecided
    } else {
        Inclusion::Free
    }
}

/// Whether `inner`, shrunk by [`CONTAINMENT_MARGIN`], lies in `outer`.
fn contains_sector_sector(outer: &PlanarSector, inner: &PlanarSector) -> bool {
    let core = inner.shrunk(CONTAINMENT_MARGIN);
    // Boundaries apart: core meets outer (a sample inside) and outer's boundary misses core.
    !intersects_boundary_boundary(&outer.boundary(), &core.boundary())
        && contains_boundary_sample(outer, &core)
        && !contains_boundary_sample(&core, outer)
}

/// Whether `region` holds the sample point of some boundary piece of `other`.
fn contains_boundary_sample(region: &PlanarSector, other: &PlanarSector) -> bool {
    other.boundary_samples().into_iter().flatten().any(|p| region.contains(p))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::Interval;
    use crate::model::Vec3;
    use crate::real::{atan2, cos, floor, sin, sqrt, PI, TAU};
    use proptest::prelude::*;
    use proptest::test_runner::{Config, RngAlgorithm, RngSeed};

    const DEG: Real = PI / 180.0;

    fn sector_at(x: Real, y: Real, range: (Real, Real), yaw: (Real, Real)) -> Sector {
        let range = Interval::new(range.0, range.1).unwrap();
        let yaw = Interval::new(yaw.0, yaw.1).unwrap();
        Sector::new(Vec3::new(x, y, 0.0), range, yaw, Interval::point(0.0)).unwrap()
    }

    /// The Table 1 primary: `[0.5, 1] × [0°, 90°]` at the origin.
    fn quarter() -> Sector {
        sector_at(0.0, 0.0, (0.5, 1.0), (0.0, 90.0 * DEG))
    }

    fn test(a: &Sector, b: &Sector) -> Inclusion {
        test_sector_sector(a, b).unwrap()
    }

    #[test]
    fn rotated_secondary_arc_crossing_the_bounding_line_is_partial() {
        // Centred on the quarter's yaw-0 line, its outer arc crosses that line at x = 0.75 ± 0.1.
        let secondary = sector_at(0.75, 0.0, (0.05, 0.1), (-60.0 * DEG, 60.0 * DEG));
        assert_eq!(test(&quarter(), &secondary), Inclusion::Undecided);
        assert_eq!(test(&secondary, &quarter()), Inclusion::Undecided);
    }

    #[test]
    fn primary_inside_a_larger_secondary_is_complete_overlap() {
        let secondary = sector_at(-0.5, -0.5, (0.0, 3.0), (-10.0 * DEG, 100.0 * DEG));
        assert_eq!(test(&quarter(), &secondary), Inclusion::Colliding);
    }

    #[test]
    fn far_apart_sectors_are_free() {
        let secondary = sector_at(10.0, -4.0, (0.5, 3.0), (0.0, TAU));
        assert_eq!(test(&quarter(), &secondary), Inclusion::Free);
    }

    #[test]
    fn secondary_turned_away_is_free_though_its_disk_would_overlap() {
        // The range disk of radius 1.5 at (1.2, 0) covers the quarter's corner; yaw 90°–270° does too,
        // but yaw −60°–60° points away from it.
        let away = sector_at(1.2, 0.0, (0.5, 1.5), (-60.0 * DEG, 60.0 * DEG));
        assert_eq!(test(&quarter(), &away), Inclusion::Free);
        let towards = sector_at(1.2, 0.0, (0.5, 1.5), (90.0 * DEG, 270.0 * DEG));
        assert_eq!(test(&quarter(), &towards), Inclusion::Undecided);
    }

    #[test]
    fn full_annulus_hole_ring_and_covered_hole() {
        let annulus = sector_at(0.0, 0.0, (1.0, 3.0), (0.0, TAU));
        let in_hole = sector_at(0.2, 0.0, (0.1, 0.5), (0.0, 90.0 * DEG));
        let in_ring = sector_at(2.0, 0.0, (0.1, 0.5), (0.0, 90.0 * DEG));
        // A disk of radius 2 covers the hole; its edge lies in the ring: no sub-intervals meet.
        let covering = sector_at(0.0, 0.0, (0.0, 2.0), (-PI, PI));
        assert_eq!(test(&annulus, &in_hole), Inclusion::Free);
        assert_eq!(test(&annulus, &in_ring), Inclusion::Colliding);
        assert_eq!(test(&annulus, &covering), Inclusion::Undecided);
        assert_eq!(test(&covering, &annulus), Inclusion::Undecided);
    }

    #[test]
    fn identical_and_unwrapped_sectors_are_complete_overlap() {
        let unwrapped = sector_at(0.0, 0.0, (0.5, 1.0), (3.0, 3.5));
        let turned = sector_at(0.0, 0.0, (0.5, 1.0), (3.0 - TAU, 3.5 - TAU));
        assert_eq!(test(&unwrapped, &unwrapped), Inclusion::Colliding);
        assert_eq!(test(&unwrapped, &turned), Inclusion::Colliding);
        assert_eq!(test(&quarter(), &turned), Inclusion::Free);
    }

    #[test]
    fn degenerate_secondaries_arc_segment_point() {
        let arc_crossing = sector_at(0.75, -0.5, (1.0, 1.0), (60.0 * DEG, 120.0 * DEG));
        let arc_inside = sector_at(0.0, 0.0, (0.75, 0.75), (10.0 * DEG, 80.0 * DEG));
        let segment_crossing = sector_at(0.5, 0.5, (0.0, 1.0), (45.0 * DEG, 45.0 * DEG));
        let point_inside = sector_at(0.5, 0.5, (0.0, 0.0), (0.0, 0.0));
        let point_outside = sector_at(0.1, 0.1, (0.0, 0.0), (0.0, 1.0));
        assert_eq!(test(&quarter(), &arc_crossing), Inclusion::Undecided);
        assert_eq!(test(&quarter(), &arc_inside), Inclusion::Colliding);
        assert_eq!(test(&quarter(), &segment_crossing), Inclusion::Undecided);
        assert_eq!(test(&quarter(), &point_inside), Inclusion::Colliding);
        assert_eq!(test(&point_inside, &quarter()), Inclusion::Colliding);
        assert_eq!(test(&quarter(), &point_outside), Inclusion::Free);
    }

    #[test]
    fn apex_on_the_boundary_is_inside_unless_an_edge_runs_along_it() {
        let edges_inward = sector_at(0.75, 0.0, (0.0, 0.1), (30.0 * DEG, 60.0 * DEG));
        let edge_along = sector_at(0.75, 0.0, (0.0, 0.1), (0.0, 60.0 * DEG));
        assert_eq!(test(&quarter(), &edges_inward), Inclusion::Colliding);
        assert_eq!(test(&quarter(), &edge_along), Inclusion::Undecided);
    }

    #[test]
    fn touching_from_outside_is_not_free() {
        // Shares the quarter's yaw-0 line from below.
        let below = sector_at(0.75, 0.0, (0.1, 0.2), (-90.0 * DEG, 0.0));
        assert_eq!(test(&quarter(), &below), Inclusion::Undecided);
    }

    #[test]
    fn non_coplanar_sectors_are_rejected_on_pitch() {
        let pitched = Sector::new(
            Vec3::ZERO,
            Interval::new_unchecked(0.5, 1.0),
            Interval::point(0.0),
            Interval::new_unchecked(0.0, 0.2),
        )
        .unwrap();
        let raised =
            Sector::new(Vec3::new(1.0, 0.0, 0.5), Interval::point(1.0), Interval::point(0.0), Interval::point(0.0))
                .unwrap();
        assert_eq!(test_sector_sector(&quarter(), &pitched).unwrap_err().field, "sector.pitch");
        assert_eq!(test_sector_sector(&pitched, &quarter()).unwrap_err().field, "sector.pitch");
        assert_eq!(test_sector_sector(&quarter(), &raised).unwrap_err().field, "sector.pitch");
    }

    #[test]
    fn invalid_sector_fields_are_rejected() {
        let mut broken = quarter();
        broken.range = Interval::new_unchecked(1.0, 0.5);
        assert_eq!(test_sector_sector(&quarter(), &broken).unwrap_err().field, "sector.range");
    }

    // ---------------------------------------------------------------------------------------
    // Properties on random coplanar pairs, checked against Monte Carlo points of the sets.
    // ---------------------------------------------------------------------------------------

    /// Samples per sector.
    const SAMPLES: usize = 200;
    /// A sample must be this far (m, rad) inside the other sector to count as inside it.
    const STRICT: Real = CONTAINMENT_MARGIN;

    fn config() -> Config {
        Config {
            cases: 512,
            rng_algorithm: RngAlgorithm::ChaCha,
            rng_seed: RngSeed::Fixed(0x5EC7_0125),
            failure_persistence: None,
            ..Config::default()
        }
    }

    /// Random coplanar sectors, degenerate widths, zero inner ranges and full turns included.
    fn any_sector() -> impl Strategy<Value = Sector> {
        // Ranges of [`Real`] (untyped float literals would make them `f64`).
        let r = |lo: Real, hi: Real| lo..hi;
        let width = prop_oneof![1 => Just(0.0), 4 => r(0.0, 2.0)];
        let inner = prop_oneof![1 => Just(0.0), 4 => r(0.0, 1.5)];
        let span = prop_oneof![1 => Just(0.0), 1 => Just(TAU), 4 => r(0.0, TAU)];
        (r(-2.5, 2.5), r(-2.5, 2.5), inner, width, r(-TAU, TAU), span)
            .prop_map(|(x, y, lo, w, yaw, span)| sector_at(x, y, (lo, lo + w), (yaw, yaw_end(yaw, span))))
    }

    /// `start + span`, rounded down until the span passes validation (at most 2π).
    fn yaw_end(start: Real, span: Real) -> Real {
        let mut end = start + span;
        while end - start > TAU {
            end = end.next_down();
        }
        end
    }

    /// Point of `s` at fractions `(u, v)` of its range and yaw.
    fn sample(s: &Sector, (u, v): (Real, Real)) -> (Real, Real) {
        let r = s.range.lo + u * (s.range.hi - s.range.lo);
        let yaw = s.yaw.lo + v * (s.yaw.hi - s.yaw.lo);
        (s.origin.x + r * cos(yaw), s.origin.y + r * sin(yaw))
    }

    /// Whether `p` is in `s` with `margin` (m, rad) to spare, or, for a negative margin, outside
    /// it by at most that much; from polar coordinates, independently of the code under test.
    fn inside(s: &Sector, (x, y): (Real, Real), margin: Real) -> bool {
        let (dx, dy) = (x - s.origin.x, y - s.origin.y);
        let r = sqrt(dx * dx + dy * dy);
        let span = s.yaw.hi - s.yaw.lo;
        // Angle past the yaw start, reduced to [0, 2π).
        let turns = (atan2(dy, dx) - s.yaw.lo) / TAU;
        let past = TAU * (turns - floor(turns));
        let in_yaw = if margin >= 0.0 {
            margin <= past && past <= span - margin
        } else {
            past <= span - margin || past >= TAU + margin || r <= -margin
        };
        let full_turn = span >= TAU - crate::real::per_precision(1e-9, 2e-5);
        r >= s.range.lo + margin && r <= s.range.hi - margin && (full_turn || in_yaw)
    }

    /// The first sample of `s` strictly (by `margin`) inside `region`, if any.
    fn first_sample_inside(
        s: &Sector,
        fractions: &[(Real, Real)],
        region: &Sector,
        margin: Real,
    ) -> Option<(Real, Real)> {
        fractions.iter().map(|&f| sample(s, f)).find(|&p| inside(region, p, margin))
    }

    fn fractions() -> impl Strategy<Value = [(Real, Real); SAMPLES]> {
        let unit = || (0.0 as Real)..=1.0;
        prop::array::uniform((unit(), unit()))
    }

    proptest! {
        #![proptest_config(config())]

        #[test]
        fn free_is_symmetric(a in any_sector(), b in any_sector()) {
            prop_assert_eq!(test(&a, &b) == Inclusion::Free, test(&b, &a) == Inclusion::Free);
        }

        #[test]
        fn free_never_when_a_sample_is_strictly_inside(
            a in any_sector(), b in any_sector(), fa in fractions(), fb in fractions()
        ) {
            if test(&a, &b) == Inclusion::Free {
                prop_assert_eq!(first_sample_inside(&a, &fa, &b, STRICT), None, "{:?} / {:?}", a, b);
                prop_assert_eq!(first_sample_inside(&b, &fb, &a, STRICT), None, "{:?} / {:?}", b, a);
            }
        }

        #[test]
        fn colliding_means_one_holds_every_sample_of_the_other(
            a in any_sector(), b in any_sector(), fa in fractions(), fb in fractions()
        ) {
            if test(&a, &b) == Inclusion::Colliding {
                let loosely_in = |s: &Sector, p| inside(s, p, -10.0 * STRICT);
                let b_in_a = fb.iter().all(|&f| loosely_in(&a, sample(&b, f)));
                let a_in_b = fa.iter().all(|&f| loosely_in(&b, sample(&a, f)));
                prop_assert!(a_in_b || b_in_a, "{:?} / {:?}", a, b);
            }
        }
    }
}
