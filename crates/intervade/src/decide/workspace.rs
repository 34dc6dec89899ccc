//! Caller-owned memory of a decision: nothing is allocated inside the core.

use super::SecondaryResult;
use crate::collision::Pending;
use crate::model::CommandBox;
use crate::secondary::Prepared;

/// Borrowed buffers: one prepared secondary and one result per secondary, and the paving's
/// stack and free boxes. Their lengths are the decision's capacities.
pub struct Buffers<'w, 's> {
    /// One slot per secondary.
    pub prepared: &'w mut [Option<Prepared<'s>>],
    /// One slot per secondary.
    pub results: &'w mut [SecondaryResult],
    /// Paving output: proved-free boxes.
    pub free: &'w mut [CommandBox],
    /// Paving working memory: its queue of undecided boxes.
    pub stack: &'w mut [Pending],
}

/// Fixed-capacity buffers for up to `N` secondaries and `B` paving boxes (no heap).
pub struct Workspace<'s, const N: usize, const B: usize> {
    prepared: [Option<Prepared<'s>>; N],
    results: [SecondaryResult; N],
    free: [CommandBox; B],
    stack: [Pending; B],
}

impl<'s, const N: usize, const B: usize> Workspace<'s, N, B> {
    /// Empty buffers.
    pub fn new() -> Self {
        let empty = CommandBox::point(crate::model::Command::new(0.0, 0.0, 0.0));
        Self {
            prepared: [None; N],
            results: [SecondaryResult::default(); N],
            free: [empty; B],
            stack: [Pending::EMPTY; B],
        }
    }

    /// The buffers as slices, for [`super::decide()`].
    pub fn buffers(&mut self) -> Buffers<'_, 's> {
        Buffers {
            prepared: &mut self.prepared,
            results: &mut self.results,
            free: &mut self.free,
            stack: &mut self.stack,
        }
    }

    /// Per-secondary results of the last decision (first `n` are valid, `n` = secondaries).
    pub fn results(&self) -> &[SecondaryResult] {
        &self.results
    }

    /// Proved-free boxes of the last paving (first `Decision::free_boxes` are valid).
    pub fn free_boxes(&self) -> &[CommandBox] {
        &self.free
    }
}

impl<const N: usize, const B: usize> Default for Workspace<'_, N, B> {
    fn default() -> Self {
        Self::new()
    }
}
