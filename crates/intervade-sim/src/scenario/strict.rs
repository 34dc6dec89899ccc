//! Tables only. serde's derived `Deserialize` of a struct also accepts a sequence, read by
//! field order: `noise = [0.1, 0.0, 1]` would fill `[config.noise]`, `agent = [["random",
//! ...]]` an `[[agent]]`. These read a struct from a table (a map: TOML table, JSON object,
//! Python dict) and refuse anything else, so such a file is rejected instead.

use core::fmt;
use core::marker::PhantomData;
use serde::de::value::MapAccessDeserializer;
use serde::de::{Deserialize, Deserializer, MapAccess, Visitor};

struct TableVisitor<T>(PhantomData<T>);

impl<'de, T: Deserialize<'de>> Visitor<'de> for TableVisitor<T> {
    type Value = T;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a table of named fields (not an array)")
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<T, A::Error> {
        T::deserialize(MapAccessDeserializer::new(map))
    }
}

/// A struct from a table only.
pub(crate) fn table<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<T, D::Error> {
    d.deserialize_map(TableVisitor(PhantomData))
}

/// `Some` struct from a table only (with `#[serde(default)]`: `None` when left out).
pub(crate) fn optional_table<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<Option<T>, D::Error> {
    table(d).map(Some)
}

/// One struct read from a table only.
struct Table<T>(T);

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Table<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        table(d).map(Table)
    }
}

/// An array of structs, each from a table only (`[[agent]]`).
pub(crate) fn tables<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<Vec<T>, D::Error> {
    Vec::<Table<T>>::deserialize(d).map(|v| v.into_iter().map(|t| t.0).collect())
}

/// `Some` array of structs, each from a table only.
pub(crate) fn optional_tables<'de, D: Deserializer<'de>, T: Deserialize<'de>>(
    d: D,
) -> Result<Option<Vec<T>>, D::Error> {
    tables(d).map(Some)
}
