//! Sines and cosines of candidate angles, remembered: the candidates of a decision lie on a
//! lattice, so a few yaws and pitches recur across many of them.

use crate::model::Vec3;
use crate::real::{bits_key, cos, sin, Real};
use core::cell::Cell;

/// Entries of the memo, direct-mapped by a hash of the angle's bits.
const SLOTS: usize = 16;

/// `(bits of the angle, sin, cos)` per slot; an empty slot holds a NaN's pattern and NaNs,
/// which is what `sin` and `cos` of that NaN are.
pub(crate) struct AngleMemo {
    slots: [Cell<(u64, Real, Real)>; SLOTS],
}

impl AngleMemo {
    /// Nothing remembered.
    pub(crate) fn new() -> Self {
        Self { slots: core::array::from_fn(|_| Cell::new((u64::MAX, Real::NAN, Real::NAN))) }
    }

    /// `Vec3::direction(yaw, pitch)`, bit for bit: the same `sin` and `cos`, the same products.
    pub(crate) fn direction(&self, yaw: Real, pitch: Real) -> Vec3 {
        let (sy, cy) = self.sin_cos(yaw);
        let (sp, cp) = self.sin_cos(pitch);
        Vec3::new(cp * cy, cp * sy, sp)
    }

    fn sin_cos(&self, x: Real) -> (Real, Real) {
        let key = bits_key(x);
        // Fibonacci hashing: the top bits of the product mix every bit of the key.
        let slot = &self.slots[(key.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 60) as usize];
        let (k, s, c) = slot.get();
        if k == key {
            return (s, c);
        }
        let (s, c) = (sin(x), cos(x));
        slot.set((key, s, c));
        (s, c)
    }
}
