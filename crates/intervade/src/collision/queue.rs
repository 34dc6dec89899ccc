//! The paving's undecided boxes, most promising first: a binary max-heap kept in the
//! caller's slice (no allocation).

use super::Active;
use crate::model::{Command, CommandBox};
use crate::real::Real;

/// A box waiting to be tested: the secondaries it still has to be tested against, and its
/// priority (higher first). Plain numbers, valid for any bit pattern: callers may hand over
/// memory of any contents.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pending {
    /// The box.
    pub b: CommandBox,
    /// Secondaries its parent's test did not prove free.
    pub active: Active,
    /// Order of the queue.
    pub priority: Real,
}

impl Pending {
    /// A slot's initial value (never read before it is written).
    pub const EMPTY: Pending = Pending {
        b: CommandBox::point(Command { speed: 0.0, yaw: 0.0, pitch: 0.0 }),
        active: Active::NONE,
        priority: 0.0,
    };
}

/// A max-heap by priority over `slots[..len]`.
pub(super) struct Queue<'a> {
    slots: &'a mut [Pending],
    len: usize,
}

impl<'a> Queue<'a> {
    pub(super) fn new(slots: &'a mut [Pending]) -> Self {
        Self { slots, len: 0 }
    }

    pub(super) fn len(&self) -> usize {
        self.len
    }

    pub(super) fn capacity(&self) -> usize {
        self.slots.len()
    }

    /// Adds `p`; the caller checks the capacity.
    pub(super) fn push(&mut self, p: Pending) {
        let mut i = self.len;
        self.slots[i] = p;
        self.len += 1;
        while i > 0 {
            let parent = (i - 1) / 2;
            if self.slots[parent].priority >= self.slots[i].priority {
                break;
            }
            self.slots.swap(parent, i);
            i = parent;
        }
    }

    /// Removes the box of highest priority.
    pub(super) fn pop(&mut self) -> Option<Pending> {
        if self.len == 0 {
            return None;
        }
        self.len -= 1;
        self.slots.swap(0, self.len);
        let mut i = 0;
        loop {
            let (l, r) = (2 * i + 1, 2 * i + 2);
            let mut top = i;
            if l < self.len && self.slots[l].priority > self.slots[top].priority {
                top = l;
            }
            if r < self.len && self.slots[r].priority > self.slots[top].priority {
                top = r;
            }
            if top == i {
                break;
            }
            self.slots.swap(i, top);
            i = top;
        }
        Some(self.slots[self.len])
    }
}

#[cfg(test)]
mod tests {
    use super::{Pending, Queue};

    /// Boxes come out by decreasing priority, whatever the order they went in.
    #[test]
    fn pops_by_priority() {
        let mut slots = [Pending::EMPTY; 16];
        let mut q = Queue::new(&mut slots);
        for (k, p) in [3.0, 0.5, 7.0, 7.0, 1.0, 9.0, 0.0, 2.0].into_iter().enumerate() {
            q.push(Pending {
                priority: p,
                b: Pending::EMPTY.b.with(0, crate::Interval::point(k as crate::Real)),
                ..Pending::EMPTY
            });
        }
        assert_eq!(q.len(), 8);
        let mut out = [0.0; 8];
        for o in out.iter_mut() {
            *o = q.pop().unwrap().priority;
        }
        assert_eq!(out, [9.0, 7.0, 7.0, 3.0, 2.0, 1.0, 0.5, 0.0]);
        assert!(q.pop().is_none() && q.capacity() == 16);
    }
}
