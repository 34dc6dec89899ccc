//! What a decision returns: plain data, serialisable (docs/design.md §5).

use super::{Fallback, PavingCounts};
use crate::collision::Pieces;
use crate::interval::Inclusion;
use crate::model::{Command, CommandBox};

/// The outcome for one secondary.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SecondaryResult {
    /// Inclusion test of the whole admissible box `U` against this secondary (of the
    /// preferred command when the decision took the fast path).
    pub test: Inclusion,
    /// Collision box `J_j` (seed, bisect): commands outside it are free of this secondary
    /// (proved for bisect; claimed by the seed's algorithm). `None`: all of `U` is. On the
    /// fast path no free set is computed and this is all of `U`. The hull of `pieces`.
    pub collision_box: Option<CommandBox>,
    /// The collision set as up to `MAX_PIECES` boxes inside `collision_box` (bisect splits
    /// a large hull, `collision::pieces`): commands in none of them are free of this
    /// secondary, a superset of the commands outside `collision_box`. Seed and the fast
    /// path: the one box `collision_box`; paving: none.
    pub pieces: Pieces,
}

impl SecondaryResult {
    /// The result of a collision set given as pieces (its hull is the collision box).
    pub fn of_pieces(test: Inclusion, pieces: Pieces) -> Self {
        Self { test, collision_box: pieces.hull(), pieces }
    }
}

impl Default for SecondaryResult {
    fn default() -> Self {
        Self { test: Inclusion::Undecided, collision_box: None, pieces: Pieces::EMPTY }
    }
}

/// The chosen command and how it was chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Decision {
    /// The command to apply for the next step.
    pub command: Command,
    /// Whether `command` lies in the method's free set (a proof for bisect and paving).
    pub proved_free: bool,
    /// Set when no command was free and the fallback chose.
    pub fallback: Option<Fallback>,
    /// The admissible box `U`.
    pub admissible: CommandBox,
    /// Inclusion tests run (one command box against one secondary each).
    pub tests: usize,
    /// Proved-free boxes written by the paving (0 for other methods).
    pub free_boxes: usize,
    /// Paving counts, for the paving method.
    pub paving: Option<PavingCounts>,
    /// Whether the preferred command was proved free outright (the fast path).
    pub preferred_free: bool,
}
