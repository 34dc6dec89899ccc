//! Bisect's pieces (`collision::pieces`): on an exactly known collision set of two separated
//! regions they cover it, are tighter than the hull, and the work bound of
//! `docs/embedded.md` is reached by a test whose centres are free and boxes undecided.
//! Python twin: `python/tests/test_pieces.py`.

#[cfg(feature = "f32")]
extern crate intervade_f32 as intervade;

use intervade::collision::{bisect_collision_box, bisect_pieces, MAX_SPLITS};
use intervade::{Command, CommandBox, Inclusion, Interval, Real};

fn unit_cube() -> CommandBox {
    let i = Interval::new(0.0, 1.0).unwrap();
    CommandBox { speed: i, yaw: i, pitch: i }
}

fn volume(b: &CommandBox) -> Real {
    (0..3).map(|d| b.get(d).width()).product()
}

fn meets(b: &CommandBox, r: &CommandBox) -> bool {
    (0..3).all(|d| b.get(d).lo <= r.get(d).hi && r.get(d).lo <= b.get(d).hi)
}

/// Two slabs at both ends of the yaw range (an obstacle behind a primary that can turn
/// about): the hull is all of `U`, the pieces hold both slabs and little else.
#[test]
fn two_separated_regions_give_two_tight_pieces() {
    let u = unit_cube();
    let yaw = |lo: Real, hi: Real| CommandBox { yaw: Interval::new(lo, hi).unwrap(), ..u };
    let regions = [yaw(0.0, 0.1), yaw(0.9, 1.0)];
    // Exact: free when the box meets neither region.
    let test = |b: &CommandBox| {
        if regions.iter().any(|r| meets(b, r)) {
            Inclusion::Undecided
        } else {
            Inclusion::Free
        }
    };
    assert_eq!(bisect_collision_box(&u, [8, 8, 8], test), Some(u), "the hull is all of U");
    let pieces = bisect_pieces(&u, [8, 8, 8], None, test);
    let covered: Real = pieces.as_slice().iter().map(volume).sum();
    assert!(covered < 0.25, "pieces {pieces:?} cover {covered} of U");
    // Every command of the regions lies in a piece (sampled on a lattice).
    for k in 0..=40 {
        for yaw in [0.0, 0.05, 0.1, 0.9, 0.95, 1.0] {
            let c = Command::new(k as Real / 40.0, yaw, 1.0 - k as Real / 40.0);
            assert!(pieces.as_slice().iter().any(|b| b.contains(&c)), "{c:?} in no piece");
        }
    }
    assert_eq!(pieces.hull().map(|h| h.yaw), Some(u.yaw));
}

/// With a focus, only a box holding it is split: between the two regions, one split frees
/// it and nothing more is split; outside the hull, nothing is.
#[test]
fn only_a_box_holding_the_focus_is_split() {
    let u = unit_cube();
    let yaw = |lo: Real, hi: Real| CommandBox { yaw: Interval::new(lo, hi).unwrap(), ..u };
    let exact = |regions: [CommandBox; 2]| {
        move |b: &CommandBox| if regions.iter().any(|r| meets(b, r)) { Inclusion::Undecided } else { Inclusion::Free }
    };
    let apart = exact([yaw(0.0, 0.1), yaw(0.9, 1.0)]);
    let between = Command::new(0.5, 0.5, 0.5);
    let focused = bisect_pieces(&u, [8, 8, 8], Some(&between), apart);
    assert_eq!(focused.as_slice().len(), 2, "{focused:?}");
    assert!(focused.as_slice().iter().all(|b| !b.contains(&between)), "the focus is freed: {focused:?}");
    let near = exact([yaw(0.0, 0.1), yaw(0.4, 0.5)]);
    let hull = bisect_collision_box(&u, [8, 8, 8], near).unwrap();
    let beyond = Command::new(0.5, 0.9, 0.5);
    assert!(!hull.contains(&beyond));
    assert!(bisect_pieces(&u, [8, 8, 8], None, near).as_slice().len() >= 2, "without a focus, the hull splits");
    assert_eq!(bisect_pieces(&u, [8, 8, 8], Some(&beyond), near).as_slice(), &[hull]);
}

/// A wall filling the box's middle is not split: its centre is not free, one test decides.
#[test]
fn a_box_filled_at_its_centre_is_not_split() {
    let u = unit_cube();
    let mut calls = 0;
    let pieces = bisect_pieces(&u, [8, 8, 8], None, |b| {
        calls += 1;
        if b.speed.hi < 0.5 {
            Inclusion::Free
        } else {
            Inclusion::Undecided
        }
    });
    assert_eq!(pieces.as_slice().len(), 1);
    assert_eq!(calls, (1 + 2 * 24) + 1, "one bisection and the centre's test");
}

/// Every box undecided, every centre free: the bound `(1 + 2S)(1 + 2N) + S` is reached.
#[test]
fn the_work_bound_is_reached() {
    let u = unit_cube();
    for steps in [[8, 8, 8], [3, 7, 2], [0, 5, 0]] {
        let mut calls = 0;
        let pieces = bisect_pieces(&u, steps, None, |b| {
            calls += 1;
            if (0..3).all(|d| b.get(d).is_point()) {
                Inclusion::Free
            } else {
                Inclusion::Undecided
            }
        });
        let n: usize = steps.iter().sum();
        assert_eq!(calls, (1 + 2 * MAX_SPLITS) * (1 + 2 * n) + MAX_SPLITS, "{steps:?}");
        assert_eq!(pieces.as_slice().len(), MAX_SPLITS + 1);
        let covered: Real = pieces.as_slice().iter().map(volume).sum();
        assert!((covered - 1.0).abs() < 1e-6, "the halves tile U: {covered}");
    }
}
