//! What a decision returns, as plain C structs.

use crate::config::{fallback_code, intervade_fallback};
use crate::inclusion::{inclusion_code, intervade_inclusion};
use crate::model::{intervade_command, intervade_command_box};
use intervade_core::decide::{PavingCounts, SecondaryResult};
use intervade_core::Decision;

/// Counts of a paving (all 0 for other methods).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct intervade_paving_counts {
    /// Proved-free boxes kept (readable with `intervade_workspace_free_box`).
    pub free: usize,
    /// Proved-free boxes that did not fit in the workspace (lost, never unsound).
    pub free_dropped: usize,
    /// Boxes where every command collides.
    pub colliding: usize,
    /// Boxes left undecided at `paving_eps` or when the budget ran out.
    pub undecided: usize,
    /// Boxes tested.
    pub tested: usize,
}

/// The chosen command and how it was chosen.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct intervade_decision {
    /// The command to apply for the next step.
    pub command: intervade_command,
    /// Whether `command` lies in the method's free set (a proof for bisect and paving).
    pub proved_free: bool,
    /// Whether no command was free and the fallback chose (`fallback` says which).
    pub fallback_used: bool,
    /// The fallback that chose, if `fallback_used`.
    pub fallback: intervade_fallback,
    /// Whether the preferred command was proved free outright (the fast path).
    pub preferred_free: bool,
    /// Whether `paving` holds counts (paving method).
    pub has_paving: bool,
    /// The admissible box `U`.
    pub admissible: intervade_command_box,
    /// Inclusion tests run (one command box against one secondary each).
    pub tests: usize,
    /// Proved-free boxes of the paving (0 for other methods).
    pub free_boxes: usize,
    /// Paving counts, if `has_paving`.
    pub paving: intervade_paving_counts,
}

/// Most boxes of one secondary's collision set (`intervade_secondary_result.pieces`).
pub const INTERVADE_MAX_PIECES: usize = 4;

const _: () = assert!(INTERVADE_MAX_PIECES == intervade_core::collision::MAX_PIECES);

/// The outcome for one secondary (`intervade_workspace_result`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct intervade_secondary_result {
    /// Inclusion test of the admissible box against this secondary (of the preferred
    /// command when the decision took the fast path).
    pub test: intervade_inclusion,
    /// Whether `collision_box` is set (seed, bisect). Unset: all of `U` is free of it.
    pub has_collision_box: bool,
    /// Commands outside it are free of this secondary (proved for bisect). The hull of
    /// `pieces`.
    pub collision_box: intervade_command_box,
    /// How many of `pieces` are set (at most `INTERVADE_MAX_PIECES`).
    pub piece_count: usize,
    /// The collision set as boxes inside `collision_box` (bisect splits a large one):
    /// commands in none of `pieces[0..piece_count]` are free of this secondary (proved for
    /// bisect), more than those outside `collision_box`. Seed and the fast path: the one
    /// box `collision_box`; paving: none.
    pub pieces: [intervade_command_box; INTERVADE_MAX_PIECES],
}

/// The pieces of a result as the C array and its count.
pub(crate) fn pieces_of(r: &SecondaryResult) -> (usize, [intervade_command_box; INTERVADE_MAX_PIECES]) {
    let mut pieces = [intervade_command_box::default(); INTERVADE_MAX_PIECES];
    let set = r.pieces.as_slice();
    for (p, b) in pieces.iter_mut().zip(set) {
        *p = (*b).into();
    }
    (set.len(), pieces)
}

impl From<PavingCounts> for intervade_paving_counts {
    fn from(p: PavingCounts) -> Self {
        Self {
            free: p.free,
            free_dropped: p.free_dropped,
            colliding: p.colliding,
            undecided: p.undecided,
            tested: p.tested,
        }
    }
}

impl From<&Decision> for intervade_decision {
    fn from(d: &Decision) -> Self {
        Self {
            command: d.command.into(),
            proved_free: d.proved_free,
            fallback_used: d.fallback.is_some(),
            fallback: fallback_code(d.fallback.unwrap_or(intervade_core::Fallback::MaxClearance)),
            preferred_free: d.preferred_free,
            has_paving: d.paving.is_some(),
            admissible: d.admissible.into(),
            tests: d.tests,
            free_boxes: d.free_boxes,
            paving: d.paving.map(Into::into).unwrap_or_default(),
        }
    }
}

impl From<&SecondaryResult> for intervade_secondary_result {
    fn from(r: &SecondaryResult) -> Self {
        let (piece_count, pieces) = pieces_of(r);
        Self {
            test: inclusion_code(r.test),
            has_collision_box: r.collision_box.is_some(),
            collision_box: r.collision_box.map(Into::into).unwrap_or_default(),
            piece_count,
            pieces,
        }
    }
}
