//! Scenario texts shared by the tests: a small valid scenario and its parsing (the tests of
//! bad input), and the crowded antipodal circle of planar unicycles.
// Each test file uses part of it.
#![allow(dead_code)]

use intervade_sim::{Scenario, ScenarioError};

/// Four holonomic agents on a circle.
pub const BASE: &str = r#"
name = "tiny"
steps = 20
[config]
dt = 0.125
[agents]
radius = 0.5
speed_max = 2.0
holonomic = true
[layout]
kind = "circle"
count = 4
radius = 5.0
"#;

/// The error of a scenario that must be rejected.
pub fn parse(text: &str) -> ScenarioError {
    Scenario::parse("scenarios/foo.toml", text).expect_err("the scenario must be rejected")
}

/// A scenario that must load.
pub fn ok(text: &str) -> Scenario {
    Scenario::parse("scenarios/foo.toml", text).unwrap_or_else(|e| panic!("must load: {e}"))
}

/// `[agents]` and `[layout]` of an antipodal circle of `count` planar unicycles (radius 0.5 m,
/// 2 m/s, 2 m/s², 2 rad/s) on a circle of `radius` m.
pub fn planar_circle(count: usize, radius: f64) -> String {
    format!(
        "[agents]\nradius = 0.5\nspeed_max = 2.0\naccel_max = 2.0\nyaw_rate_max = 2.0\nplanar = true\n\
         [layout]\nkind = \"circle\"\ncount = {count}\nradius = {radius:?}\n"
    )
}
