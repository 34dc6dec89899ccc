//! The distance below which two bodies are in contact, as every test of the core uses it.

use crate::real::Real;

/// `radius_a + radius_b + margin`, rounded up: never below the exact sum, so a proof that
/// two centres stay farther apart than it is a proof that the bodies (and margin) never meet.
///
/// Derivation: each rounded-to-nearest addition is off by at most half an ulp of its result,
/// so stepping it up by one ulp (`next_up`) gives a value at least the exact sum of its
/// operands; both additions are stepped up, hence the result bounds the exact total.
pub fn contact_distance(radius_a: Real, radius_b: Real, margin: Real) -> Real {
    ((radius_a + radius_b).next_up() + margin).next_up()
}

/// `radius_a + radius_b + margin`, rounded down (at least 0): never above the exact sum, so
/// centres proved closer than it are proved in contact (`inclusion::certain_collision`).
///
/// Derivation: as [`contact_distance`], each addition stepped down by one ulp (`next_down`)
/// is at most the exact sum of its operands, and the second adds the exact margin to a
/// value at most the exact `radius_a + radius_b`.
pub fn contact_distance_lower(radius_a: Real, radius_b: Real, margin: Real) -> Real {
    ((radius_a + radius_b).next_down() + margin).next_down().max(0.0)
}

#[cfg(test)]
mod tests {
    use super::{contact_distance, contact_distance_lower};
    use crate::real::Real;

    /// Knuth's error-free sum: `x + y = s + e` exactly.
    fn two_sum(x: Real, y: Real) -> (Real, Real) {
        let s = x + y;
        let yy = s - x;
        let xx = s - yy;
        (s, (x - xx) + (y - yy))
    }

    /// `up` is at least the exact `x + y` (`up - s` is an ulp of `s`, or 0: exact).
    fn covers(x: Real, y: Real, up: Real) -> bool {
        let (s, e) = two_sum(x, y);
        up >= s && up - s >= e
    }

    /// `down` is at most the exact `x + y`.
    fn below(x: Real, y: Real, down: Real) -> bool {
        let (s, e) = two_sum(x, y);
        down <= s && s - down >= -e
    }

    #[test]
    fn exact_sums_are_stepped_up_twice() {
        let exact: Real = 0.75;
        assert_eq!(contact_distance(0.5, 0.25, 0.0), exact.next_up().next_up());
        assert!(contact_distance(0.0, 0.0, 0.0) > 0.0);
    }

    #[test]
    fn never_below_the_exact_sum() {
        let values: [Real; 9] = [0.0, 0.05, 0.1, 0.2, 0.3, 1.0 / 3.0, 0.7, 1.5e-7, 12_345.678];
        for &a in &values {
            for &b in &values {
                for &m in &values {
                    let first = (a + b).next_up();
                    assert!(covers(a, b, first), "{a} + {b}");
                    let d = contact_distance(a, b, m);
                    assert!(covers(first, m, d), "{a} + {b} + {m}");
                    assert!(d > a + b + m);
                    let first = (a + b).next_down();
                    assert!(below(a, b, first), "{a} + {b}");
                    let l = contact_distance_lower(a, b, m);
                    assert!(l == 0.0 || below(first, m, l), "{a} + {b} + {m}");
                    assert!(l < d);
                }
            }
        }
    }
}
