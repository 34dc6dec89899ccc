//! The core's decision on arbitrary numbers: an agent, its limits, up to eight secondaries of
//! every kind and a configuration of every method. It must return (a decision or an error
//! naming a field), never panic, never hang, never exceed its memory. A decision's results
//! must hold together: each secondary's pieces at most `MAX_PIECES`, inside its collision
//! box (their hull) and `U`; the paving's free boxes inside `U`; a command proved free
//! outside every piece of every secondary, unless bisect's refinement tested it alone.
#![no_main]

#[path = "bytes.rs"]
mod bytes;

use bytes::Bytes;
use intervade::collision::MAX_PIECES;
use intervade::secondary::{ConstantVelocity, Cooperative, Motion, Obstacle, RandomMover, SensedState};
use intervade::{
    decide, AgentState, Command, CommandBox, Config, Continuation, Decision, Fallback, ExecutionError, IBox3, Interval, Limits, Method, Secondary, Vec3,
    Workspace,
};
use libfuzzer_sys::fuzz_target;

fn vec3(b: &mut Bytes) -> Vec3 {
    Vec3::new(b.real(), b.real(), b.real())
}

fn interval(b: &mut Bytes) -> Interval {
    let (x, w) = (b.real(), b.real());
    Interval::new_unchecked(x, x + w)
}

fn ibox(b: &mut Bytes) -> IBox3 {
    IBox3::new(interval(b), interval(b), interval(b))
}

fn limits(b: &mut Bytes) -> Limits {
    Limits {
        speed_min: b.real(),
        speed_max: b.real(),
        accel_max: b.real(),
        yaw_rate_max: b.real(),
        pitch_rate_max: b.real(),
        pitch_max: b.real(),
    }
}

fn sensed(b: &mut Bytes) -> SensedState {
    SensedState { position: ibox(b), speed: interval(b), yaw: interval(b), pitch: interval(b) }
}

/// Exact execution half the time (the common case), else any five numbers (NaN, negative...).
fn execution(b: &mut Bytes) -> ExecutionError {
    if b.byte() % 2 == 0 {
        return ExecutionError::ZERO;
    }
    ExecutionError { delay: b.real(), speed: b.real(), heading: b.real(), position: b.real(), position_rate: b.real() }
}

fn secondary(b: &mut Bytes, dt: f64) -> Option<Secondary<'static>> {
    let motion = match b.byte() % 5 {
        0 => Motion::Static(Obstacle::Point(vec3(b))),
        1 => Motion::Static(Obstacle::Aabb { min: vec3(b), max: vec3(b) }),
        2 => Motion::ConstantVelocity(ConstantVelocity { position: ibox(b), velocity: ibox(b) }),
        3 => Motion::Random(RandomMover { state: sensed(b), limits: limits(b), dt }),
        _ => {
            let mover = RandomMover { state: sensed(b), limits: limits(b), dt };
            let shared = (b.byte() % 2 == 0).then(|| Command::new(b.real(), b.real(), b.real()));
            let brakes_after = b.byte() % 2 == 0;
            Motion::Cooperative(Cooperative { mover, shared, brakes_after, execution: execution(b) })
        }
    };
    Secondary::new(motion, b.real()).ok()
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let mut config = Config { dt: b.real(), horizon: b.real(), margin: b.real(), ..Config::default() };
    config.method = match b.byte() % 3 {
        0 => Method::Seed { steps: [usize::from(b.byte() % 12); 3] },
        1 => Method::Bisect {
            steps: [usize::from(b.byte() % 12), usize::from(b.byte() % 12), usize::from(b.byte() % 12)],
        },
        _ => Method::Paving { eps: b.real(), max_boxes: usize::from(b.byte()) * 16 },
    };
    config.time.max_slices = usize::from(b.byte() % 40);
    config.grid = usize::from(b.byte() % 20);
    config.refine = b.byte() % 2 == 0;
    // Every continuation; `Stop` with a fallback it refuses too.
    (config.continuation, config.fallback) = match b.byte() % 4 {
        0 => (Continuation::Hold, Fallback::MaxClearance),
        1 => (Continuation::Brake, Fallback::Brake),
        2 => (Continuation::Stop, Fallback::Brake),
        _ => (Continuation::Stop, Fallback::MaxClearance),
    };
    config.execution = execution(&mut b);
    let state = AgentState { position: vec3(&mut b), speed: b.real(), yaw: b.real(), pitch: b.real() };
    let agent = intervade::Agent { state, limits: limits(&mut b), radius: b.real() };
    let preferred = Command::new(b.real(), b.real(), b.real());
    let mut secondaries = Vec::new();
    while !b.is_empty() && secondaries.len() < 8 {
        secondaries.extend(secondary(&mut b, config.dt));
    }
    let mut ws = Workspace::<8, 4096>::new();
    if let Ok(d) = decide(&agent, &preferred, &secondaries, &config, ws.buffers()) {
        check(&d, &config, &ws, secondaries.len());
    }
});

fn inside(b: &CommandBox, outer: &CommandBox) -> bool {
    (0..3).all(|d| outer.get(d).lo <= b.get(d).lo && b.get(d).lo <= b.get(d).hi && b.get(d).hi <= outer.get(d).hi)
}

/// Whether `c` lies in `b`, yaw as given (the decision's commands are in U's yaw range, as
/// its boxes: `CommandBox::contains` would compare yaw modulo 2π).
fn holds(b: &CommandBox, c: &Command) -> bool {
    b.speed.contains(c.speed) && b.yaw.contains(c.yaw) && b.pitch.contains(c.pitch)
}

/// The results of a decision on `n` secondaries hold together (the module comment).
fn check(d: &Decision, config: &Config, ws: &Workspace<8, 4096>, n: usize) {
    let u = &d.admissible;
    let refined = config.refine && matches!(config.method, Method::Bisect { .. });
    // The fast path reports all of U as each secondary's box: no free set was computed.
    let chosen_from_pieces = d.proved_free && !d.preferred_free;
    for (j, r) in ws.results()[..n].iter().enumerate() {
        let pieces = r.pieces.as_slice();
        assert!(pieces.len() <= MAX_PIECES, "secondary {j}: {} pieces", pieces.len());
        assert_eq!(r.collision_box, r.pieces.hull(), "secondary {j}: the box is not the pieces' hull");
        for p in pieces {
            assert!(inside(p, u), "secondary {j}: piece {p:?} outside U {u:?}");
            assert!(r.collision_box.is_some_and(|h| inside(p, &h)), "secondary {j}: piece {p:?} outside its box");
        }
        if chosen_from_pieces && !refined {
            let c = &d.command;
            assert!(!pieces.iter().any(|p| holds(p, c)), "secondary {j}: proved-free {c:?} in a piece {pieces:?}");
        }
    }
    assert!(d.free_boxes <= 4096, "{} free boxes", d.free_boxes);
    for b in &ws.free_boxes()[..d.free_boxes] {
        assert!(inside(b, u), "free box {b:?} outside U {u:?}");
    }
}
