//! The paving drops a box whose every command is proved to collide
//! (`inclusion::certain_collision`) without testing it, so a collision set filling `U`
//! costs it a test or two, not its budget. Python twin:
//! `python/tests/test_decide.py::test_paving_drops_boxes_proved_colliding_without_testing_them`.

use intervade::{decide, Agent, AgentState, Command, Config, Limits, Method, Secondary, Vec3, Workspace};

/// A pillar 1.5 m ahead that every admissible command runs into within 2 s (the slowest
/// goes 1 m, the pillar's surface is 0.7 m away, and the widest heading passes 0.28 m from
/// its centre, against a contact distance of 0.8 m).
#[test]
fn a_pillar_every_command_runs_into_costs_the_paving_no_budget() {
    let limits = Limits::new(0.0, 2.0, 4.0, 1.5, 0.0, 0.0).unwrap();
    let robot = Agent::new(AgentState::new(Vec3::ZERO, 1.0, 0.0, 0.0).unwrap(), limits, 0.5).unwrap();
    let pillar = [Secondary::sphere(Vec3::new(1.5, 0.0, 0.0), 0.3).unwrap()];
    let config = Config { horizon: 2.0, method: Method::paving(), ..Config::default() };
    let mut ws = Workspace::<1, 257>::new();
    let d = decide(&robot, &Command::new(1.0, 0.0, 0.0), &pillar, &config, ws.buffers()).unwrap();
    let counts = d.paving.unwrap();
    assert!(!d.proved_free && d.fallback.is_some(), "{d:?}");
    assert_eq!((counts.free, counts.undecided), (0, 0), "{counts:?}");
    assert!(counts.colliding >= 1 && counts.tested <= 4, "{counts:?}");
}
