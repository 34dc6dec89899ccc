//! The nearest `most` of a stream of candidates, by (distance of the estimates, id): a
//! bounded max-heap, so that a candidate that cannot enter is dropped at once (most are: a
//! crowd holds hundreds within the sensing range).

use alloc::collections::BinaryHeap;
use alloc::vec::Vec;

/// One candidate (`index` into the seen entries), ordered by (distance, id): a total order,
/// ids being unique. The distance is kept as its bits, whose integer order is the order of
/// non-negative floats (a norm of finite estimates is never −0 or NaN).
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) struct Entry {
    pub(crate) distance_bits: u64,
    pub(crate) id: u64,
    pub(crate) interacting: bool,
    pub(crate) index: usize,
}

impl Entry {
    pub(crate) fn distance(&self) -> f64 {
        f64::from_bits(self.distance_bits)
    }
}

/// The nearest `most` so far (the farthest on top).
pub(crate) struct Nearest {
    heap: BinaryHeap<Entry>,
    most: usize,
}

impl Nearest {
    pub(crate) fn new(most: usize) -> Self {
        // One more slot than kept: a full heap is never regrown.
        Self { heap: BinaryHeap::with_capacity(most.min(64) + 1), most }
    }

    /// Takes `e` if it is among the nearest; the entry left out (`e`, or the farthest it
    /// displaced), if any.
    pub(crate) fn offer(&mut self, e: Entry) -> Option<Entry> {
        if self.heap.len() < self.most {
            self.heap.push(e);
            return None;
        }
        match self.heap.peek_mut() {
            // The farthest kept leaves for it (one sift instead of a pop and a push).
            Some(mut top) if e < *top => Some(core::mem::replace(&mut *top, e)),
            _ => Some(e),
        }
    }

    /// Whether `most` are kept (always, for `most` = 0).
    pub(crate) fn is_full(&self) -> bool {
        self.heap.len() >= self.most
    }

    /// The distance of the farthest kept, when full and not empty.
    pub(crate) fn full_farthest(&self) -> Option<f64> {
        self.heap.peek().filter(|_| self.is_full()).map(Entry::distance)
    }

    /// Whether a candidate farther than `bound` cannot enter.
    pub(crate) fn is_complete_beyond(&self, bound: f64) -> bool {
        self.most == 0 || self.full_farthest().is_some_and(|f| f < bound)
    }

    /// The entries kept, nearest first.
    pub(crate) fn into_sorted(self) -> Vec<Entry> {
        let mut v = self.heap.into_vec();
        v.sort_unstable();
        v
    }
}
