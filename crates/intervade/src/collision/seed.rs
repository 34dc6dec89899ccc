//! Algorithm 1 of the seed report, as written (docs/design.md §5, `docs/seed-algorithm.md`).
//!
//! Per dimension, `[L]` and `[R]` track the lowest and highest parts of the collision set
//! by bisection; the result is `J = [lo(L), hi(R)]` per dimension. Line 20 of the report
//! tests `[R]` where the symmetric reading is `[RR]`: the symmetric reading is used. The
//! algorithm assumes exact tests and a connected collision set: when `[L]` and `[R]` are
//! not adjacent, the branches of lines 10–13 drop the untested middle, so collisions there
//! are missed. This module reproduces that behaviour faithfully; use `bisect` for a sound
//! collision box.

use crate::interval::Inclusion;
use crate::model::{CommandBox, DIMS};

/// Collision box `J` of Algorithm 1 with `steps[i]` bisections along dimension `i`
/// (`N_r`, `N_theta`, `N_gamma`), or `None` when `[I]` itself is proved free.
pub fn seed_collision_box(
    u: &CommandBox,
    steps: [usize; DIMS],
    mut test: impl FnMut(&CommandBox) -> Inclusion,
) -> Option<CommandBox> {
    if test(u).is_free() {
        return None;
    }
    let mut j = *u;
    for (dim, &n) in steps.iter().enumerate() {
        if u.get(dim).is_point() {
            continue;
        }
        let (mut l, mut r) = u.bisect(dim);
        for _ in 0..n {
            let (ll, lr) = l.bisect(dim);
            let (rl, rr) = r.bisect(dim);
            let before = (l, r);
            if test(&r).is_free() {
                (l, r) = (ll, lr);
            } else if test(&l).is_free() {
                (l, r) = (rl, rr);
            } else {
                l = if test(&ll).is_free() { lr } else { ll };
                r = if test(&rr).is_free() { rl } else { rr };
            }
            if (l, r) == before {
                // No progress (halves a few ulps wide are their own halves): every later
                // step would repeat these tests with these outcomes.
                break;
            }
        }
        j = j.with(dim, crate::interval::Interval::new_unchecked(l.get(dim).lo, r.get(dim).hi));
    }
    Some(j)
}
