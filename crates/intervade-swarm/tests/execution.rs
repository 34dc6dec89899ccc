//! The declared execution error in the protocol (`docs/guarantee.md`, "Execution error"):
//! messages carry it (older messages without it read as zero), configs validate it by name,
//! and what `sender_state` makes of a committed message holds every execution within it.

mod common;

use common::Noise;
use core::f64::consts::FRAC_PI_2;
use intervade::{AgentState, Command, ExecutionError, IBox3, Limits, Vec3};
use intervade_swarm::{holonomic, sender_state, Measured, Message, Model, Robot, SwarmConfig, Target};

fn message(execution: ExecutionError, command: Option<Command>, state: AgentState) -> Message {
    Message {
        id: 1,
        priority: 0,
        radius: 0.5,
        limits: holonomic(2.0, 0.125),
        state: Measured::exact(0.0, &state),
        command,
        continuation: intervade::Continuation::Hold,
        execution,
    }
}

const BOUND: ExecutionError =
    ExecutionError { delay: 0.05, speed: 0.2, heading: 0.1, position: 0.03, position_rate: 0.1 };

#[test]
fn messages_carry_it_and_older_ones_read_as_zero() {
    let state = AgentState::new(Vec3::ZERO, 1.0, 0.0, 0.0).unwrap();
    let exact = message(ExecutionError::ZERO, None, state);
    let json = serde_json::to_string(&exact).unwrap();
    assert!(!json.contains("execution"), "a zero bound keeps the old form: {json}");
    assert_eq!(serde_json::from_str::<Message>(&json).unwrap(), exact);
    let declared = message(BOUND, None, state);
    let json = serde_json::to_string(&declared).unwrap();
    assert_eq!(serde_json::from_str::<Message>(&json).unwrap(), declared);
    let bad = message(ExecutionError { speed: -1.0, ..BOUND }, None, state);
    assert_eq!(bad.validate("message").unwrap_err().field, "message.execution.speed");
}

#[test]
fn configs_name_the_field_and_robots_declare_it() {
    for (i, name) in ["delay", "speed", "heading", "position", "position_rate"].iter().enumerate() {
        for bad in [f64::NAN, f64::INFINITY, -1.0] {
            let mut v = [0.0; 5];
            v[i] = bad;
            let mut c = SwarmConfig::default();
            c.interval.execution =
                ExecutionError { delay: v[0], speed: v[1], heading: v[2], position: v[3], position_rate: v[4] };
            assert_eq!(c.validate().unwrap_err().field, format!("config.interval.execution.{name}"));
        }
    }
    let mut c = SwarmConfig::default();
    c.interval.execution = BOUND;
    let robot = Robot::new(0, 0.5, holonomic(2.0, c.dt), Target::Goal(Vec3::new(5.0, 0.0, 0.0)), c).unwrap();
    let own = Measured::exact(0.0, &AgentState::new(Vec3::ZERO, 0.0, 0.0, 0.0).unwrap());
    assert_eq!(robot.announce(&own).execution, BOUND);
}

/// A committed sender executing its command within the bound, seen at ages within its step:
/// its true position lies in what `sender_state` makes of its message.
#[test]
fn a_committed_sender_is_where_its_execution_may_take_it() {
    let mut n = Noise::new(3);
    let dt = 0.125;
    let l: Limits = holonomic(2.0, dt);
    let mut checked = 0;
    for _ in 0..20_000 {
        let state =
            AgentState::new(Vec3::new(n.next(), n.next(), n.next()), 1.0 + n.next(), 3.0 * n.next(), 0.5 * n.next())
                .unwrap();
        let c = Command::new(1.0 + n.next(), 3.0 * n.next(), 0.5 * n.next());
        let m = Message { limits: l, ..message(BOUND, Some(c), state) };
        let age = dt * 0.5 * (n.next() + 1.0);
        let (seen, model) = sender_state(&m, age, dt, 0.0);
        assert!(matches!(model, Model::Committed));
        // The execution: the delay at the state's velocity, then the command with errors, and
        // a tube deviation (every draw at a bound a third of the time).
        let at_bound = |n: &mut Noise, b: f64| match n.next() {
            x if x > 0.33 => b,
            x if x < -0.33 => -b,
            x => b * x * 3.0,
        };
        let delay = at_bound(&mut n, BOUND.delay).abs().min(age);
        let before = Command::new(state.speed, state.yaw, state.pitch).velocity();
        let speed = (c.speed + at_bound(&mut n, BOUND.speed)).max(0.0);
        let pitch = (c.pitch + at_bound(&mut n, BOUND.heading)).clamp(-FRAC_PI_2, FRAC_PI_2);
        let executed = Command::new(speed, c.yaw + at_bound(&mut n, BOUND.heading), pitch).velocity();
        let tube = BOUND.position + BOUND.position_rate * age;
        let dev = Vec3::new(n.next(), n.next(), n.next());
        let dev = dev * (at_bound(&mut n, tube).abs() / dev.norm().max(1e-12));
        let truth = state.position + before * delay + executed * (age - delay) + dev;
        let b: IBox3 = seen.position;
        let inside = |i: intervade::Interval, x: f64| i.lo <= x && x <= i.hi;
        assert!(inside(b.x, truth.x) && inside(b.y, truth.y) && inside(b.z, truth.z), "{truth:?} outside {b:?}");
        checked += 1;
    }
    assert_eq!(checked, 20_000);
}
