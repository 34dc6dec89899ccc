//! The swarm part of the C ABI (feature `swarm`), called as C would call it:
//! - the façade through the ABI decides exactly as the Rust `Swarm` on the same problem
//!   (agents, every kind of mover, obstacles, noisy states, several steps and settings);
//! - the per-robot decision through the ABI is the Rust `Robot`'s, on the same messages,
//!   movers and obstacles, and its messages round-trip (Rust → C → Rust, and bytes);
//! - the localiser through the ABI estimates bit for bit as the Rust `Localiser`;
//! - every error class (NULL pointers, NaN, negative radii and limits, unknown enum codes,
//!   unknown ids, indices past the end, a handle of the wrong type, a handle in use by
//!   another thread) returns its status and names its field.

#![cfg(feature = "swarm")]

use ::intervade_swarm::{
    holonomic, AgentDecision, Localiser, Measured, Message, MethodKind, Mover, MoverMotion, Obstacle, Preference,
    Robot, Surroundings, Swarm, SwarmConfig, Target, TimedPoint, UndecidedModel,
};
use intervade_c::swarm::*;
use intervade_c::{
    intervade_error, intervade_execution_error, intervade_ibox3, intervade_interval, intervade_limits,
    intervade_sensed_state, intervade_status, intervade_vec3, intervade_waypoint,
};
use intervade_core::secondary::{Obstacle as Shape, SensedState};
use intervade_core::{AgentState, Command, Continuation, ExecutionError, IBox3, Interval, Limits, Strategy, Vec3};
use std::ptr::{null, null_mut};

use intervade_status::*;

// --- Helpers -------------------------------------------------------------------------------

fn new_error() -> intervade_error {
    intervade_error { status: INTERVADE_STATUS_OK, field: [0; 96], reason: [0; 160] }
}

fn text(buf: &[core::ffi::c_char]) -> String {
    let bytes: Vec<u8> = buf.iter().map(|&c| c as u8).collect();
    core::ffi::CStr::from_bytes_until_nul(&bytes).expect("NUL-terminated").to_str().expect("UTF-8").to_string()
}

/// Asserts a call's status and the field its error names.
#[track_caller]
fn expect(status: intervade_status, e: &intervade_error, want: intervade_status, field: &str) {
    let (f, r) = (text(&e.field), text(&e.reason));
    assert_eq!((status, e.status, f.as_str()), (want, want, field), "reason: {r}");
    assert!(!r.is_empty(), "{field}: a reason is given");
}

#[track_caller]
fn ok(status: intervade_status, e: &intervade_error) {
    assert_eq!(status, INTERVADE_STATUS_OK, "{}: {}", text(&e.field), text(&e.reason));
}

fn c_vec(v: Vec3) -> intervade_vec3 {
    intervade_vec3 { x: v.x, y: v.y, z: v.z }
}

fn c_interval(i: Interval) -> intervade_interval {
    intervade_interval { lo: i.lo, hi: i.hi }
}

fn c_box(b: &IBox3) -> intervade_ibox3 {
    intervade_ibox3 { x: c_interval(b.x), y: c_interval(b.y), z: c_interval(b.z) }
}

fn c_limits(l: &Limits) -> intervade_limits {
    intervade_limits {
        speed_min: l.speed_min,
        speed_max: l.speed_max,
        accel_max: l.accel_max,
        yaw_rate_max: l.yaw_rate_max,
        pitch_rate_max: l.pitch_rate_max,
        pitch_max: l.pitch_max,
    }
}

fn c_measured(m: &Measured) -> intervade_measured {
    let s = &m.state;
    intervade_measured {
        time: m.time,
        state: intervade_sensed_state {
            position: c_box(&s.position),
            speed: c_interval(s.speed),
            yaw: c_interval(s.yaw),
            pitch: c_interval(s.pitch),
        },
    }
}

fn c_target(t: &Target) -> intervade_target {
    match *t {
        Target::Goal(g) => {
            intervade_target { kind: intervade_target_kind::INTERVADE_TARGET_GOAL as i32, value: c_vec(g) }
        }
        Target::Velocity(v) => {
            intervade_target { kind: intervade_target_kind::INTERVADE_TARGET_VELOCITY as i32, value: c_vec(v) }
        }
        _ => unreachable!("the ABI's targets are goals and velocities"),
    }
}

fn c_config(c: &SwarmConfig) -> intervade_swarm_config {
    // Built field by field from the C default (the ABI's own conversion is private).
    let mut out = default_config();
    out.dt = c.dt;
    out.horizon = c.horizon;
    out.margin = c.margin;
    out.seed = c.seed;
    out.method = match c.method {
        MethodKind::Seed => 0,
        MethodKind::Bisect => 1,
        MethodKind::Paving => 2,
        MethodKind::Orca => 3,
        MethodKind::PotentialField => 4,
        MethodKind::Straight => 5,
    };
    out.strategy = match c.strategy {
        Strategy::GoalDirected => 0,
        Strategy::Fastest => 1,
        Strategy::LeastChange => 2,
        Strategy::MostClearance => 3,
    };
    out.undecided = match c.undecided {
        UndecidedModel::Yield => 0,
        UndecidedModel::Random => 1,
    };
    out.interval.preference = match c.interval.preference {
        Preference::Goal => 0,
        Preference::Orca => 1,
    };
    out.interval.continuation = match c.interval.continuation {
        Continuation::Hold => 0,
        Continuation::Brake => 1,
        Continuation::Stop => 2,
    };
    out.interval.time_slices = c.interval.time_slices;
    out.interval.grid = c.interval.grid;
    out.interval.max_boxes = c.interval.max_boxes;
    out.interval.steps = c.interval.steps;
    out.interval.buffer = c.interval.buffer;
    out.interval.anticipation = c.interval.anticipation;
    out.interval.refine = i32::from(c.interval.refine);
    out.max_rounds = c.max_rounds;
    out.max_neighbours = c.max_neighbours;
    out.sensing_range = c.sensing_range;
    out
}

/// `intervade_swarm_config_default`'s settings.
fn default_config() -> intervade_swarm_config {
    let mut e = new_error();
    let mut out = zeroed_config();
    ok(intervade_swarm_config_default(&mut out, &mut e), &e);
    out
}

fn zeroed_config() -> intervade_swarm_config {
    let zero_i = intervade_swarm_interval_params {
        steps: [0; 3],
        eps: 0.0,
        max_boxes: 0,
        grid: 0,
        fallback: 0,
        time_slices: 0,
        buffer: 0.0,
        refine: 0,
        anticipation: 0.0,
        preference: 0,
        continuation: 0,
        execution: intervade_execution_error::default(),
    };
    intervade_swarm_config {
        dt: 0.0,
        horizon: 0.0,
        margin: 0.0,
        method: 0,
        strategy: 0,
        interval: zero_i,
        potential: intervade_swarm_potential_params { range: 0.0, gain: 0.0 },
        orca: intervade_swarm_orca_params { time_horizon: 0.0, max_neighbours: 0, perturbation: 0.0 },
        seed: 0,
        max_rounds: 0,
        undecided: 0,
        max_neighbours: 0,
        sensing_range: 0.0,
    }
}

/// A small deterministic generator (xorshift64*), uniform in `[-1, 1]`.
struct Noise(u64);

impl Noise {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        2.0 * (x as f64 / (1u64 << 53) as f64) - 1.0
    }
}

/// `state` measured at `now`: the position within ±`bound` per axis (off by noise), the rest exact.
fn measured(state: &AgentState, now: f64, bound: f64, noise: &mut Noise) -> Measured {
    let mut m = Measured::exact(now, state);
    let p = state.position;
    let w = |c: f64| Interval::new_unchecked(c - bound - 1e-9 * (1.0 + c.abs()), c + bound + 1e-9 * (1.0 + c.abs()));
    let (x, y) = (p.x + bound * noise.next(), p.y + bound * noise.next());
    m.state = SensedState { position: IBox3::new(w(x), w(y), Interval::point(p.z)), ..m.state };
    m
}

/// Decision `index` of the ABI swarm, with its `against` list.
fn abi_decision(swarm: *mut intervade_swarm, index: usize) -> (intervade_agent_decision, Vec<(u64, i32)>) {
    let mut e = new_error();
    let mut d = intervade_agent_decision::default();
    ok(intervade_swarm_decision(swarm, index, &mut d, &mut e), &e);
    let against = (0..d.against_count)
        .map(|k| {
            let (mut id, mut model) = (0, -1);
            ok(intervade_swarm_decision_against(swarm, index, k, &mut id, &mut model, &mut e), &e);
            (id, model)
        })
        .collect();
    (d, against)
}

fn model_code(m: ::intervade_swarm::Model) -> i32 {
    use ::intervade_swarm::Model::*;
    match m {
        Shared => 0,
        Yielding => 1,
        Undecided => 2,
        Stale => 3,
        Random => 4,
        ConstantVelocity => 5,
        Waypoints => 6,
        Obstacle => 7,
        Committed => 8,
    }
}

/// The ABI's decision is the Rust one, field for field (but the wall time).
#[track_caller]
fn same_decision(c: &intervade_agent_decision, against: &[(u64, i32)], r: &AgentDecision) {
    assert_eq!(c.id, r.id);
    assert_eq!((c.command.speed, c.command.yaw, c.command.pitch), (r.command.speed, r.command.yaw, r.command.pitch));
    assert_eq!(
        (c.proved_free, c.fallback, c.round, c.capped, c.tests),
        (r.proved_free, r.fallback, r.round, r.capped, r.tests)
    );
    let want: Vec<(u64, i32)> = r.against.iter().map(|a| (a.id, model_code(a.model))).collect();
    assert_eq!(against, want.as_slice());
}

// --- The façade --------------------------------------------------------------------------

/// 10 agents swapping across a circle (one following a preferred velocity), a random mover,
/// a constant-velocity mover, a waypoint mover, a sphere and a box; noisy positions.
fn facade_equals_rust(config: SwarmConfig, steps: usize) {
    let mut e = new_error();
    let mut status = INTERVADE_STATUS_PANIC;
    let c = intervade_swarm_new(&c_config(&config), &mut status, &mut e);
    ok(status, &e);
    assert!(!c.is_null());
    let mut rust = Swarm::new(config).unwrap();
    let limits = holonomic(1.0, config.dt);
    let n = 10;
    let mut states: Vec<AgentState> = Vec::new();
    let mut noise_r = Noise(0x1234_5678_9ABC_DEF1);
    let mut noise_c = Noise(0x1234_5678_9ABC_DEF1);
    for i in 0..n {
        let a = std::f64::consts::TAU * i as f64 / n as f64;
        let p = Vec3::new(3.0 * a.cos(), 3.0 * a.sin(), 0.0);
        let target = if i == 3 { Target::Velocity(Vec3::new(-0.5, 0.2, 0.0)) } else { Target::Goal(p * -1.0) };
        let s = AgentState::new(p, 0.0, a + std::f64::consts::PI, 0.0).unwrap();
        let (mr, mc) = (measured(&s, 0.0, 0.01, &mut noise_r), measured(&s, 0.0, 0.01, &mut noise_c));
        let id_r = rust.add_agent(0.3, limits, mr, target).unwrap();
        let mut id_c = u64::MAX;
        ok(
            intervade_swarm_add_agent(
                c,
                0.3,
                &c_limits(&limits),
                &c_measured(&mc),
                &c_target(&target),
                &mut id_c,
                &mut e,
            ),
            &e,
        );
        assert_eq!(id_r, id_c);
        states.push(s);
    }
    // Movers and obstacles, the same through both.
    let mover_limits = Limits::new(0.0, 0.5, 2.0, 1.0, 0.0, 0.0).unwrap();
    let mover_state =
        |t: f64| Measured::exact(t, &AgentState::new(Vec3::new(0.3 * t, 0.4, 0.0), 0.3, 0.0, 0.0).unwrap());
    let random = rust.add_mover(0.2, MoverMotion::Random { state: mover_state(0.0), limits: mover_limits }).unwrap();
    let mut id = 0;
    ok(
        intervade_swarm_add_random_mover(
            c,
            0.2,
            &c_limits(&mover_limits),
            &c_measured(&mover_state(0.0)),
            &mut id,
            &mut e,
        ),
        &e,
    );
    assert_eq!(id, random);
    let (position, velocity) =
        (IBox3::centered(Vec3::new(-2.0, -2.5, 0.0), 0.05), IBox3::centered(Vec3::new(0.2, 0.1, 0.0), 0.02));
    let cv = rust.add_mover(0.25, MoverMotion::ConstantVelocity { time: 0.0, position, velocity }).unwrap();
    ok(
        intervade_swarm_add_constant_velocity_mover(
            c,
            0.25,
            0.0,
            &c_box(&position),
            &c_box(&velocity),
            &mut id,
            &mut e,
        ),
        &e,
    );
    assert_eq!(id, cv);
    let points = [
        TimedPoint { t: 0.0, position: Vec3::new(2.5, -2.0, 0.0) },
        TimedPoint { t: 5.0, position: Vec3::new(2.5, 2.0, 0.0) },
    ];
    let w = rust.add_mover(0.2, MoverMotion::Waypoints { points: points.to_vec(), tolerance: 0.05 }).unwrap();
    let c_points: Vec<intervade_waypoint> =
        points.iter().map(|p| intervade_waypoint { t: p.t, position: c_vec(p.position) }).collect();
    ok(intervade_swarm_add_waypoints_mover(c, 0.2, c_points.as_ptr(), c_points.len(), 0.05, &mut id, &mut e), &e);
    assert_eq!(id, w);
    let sphere = rust.add_obstacle(Shape::Point(Vec3::new(1.2, 1.0, 0.0)), 0.2).unwrap();
    ok(intervade_swarm_add_sphere(c, c_vec(Vec3::new(1.2, 1.0, 0.0)), 0.2, &mut id, &mut e), &e);
    assert_eq!(id, sphere);
    let (lo, hi) = (Vec3::new(-1.5, 0.8, -0.5), Vec3::new(-1.2, 1.1, 0.5));
    let boxed = rust.add_obstacle(Shape::Aabb { min: lo, max: hi }, 0.0).unwrap();
    ok(intervade_swarm_add_box(c, c_vec(lo), c_vec(hi), &mut id, &mut e), &e);
    assert_eq!(id, boxed);

    let mut compared = 0;
    for step in 0..steps {
        let now = step as f64 * config.dt;
        for (i, s) in states.iter().enumerate() {
            let (mr, mc) = (measured(s, now, 0.01, &mut noise_r), measured(s, now, 0.01, &mut noise_c));
            rust.set_state(i as u64, mr).unwrap();
            ok(intervade_swarm_set_state(c, i as u64, &c_measured(&mc), &mut e), &e);
        }
        rust.set_mover_motion(random, MoverMotion::Random { state: mover_state(now), limits: mover_limits }).unwrap();
        ok(
            intervade_swarm_set_random_mover(
                c,
                random,
                &c_limits(&mover_limits),
                &c_measured(&mover_state(now)),
                &mut e,
            ),
            &e,
        );
        if step == steps / 2 {
            // Targets changed halfway, and the constant-velocity mover re-measured.
            rust.set_target(0, Target::Goal(Vec3::new(0.0, 2.0, 0.0))).unwrap();
            ok(intervade_swarm_set_goal(c, 0, c_vec(Vec3::new(0.0, 2.0, 0.0)), &mut e), &e);
            rust.set_target(5, Target::Velocity(Vec3::new(0.0, -0.3, 0.0))).unwrap();
            ok(intervade_swarm_set_preferred_velocity(c, 5, c_vec(Vec3::new(0.0, -0.3, 0.0)), &mut e), &e);
            let p = IBox3::centered(Vec3::new(-1.0, -2.0, 0.0), 0.05);
            rust.set_mover_motion(cv, MoverMotion::ConstantVelocity { time: now, position: p, velocity }).unwrap();
            ok(intervade_swarm_set_constant_velocity_mover(c, cv, now, &c_box(&p), &c_box(&velocity), &mut e), &e);
        }
        let outcome = rust.decide(now).unwrap().clone();
        let mut rounds = 0;
        ok(intervade_swarm_decide(c, now, &mut rounds, &mut e), &e);
        assert_eq!(rounds, outcome.rounds, "step {step}");
        let mut count = 0;
        ok(intervade_swarm_decision_count(c, &mut count, &mut e), &e);
        assert_eq!(count, outcome.decisions.len());
        for (k, r) in outcome.decisions.iter().enumerate() {
            let (d, against) = abi_decision(c, k);
            same_decision(&d, &against, r);
            compared += 1;
        }
        for (s, d) in states.iter_mut().zip(&outcome.decisions) {
            let v = d.command.velocity();
            *s = AgentState::new(s.position + v * config.dt, d.command.speed, d.command.yaw, d.command.pitch).unwrap();
        }
    }
    assert_eq!(compared, steps * n);
    intervade_swarm_free(c);
}

#[test]
#[cfg_attr(miri, ignore = "800 decisions of a 10-agent swarm (the ABI and the Rust swarm, 40 steps): hours under Miri")]
fn the_facade_through_the_abi_decides_as_the_rust_swarm() {
    let base = SwarmConfig { dt: 0.1, horizon: 0.2, seed: 3, ..SwarmConfig::default() };
    facade_equals_rust(base, 40);
}

#[test]
#[cfg_attr(miri, ignore = "480 decisions of a 10-agent swarm over three settings: hours under Miri")]
fn the_facade_through_the_abi_decides_as_the_rust_swarm_with_other_settings() {
    let mut paving = SwarmConfig {
        dt: 0.1,
        horizon: 0.1,
        method: MethodKind::Paving,
        undecided: UndecidedModel::Random,
        seed: 11,
        ..SwarmConfig::default()
    };
    paving.interval.preference = Preference::Goal;
    paving.interval.max_boxes = 64;
    facade_equals_rust(paving, 8);
    let mut brake = SwarmConfig { dt: 0.1, horizon: 0.3, strategy: Strategy::MostClearance, ..SwarmConfig::default() };
    brake.interval.continuation = Continuation::Brake;
    facade_equals_rust(brake, 8);
    facade_equals_rust(SwarmConfig { dt: 0.1, horizon: 0.1, method: MethodKind::Orca, ..SwarmConfig::default() }, 8);
}

#[test]
fn the_default_config_is_the_swarms() {
    let c = default_config();
    let d = SwarmConfig::default();
    assert_eq!((c.dt, c.horizon, c.margin, c.seed, c.max_rounds), (d.dt, d.horizon, d.margin, d.seed, d.max_rounds));
    assert_eq!((c.max_neighbours, c.sensing_range), (d.max_neighbours, d.sensing_range));
    assert_eq!(c, c_config(&d));
    let i = &d.interval;
    assert_eq!((c.interval.steps, c.interval.eps, c.interval.max_boxes), (i.steps, i.eps, i.max_boxes));
    assert_eq!((c.interval.grid, c.interval.time_slices, c.interval.buffer), (i.grid, i.time_slices, i.buffer));
    assert_eq!((c.potential.range, c.potential.gain), (d.potential.range, d.potential.gain));
    assert_eq!(
        (c.orca.time_horizon, c.orca.max_neighbours, c.orca.perturbation),
        (d.orca.time_horizon, d.orca.max_neighbours, d.orca.perturbation)
    );
    let mut e = new_error();
    let mut l = intervade_limits::default();
    ok(intervade_holonomic_limits(1.5, 0.1, &mut l, &mut e), &e);
    assert_eq!(l, c_limits(&holonomic(1.5, 0.1)));
}

// --- The per-robot decision -----------------------------------------------------------------

fn c_message(m: &Message) -> intervade_message {
    intervade_message {
        id: m.id,
        priority: m.priority,
        radius: m.radius,
        limits: c_limits(&m.limits),
        state: c_measured(&m.state),
        has_command: i32::from(m.command.is_some()),
        command: m
            .command
            .map(|c| intervade_c::intervade_command { speed: c.speed, yaw: c.yaw, pitch: c.pitch })
            .unwrap_or_default(),
        continuation: match m.continuation {
            Continuation::Hold => 0,
            Continuation::Brake => 1,
            Continuation::Stop => 2,
        },
        execution: {
            let e = &m.execution;
            intervade_execution_error {
                delay: e.delay,
                speed: e.speed,
                heading: e.heading,
                position: e.position,
                position_rate: e.position_rate,
            }
        },
    }
}

struct Pair {
    rust: Vec<Robot>,
    abi: Vec<*mut intervade_robot>,
}

impl Pair {
    fn new(config: &SwarmConfig, n: usize) -> Self {
        let limits = holonomic(1.0, config.dt);
        let mut e = new_error();
        let (mut rust, mut abi) = (Vec::new(), Vec::new());
        for i in 0..n {
            let target = Target::Goal(Vec3::new(if i % 2 == 0 { 3.0 } else { -3.0 }, 0.1 * i as f64, 0.0));
            rust.push(Robot::new(i as u64, 0.3, limits, target, *config).unwrap());
            let mut status = INTERVADE_STATUS_PANIC;
            let r = intervade_robot_new(
                i as u64,
                0.3,
                &c_limits(&limits),
                &c_target(&target),
                &c_config(config),
                &mut status,
                &mut e,
            );
            ok(status, &e);
            abi.push(r);
        }
        Self { rust, abi }
    }
}

impl Drop for Pair {
    fn drop(&mut self) {
        for &r in &self.abi {
            intervade_robot_free(r);
        }
    }
}

#[test]
#[cfg_attr(
    miri,
    ignore = "dozens of robot decisions compared with the Rust robot: over 20 minutes under Miri; a robot decision runs under Miri in tests/raw_bytes.rs"
)]
fn the_robot_through_the_abi_decides_as_the_rust_robot_and_messages_round_trip() {
    let config = SwarmConfig { dt: 0.1, horizon: 0.2, seed: 5, ..SwarmConfig::default() };
    let robots = Pair::new(&config, 4);
    let mover_limits = Limits::new(0.0, 0.5, 2.0, 1.0, 0.0, 0.0).unwrap();
    let mover = Mover {
        id: 100,
        radius: 0.2,
        motion: MoverMotion::Random {
            state: Measured::exact(0.0, &AgentState::new(Vec3::new(0.0, 0.8, 0.0), 0.3, -1.0, 0.0).unwrap()),
            limits: mover_limits,
        },
    };
    let MoverMotion::Random { state: mover_state, .. } = mover.motion else { unreachable!() };
    let c_mover =
        intervade_mover { id: 100, radius: 0.2, limits: c_limits(&mover_limits), state: c_measured(&mover_state) };
    let obstacles = [
        Obstacle { id: 200, shape: Shape::Point(Vec3::new(0.5, -0.7, 0.0)), radius: 0.2 },
        Obstacle {
            id: 201,
            shape: Shape::Aabb { min: Vec3::new(-0.5, -1.2, -1.0), max: Vec3::new(-0.3, -0.9, 1.0) },
            radius: 0.0,
        },
    ];
    let c_obstacles = [
        intervade_obstacle {
            id: 200,
            kind: 0,
            radius: 0.2,
            center: c_vec(Vec3::new(0.5, -0.7, 0.0)),
            ..Default::default()
        },
        intervade_obstacle {
            id: 201,
            kind: 1,
            radius: 0.0,
            min: c_vec(Vec3::new(-0.5, -1.2, -1.0)),
            max: c_vec(Vec3::new(-0.3, -0.9, 1.0)),
            ..Default::default()
        },
    ];
    let mut noise = Noise(77);
    let mut e = new_error();
    let mut shared_seen = 0;
    for step in 0..20 {
        let now = step as f64 * config.dt;
        let own: Vec<Measured> = (0..4)
            .map(|i| {
                let x = if i % 2 == 0 { -1.5 + 0.1 * step as f64 } else { 1.5 - 0.1 * step as f64 };
                let yaw = if i % 2 == 0 { 0.0 } else { std::f64::consts::PI };
                measured(
                    &AgentState::new(Vec3::new(x, 0.2 * i as f64 - 0.3, 0.0), 1.0, yaw, 0.0).unwrap(),
                    now,
                    0.01,
                    &mut noise,
                )
            })
            .collect();
        // Announcements: the ABI's message is the Rust one (Rust → C), and back (C → Rust
        // through intervade_robot_decide below).
        let mut board_r: Vec<Message> = Vec::new();
        let mut board_c: Vec<intervade_message> = Vec::new();
        for (i, own) in own.iter().enumerate() {
            let r = robots.rust[i].announce(own);
            let mut m = intervade_message::default();
            ok(intervade_robot_announce(robots.abi[i], &c_measured(own), &mut m, &mut e), &e);
            assert_eq!(m, c_message(&r));
            // Bytes: the struct is plain data, copied as is by a middleware.
            let bytes: [u8; size_of::<intervade_message>()] = zerocopy_bytes(&m);
            assert_eq!(from_bytes(&bytes), m);
            board_r.push(r);
            board_c.push(m);
        }
        // Whom each waits for, then the robots in priority order, each deciding on the board
        // with the decided messages of those before it.
        let mut order: Vec<usize> = (0..4).collect();
        order.sort_by(|&a, &b| board_r[b].priority.cmp(&board_r[a].priority).then(a.cmp(&b)));
        for &i in &order {
            let around =
                Surroundings { messages: &board_r, movers: std::slice::from_ref(&mover), obstacles: &obstacles };
            let waiting_r = robots.rust[i].waiting_for(&own[i], &around, now).unwrap();
            let mut ids = [0u64; 4];
            let mut count = usize::MAX;
            let s = intervade_robot_waiting_for(
                robots.abi[i],
                &c_measured(&own[i]),
                board_c.as_ptr(),
                4,
                &c_mover,
                1,
                c_obstacles.as_ptr(),
                2,
                now,
                ids.as_mut_ptr(),
                4,
                &mut count,
                &mut e,
            );
            ok(s, &e);
            assert_eq!(&ids[..count], waiting_r.as_slice());
            let (dr, mr) = robots.rust[i].decide(&own[i], &around, now).unwrap();
            let (mut dc, mut mc) = (intervade_agent_decision::default(), intervade_message::default());
            let s = intervade_robot_decide(
                robots.abi[i],
                &c_measured(&own[i]),
                board_c.as_ptr(),
                4,
                &c_mover,
                1,
                c_obstacles.as_ptr(),
                2,
                now,
                &mut dc,
                &mut mc,
                &mut e,
            );
            ok(s, &e);
            let against: Vec<(u64, i32)> = (0..dc.against_count)
                .map(|k| {
                    let (mut id, mut model) = (0, -1);
                    ok(intervade_robot_decision_against(robots.abi[i], k, &mut id, &mut model, &mut e), &e);
                    (id, model)
                })
                .collect();
            same_decision(&dc, &against, &dr);
            shared_seen += against.iter().filter(|a| a.1 == 0).count();
            assert_eq!(mc, c_message(&mr));
            assert_eq!(mc.has_command, 1);
            board_r[i] = mr;
            board_c[i] = mc;
        }
    }
    assert!(shared_seen > 0, "some decisions took a neighbour's shared command");
}

/// The bytes of a message, as a middleware would send them (plain data: no pointer).
fn zerocopy_bytes(m: &intervade_message) -> [u8; size_of::<intervade_message>()] {
    let mut out = [0u8; size_of::<intervade_message>()];
    // Field by field, in native byte order, at the C layout's offsets.
    let mut put = |offset: usize, bytes: &[u8]| out[offset..offset + bytes.len()].copy_from_slice(bytes);
    put(core::mem::offset_of!(intervade_message, id), &m.id.to_ne_bytes());
    put(core::mem::offset_of!(intervade_message, priority), &m.priority.to_ne_bytes());
    put(core::mem::offset_of!(intervade_message, radius), &m.radius.to_ne_bytes());
    let l = &m.limits;
    let lo = core::mem::offset_of!(intervade_message, limits);
    for (k, x) in
        [l.speed_min, l.speed_max, l.accel_max, l.yaw_rate_max, l.pitch_rate_max, l.pitch_max].iter().enumerate()
    {
        put(lo + 8 * k, &x.to_ne_bytes());
    }
    let so = core::mem::offset_of!(intervade_message, state);
    let s = &m.state;
    let p = &s.state.position;
    for (k, x) in [
        s.time,
        p.x.lo,
        p.x.hi,
        p.y.lo,
        p.y.hi,
        p.z.lo,
        p.z.hi,
        s.state.speed.lo,
        s.state.speed.hi,
        s.state.yaw.lo,
        s.state.yaw.hi,
        s.state.pitch.lo,
        s.state.pitch.hi,
    ]
    .iter()
    .enumerate()
    {
        put(so + 8 * k, &x.to_ne_bytes());
    }
    put(core::mem::offset_of!(intervade_message, has_command), &m.has_command.to_ne_bytes());
    let co = core::mem::offset_of!(intervade_message, command);
    for (k, x) in [m.command.speed, m.command.yaw, m.command.pitch].iter().enumerate() {
        put(co + 8 * k, &x.to_ne_bytes());
    }
    put(core::mem::offset_of!(intervade_message, continuation), &m.continuation.to_ne_bytes());
    out
}

/// The message back from its bytes.
fn from_bytes(b: &[u8; size_of::<intervade_message>()]) -> intervade_message {
    let f = |o: usize| f64::from_ne_bytes(b[o..o + 8].try_into().unwrap());
    let u = |o: usize| u64::from_ne_bytes(b[o..o + 8].try_into().unwrap());
    let i = |o: usize| i32::from_ne_bytes(b[o..o + 4].try_into().unwrap());
    let lo = core::mem::offset_of!(intervade_message, limits);
    let so = core::mem::offset_of!(intervade_message, state);
    let co = core::mem::offset_of!(intervade_message, command);
    let iv = |o: usize| intervade_interval { lo: f(o), hi: f(o + 8) };
    intervade_message {
        id: u(core::mem::offset_of!(intervade_message, id)),
        priority: u(core::mem::offset_of!(intervade_message, priority)),
        radius: f(core::mem::offset_of!(intervade_message, radius)),
        limits: intervade_limits {
            speed_min: f(lo),
            speed_max: f(lo + 8),
            accel_max: f(lo + 16),
            yaw_rate_max: f(lo + 24),
            pitch_rate_max: f(lo + 32),
            pitch_max: f(lo + 40),
        },
        state: intervade_measured {
            time: f(so),
            state: intervade_sensed_state {
                position: intervade_ibox3 { x: iv(so + 8), y: iv(so + 24), z: iv(so + 40) },
                speed: iv(so + 56),
                yaw: iv(so + 72),
                pitch: iv(so + 88),
            },
        },
        has_command: i(core::mem::offset_of!(intervade_message, has_command)),
        command: intervade_c::intervade_command { speed: f(co), yaw: f(co + 8), pitch: f(co + 16) },
        continuation: i(core::mem::offset_of!(intervade_message, continuation)),
        execution: {
            let eo = core::mem::offset_of!(intervade_message, execution);
            intervade_execution_error {
                delay: f(eo),
                speed: f(eo + 8),
                heading: f(eo + 16),
                position: f(eo + 24),
                position_rate: f(eo + 32),
            }
        },
    }
}

// --- Errors ------------------------------------------------------------------------------

/// A swarm with one agent (id 0), one random mover (1) and one sphere (2).
fn small_swarm() -> (*mut intervade_swarm, intervade_limits, intervade_measured, intervade_target) {
    let mut e = new_error();
    let s = intervade_swarm_new(&default_config(), null_mut(), &mut e);
    ok(e.status, &e);
    let limits = c_limits(&holonomic(1.0, 0.125));
    let state = c_measured(&Measured::exact(0.0, &AgentState::new(Vec3::ZERO, 0.0, 0.0, 0.0).unwrap()));
    let target = c_target(&Target::Goal(Vec3::new(3.0, 0.0, 0.0)));
    let mut id = 0;
    ok(intervade_swarm_add_agent(s, 0.3, &limits, &state, &target, &mut id, &mut e), &e);
    ok(intervade_swarm_add_random_mover(s, 0.3, &limits, &state_at(Vec3::new(0.8, 0.0, 0.0)), &mut id, &mut e), &e);
    ok(intervade_swarm_add_sphere(s, c_vec(Vec3::new(-2.0, 0.0, 0.0)), 0.5, &mut id, &mut e), &e);
    (s, limits, state, target)
}

fn state_at(p: Vec3) -> intervade_measured {
    c_measured(&Measured::exact(0.0, &AgentState::new(p, 0.0, 0.0, 0.0).unwrap()))
}

#[test]
fn null_pointers_are_reported_on_their_parameter() {
    let (s, limits, state, target) = small_swarm();
    let mut e = new_error();
    let mut id = 0;
    let mut status = INTERVADE_STATUS_OK;
    assert!(intervade_swarm_new(null(), &mut status, &mut e).is_null());
    expect(status, &e, INTERVADE_STATUS_NULL_POINTER, "config");
    expect(intervade_swarm_config_default(null_mut(), &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "out");
    expect(intervade_holonomic_limits(1.0, 0.1, null_mut(), &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "out");
    expect(
        intervade_swarm_add_agent(null_mut(), 0.3, &limits, &state, &target, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "swarm",
    );
    expect(
        intervade_swarm_add_agent(s, 0.3, null(), &state, &target, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "limits",
    );
    expect(
        intervade_swarm_add_agent(s, 0.3, &limits, null(), &target, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "state",
    );
    expect(
        intervade_swarm_add_agent(s, 0.3, &limits, &state, null(), &mut id, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "target",
    );
    expect(
        intervade_swarm_add_agent(s, 0.3, &limits, &state, &target, null_mut(), &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "id_out",
    );
    expect(
        intervade_swarm_add_random_mover(s, 0.3, null(), &state, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "limits",
    );
    let b = c_box(&IBox3::ZERO);
    expect(
        intervade_swarm_add_constant_velocity_mover(s, 0.3, 0.0, null(), &b, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "position",
    );
    expect(
        intervade_swarm_add_constant_velocity_mover(s, 0.3, 0.0, &b, null(), &mut id, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "velocity",
    );
    expect(
        intervade_swarm_add_waypoints_mover(s, 0.3, null(), 2, 0.0, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "points",
    );
    expect(
        intervade_swarm_add_sphere(s, c_vec(Vec3::ZERO), 0.1, null_mut(), &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "id_out",
    );
    expect(intervade_swarm_set_state(s, 0, null(), &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "state");
    expect(intervade_swarm_set_random_mover(s, 1, &limits, null(), &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "state");
    expect(intervade_swarm_remove(null_mut(), 0, &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "swarm");
    expect(intervade_swarm_decide(null_mut(), 0.0, null_mut(), &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "swarm");
    ok(intervade_swarm_decide(s, 0.0, null_mut(), &mut e), &e); // rounds_out is optional
    let mut n = 0;
    expect(intervade_swarm_decision_count(s, null_mut(), &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "count_out");
    expect(intervade_swarm_decision_count(null(), &mut n, &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "swarm");
    expect(intervade_swarm_decision(s, 0, null_mut(), &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "out");
    let mut model = 0;
    expect(
        intervade_swarm_decision_against(s, 0, 0, null_mut(), &mut model, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "id_out",
    );
    expect(
        intervade_swarm_decision_against(s, 0, 0, &mut id, null_mut(), &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "model_out",
    );
    // The error pointer itself may be NULL; the free functions take NULL.
    assert_eq!(intervade_swarm_decide(null_mut(), 0.0, null_mut(), null_mut()), INTERVADE_STATUS_NULL_POINTER);
    intervade_swarm_free(null_mut());
    intervade_robot_free(null_mut());
    intervade_swarm_free(s);

    // The robot.
    let config = default_config();
    assert!(intervade_robot_new(0, 0.3, null(), &target, &config, &mut status, &mut e).is_null());
    expect(status, &e, INTERVADE_STATUS_NULL_POINTER, "limits");
    assert!(intervade_robot_new(0, 0.3, &limits, null(), &config, &mut status, &mut e).is_null());
    expect(status, &e, INTERVADE_STATUS_NULL_POINTER, "target");
    assert!(intervade_robot_new(0, 0.3, &limits, &target, null(), &mut status, &mut e).is_null());
    expect(status, &e, INTERVADE_STATUS_NULL_POINTER, "config");
    let r = intervade_robot_new(0, 0.3, &limits, &target, &config, null_mut(), null_mut());
    assert!(!r.is_null());
    let (mut d, mut m) = (intervade_agent_decision::default(), intervade_message::default());
    let decide = |own: *const intervade_measured,
                  msgs: *const intervade_message,
                  movers: *const intervade_mover,
                  obstacles: *const intervade_obstacle,
                  d: *mut intervade_agent_decision,
                  m: *mut intervade_message,
                  e: &mut intervade_error| {
        intervade_robot_decide(r, own, msgs, 1, movers, 1, obstacles, 1, 0.0, d, m, e)
    };
    let msg = intervade_message {
        id: 1,
        radius: 0.3,
        limits,
        state: state_at(Vec3::new(1.0, 0.0, 0.0)),
        ..Default::default()
    };
    let mover = intervade_mover { id: 2, radius: 0.3, limits, state: state_at(Vec3::new(0.0, 2.0, 0.0)) };
    let obstacle = intervade_obstacle {
        id: 3,
        kind: 0,
        radius: 0.2,
        center: c_vec(Vec3::new(-2.0, 0.0, 0.0)),
        ..Default::default()
    };
    ok(decide(&state, &msg, &mover, &obstacle, &mut d, &mut m, &mut e), &e);
    expect(decide(null(), &msg, &mover, &obstacle, &mut d, &mut m, &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "own");
    expect(
        decide(&state, null(), &mover, &obstacle, &mut d, &mut m, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "messages",
    );
    expect(
        decide(&state, &msg, null(), &obstacle, &mut d, &mut m, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "movers",
    );
    expect(
        decide(&state, &msg, &mover, null(), &mut d, &mut m, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "obstacles",
    );
    expect(
        decide(&state, &msg, &mover, &obstacle, null_mut(), &mut m, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "out",
    );
    expect(
        decide(&state, &msg, &mover, &obstacle, &mut d, null_mut(), &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "message_out",
    );
    // Empty arrays may be NULL.
    ok(intervade_robot_decide(r, &state, null(), 0, null(), 0, null(), 0, 0.0, &mut d, &mut m, &mut e), &e);
    expect(
        intervade_robot_decide(null_mut(), &state, null(), 0, null(), 0, null(), 0, 0.0, &mut d, &mut m, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "robot",
    );
    expect(intervade_robot_announce(r, &state, null_mut(), &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "out");
    expect(intervade_robot_announce(r, null(), &mut m, &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "own");
    let mut count = 0;
    let mut ids = [0u64; 1];
    expect(
        intervade_robot_waiting_for(r, &state, null(), 0, null(), 0, null(), 0, 0.0, null_mut(), 1, &mut count, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "ids_out",
    );
    expect(
        intervade_robot_waiting_for(
            r,
            &state,
            null(),
            0,
            null(),
            0,
            null(),
            0,
            0.0,
            ids.as_mut_ptr(),
            1,
            null_mut(),
            &mut e,
        ),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "count_out",
    );
    ok(
        intervade_robot_waiting_for(r, &state, null(), 0, null(), 0, null(), 0, 0.0, null_mut(), 0, &mut count, &mut e),
        &e,
    );
    expect(intervade_robot_set_target(r, null(), &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "target");
    intervade_robot_free(r);
}

#[test]
fn nan_negative_and_unknown_codes_name_their_field() {
    let d = default_config();
    let mut e = new_error();
    let mut status = INTERVADE_STATUS_OK;
    let mut bad_config = |c: intervade_swarm_config, field: &str| {
        assert!(intervade_swarm_new(&c, &mut status, &mut e).is_null(), "{field}");
        expect(status, &e, INTERVADE_STATUS_INVALID_ARGUMENT, field);
    };
    let with_interval = |f: &dyn Fn(&mut intervade_swarm_interval_params)| {
        let mut c = d;
        f(&mut c.interval);
        c
    };
    bad_config(intervade_swarm_config { dt: f64::NAN, ..d }, "config.dt");
    bad_config(intervade_swarm_config { horizon: -1.0, ..d }, "config.horizon");
    bad_config(intervade_swarm_config { margin: -0.1, ..d }, "config.margin");
    bad_config(intervade_swarm_config { sensing_range: f64::NAN, ..d }, "config.sensing_range");
    bad_config(intervade_swarm_config { max_rounds: 0, ..d }, "config.max_rounds");
    bad_config(intervade_swarm_config { method: 6, ..d }, "config.method");
    bad_config(intervade_swarm_config { method: -1, ..d }, "config.method");
    bad_config(intervade_swarm_config { strategy: 4, ..d }, "config.strategy");
    bad_config(intervade_swarm_config { undecided: 2, ..d }, "config.undecided");
    bad_config(with_interval(&|i| i.fallback = 2), "config.interval.fallback");
    bad_config(with_interval(&|i| i.preference = 7), "config.interval.preference");
    bad_config(with_interval(&|i| i.continuation = 3), "config.interval.continuation");
    bad_config(with_interval(&|i| i.refine = -1), "config.interval.refine");
    bad_config(with_interval(&|i| i.buffer = f64::NAN), "config.interval.buffer");
    bad_config(with_interval(&|i| i.time_slices = 0), "config.interval.time_slices");
    bad_config(
        intervade_swarm_config { orca: intervade_swarm_orca_params { time_horizon: -1.0, ..d.orca }, ..d },
        "config.orca.time_horizon",
    );
    bad_config(
        intervade_swarm_config { potential: intervade_swarm_potential_params { range: 0.0, ..d.potential }, ..d },
        "config.potential.range",
    );

    let (s, limits, state, target) = small_swarm();
    let mut id = 0;
    let negative = intervade_limits { speed_max: -1.0, ..limits };
    let nan_state = intervade_measured { time: f64::NAN, ..state };
    let mut nan_position = state;
    nan_position.state.position.x.lo = f64::NAN;
    let unknown_target = intervade_target { kind: 2, ..target };
    let nan_goal = intervade_target { value: intervade_vec3 { x: f64::NAN, y: 0.0, z: 0.0 }, ..target };
    let add =
        |radius: f64, l: &intervade_limits, st: &intervade_measured, t: &intervade_target, e: &mut intervade_error| {
            let mut id = 0;
            intervade_swarm_add_agent(s, radius, l, st, t, &mut id, e)
        };
    // The next id is 3: the swarm names the would-be agent.
    expect(add(-0.3, &limits, &state, &target, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "agents[3].radius");
    expect(add(f64::NAN, &limits, &state, &target, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "agents[3].radius");
    expect(
        add(0.3, &negative, &state, &target, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].limits.speed_max",
    );
    expect(
        add(0.3, &limits, &nan_state, &target, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].state.time",
    );
    expect(
        add(0.3, &limits, &nan_position, &target, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].state.sensed.position.x",
    );
    expect(add(0.3, &limits, &state, &unknown_target, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "target.kind");
    expect(add(0.3, &limits, &state, &nan_goal, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "agents[3].goal");
    expect(
        intervade_swarm_add_random_mover(s, -1.0, &limits, &state, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].radius",
    );
    expect(
        intervade_swarm_add_random_mover(s, 0.3, &negative, &state, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].limits.speed_max",
    );
    let empty = intervade_ibox3 { x: intervade_interval { lo: 1.0, hi: 0.0 }, ..c_box(&IBox3::ZERO) };
    let b = c_box(&IBox3::ZERO);
    expect(
        intervade_swarm_add_constant_velocity_mover(s, 0.3, 0.0, &empty, &b, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].position.x",
    );
    expect(
        intervade_swarm_add_constant_velocity_mover(s, 0.3, f64::NAN, &b, &b, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].time",
    );
    let backwards = [
        intervade_waypoint { t: 1.0, position: c_vec(Vec3::ZERO) },
        intervade_waypoint { t: 0.5, position: c_vec(Vec3::ZERO) },
    ];
    expect(
        intervade_swarm_add_waypoints_mover(s, 0.3, backwards.as_ptr(), 2, 0.0, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].waypoints[1].t",
    );
    expect(
        intervade_swarm_add_waypoints_mover(s, 0.3, backwards.as_ptr(), 0, 0.0, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].waypoints",
    );
    expect(
        intervade_swarm_add_sphere(s, c_vec(Vec3::ZERO), -0.5, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].radius",
    );
    let nan = intervade_vec3 { x: f64::NAN, y: 0.0, z: 0.0 };
    expect(
        intervade_swarm_add_sphere(s, nan, 0.5, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].obstacle.position",
    );
    let (lo, hi) = (c_vec(Vec3::new(1.0, 0.0, 0.0)), c_vec(Vec3::ZERO));
    expect(
        intervade_swarm_add_box(s, lo, hi, &mut id, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[3].obstacle.aabb",
    );
    expect(
        intervade_swarm_set_state(s, 0, &nan_state, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[0].state.time",
    );
    expect(intervade_swarm_set_goal(s, 0, nan, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "agents[0].goal");
    expect(
        intervade_swarm_set_preferred_velocity(s, 0, nan, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[0].preferred_velocity",
    );
    expect(
        intervade_swarm_set_random_mover(s, 1, &negative, &state, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[1].limits.speed_max",
    );
    expect(intervade_swarm_decide(s, f64::NAN, null_mut(), &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "now");
    // Nothing was added by the failed calls: the next id is still 3.
    ok(intervade_swarm_add_sphere(s, c_vec(Vec3::new(5.0, 5.0, 0.0)), 0.5, &mut id, &mut e), &e);
    assert_eq!(id, 3);
    let mut l = intervade_limits::default();
    expect(
        intervade_holonomic_limits(f64::NAN, 0.1, &mut l, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "speed_max",
    );
    expect(intervade_holonomic_limits(1.0, 0.0, &mut l, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "dt");
    intervade_swarm_free(s);

    // The robot and what it is given.
    let mut rb = |radius: f64, l: &intervade_limits, t: &intervade_target, c: &intervade_swarm_config, field: &str| {
        assert!(intervade_robot_new(0, radius, l, t, c, &mut status, &mut e).is_null());
        expect(status, &e, INTERVADE_STATUS_INVALID_ARGUMENT, field);
    };
    rb(-0.3, &limits, &target, &d, "radius");
    rb(0.3, &negative, &target, &d, "limits.speed_max");
    rb(0.3, &limits, &unknown_target, &d, "target.kind");
    rb(0.3, &limits, &nan_goal, &d, "goal");
    rb(0.3, &limits, &target, &intervade_swarm_config { method: 99, ..d }, "config.method");
    let r = intervade_robot_new(0, 0.3, &limits, &target, &d, null_mut(), null_mut());
    let msg = intervade_message {
        id: 1,
        radius: 0.3,
        limits,
        state: state_at(Vec3::new(1.0, 0.0, 0.0)),
        ..Default::default()
    };
    let mover = intervade_mover { id: 2, radius: 0.3, limits, state: state_at(Vec3::new(0.0, 2.0, 0.0)) };
    let obstacle = intervade_obstacle {
        id: 3,
        kind: 0,
        radius: 0.2,
        center: c_vec(Vec3::new(-2.0, 0.0, 0.0)),
        ..Default::default()
    };
    let mut decide = |own: intervade_measured,
                      m: intervade_message,
                      v: intervade_mover,
                      o: intervade_obstacle,
                      now: f64,
                      field: &str| {
        let (mut d, mut out) = (intervade_agent_decision::default(), intervade_message::default());
        let st = intervade_robot_decide(r, &own, &m, 1, &v, 1, &o, 1, now, &mut d, &mut out, &mut e);
        if field.is_empty() {
            ok(st, &e);
        } else {
            expect(st, &e, INTERVADE_STATUS_INVALID_ARGUMENT, field);
        }
    };
    decide(state, msg, mover, obstacle, 0.0, "");
    decide(state, msg, mover, obstacle, f64::NAN, "now");
    decide(nan_state, msg, mover, obstacle, 0.0, "own.time");
    decide(state, intervade_message { radius: -1.0, ..msg }, mover, obstacle, 0.0, "messages[0].radius");
    decide(state, intervade_message { limits: negative, ..msg }, mover, obstacle, 0.0, "messages[0].limits.speed_max");
    decide(state, intervade_message { state: nan_state, ..msg }, mover, obstacle, 0.0, "messages[0].state.time");
    decide(state, intervade_message { has_command: 2, ..msg }, mover, obstacle, 0.0, "messages[0].has_command");
    decide(state, intervade_message { continuation: 3, ..msg }, mover, obstacle, 0.0, "messages[0].continuation");
    let nan_command = intervade_c::intervade_command { speed: f64::NAN, yaw: 0.0, pitch: 0.0 };
    decide(
        state,
        intervade_message { has_command: 1, command: nan_command, ..msg },
        mover,
        obstacle,
        0.0,
        "messages[0].command",
    );
    decide(state, msg, intervade_mover { radius: -1.0, ..mover }, obstacle, 0.0, "movers[0].radius");
    decide(state, msg, intervade_mover { limits: negative, ..mover }, obstacle, 0.0, "movers[0].limits.speed_max");
    decide(state, msg, intervade_mover { state: nan_state, ..mover }, obstacle, 0.0, "movers[0].state.time");
    decide(state, msg, mover, intervade_obstacle { radius: -1.0, ..obstacle }, 0.0, "obstacles[0].radius");
    decide(state, msg, mover, intervade_obstacle { kind: 2, ..obstacle }, 0.0, "obstacles[0].kind");
    decide(state, msg, mover, intervade_obstacle { center: nan, ..obstacle }, 0.0, "obstacles[0].center");
    decide(state, msg, mover, intervade_obstacle { kind: 1, min: lo, max: hi, ..obstacle }, 0.0, "obstacles[0].min");
    let mut m = intervade_message::default();
    expect(intervade_robot_announce(r, &nan_state, &mut m, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "own.time");
    expect(intervade_robot_set_target(r, &nan_goal, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "goal");
    expect(
        intervade_robot_set_target(r, &unknown_target, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "target.kind",
    );
    ok(intervade_robot_set_target(r, &c_target(&Target::Velocity(Vec3::new(0.1, 0.0, 0.0))), &mut e), &e);
    intervade_robot_free(r);
}

#[test]
fn unknown_ids_indices_and_handles_are_reported() {
    let (s, limits, state, _) = small_swarm();
    let mut e = new_error();
    expect(intervade_swarm_set_state(s, 99, &state, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "agents[99]");
    expect(
        intervade_swarm_set_goal(s, 99, c_vec(Vec3::ZERO), &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[99]",
    );
    expect(intervade_swarm_remove(s, 99, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "agents[99]");
    // The wrong kind of member: a mover is not an agent, an agent not a mover.
    expect(intervade_swarm_set_state(s, 1, &state, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "agents[1]");
    assert_eq!(text(&e.reason), "is not a cooperative agent");
    expect(
        intervade_swarm_set_random_mover(s, 0, &limits, &state, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[0]",
    );
    assert_eq!(text(&e.reason), "is not a mover");
    expect(
        intervade_swarm_set_preferred_velocity(s, 2, c_vec(Vec3::ZERO), &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "agents[2]",
    );
    // Removed: its id is unknown from then on.
    ok(intervade_swarm_remove(s, 2, &mut e), &e);
    expect(intervade_swarm_remove(s, 2, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "agents[2]");

    // Decisions: none before deciding; indices past the end.
    let mut d = intervade_agent_decision::default();
    let (mut id, mut model, mut n) = (0, 0, usize::MAX);
    ok(intervade_swarm_decision_count(s, &mut n, &mut e), &e);
    assert_eq!(n, 0);
    expect(intervade_swarm_decision(s, 0, &mut d, &mut e), &e, INTERVADE_STATUS_OUT_OF_RANGE, "index");
    let mut rounds = 0;
    ok(intervade_swarm_decide(s, 0.0, &mut rounds, &mut e), &e);
    assert_eq!(rounds, 1);
    ok(intervade_swarm_decision_count(s, &mut n, &mut e), &e);
    assert_eq!(n, 1);
    ok(intervade_swarm_decision(s, 0, &mut d, &mut e), &e);
    assert_eq!((d.id, d.round, d.against_count), (0, 1, 1)); // the random mover; the sphere was removed
    ok(intervade_swarm_decision_against(s, 0, 0, &mut id, &mut model, &mut e), &e);
    assert_eq!((id, model), (1, intervade_model::INTERVADE_MODEL_RANDOM as i32));
    expect(intervade_swarm_decision(s, 1, &mut d, &mut e), &e, INTERVADE_STATUS_OUT_OF_RANGE, "index");
    expect(
        intervade_swarm_decision_against(s, 1, 0, &mut id, &mut model, &mut e),
        &e,
        INTERVADE_STATUS_OUT_OF_RANGE,
        "index",
    );
    expect(
        intervade_swarm_decision_against(s, 0, 1, &mut id, &mut model, &mut e),
        &e,
        INTERVADE_STATUS_OUT_OF_RANGE,
        "k",
    );
    // A failed decide leaves no decisions to read.
    expect(intervade_swarm_decide(s, f64::INFINITY, null_mut(), &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "now");
    ok(intervade_swarm_decision_count(s, &mut n, &mut e), &e);
    assert_eq!(n, 0);

    // A handle of the other type is recognised, not used.
    let target = c_target(&Target::Goal(Vec3::ZERO));
    let r = intervade_robot_new(0, 0.3, &limits, &target, &default_config(), null_mut(), null_mut());
    expect(intervade_swarm_decide(r.cast(), 0.0, null_mut(), &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "swarm");
    assert_eq!(text(&e.reason), "is not a live intervade_swarm (freed, or not made by intervade_swarm_new)");
    let mut m = intervade_message::default();
    expect(intervade_robot_announce(s.cast(), &state, &mut m, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "robot");
    intervade_swarm_free(r.cast()); // not a swarm: left alone
    expect(
        intervade_robot_decision_against(r, 0, &mut id, &mut model, &mut e),
        &e,
        INTERVADE_STATUS_OUT_OF_RANGE,
        "robot",
    );
    // Misaligned handles.
    let odd = (s as usize + 1) as *mut intervade_swarm;
    expect(intervade_swarm_decide(odd, 0.0, null_mut(), &mut e), &e, INTERVADE_STATUS_MISALIGNED, "swarm");
    // Capacity of waiting_for's output: the count is given, the first ids written.
    let own = state_at(Vec3::ZERO);
    let r2 = intervade_robot_new(1, 0.3, &limits, &target, &default_config(), null_mut(), null_mut());
    let mut board = [intervade_message::default(); 2];
    ok(intervade_robot_announce(r, &own, &mut board[0], &mut e), &e);
    ok(intervade_robot_announce(r2, &state_at(Vec3::new(0.8, 0.0, 0.0)), &mut board[1], &mut e), &e);
    let (low, low_own) =
        if board[0].priority > board[1].priority { (r2, state_at(Vec3::new(0.8, 0.0, 0.0))) } else { (r, own) };
    let mut count = 0;
    let null_ids = null_mut();
    let st = intervade_robot_waiting_for(
        low,
        &low_own,
        board.as_ptr(),
        2,
        null(),
        0,
        null(),
        0,
        0.0,
        null_ids,
        0,
        &mut count,
        &mut e,
    );
    expect(st, &e, INTERVADE_STATUS_CAPACITY, "capacity");
    assert_eq!(count, 1, "the lower-priority robot waits for the other");
    intervade_robot_free(r);
    intervade_robot_free(r2);
    intervade_swarm_free(s);
}

/// How long the two threads of the busy-handle test try to meet.
const LONGEST: std::time::Duration = std::time::Duration::from_secs(20);

/// A handle serves one call at a time: a call while another thread's runs fails, naming the
/// handle, instead of racing.
#[test]
#[cfg_attr(
    miri,
    ignore = "a timed 2 s loop of 60-agent swarm decisions; the busy flag is covered under Miri by swarm::handles::tests and tests/workspace_abi.rs"
)]
fn a_handle_in_use_by_another_thread_is_refused() {
    #[derive(Clone, Copy)]
    struct Shared(*mut intervade_swarm);
    // SAFETY (of the test's sharing): the library's busy flag is what is under test; every
    // access goes through the ABI.
    #[allow(unsafe_code)]
    unsafe impl Send for Shared {}
    let mut e = new_error();
    let s = intervade_swarm_new(&default_config(), null_mut(), &mut e);
    let limits = c_limits(&holonomic(1.0, 0.125));
    for i in 0..60 {
        let a = std::f64::consts::TAU * i as f64 / 60.0;
        let p = Vec3::new(6.0 * a.cos(), 6.0 * a.sin(), 0.0);
        let mut id = 0;
        ok(
            intervade_swarm_add_agent(
                s,
                0.3,
                &limits,
                &state_at(p),
                &c_target(&Target::Goal(p * -1.0)),
                &mut id,
                &mut e,
            ),
            &e,
        );
    }
    let shared = Shared(s);
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let stop2 = stop.clone();
    let worker = std::thread::spawn(move || {
        let shared = shared;
        let mut e = new_error();
        // Deciding until the other thread has met it (a fixed count could end before that
        // thread is even scheduled, on a loaded machine), at most 20 s.
        let start = std::time::Instant::now();
        while !stop2.load(std::sync::atomic::Ordering::Relaxed) && start.elapsed() < LONGEST {
            let st = intervade_swarm_decide(shared.0, 0.0, null_mut(), &mut e);
            assert!(st == INTERVADE_STATUS_OK || (st == INTERVADE_STATUS_BUSY && text(&e.field) == "swarm"));
        }
    });
    let (mut busy, mut fine) = (0, 0);
    let start = std::time::Instant::now();
    while start.elapsed() < LONGEST && busy == 0 {
        let mut n = 0;
        let st = intervade_swarm_decision_count(s, &mut n, &mut e);
        match st {
            INTERVADE_STATUS_OK => fine += 1,
            _ => {
                expect(st, &e, INTERVADE_STATUS_BUSY, "swarm");
                assert!(text(&e.reason).starts_with("is in use by another call"));
                busy += 1;
            }
        }
    }
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    worker.join().unwrap();
    println!("{busy} calls refused while in use, {fine} served");
    if std::thread::available_parallelism().map_or(1, |n| n.get()) > 1 {
        assert!(busy > 0, "two threads on one handle met at least once in 20 s");
    }
    intervade_swarm_free(s);
}

// --- Localisation --------------------------------------------------------------------------

/// The ABI's estimate is the Rust one, bit for bit.
#[track_caller]
fn same_measured(c: &intervade_measured, r: &Measured) {
    let bits = |m: &intervade_measured| {
        let s = &m.state;
        let p = &s.position;
        [m.time, p.x.lo, p.x.hi, p.y.lo, p.y.hi, p.z.lo, p.z.hi, s.speed.lo, s.speed.hi, s.yaw.lo, s.yaw.hi]
            .into_iter()
            .chain([s.pitch.lo, s.pitch.hi])
            .map(f64::to_bits)
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(c), bits(&c_measured(r)));
}

/// A robot at rest measured with noise (±0.05 m on x and y) for 12 steps, through the ABI
/// and the Rust `Localiser` made from the same settings; one step without a recorded command
/// and one late measurement (past `dt`) on the way. Returns the last estimate's x width.
fn localiser_equals_rust(execution: ExecutionError) -> f64 {
    let mut config = SwarmConfig { dt: 0.1, horizon: 0.2, ..SwarmConfig::default() };
    config.interval.execution = execution;
    let mut c_cfg = c_config(&config);
    let ExecutionError { delay, speed, heading, position, position_rate } = execution;
    c_cfg.interval.execution = intervade_execution_error { delay, speed, heading, position, position_rate };
    let mut e = new_error();
    let mut status = INTERVADE_STATUS_PANIC;
    let c = intervade_localiser_new(&c_cfg, &mut status, &mut e);
    ok(status, &e);
    assert!(!c.is_null());
    let mut rust = Localiser::of(&config).unwrap();
    let truth = AgentState::new(Vec3::new(1.0, -2.0, 0.5), 0.0, 0.3, 0.0).unwrap();
    let rest = Command::new(0.0, 0.3, 0.0);
    let c_rest = intervade_c::intervade_command { speed: rest.speed, yaw: rest.yaw, pitch: rest.pitch };
    let mut noise = Noise(0x5EED_1234);
    let mut now = 0.0;
    let mut last = f64::NAN;
    for step in 0..12 {
        let m = measured(&truth, now, 0.05, &mut noise);
        let r = rust.localise(m).unwrap();
        let mut out = intervade_measured::default();
        ok(intervade_localiser_localise(c, &c_measured(&m), &mut out, &mut e), &e);
        same_measured(&out, &r);
        assert!(r.state.position.contains(truth.position), "step {step}: {r:?}");
        assert!(r.state.position.x.width() <= m.state.position.x.width(), "step {step}");
        last = r.state.position.x.width().max(r.state.position.y.width());
        if step != 4 {
            rust.executes(rest).unwrap();
            ok(intervade_localiser_executes(c, &c_rest, &mut e), &e);
        }
        now += if step == 8 { 2.5 * config.dt } else { config.dt };
    }
    intervade_localiser_free(c);
    last
}

#[test]
fn the_localiser_through_the_abi_localises_as_the_rust_localiser() {
    // The measurement's box is 0.1 m wide: a robot at rest is narrowed well below it.
    let exact = localiser_equals_rust(ExecutionError::ZERO);
    assert!(exact < 0.05, "{exact}");
    let declared = ExecutionError { delay: 0.02, speed: 0.01, heading: 0.01, position: 0.002, position_rate: 0.001 };
    let loose = localiser_equals_rust(declared);
    println!("last estimate width: {exact} m (exact execution), {loose} m (declared execution error)");
    assert!(loose < 0.1 && loose >= exact, "{loose} (exact: {exact})");
}

#[test]
fn the_localiser_reports_null_pointers_nan_bad_handles_and_configs() {
    let mut e = new_error();
    let mut status = INTERVADE_STATUS_OK;
    let d = default_config();
    // The settings: NULL, and the swarm's checks under `config`.
    assert!(intervade_localiser_new(null(), &mut status, &mut e).is_null());
    expect(status, &e, INTERVADE_STATUS_NULL_POINTER, "config");
    let mut bad = |c: intervade_swarm_config, field: &str| {
        assert!(intervade_localiser_new(&c, &mut status, &mut e).is_null(), "{field}");
        expect(status, &e, INTERVADE_STATUS_INVALID_ARGUMENT, field);
    };
    bad(intervade_swarm_config { dt: f64::NAN, ..d }, "config.dt");
    bad(intervade_swarm_config { dt: 0.0, ..d }, "config.dt");
    bad(intervade_swarm_config { method: 99, ..d }, "config.method");
    let mut negative = d;
    negative.interval.execution.speed = -1.0;
    bad(negative, "config.interval.execution.speed");
    assert!(intervade_localiser_new(null(), null_mut(), null_mut()).is_null(), "status and error may be NULL");

    let l = intervade_localiser_new(&d, null_mut(), null_mut());
    assert!(!l.is_null());
    let state = state_at(Vec3::ZERO);
    let mut out = intervade_measured::default();
    let command = intervade_c::intervade_command::default();
    // NULL pointers, on their parameter.
    expect(
        intervade_localiser_localise(null_mut(), &state, &mut out, &mut e),
        &e,
        INTERVADE_STATUS_NULL_POINTER,
        "localiser",
    );
    expect(intervade_localiser_localise(l, null(), &mut out, &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "measured");
    expect(intervade_localiser_localise(l, &state, null_mut(), &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "out");
    expect(intervade_localiser_executes(null_mut(), &command, &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "localiser");
    expect(intervade_localiser_executes(l, null(), &mut e), &e, INTERVADE_STATUS_NULL_POINTER, "command");
    assert_eq!(intervade_localiser_executes(l, null(), null_mut()), INTERVADE_STATUS_NULL_POINTER);
    intervade_localiser_free(null_mut());
    // NaN and other bad values, named by the swarm's checks.
    let nan_time = intervade_measured { time: f64::NAN, ..state };
    expect(
        intervade_localiser_localise(l, &nan_time, &mut out, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "measured.time",
    );
    let mut nan_position = state;
    nan_position.state.position.x.lo = f64::NAN;
    expect(
        intervade_localiser_localise(l, &nan_position, &mut out, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "measured.sensed.position.x",
    );
    let mut empty = state;
    empty.state.position.y = intervade_interval { lo: 1.0, hi: 0.0 };
    expect(
        intervade_localiser_localise(l, &empty, &mut out, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "measured.sensed.position.y",
    );
    for (c, field) in [
        (intervade_c::intervade_command { speed: f64::NAN, ..command }, "command.speed"),
        (intervade_c::intervade_command { speed: -1.0, ..command }, "command.speed"),
        (intervade_c::intervade_command { yaw: f64::INFINITY, ..command }, "command.yaw"),
        (intervade_c::intervade_command { pitch: 2.0, ..command }, "command.pitch"),
    ] {
        expect(intervade_localiser_executes(l, &c, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, field);
    }
    // Failed calls changed nothing: the first estimate is the first measurement.
    ok(intervade_localiser_localise(l, &state, &mut out, &mut e), &e);
    assert_eq!(out, state);

    // A handle of another type is recognised, not used, and not freed as a localiser; a
    // localiser is not a robot nor a swarm.
    let limits = c_limits(&holonomic(1.0, 0.125));
    let target = c_target(&Target::Goal(Vec3::ZERO));
    let r = intervade_robot_new(0, 0.3, &limits, &target, &d, null_mut(), null_mut());
    let s = intervade_swarm_new(&d, null_mut(), null_mut());
    for other in [r.cast::<intervade_localiser>(), s.cast()] {
        expect(
            intervade_localiser_localise(other, &state, &mut out, &mut e),
            &e,
            INTERVADE_STATUS_INVALID_ARGUMENT,
            "localiser",
        );
        assert_eq!(
            text(&e.reason),
            "is not a live intervade_localiser (freed, or not made by intervade_localiser_new)"
        );
        expect(
            intervade_localiser_executes(other, &command, &mut e),
            &e,
            INTERVADE_STATUS_INVALID_ARGUMENT,
            "localiser",
        );
        intervade_localiser_free(other); // not a localiser: left alone
    }
    let mut m = intervade_message::default();
    ok(intervade_robot_announce(r, &state, &mut m, &mut e), &e); // still a live robot
    expect(intervade_robot_announce(l.cast(), &state, &mut m, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "robot");
    expect(intervade_swarm_decide(l.cast(), 0.0, null_mut(), &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "swarm");
    intervade_robot_free(l.cast()); // not a robot: left alone
    intervade_swarm_free(l.cast());
    ok(intervade_localiser_executes(l, &command, &mut e), &e); // still a live localiser
                                                               // A misaligned handle.
    let odd = (l as usize + 1) as *mut intervade_localiser;
    expect(intervade_localiser_executes(odd, &command, &mut e), &e, INTERVADE_STATUS_MISALIGNED, "localiser");
    intervade_localiser_free(odd); // misaligned: nothing
    intervade_robot_free(r);
    intervade_swarm_free(s);
    intervade_localiser_free(l);
}
