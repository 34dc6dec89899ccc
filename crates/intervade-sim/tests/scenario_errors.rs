//! Scenario validation: errors name the file, the field and the reason.

use intervade_sim::Scenario;

mod common;
use common::{parse, BASE};

#[test]
fn the_base_scenario_is_valid() {
    let s = Scenario::parse("scenarios/foo.toml", BASE).expect("valid");
    assert_eq!(s.agents.len(), 4);
    assert_eq!(s.name, "tiny");
}

#[test]
fn negative_radius_names_file_and_field() {
    let e = parse(&BASE.replace("radius = 0.5", "radius = -1.0"));
    assert_eq!(e.to_string(), "scenarios/foo.toml: agents.radius: must be non-negative");
}

#[test]
fn nan_is_rejected_with_its_field() {
    let e = parse(&BASE.replace("speed_max = 2.0", "speed_max = nan"));
    assert_eq!((e.file.as_str(), e.field.as_str()), ("scenarios/foo.toml", "agents.speed_max"));
    assert!(e.reason.contains("finite"), "{e}");
    let e = parse(&BASE.replace("dt = 0.125", "dt = nan"));
    assert_eq!(e.field, "config.dt", "{e}");
}

#[test]
fn unknown_field_is_named() {
    let e = parse(&BASE.replace("speed_max = 2.0", "speed_max = 2.0\nturbo = true"));
    assert_eq!(e.field, "agents.turbo", "{e}");
    assert!(e.reason.contains("unknown field"), "{e}");
    let e = parse(&BASE.replace("[config]", "[config]\nhorizn = 0.5"));
    assert_eq!(e.field, "config.horizn", "{e}");
}

#[test]
fn unknown_method_is_named() {
    let e = parse(&BASE.replace("dt = 0.125", "dt = 0.125\nmethod = \"telepathy\""));
    assert_eq!(e.field, "config.method", "{e}");
    assert!(e.reason.contains("telepathy"), "{e}");
    assert!(e.to_string().starts_with("scenarios/foo.toml: config.method: "), "{e}");
}

#[test]
fn unknown_layout_and_unused_parameter_are_named() {
    let e = parse(&BASE.replace("kind = \"circle\"", "kind = \"spiral\""));
    assert_eq!(e.field, "layout.kind", "{e}");
    let e = parse(&BASE.replace("count = 4", "count = 4\ndensity = 0.1"));
    assert_eq!(e.field, "layout.density", "{e}");
}

#[test]
fn listed_agent_errors_name_the_entry() {
    let text = format!("{BASE}\n[[agent]]\nkind = \"cooperative\"\nposition = [20.0, 0.0, 0.0]\ngoal = [30.0, 0.0, 0.0]\n[[agent]]\nkind = \"cooperative\"\nposition = [40.0, 0.0, 0.0]\nradius = -2.0\ngoal = [50.0, 0.0, 0.0]\n");
    let e = parse(&text);
    assert_eq!(e.field, "agent[1].radius", "{e}");
}

#[test]
fn holonomic_with_rate_limits_is_contradictory() {
    let e = parse(&BASE.replace("holonomic = true", "holonomic = true\nyaw_rate_max = 1.0"));
    assert_eq!(e.field, "agents.yaw_rate_max", "{e}");
}

#[test]
fn a_missing_file_is_reported_with_the_standard_names() {
    let e = Scenario::load("no/such/file.toml").expect_err("missing");
    assert_eq!(e.file, "no/such/file.toml");
    assert!(e.reason.contains("sphere"), "{e}");
}

#[test]
fn every_standard_scenario_loads() {
    for name in Scenario::BUILTIN {
        let s = Scenario::load(name).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(&s.name, name);
        assert!(!s.agents.is_empty());
    }
}
