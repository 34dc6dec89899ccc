//! The seed report's Table 1 (`tests/data/table1.json`, a copy of the shared vectors): the
//! geometric inclusion test must give each case's result, `1`, `[0,1]` or `0`.
//!
//! Convention of the data: primary at the origin, sectors `[range] × [yaw in degrees]`,
//! elevation 0, both sectors' angles in the world frame.

// Also built by `intervade-f32`: the crate under test is then the `f32` one.
#[cfg(feature = "f32")]
extern crate intervade_f32 as intervade;

use intervade::inclusion::test_sector_sector;
use intervade::real::{Real, PI};
use intervade::{Interval, Sector, Vec3};
use serde_json::Value;

const TABLE1: &str = include_str!("data/table1.json");

/// A JSON number in the core's precision.
#[allow(clippy::unnecessary_cast)]
fn number(v: &Value) -> Real {
    v.as_f64().expect("numeric value") as Real
}

/// `[lo, hi]` from a JSON pair, times `scale`.
fn interval(pair: &Value, scale: Real) -> Interval {
    let bound = |i: usize| number(&pair[i]) * scale;
    Interval::new(bound(0), bound(1)).expect("valid interval")
}

/// The sector at `origin` described by a `{ "range": [..], "yaw_deg": [..] }` object.
fn sector(origin: Vec3, spec: &Value) -> Sector {
    let range = interval(&spec["range"], 1.0);
    let yaw = interval(&spec["yaw_deg"], PI / 180.0);
    Sector::new(origin, range, yaw, Interval::point(0.0)).expect("valid sector")
}

fn point(triple: &Value) -> Vec3 {
    Vec3::new(number(&triple[0]), number(&triple[1]), number(&triple[2]))
}

#[test]
fn table1_results_match_the_report() {
    let table: Value = serde_json::from_str(TABLE1).expect("table1.json parses");
    let cases = table["cases"].as_array().expect("cases array");
    let expected: Vec<&str> = cases.iter().map(|c| c["result"].as_str().expect("result string")).collect();
    assert_eq!(expected, ["1", "[0,1]", "0"], "Table 1: no overlap, partial, complete");
    for (i, (case, expected)) in cases.iter().zip(expected).enumerate() {
        let primary = sector(Vec3::ZERO, &case["primary"]);
        let secondary = sector(point(&case["secondary_origin"]), &case["secondary"]);
        let got = test_sector_sector(&primary, &secondary).expect("coplanar case");
        assert_eq!(got.as_str(), expected, "case {} ({:?} vs {:?})", i + 1, primary, secondary);
    }
}
