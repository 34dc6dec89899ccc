//! The secondaries a paving box still has to be tested against.
//!
//! A box inside a parent proved free of secondary `j` is free of `j` (every command of the
//! box is a command of the parent), so each box carries the secondaries its parent's test
//! left undecided and is tested against those only. One bit per secondary below
//! [`Active::SHARED`]; the secondaries from it on share the last bit, which is cleared only
//! when every one of them was proved free: a superset of the undecided ones, never fewer.

/// A set of secondaries, by index.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(transparent)]
pub struct Active(u64);

impl Active {
    /// No secondary.
    pub const NONE: Active = Active(0);
    /// Index of the bit every secondary from this one on shares.
    pub const SHARED: usize = 63;

    fn bit(j: usize) -> u64 {
        1 << j.min(Self::SHARED)
    }

    /// Whether secondary `j` is in the set (for `j >= SHARED`: whether any of them may be).
    pub fn contains(self, j: usize) -> bool {
        self.0 & Self::bit(j) != 0
    }

    /// Adds secondary `j`.
    pub fn insert(&mut self, j: usize) {
        self.0 |= Self::bit(j);
    }

    /// Whether the set is empty.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }
}

#[cfg(test)]
mod tests {
    use super::Active;

    /// Secondaries from `SHARED` on share one bit: each reads as present once one is.
    #[test]
    fn the_last_bit_is_shared() {
        let mut a = Active::NONE;
        assert!(a.is_empty() && !a.contains(0) && !a.contains(1000));
        a.insert(5);
        assert!(a.contains(5) && !a.contains(4) && !a.contains(63));
        a.insert(70);
        assert!(a.contains(63) && a.contains(64) && a.contains(usize::MAX) && !a.contains(62));
    }
}
