//! Bad input gets an error naming the field and the reason, never a panic or a silently
//! wrong answer. Twin: python/tests/test_swarm.py (errors).

use intervade::secondary::{Obstacle as Shape, SensedState};
use intervade::{AgentState, IBox3, Interval, Vec3};
use intervade_swarm::{holonomic, Measured, MoverMotion, Robot, Surroundings, Swarm, SwarmConfig, Target, TimedPoint};

fn at(x: f64) -> Measured {
    Measured::exact(0.0, &AgentState { position: Vec3::new(x, 0.0, 0.0), speed: 0.0, yaw: 0.0, pitch: 0.0 })
}

fn field_of<T: core::fmt::Debug>(r: Result<T, intervade_swarm::SwarmError>) -> String {
    let e = r.expect_err("must be refused");
    assert!(!e.reason.is_empty());
    e.field
}

#[test]
fn settings_are_checked() {
    let bad = |c: SwarmConfig| field_of(Swarm::new(c));
    assert_eq!(bad(SwarmConfig { dt: f64::NAN, ..SwarmConfig::default() }), "config.dt");
    assert_eq!(bad(SwarmConfig { horizon: 0.01, ..SwarmConfig::default() }), "config.horizon");
    assert_eq!(bad(SwarmConfig { max_rounds: 0, ..SwarmConfig::default() }), "config.max_rounds");
    let mut c = SwarmConfig::default();
    c.interval.buffer = -1.0;
    assert_eq!(bad(c), "config.interval.buffer");
    let mut c = SwarmConfig::default();
    c.interval.grid = 0;
    assert_eq!(bad(c), "config.interval.grid");
    let unknown = serde_json::from_str::<SwarmConfig>(r#"{"dt": 0.1, "horizn": 0.2}"#).unwrap_err();
    assert!(unknown.to_string().contains("horizn"), "{unknown}");
}

#[test]
fn agents_movers_and_obstacles_are_checked() {
    let mut s = Swarm::new(SwarmConfig::default()).unwrap();
    let l = holonomic(1.0, 0.125);
    let goal = Target::Goal(Vec3::new(1.0, 0.0, 0.0));
    assert_eq!(field_of(s.add_agent(-0.5, l, at(0.0), goal)), "agents[0].radius");
    assert_eq!(field_of(s.add_agent(0.5, l, at(f64::NAN), goal)), "agents[0].state.sensed.position.x");
    assert_eq!(
        field_of(s.add_agent(0.5, l, at(0.0), Target::Goal(Vec3::new(f64::INFINITY, 0.0, 0.0)))),
        "agents[0].goal"
    );
    let a = s.add_agent(0.5, l, at(0.0), goal).unwrap();
    let empty = MoverMotion::Waypoints { points: Vec::new(), tolerance: 0.0 };
    assert_eq!(field_of(s.add_mover(0.1, empty)), "agents[1].waypoints");
    let backwards = vec![TimedPoint { t: 1.0, position: Vec3::ZERO }, TimedPoint { t: 0.5, position: Vec3::ZERO }];
    assert_eq!(
        field_of(s.add_mover(0.1, MoverMotion::Waypoints { points: backwards, tolerance: 0.0 })),
        "agents[1].waypoints[1].t"
    );
    let inverted = IBox3::new(Interval::new_unchecked(1.0, 0.0), Interval::point(0.0), Interval::point(0.0));
    let cv = MoverMotion::ConstantVelocity { time: 0.0, position: inverted, velocity: IBox3::ZERO };
    assert_eq!(field_of(s.add_mover(0.1, cv)), "agents[1].position.x");
    assert!(field_of(s.add_obstacle(Shape::Point(Vec3::new(0.0, f64::NAN, 0.0)), 1.0)).starts_with("agents[1]"));
    let o = s.add_obstacle(Shape::Point(Vec3::new(5.0, 0.0, 0.0)), 1.0).unwrap();
    assert_eq!(field_of(s.set_state(o, at(0.0))), format!("agents[{o}]"));
    assert_eq!(field_of(s.set_state(99, at(0.0))), "agents[99]");
    s.remove(a).unwrap();
    assert_eq!(field_of(s.set_state(a, at(0.0))), "agents[0]");
    assert_eq!(field_of(s.remove(a)), "agents[0]");
    assert_eq!(field_of(s.decide(f64::NAN)), "now");
}

#[test]
fn an_own_state_too_uncertain_to_command_is_refused() {
    let r = Robot::new(
        0,
        0.5,
        intervade::Limits { accel_max: 1.0, ..holonomic(1.0, 0.125) },
        Target::Goal(Vec3::ZERO),
        SwarmConfig::default(),
    )
    .unwrap();
    let mut own = at(3.0);
    // Wider than the 2·accel_max·dt = 0.25 m/s one step can span: no command is admissible from every speed.
    own.state = SensedState { speed: Interval::new_unchecked(0.0, 0.5), ..own.state };
    let e = r.decide(&own, &Surroundings::default(), 0.0).unwrap_err();
    assert_eq!(e.field, "state.speed");
    // Within it, the decision narrows the admissible box instead.
    own.state.speed = Interval::new_unchecked(0.2, 0.3);
    let (d, _) = r.decide(&own, &Surroundings::default(), 0.0).unwrap();
    assert!(d.command.speed >= 0.3 - 0.125 && d.command.speed <= 0.2 + 0.125, "{d:?}");
}

#[test]
fn a_stale_own_state_of_a_holonomic_robot_still_decides() {
    // One step of a holonomic robot reaches every speed and heading: an aged own state needs
    // no narrowing of its admissible box.
    let mut s = Swarm::new(SwarmConfig::default()).unwrap();
    let id = s.add_agent(0.5, holonomic(1.0, 0.125), at(0.0), Target::Goal(Vec3::new(3.0, 0.0, 0.0))).unwrap();
    let d = &s.decide(0.125).unwrap().decisions[0];
    assert!(d.proved_free && d.command.speed > 0.0, "{d:?}");
    // A limited one is refused, naming the agent and the field.
    let mut s = Swarm::new(SwarmConfig::default()).unwrap();
    let limited = intervade::Limits { accel_max: 0.5, yaw_rate_max: 0.5, ..holonomic(1.0, 0.125) };
    s.add_agent(0.5, limited, at(0.0), Target::Goal(Vec3::new(3.0, 0.0, 0.0))).unwrap();
    s.set_state(id, Measured { time: -0.5, ..at(0.0) }).unwrap();
    assert_eq!(field_of(s.decide(0.5)), "agents[0].state.speed");
}

#[test]
fn extreme_but_finite_values_return() {
    // An infinite query radius once made the grid scan 2^64 cells per axis (a hang).
    let big = 1.7e308;
    let l = intervade::Limits {
        speed_min: 0.0,
        speed_max: big,
        accel_max: big,
        yaw_rate_max: big,
        pitch_rate_max: big,
        pitch_max: 1.5,
    };
    let mut s = Swarm::new(SwarmConfig { horizon: 0.5, ..SwarmConfig::default() }).unwrap();
    let state = |p: Vec3, speed: f64| Measured::exact(0.0, &AgentState { position: p, speed, yaw: 0.0, pitch: 0.0 });
    let v = Target::Velocity(Vec3::new(1.0, 0.0, 0.0));
    // Speeds beyond the protocol's bound (what reaches ORCA, in f32) are refused, naming it.
    let e = s.add_agent(0.5, l, state(Vec3::new(big, 0.0, 0.0), 0.0), v).unwrap_err();
    assert_eq!(e.field, "agents[0].limits.speed_max", "{e}");
    // At the bound, at the ends of f64.
    let (top, l) = (intervade_swarm::MAX_SPEED, intervade::Limits { speed_max: intervade_swarm::MAX_SPEED, ..l });
    s.add_agent(0.5, l, state(Vec3::new(big, 0.0, 0.0), top), v).unwrap();
    s.add_agent(0.5, l, state(Vec3::new(0.0, big, 0.0), top), v).unwrap();
    // An answer or an error naming a field: either way, it returns.
    if let Err(e) = s.decide(0.0) {
        assert!(!e.field.is_empty());
    }
}

#[test]
fn a_corrupt_message_is_an_error_naming_it() {
    // Found by the swarm fuzz target: a NaN from the network reached ORCA and panicked.
    let config = SwarmConfig::default();
    let robot = Robot::new(0, 0.5, holonomic(1.0, 0.125), Target::Goal(Vec3::new(3.0, 0.0, 0.0)), config).unwrap();
    let other = Robot::new(1, 0.5, holonomic(1.0, 0.125), Target::Goal(Vec3::ZERO), config).unwrap();
    let mut message = other.announce(&at(1.0));
    message.state.state.speed = Interval::new_unchecked(f64::NAN, f64::NAN);
    let around = Surroundings { messages: &[message], ..Surroundings::default() };
    let e = robot.decide(&at(0.0), &around, 0.0).unwrap_err();
    assert!(e.field.starts_with("messages[0]."), "{e:?}");
    message.radius = f64::INFINITY;
    message.state = at(1.0);
    let around = Surroundings { messages: &[message], ..Surroundings::default() };
    assert_eq!(robot.decide(&at(0.0), &around, 0.0).unwrap_err().field, "messages[0].radius");
}
