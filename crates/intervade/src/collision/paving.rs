//! SIVIA paving of the admissible box (Jaulin & Walter; docs/design.md §5, `paving`).
//!
//! Boxes are tested against the secondaries: proved free boxes are kept (their union is the
//! inner approximation of the free set), boxes where a collision is certain are dropped,
//! undecided boxes are bisected until they are narrower than `eps` times `U` or the box
//! budget is spent. Four choices make a budget count (measured in `docs/methods.md`):
//! - A half that [`PavingTests::all_collide`] proves colliding (every command of it meets
//!   a secondary: an inner bound, `inclusion::certain_collision`) is dropped at once: it
//!   takes no test, no place in the queue and no part of the budget. The interval test
//!   rarely proves a large box colliding, so without it the budget went on halving boxes
//!   inside a collision set.
//! - Each box is tested only against the secondaries its parent's test left undecided
//!   ([`Active`]): a box inside a parent proved free of a secondary is free of it.
//! - The undecided boxes wait in a priority queue ([`Pending`]), largest first relative to
//!   `U`, except that a box whose centre's nominal motion (the middle of every enclosure)
//!   comes within contact of an active secondary waits behind boxes [`LIKELY_COLLIDING`]
//!   times smaller: such a box lies mostly inside a collision set, where halving rarely
//!   proves anything free, while the budget is better spent where the boundary is. The
//!   guess only orders the queue; every kept box is proved free by a test.
//! - A box is halved along the dimension that spreads the positions its commands reach
//!   the most: at time `t` a speed range `Δs` spreads them over `t·Δs`, a pitch range `Δθ`
//!   over about `t·|s|·Δθ`, a yaw range over about `t·|s|·cos(pitch)·Δθ` (the yaw circle at
//!   pitch `γ` has radius `cos γ`; the largest over the box). That spread is what leaves a test undecided; halving the
//!   widest dimension relative to `U` instead spends tests on angles at low speed, where
//!   they barely move the primary. Only dimensions wider than `eps` relative to `U` are
//!   halved.
//!
//! Only a dimension that can be halved is bisected: one whose midpoint rounds to an end
//! (a box a few ulps wide there, e.g. when `eps` lies below the float resolution or `U`
//! itself is that narrow) would split into a copy of itself. A box with no such dimension
//! left is an undecided leaf: no box is tested twice, and a box is halved at most about
//! 2^11 times per dimension in `f64` (the exponent and mantissa bits of its widths), however
//! small `eps` is; the budget `max_boxes` (at most `MAX_BOXES`) bounds the total. The queue
//! holds at most one box more than were tested (each test takes one out and puts at most
//! two in), so `max_boxes + 1` slots always suffice.

use super::queue::Queue;
use super::{Active, Pending};
use crate::interval::Inclusion;
use crate::model::{CommandBox, DIMS};
use crate::real::Real;

/// Priority factor of a box whose centre's nominal motion collides: it waits behind boxes
/// about three halvings smaller (measured: 0.02 to 0.3 do about as well, 1 loses 2 points
/// of the harsher mix's pooled tightness at the default budget).
pub const LIKELY_COLLIDING: Real = 0.1;

/// What a paving asks of its problem.
pub trait PavingTests {
    /// The test of `b` against the secondaries of `active`: their conjunction (stopping at
    /// the first certain collision), and those of them it did not prove free.
    fn test(&mut self, b: &CommandBox, active: Active) -> (Inclusion, Active);
    /// Whether the nominal motion of `b`'s centre comes within contact of a secondary of
    /// `active`: a guess that orders the queue, never a proof.
    fn centre_collides(&mut self, b: &CommandBox, active: Active) -> bool;
    /// Whether every command of `b` is proved to collide with some secondary of `active`,
    /// by a bound cheaper than a test (no test counted): such a half is dropped before it
    /// takes a place in the queue or the budget. `false` (the default) means "not proved".
    fn all_collide(&mut self, _b: &CommandBox, _active: Active) -> bool {
        false
    }
}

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
    /// Boxes tested, `u` included.
    pub tested: usize,
}

/// Paves `u`, whose test the caller ran (`root`: the outcome, and the secondaries it did
/// not prove free), with `queue` as working memory; writes proved-free boxes into `free`.
///
/// `eps` is relative to `u`'s widths; at most `max_boxes` boxes are tested, `u` the first.
pub fn pave(
    u: &CommandBox,
    eps: Real,
    max_boxes: usize,
    root: (Inclusion, Active),
    queue: &mut [Pending],
    free: &mut [CommandBox],
    tests: &mut impl PavingTests,
) -> PavingCounts {
    let mut counts = PavingCounts { tested: 1, ..PavingCounts::default() };
    let scale = [u.speed.width(), u.yaw.width(), u.pitch.width()];
    let mut queue = Queue::new(queue);
    let mut next = Some((*u, root));
    loop {
        let (b, (outcome, active)) = match next.take() {
            Some(first) => first,
            None => {
                let Some(p) = queue.pop() else { break };
                if counts.tested >= max_boxes {
                    counts.undecided += queue.len() + 1;
                    break;
                }
                counts.tested += 1;
                (p.b, tests.test(&p.b, p.active))
            }
        };
        match outcome {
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
                Some(dim) if queue.len() + 2 <= queue.capacity() => {
                    let (lo, hi) = b.bisect(dim);
                    for half in [lo, hi] {
                        if tests.all_collide(&half, active) {
                            counts.colliding += 1;
                            continue;
                        }
                        let guess = if tests.centre_collides(&half, active) { LIKELY_COLLIDING } else { 1.0 };
                        queue.push(Pending { b: half, active, priority: share(&half, &scale) * guess });
                    }
                }
                _ => counts.undecided += 1,
            },
        }
    }
    counts
}

/// `b`'s share of `U`'s volume over the dimensions where `U` is not a point.
fn share(b: &CommandBox, scale: &[Real; DIMS]) -> Real {
    let mut v = 1.0;
    for (dim, &s) in scale.iter().enumerate() {
        if s > 0.0 {
            v *= b.get(dim).width() / s;
        }
    }
    v
}

/// The dimension along which `b`'s commands spread the primary's positions the most (ties
/// to the widest relative to `U`), among those wider than `eps` relative to `U` that can be
/// halved (`Interval::halvable`).
fn widest(b: &CommandBox, scale: &[Real; DIMS], eps: Real) -> Option<usize> {
    let fastest = b.speed.lo.abs().max(b.speed.hi.abs());
    let mut best = None;
    let mut best_key = (Real::NEG_INFINITY, Real::NEG_INFINITY);
    for (dim, &s) in scale.iter().enumerate() {
        let w = b.get(dim).width();
        if s > 0.0 && w / s > eps && b.get(dim).halvable() {
            let spread = match dim {
                0 => w,
                // At pitch γ a yaw range spreads over a circle of radius cos γ, largest at the
                // pitch of least |γ| (a guess: any choice is sound).
                1 => w * fastest * crate::real::cos(b.pitch.mig()),
                _ => w * fastest,
            };
            let key = (spread, w / s);
            if key > best_key {
                best_key = key;
                best = Some(dim);
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::{pave, PavingTests};
    use crate::collision::{Active, Pending};
    use crate::interval::{Inclusion, Interval};
    use crate::model::{Command, CommandBox};
    use crate::real::Real;

    /// `[x, x + k ulps]`.
    fn ulps(x: Real, k: usize) -> Interval {
        let hi = (0..k).fold(x, |h, _| h.next_up());
        Interval::new_unchecked(x, hi)
    }

    fn one_secondary() -> Active {
        let mut a = Active::NONE;
        a.insert(0);
        a
    }

    /// Every box undecided against secondary 0; counts the tests.
    struct Undecided(usize);

    impl PavingTests for Undecided {
        fn test(&mut self, _: &CommandBox, active: Active) -> (Inclusion, Active) {
            self.0 += 1;
            (Inclusion::Undecided, active)
        }
        fn centre_collides(&mut self, _: &CommandBox, _: Active) -> bool {
            false
        }
    }

    fn empty() -> CommandBox {
        CommandBox::point(Command::new(0.0, 0.0, 0.0))
    }

    /// In both precisions: a box that cannot be halved is a leaf, and `eps` below the
    /// resolution refines a U a few ulps wide to the resolution, not to the budget.
    #[test]
    fn boxes_that_cannot_be_halved_are_leaves() {
        let (mut queue, mut free) = ([Pending::EMPTY; 512], [empty(); 512]);
        let root = (Inclusion::Undecided, one_secondary());
        let one = CommandBox { speed: ulps(1.0, 1), yaw: Interval::point(0.0), pitch: Interval::point(0.0) };
        let counts = pave(&one, Real::MIN_POSITIVE, 1 << 20, root, &mut queue, &mut free, &mut Undecided(0));
        assert_eq!((counts.tested, counts.undecided), (1, 1), "{counts:?}");
        let few = CommandBox { speed: ulps(1.0, 4), yaw: ulps(-3.0, 4), pitch: ulps(0.5, 4) };
        let counts = pave(&few, Real::MIN_POSITIVE, 1 << 20, root, &mut queue, &mut free, &mut Undecided(0));
        assert!(counts.tested < 1000, "{counts:?}");
        assert!(Interval::new_unchecked(1.0, 2.0).halvable() && !ulps(1.0, 1).halvable());
        assert!(!Interval::point(1.0).halvable() && !ulps(0.0, 1).halvable());
    }

    fn u() -> CommandBox {
        CommandBox {
            speed: Interval::new_unchecked(0.0, 2.0),
            yaw: Interval::new_unchecked(-1.0, 1.0),
            pitch: Interval::point(0.0),
        }
    }

    /// The budget counts `U` (tested by the caller) and a queue of `max_boxes + 1` slots
    /// never runs out, for any budget.
    #[test]
    fn budget_and_queue_bounds() {
        for max_boxes in [1, 2, 3, 10, 100, 257] {
            let mut queue = [Pending::EMPTY; 258];
            let mut free = [empty(); 258];
            let mut t = Undecided(0);
            let root = (Inclusion::Undecided, one_secondary());
            let counts = pave(&u(), 1e-9, max_boxes, root, &mut queue[..max_boxes + 1], &mut free, &mut t);
            assert_eq!((counts.tested, t.0), (max_boxes, max_boxes - 1), "{counts:?}");
            // Every tested box was split in two: leaves = splits + 1, all undecided here.
            assert_eq!(counts.undecided, max_boxes + 1, "{counts:?}");
        }
    }

    /// Secondary 0 collides at speeds above 1.3, secondary 1 at yaw above 0.3. Remembers
    /// the boxes proved free of each, whether a test asked about a secondary for a box
    /// inside one proved free of it, and whether a box beyond a wall (proved colliding
    /// before any test) was tested.
    struct TwoWalls {
        proved: [[CommandBox; 256]; 2],
        count: [usize; 2],
        asked_again: bool,
        tested_beyond: bool,
    }

    fn beyond(b: &CommandBox) -> bool {
        b.speed.lo > 1.3 || b.yaw.lo > 0.3
    }

    fn inside(a: &CommandBox, b: &CommandBox) -> bool {
        (0..3).all(|d| b.get(d).lo <= a.get(d).lo && a.get(d).hi <= b.get(d).hi)
    }

    impl PavingTests for TwoWalls {
        fn test(&mut self, b: &CommandBox, active: Active) -> (Inclusion, Active) {
            self.tested_beyond |= beyond(b);
            let (mut all, mut left) = (Inclusion::Free, Active::NONE);
            for (j, (lo, hi)) in [(b.speed.lo, b.speed.hi), (b.yaw.lo, b.yaw.hi)].into_iter().enumerate() {
                if !active.contains(j) {
                    continue;
                }
                self.asked_again |= self.proved[j][..self.count[j]].iter().any(|p| inside(b, p));
                let wall = [1.3, 0.3][j];
                let t = if hi < wall {
                    Inclusion::Free
                } else if lo > wall {
                    Inclusion::Colliding
                } else {
                    Inclusion::Undecided
                };
                if t.is_free() && self.count[j] < 256 {
                    self.proved[j][self.count[j]] = *b;
                    self.count[j] += 1;
                } else if !t.is_free() {
                    left.insert(j);
                }
                all = all.and(t);
            }
            (all, left)
        }
        fn centre_collides(&mut self, b: &CommandBox, _: Active) -> bool {
            b.center().speed > 1.3 || b.center().yaw > 0.3
        }
        fn all_collide(&mut self, b: &CommandBox, _: Active) -> bool {
            beyond(b)
        }
    }

    /// A box is tested only against the secondaries its parent left undecided, a half
    /// proved colliding is never tested, every free box it keeps lies in the true free set,
    /// and most of that set is kept.
    #[test]
    fn free_secondaries_are_not_tested_again() {
        let (mut queue, mut free) = ([Pending::EMPTY; 257], [empty(); 257]);
        let mut both = Active::NONE;
        both.insert(0);
        both.insert(1);
        let mut t = TwoWalls { proved: [[empty(); 256]; 2], count: [0, 0], asked_again: false, tested_beyond: false };
        let counts = pave(&u(), 0.01, 256, (Inclusion::Undecided, both), &mut queue, &mut free, &mut t);
        assert!(!t.asked_again && t.count[0] > 0 && t.count[1] > 0, "{counts:?}");
        // Halves proved colliding are dropped untested.
        assert!(!t.tested_beyond && counts.colliding > 0, "{counts:?}");
        for b in &free[..counts.free] {
            assert!(b.speed.hi <= 1.3 && b.yaw.hi <= 0.3, "{b:?}");
        }
        // The free quadrant, 1.3 × 1.3 (walls off the dyadic points, which halving reaches).
        let area: Real = free[..counts.free].iter().map(|b| b.speed.width() * b.yaw.width()).sum();
        assert!(area > 0.9 * 1.3 * 1.3, "{area} {counts:?}");
    }
}
