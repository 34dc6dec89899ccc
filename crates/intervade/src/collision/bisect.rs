//! A sound per-dimension bisection (docs/design.md §5, `bisect`).
//!
//! Invariant, per dimension `i`: every command of the current box with `c_i < a` (or
//! `c_i > b`) is proved free. Dimensions are shrunk in turn, each within the box the
//! previous ones left, so `U \ J` is a union of proved-free slabs: a command outside the
//! open box `J` is proved free against this secondary.
//!
//! A side's bisection stops early when a step leaves it unchanged (the midpoint rounded to
//! an end of an interval a few ulps wide): the test is a function of the box, so every
//! later step would repeat it with the same outcome, and the result is that of all steps.

use crate::interval::{Inclusion, Interval};
use crate::model::{CommandBox, DIMS};

/// Collision box `J` with `steps[i]` bisections from each side along dimension `i`, or
/// `None` when `U` is proved free. Everything of `U` outside `J`'s interior is proved free.
pub fn bisect_collision_box(
    u: &CommandBox,
    steps: [usize; DIMS],
    mut test: impl FnMut(&CommandBox) -> Inclusion,
) -> Option<CommandBox> {
    if test(u).is_free() {
        return None;
    }
    let mut j = *u;
    for (dim, &n) in steps.iter().enumerate() {
        let full = j.get(dim);
        if full.is_point() {
            continue;
        }
        // Proved free: [full.lo, a] and [b, full.hi]; unknown: (a, b) at most.
        let (mut a, mut a_out) = (full.lo, full.hi);
        for _ in 0..n {
            let m = Interval::new_unchecked(a, a_out).mid();
            let before = (a, a_out);
            if test(&j.with(dim, Interval::new_unchecked(a, m))).is_free() {
                a = m;
            } else {
                a_out = m;
            }
            if (a, a_out) == before {
                // No progress (the midpoint rounded to an end): every later step would
                // repeat this test with this outcome.
                break;
            }
        }
        let (mut b, mut b_out) = (full.hi, a);
        for _ in 0..n {
            let m = Interval::new_unchecked(b_out, b).mid();
            let before = (b, b_out);
            if test(&j.with(dim, Interval::new_unchecked(m, b))).is_free() {
                b = m;
            } else {
                b_out = m;
            }
            if (b, b_out) == before {
                break;
            }
        }
        if a >= b {
            // Every slab is proved free: so is the whole box.
            return None;
        }
        j = j.with(dim, Interval::new_unchecked(a, b));
    }
    Some(j)
}
