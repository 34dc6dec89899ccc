//! SIVIA paving of the admissible box (Jaulin & Walter; docs/design.md §5, `paving`).
//!
//! Boxes are tested against every secondary at once: proved free boxes are kept (their
//! union is the inner approximation of the free set), boxes where a collision is certain
//! are dropped, undecided boxes are bisected along their widest dimension (widths scaled
//! by `U`'s) until they are narrower than `eps` times `U` or the box budget is spent.
//!
//! Only a dimension that can be halved is bisected: one whose midpoint rounds to an end
//! (a box a few ulps wide there, e.g. when `eps` lies below the float resolution or `U`
//! itself is that narrow) would split into a copy of itself. A box with no such dimension
//! left is an undecided leaf: no box is tested twice, and a box is halved at most about
//! 2^11 times per dimension in `f64` (the exponent and mantissa bits of its widths), however
//! small `eps` is; the budget `max_boxes` (at most `MAX_BOXES`) bounds the total.

use crate::interval::Inclusion;
use crate::model::{CommandBox, DIMS};
use crate::real::Real;

/// Counts of a paving.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PavingCounts {
    /// Proved-free boxes written to the output.
    pub free: usize,
    /// Proved-free boxes that did not fit in the output (lost, never unsound).
    pub free_dropped: usize,
    /// Boxes where every command collides.
    pub colliding: usize,
    /// Boxes left undecided at `eps` or when the budget ran out.
    pub undecided: usize,
    /// Boxes tested.
    pub tested: usize,
}

/// Paves `u` with `stack` as working memory (a queue); writes proved-free boxes into `free`.
///
/// `eps` is relative to `u`'s widths; at most `max_boxes` boxes are tested.
pub fn pave(
    u: &CommandBox,
    eps: Real,
    max_boxes: usize,
    stack: &mut [CommandBox],
    free: &mut [CommandBox],
    mut test: impl FnMut(&CommandBox) -> Inclusion,
) -> PavingCounts {
    let mut counts = PavingCounts::default();
    if stack.is_empty() {
        return counts;
    }
    let scale = [u.speed.width(), u.yaw.width(), u.pitch.width()];
    // Breadth first (a ring buffer), so that a budget cut leaves boxes of even size.
    let cap = stack.len();
    let (mut head, mut len) = (0, 1);
    stack[0] = *u;
    while len > 0 {
        let b = stack[head];
        head = (head + 1) % cap;
        len -= 1;
        if counts.tested == max_boxes {
            counts.undecided += len + 1;
            break;
        }
        counts.tested += 1;
        match test(&b) {
            Inclusion::Free => {
                if counts.free < free.len() {
                    free[counts.free] = b;
                    counts.free += 1;
                } else {
                    counts.free_dropped += 1;
                }
            }
            Inclusion::Colliding => counts.colliding += 1,
            Inclusion::Undecided => match widest(&b, &scale, eps) {
                Some(dim) if len + 2 <= cap => {
                    let (lo, hi) = b.bisect(dim);
                    stack[(head + len) % cap] = lo;
                    stack[(head + len + 1) % cap] = hi;
                    len += 2;
                }
                _ => counts.undecided += 1,
            },
        }
    }
    counts
}

/// Dimension of largest relative width, if that width is still above `eps`, among those
/// that can be halved (`Interval::halvable`).
fn widest(b: &CommandBox, scale: &[Real; DIMS], eps: Real) -> Option<usize> {
    let mut best = None;
    let mut best_w = eps;
    for (dim, &s) in scale.iter().enumerate() {
        if s > 0.0 && b.get(dim).halvable() {
            let w = b.get(dim).width() / s;
            if w > best_w {
                best_w = w;
                best = Some(dim);
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::pave;
    use crate::interval::{Inclusion, Interval};
    use crate::model::{Command, CommandBox};
    use crate::real::Real;

    /// `[x, x + k ulps]`.
    fn ulps(x: Real, k: usize) -> Interval {
        let hi = (0..k).fold(x, |h, _| h.next_up());
        Interval::new_unchecked(x, hi)
    }

    /// In both precisions: a box that cannot be halved is a leaf, and `eps` below the
    /// resolution refines a U a few ulps wide to the resolution, not to the budget.
    #[test]
    fn boxes_that_cannot_be_halved_are_leaves() {
        let empty = CommandBox::point(Command::new(0.0, 0.0, 0.0));
        let (mut stack, mut free) = ([empty; 512], [empty; 512]);
        let one = CommandBox { speed: ulps(1.0, 1), yaw: Interval::point(0.0), pitch: Interval::point(0.0) };
        let counts = pave(&one, Real::MIN_POSITIVE, 1 << 20, &mut stack, &mut free, |_| Inclusion::Undecided);
        assert_eq!((counts.tested, counts.undecided), (1, 1), "{counts:?}");
        let few = CommandBox { speed: ulps(1.0, 4), yaw: ulps(-3.0, 4), pitch: ulps(0.5, 4) };
        let counts = pave(&few, Real::MIN_POSITIVE, 1 << 20, &mut stack, &mut free, |_| Inclusion::Undecided);
        assert!(counts.tested < 1000, "{counts:?}");
        assert!(Interval::new_unchecked(1.0, 2.0).halvable() && !ulps(1.0, 1).halvable());
        assert!(!Interval::point(1.0).halvable() && !ulps(0.0, 1).halvable());
    }
}
