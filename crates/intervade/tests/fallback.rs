//! The `MaxClearance` fallback, when nothing is proved free (`decide/fallback.rs`): it does
//! not run into a static obstacle to keep more room from a mover's worst case, and a robot
//! already in contact turns as the strategy wants instead of braking on its heading for
//! good (the `obstacles` scenario's robot that stayed stuck against a box for 650 steps).
//! Python twins: `test_fallback_keeps_off_the_wall_behind_a_mover` and
//! `test_fallback_in_contact_turns_toward_the_preferred_heading` in `test_decide.py`.

use intervade::{decide, Agent, AgentState, Command, Config, Fallback, Limits, Secondary, Vec3, Workspace};

const DT: f64 = 0.125;

/// A planar unicycle: speeds 0 to 2 m/s, 2 m/s², 2 rad/s.
fn unicycle(speed: f64) -> Agent {
    let limits = Limits::new(0.0, 2.0, 2.0, 2.0, 0.0, 0.0).unwrap();
    Agent::new(AgentState::new(Vec3::ZERO, speed, 0.0, 0.0).unwrap(), limits, 0.5).unwrap()
}

/// Least distance over `[0, horizon]` of the straight path under `c` to `centre`.
fn least_distance(c: &Command, centre: Vec3, horizon: f64) -> f64 {
    intervade::model::min_distance_linear(Vec3::ZERO - centre, c.velocity(), horizon)
}

#[test]
fn fallback_keeps_off_the_wall_behind_a_mover() {
    // A pillar 0.2 m ahead, a random mover 0.3 m behind at full speed toward the robot:
    // braking is not provable (the mover may close in), nor is anything faster than 0.4 m/s
    // (the pillar). The mover's worst case leaves more room to the fastest commands.
    let wall = Vec3::new(1.2, 0.0, 0.0);
    let mover = AgentState::new(Vec3::new(-1.3, 0.0, 0.0), 2.0, 0.0, 0.0).unwrap();
    let limits = Limits::new(0.0, 2.0, 2.0, 2.0, 0.0, 0.0).unwrap();
    let secondaries = [Secondary::sphere(wall, 0.5).unwrap(), Secondary::random(mover, limits, DT, 0.5).unwrap()];
    let config = Config { horizon: 4.0 * DT, ..Config::default() };
    let mut ws = Workspace::<2, 0>::new();
    let robot = unicycle(0.25);
    let d = decide(&robot, &Command::new(2.0, 0.0, 0.0), &secondaries, &config, ws.buffers()).unwrap();
    assert!(!d.proved_free && d.fallback == Some(Fallback::MaxClearance), "{d:?}");
    // Some admissible command keeps off the pillar, so the fallback's does.
    assert!(least_distance(&Command::new(0.0, 0.0, 0.0), wall, config.horizon) >= 1.0);
    assert!(least_distance(&d.command, wall, config.horizon) >= 1.0, "{d:?}");
}

#[test]
fn fallback_in_contact_turns_toward_the_preferred_heading() {
    // Stopped, already within contact distance of a pillar ahead: every command keeps the
    // present distance at best, and none is provable. The preferred heading is to the left.
    let pillar = [Secondary::sphere(Vec3::new(0.9, 0.0, 0.0), 0.5).unwrap()];
    let config = Config { horizon: 4.0 * DT, ..Config::default() };
    let mut ws = Workspace::<1, 0>::new();
    let robot = unicycle(0.0);
    let preferred = Command::new(2.0, 2.5, 0.0);
    let d = decide(&robot, &preferred, &pillar, &config, ws.buffers()).unwrap();
    assert!(!d.proved_free && d.fallback == Some(Fallback::MaxClearance), "{d:?}");
    // It stays put (moving on would close in) and turns as far left as one step allows.
    assert_eq!(d.command.speed, 0.0, "{d:?}");
    assert_eq!(d.command.yaw, d.admissible.yaw.hi, "{d:?}");
}
