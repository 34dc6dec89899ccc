//! Structs read from JSON objects only.
//!
//! serde's derived `Deserialize` reads a struct from a map or from a sequence, the latter by
//! field order (`"preferred": [1.0, 0.5]` for `{"speed": 1.0, "yaw": 0.5}`), which
//! `#[serde(deny_unknown_fields)]` does not stop. The problem format names every field: a
//! struct marked with [`objects_only!`] derives its fields' reading as an inherent function
//! (`#[serde(remote = "Self")]`) and its `Deserialize` asks for a map, so that a sequence is
//! `invalid type: sequence, expected an object` at its path.

use core::fmt;
use core::marker::PhantomData;
use serde::de::value::MapAccessDeserializer;
use serde::de::{Deserializer, MapAccess, Visitor};

/// A struct with named fields, read by its derived (inherent) reader.
pub trait FromFields<'de>: Sized {
    /// What the file should hold there, for `expected ...` in errors.
    const EXPECTING: &'static str;
    /// The derived reader (`#[serde(remote = "Self")]`).
    fn from_fields<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error>;
}

struct ObjectVisitor<T>(PhantomData<T>);

impl<'de, T: FromFields<'de>> Visitor<'de> for ObjectVisitor<T> {
    type Value = T;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(T::EXPECTING)
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<T, A::Error> {
        T::from_fields(MapAccessDeserializer::new(map))
    }
}

/// Reads a `T` from a map only (any other JSON type is an `invalid type` error).
pub fn deserialize_object<'de, D: Deserializer<'de>, T: FromFields<'de>>(d: D) -> Result<T, D::Error> {
    d.deserialize_map(ObjectVisitor(PhantomData))
}

/// `Deserialize` from maps only, and `Serialize` as derived, for structs that derive both
/// with `#[serde(remote = "Self")]`: `objects_only!(Type: "an object (what it is)", ...)`.
macro_rules! objects_only {
    ($($t:ident: $expecting:literal),* $(,)?) => {$(
        impl<'de> $crate::input::FromFields<'de> for $t {
            const EXPECTING: &'static str = $expecting;
            fn from_fields<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                $t::deserialize(d)
            }
        }
        impl<'de> serde::Deserialize<'de> for $t {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                $crate::input::deserialize_object(d)
            }
        }
        impl serde::Serialize for $t {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                $t::serialize(self, s)
            }
        }
    )*};
}
pub(crate) use objects_only;
