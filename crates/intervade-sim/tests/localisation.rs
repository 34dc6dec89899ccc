//! Localisation in simulation (`docs/guarantee.md`, "Localisation"): 40 robots swap on a
//! circle with ±5 cm of position noise under passive safety. Measured afresh each step, pairs
//! that a proof kept just apart see their boxes overlap again and wait, and the crowd jams;
//! with each measurement intersected with the prediction, everyone gets home, and nothing is
//! violated, also when the robots execute their commands with the error they declare.
//! Twin: python/tests/test_localisation.py.

mod common;

use intervade_sim::{Metrics, Scenario};

/// Passive safety: the stop continuation over a horizon that holds the stop.
const STOP: &str = "horizon = 1.5\n[config.interval]\ncontinuation = \"stop\"\nfallback = \"brake\"";

/// The swap with `[config]` lines `config` (then its tables), `[config.noise]` lines
/// `noise` and `[config.interval.execution]` and `[config.actual_execution]` lines
/// `execution`, run for at most `steps`.
fn run(config: &str, noise: &str, execution: &str, steps: usize) -> Metrics {
    let text = format!(
        r#"
name = "jam"
[config]
dt = 0.125
seed = 1
goal_tolerance = 0.5
{config}
[config.interval.execution]
{execution}
[config.actual_execution]
{execution}
[config.noise]
position = 0.05
{noise}
{circle}
"#,
        circle = common::planar_circle(40, 12.0)
    );
    let s = Scenario::parse("jam", &text).unwrap_or_else(|e| panic!("{e}"));
    s.simulation().unwrap().run(steps).unwrap()
}

#[test]
fn contracted_localisation_gets_a_noisy_crowd_home_that_measurement_alone_jams() {
    let contracted = run(STOP, "", "", 400);
    assert_eq!((contracted.collisions, contracted.guarantee_violations), (0, 0), "{contracted:#?}");
    assert_eq!(contracted.reached, 40, "{contracted:#?}");
    let measured = run(STOP, r#"localisation = "measured""#, "", 100);
    assert_eq!(measured.guarantee_violations, 0, "{measured:#?}");
    // Over its first 100 steps alone, waiting costs the measured crowd many times more.
    assert!(
        measured.empty_free_set_steps > 20 * contracted.empty_free_set_steps.max(1),
        "measured {}, contracted {}",
        measured.empty_free_set_steps,
        contracted.empty_free_set_steps
    );
}

#[test]
fn contracted_localisation_keeps_every_proof_under_the_declared_execution_error() {
    // Under the default continuation (hold, 0.5 s): under stop, an error this large leaves
    // the crowd little to prove.
    let m = run("horizon = 0.5", "", "speed = 0.3\nheading = 0.2", 300);
    assert_eq!(m.guarantee_violations, 0, "{m:#?}");
    assert!(m.reached >= 20 && m.min_separation_ratio.expect("they met") < 1.5, "{m:#?}");
}
