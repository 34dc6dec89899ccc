//! A number known exactly or up to a bound: `1.5` or `[1.4, 1.6]` (sensing uncertainty).

use core::fmt;
use intervade::{IBox3, Interval};
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::{Deserialize, Serialize, Serializer};

/// A finite number or a non-empty interval `[lo, hi]` of finite numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scalar {
    /// Known exactly.
    Exact(f64),
    /// Known to lie in `[lo, hi]`.
    Range(f64, f64),
}

impl Scalar {
    /// The interval it stands for (`[x, x]` for an exact value).
    pub fn interval(self) -> Interval {
        match self {
            Scalar::Exact(x) => Interval::point(x),
            Scalar::Range(lo, hi) => Interval::new_unchecked(lo, hi),
        }
    }

    /// The value if exact.
    pub fn exact(self) -> Option<f64> {
        match self {
            Scalar::Exact(x) => Some(x),
            Scalar::Range(..) => None,
        }
    }

    /// The same scalar multiplied by `k > 0` (degrees to radians).
    pub fn scaled(self, k: f64) -> Self {
        match self {
            Scalar::Exact(x) => Scalar::Exact(x * k),
            Scalar::Range(lo, hi) => Scalar::Range(lo * k, hi * k),
        }
    }
}

impl<'de> Deserialize<'de> for Scalar {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ScalarVisitor)
    }
}

impl Serialize for Scalar {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match *self {
            Scalar::Exact(x) => s.serialize_f64(x),
            Scalar::Range(lo, hi) => [lo, hi].serialize(s),
        }
    }
}

struct ScalarVisitor;

impl<'de> Visitor<'de> for ScalarVisitor {
    type Value = Scalar;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number or an interval [lo, hi] of two numbers with lo <= hi")
    }

    fn visit_f64<E: de::Error>(self, x: f64) -> Result<Scalar, E> {
        if x.is_finite() {
            Ok(Scalar::Exact(x))
        } else {
            Err(E::custom("must be finite"))
        }
    }

    fn visit_i64<E: de::Error>(self, x: i64) -> Result<Scalar, E> {
        Ok(Scalar::Exact(x as f64))
    }

    fn visit_u64<E: de::Error>(self, x: u64) -> Result<Scalar, E> {
        Ok(Scalar::Exact(x as f64))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Scalar, A::Error> {
        let lo: f64 = seq.next_element()?.ok_or_else(|| de::Error::invalid_length(0, &self))?;
        let hi: f64 = seq.next_element()?.ok_or_else(|| de::Error::invalid_length(1, &self))?;
        if seq.next_element::<de::IgnoredAny>()?.is_some() {
            return Err(de::Error::invalid_length(3, &self));
        }
        if !(lo.is_finite() && hi.is_finite()) {
            return Err(de::Error::custom("interval bounds must be finite"));
        }
        if lo > hi {
            return Err(de::Error::custom(format!("interval [{lo}, {hi}] is empty (lo > hi)")));
        }
        Ok(Scalar::Range(lo, hi))
    }
}

/// A point or a box: `[x, y, z]`, each coordinate a [`Scalar`].
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize)]
pub struct Vec3Input(pub [Scalar; 3]);

impl Vec3Input {
    /// The box it stands for.
    pub fn ibox(&self) -> IBox3 {
        IBox3::new(self.0[0].interval(), self.0[1].interval(), self.0[2].interval())
    }

    /// The point if every coordinate is exact.
    pub fn point(&self) -> Option<intervade::Vec3> {
        Some(intervade::Vec3::new(self.0[0].exact()?, self.0[1].exact()?, self.0[2].exact()?))
    }
}
