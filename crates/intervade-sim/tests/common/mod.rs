//! A small valid scenario and its parsing, shared by the tests of bad input.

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
#[allow(dead_code)] // not every test file loads one
pub fn ok(text: &str) -> Scenario {
    Scenario::parse("scenarios/foo.toml", text).unwrap_or_else(|e| panic!("must load: {e}"))
}
