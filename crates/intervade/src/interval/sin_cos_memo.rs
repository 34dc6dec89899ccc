//! Interval sines and cosines remembered across calls: a bisection asks for the same
//! intervals, and intervals sharing an end, again and again.

use super::Interval;
use crate::real::{bits_key, sincos, Real};

/// The last interval asked for and its result, and the last two ends and their `sincos`.
/// Every value is that of [`Interval::sin_cos`] bit for bit: keys compare by bits (so `-0`
/// and `0` stay apart) and the ends are `sincos` of the same number.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SinCosMemo {
    last: Option<(Interval, (Interval, Interval))>,
    /// Newest first; keyed by bit pattern.
    ends: [Option<(u64, (Real, Real))>; 2],
}

impl SinCosMemo {
    /// Nothing remembered.
    pub(crate) const fn new() -> Self {
        Self { last: None, ends: [None; 2] }
    }

    /// `x.sin_cos()`.
    pub(crate) fn sin_cos(&mut self, x: Interval) -> (Interval, Interval) {
        if let Some((i, r)) = self.last {
            if i.lo.to_bits() == x.lo.to_bits() && i.hi.to_bits() == x.hi.to_bits() {
                return r;
            }
        }
        let ends = &mut self.ends;
        let r = x.sin_cos_with(|t| {
            let key = bits_key(t);
            if let Some((_, v)) = ends.iter().flatten().find(|e| e.0 == key) {
                return *v;
            }
            let v = sincos(t);
            *ends = [Some((key, v)), ends[0]];
            v
        });
        self.last = Some((x, r));
        r
    }
}

#[cfg(test)]
mod tests {
    use super::SinCosMemo;
    use crate::interval::Interval;

    /// Remembered or not, the values are `Interval::sin_cos`'s, bit for bit: a bisection's
    /// boxes (sharing ends), a repeat, a point, and `-0` after `0`.
    #[test]
    fn gives_the_values_of_sin_cos() {
        let mut memo = SinCosMemo::new();
        let (lo, mut hi) = (-0.25, 0.25);
        let mut asked = [Interval::new_unchecked(0.0, 1.0), Interval::new_unchecked(-0.0, 1.0), Interval::point(-0.0)];
        for _ in 0..12 {
            hi = Interval::new_unchecked(lo, hi).mid();
            for x in
                [Interval::new_unchecked(lo, hi), Interval::new_unchecked(hi, 3.5), Interval::new_unchecked(lo, hi)]
                    .into_iter()
                    .chain(asked)
            {
                let (s, c) = memo.sin_cos(x);
                let (s0, c0) = x.sin_cos();
                for (a, b) in [(s.lo, s0.lo), (s.hi, s0.hi), (c.lo, c0.lo), (c.hi, c0.hi)] {
                    assert_eq!(a.to_bits(), b.to_bits(), "{x:?}");
                }
            }
            asked.rotate_left(1);
        }
    }
}
