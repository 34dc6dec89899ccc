//! The three-valued result of an inclusion test (docs/design.md §3).

/// `1` (proved: no collision), `0` (collision certain), `[0,1]` (undecided).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Inclusion {
    /// `1`: no command of the box can collide (a proof under the model).
    Free,
    /// `[0,1]`: neither proved free nor proved colliding.
    Undecided,
    /// `0`: complete overlap (geometric) or every command of the box collides (interval).
    Colliding,
}

impl Inclusion {
    /// The report's notation: `"1"`, `"[0,1]"` or `"0"`.
    pub const fn as_str(self) -> &'static str {
        match self {
            Inclusion::Free => "1",
            Inclusion::Undecided => "[0,1]",
            Inclusion::Colliding => "0",
        }
    }

    /// Whether this is the proof `1`.
    #[inline]
    pub const fn is_free(self) -> bool {
        matches!(self, Inclusion::Free)
    }

    /// Conjunction over several secondaries: free only if all are free, colliding if any is.
    #[inline]
    pub fn and(self, other: Inclusion) -> Inclusion {
        match (self, other) {
            (Inclusion::Colliding, _) | (_, Inclusion::Colliding) => Inclusion::Colliding,
            (Inclusion::Free, Inclusion::Free) => Inclusion::Free,
            _ => Inclusion::Undecided,
        }
    }
}

impl core::fmt::Display for Inclusion {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}
