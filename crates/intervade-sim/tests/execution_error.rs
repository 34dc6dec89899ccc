//! The declared execution error in simulation (`docs/guarantee.md`, "Execution error"): agents
//! that declare the error the simulator applies to them keep their proofs (no guarantee
//! violation); agents whose actual error exceeds their declared one (the negative control)
//! do not, and the accounting counts it.

mod common;

use intervade_sim::{Metrics, Scenario};

/// Antipodal circle of 20 agents, 100 steps: a crowded centre. `declared` and `actual` are
/// the TOML tables `[config.interval.execution]` and `[config.actual_execution]`.
fn run(declared: &str, actual: &str) -> Metrics {
    let text = format!(
        r#"
name = "circle-execution"
[config]
horizon = 0.5
seed = 11
[config.interval.execution]
{declared}
[config.actual_execution]
{actual}
{circle}
"#,
        circle = common::planar_circle(20, 6.0)
    );
    let s = Scenario::parse("circle-execution", &text).unwrap_or_else(|e| panic!("{e}"));
    let mut sim = s.simulation().unwrap();
    sim.run(100).unwrap()
}

#[test]
fn actual_within_declared_violates_nothing() {
    let m = run("speed = 0.6\nheading = 0.4", "speed = 0.6\nheading = 0.4");
    assert_eq!(m.guarantee_violations, 0, "{m:#?}");
    let ratio = m.min_separation_ratio.expect("agents came within range");
    assert!(ratio < 3.0, "agents never interacted: {m:#?}");
}

#[test]
fn actual_beyond_declared_violates() {
    let m = run("", "speed = 1.0\nheading = 0.8");
    assert!(m.guarantee_violations > 0, "the negative control found no violation: {m:#?}");
}
