//! A small union of collision boxes per secondary: bisect's hull, split where it is large.
//!
//! One box per secondary is a hull: a collision set of two separated regions (a yaw range
//! that wraps about the primary, headings on both sides of a free one) becomes one box that
//! may cover most of `U` while most of `U` is free. So the largest box is halved along its
//! widest dimension relative to `U`, and each half bisected inside itself as `U` was
//! (`bisect_collision_box`, same steps), while splits remain (at most `MAX_SPLITS`), the
//! box holds at least [`SPLIT_SHARE`] of `U`'s volume and its centre is proved free. The
//! centre is where the cut goes: a box whose collision set fills its middle (a wall ahead)
//! gains little from halving and is not split, for one test; measured in `docs/methods.md`.
//! Given a *focus* (the command the strategy wants most: goal-directed, the preferred one),
//! only a box holding the focus is split: elsewhere the hull costs the choice little that
//! the refinement would not recover, and a crowd's decisions pay two bisections per split.
//!
//! Soundness. Bisection of a box `B` leaves `J ⊆ B` with every command of `B` outside `J`
//! proved free, or proves all of `B` free. Halving a box `J` gives two closed halves
//! covering it; a command of `J` lies in one half `H`, and outside the box left in `H` it is
//! proved free. By induction, every command of `U` in none of the pieces is proved free.
//! The pieces lie in the first hull: `collision_box`, their hull, still means "outside it is
//! free".
//!
//! Work per secondary: the first bisection, then per split the centre's test and two
//! bisections: at most `(1 + 2·MAX_SPLITS)·(1 + 2N) + MAX_SPLITS` inclusion tests (`N` the
//! steps summed over the non-point dimensions of `U`).

use super::bisect_collision_box;
use crate::interval::{Inclusion, Interval};
use crate::model::{Command, CommandBox, DIMS};
use crate::real::Real;

/// Most boxes of one secondary's collision set.
pub const MAX_PIECES: usize = 4;

/// Most halvings of a secondary's boxes.
pub const MAX_SPLITS: usize = MAX_PIECES - 1;

/// Least share of `U`'s volume (over its non-point dimensions) of a box worth splitting:
/// below it, a split gains less than this share of `U` and costs two bisections.
pub const SPLIT_SHARE: Real = 0.25;

/// Up to [`MAX_PIECES`] boxes whose interiors hold every command of `U` not proved free.
/// (Slots past the count are stale, never read: equality compares the boxes.)
#[derive(Clone, Copy, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Pieces {
    boxes: [CommandBox; MAX_PIECES],
    len: usize,
}

impl Pieces {
    /// No box: all of `U` is free.
    pub const EMPTY: Pieces = {
        let zero = Interval::point(0.0);
        Pieces { boxes: [CommandBox { speed: zero, yaw: zero, pitch: zero }; MAX_PIECES], len: 0 }
    };

    /// One box, or none.
    pub fn one(b: Option<CommandBox>) -> Self {
        let mut p = Self::EMPTY;
        p.extend(b);
        p
    }

    /// Makes it the one box `b`, writing only that slot (the fast path writes one per
    /// secondary per decision).
    #[inline]
    pub fn set_one(&mut self, b: CommandBox) {
        self.boxes[0] = b;
        self.len = 1;
    }

    /// The boxes.
    pub fn as_slice(&self) -> &[CommandBox] {
        // `min`: a deserialised value may hold any count.
        &self.boxes[..self.len.min(MAX_PIECES)]
    }

    /// Their hull, if any.
    pub fn hull(&self) -> Option<CommandBox> {
        let mut boxes = self.as_slice().iter();
        let first = *boxes.next()?;
        Some(boxes.fold(first, |h, b| {
            let dim = |d: usize| {
                let (x, y) = (h.get(d), b.get(d));
                Interval::new_unchecked(x.lo.min(y.lo), x.hi.max(y.hi))
            };
            CommandBox { speed: dim(0), yaw: dim(1), pitch: dim(2) }
        }))
    }

    fn extend(&mut self, b: Option<CommandBox>) {
        if let Some(b) = b {
            self.boxes[self.len] = b;
            self.len += 1;
        }
    }

    fn remove(&mut self, i: usize) -> CommandBox {
        let b = self.boxes[i];
        self.len -= 1;
        self.boxes[i] = self.boxes[self.len];
        b
    }
}

impl PartialEq for Pieces {
    fn eq(&self, o: &Self) -> bool {
        self.as_slice() == o.as_slice()
    }
}

/// Bisect's collision set of one secondary as [`Pieces`], splitting only boxes that hold
/// `focus` when one is given (see the module documentation).
pub fn bisect_pieces(
    u: &CommandBox,
    steps: [usize; DIMS],
    focus: Option<&Command>,
    mut test: impl FnMut(&CommandBox) -> Inclusion,
) -> Pieces {
    let mut pieces = Pieces::one(bisect_collision_box(u, steps, &mut test));
    let share =
        |b: &CommandBox| (0..DIMS).filter(|&d| !u.get(d).is_point()).map(|d| relative(b, u, d)).product::<Real>();
    let wanted = |b: &CommandBox| focus.is_none_or(|c| b.contains(c));
    for _ in 0..MAX_SPLITS {
        let candidates = pieces.as_slice().iter().enumerate().filter(|(_, b)| wanted(b));
        let Some((i, largest)) = candidates.map(|(i, b)| (i, share(b))).max_by(|a, b| a.1.total_cmp(&b.1)) else {
            break;
        };
        // Ties go to yaw, then speed: collision sets split along the bearing (`max_by`
        // keeps the last of equal elements).
        let widest = [2, 0, 1]
            .into_iter()
            .filter(|&d| pieces.boxes[i].get(d).halvable())
            .max_by(|&a, &b| relative(&pieces.boxes[i], u, a).total_cmp(&relative(&pieces.boxes[i], u, b)));
        let Some(dim) = widest.filter(|_| largest >= SPLIT_SHARE) else { break };
        if !test(&CommandBox::point(pieces.boxes[i].center())).is_free() {
            break;
        }
        let (lo, hi) = pieces.remove(i).bisect(dim);
        pieces.extend(bisect_collision_box(&lo, steps, &mut test));
        pieces.extend(bisect_collision_box(&hi, steps, &mut test));
    }
    pieces
}

/// Width of `b` along `d` relative to `u`'s (`u`'s is not zero where it is asked).
fn relative(b: &CommandBox, u: &CommandBox, d: usize) -> Real {
    let w = u.get(d).width();
    if w > 0.0 {
        b.get(d).width() / w
    } else {
        0.0
    }
}
