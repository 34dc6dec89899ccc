//! The report's Table 1 vectors, embedded (`data/table1.json`, a copy of the shared vectors).

use serde::{Deserialize, Serialize};

/// The vectors file, as shipped.
pub const TABLE1_JSON: &str = include_str!("../../data/table1.json");

/// The file: provenance, conventions, cases.
#[derive(Clone, Debug, Deserialize)]
pub struct Vectors {
    /// Where the table comes from.
    pub source: String,
    /// How sectors are written.
    pub convention: String,
    /// The cases, in the report's order.
    pub cases: Vec<Case>,
}

/// One row of Table 1.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// The secondary's apex (the primary is at the origin).
    pub secondary_origin: [f64; 3],
    /// The primary's sector.
    pub primary: SectorSpec,
    /// The secondary's sector.
    pub secondary: SectorSpec,
    /// `"1"`, `"[0,1]"` or `"0"`.
    pub result: String,
}

/// `[range_min, range_max] × [yaw_min_deg, yaw_max_deg]`, elevation 0.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SectorSpec {
    /// Ranges (m).
    pub range: [f64; 2],
    /// Yaws (degrees, world frame).
    pub yaw_deg: [f64; 2],
}

/// The embedded vectors (a parse failure is a build defect, caught by the tests).
pub fn vectors() -> Vectors {
    match serde_json::from_str(TABLE1_JSON) {
        Ok(v) => v,
        Err(e) => panic!("embedded data/table1.json is invalid: {e}"),
    }
}
