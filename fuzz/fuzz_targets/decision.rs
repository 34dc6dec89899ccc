//! The core's decision on arbitrary numbers: an agent, its limits, up to eight secondaries of
//! every kind and a configuration of every method. It must return (a decision or an error
//! naming a field), never panic, never hang, never exceed its memory.
#![no_main]

#[path = "bytes.rs"]
mod bytes;

use bytes::Bytes;
use intervade::secondary::{ConstantVelocity, Cooperative, Motion, Obstacle, RandomMover, SensedState};
use intervade::{decide, AgentState, Command, Config, IBox3, Interval, Limits, Method, Secondary, Vec3, Workspace};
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

fn secondary(b: &mut Bytes, dt: f64) -> Option<Secondary<'static>> {
    let motion = match b.byte() % 5 {
        0 => Motion::Static(Obstacle::Point(vec3(b))),
        1 => Motion::Static(Obstacle::Aabb { min: vec3(b), max: vec3(b) }),
        2 => Motion::ConstantVelocity(ConstantVelocity { position: ibox(b), velocity: ibox(b) }),
        3 => Motion::Random(RandomMover { state: sensed(b), limits: limits(b), dt }),
        _ => {
            let mover = RandomMover { state: sensed(b), limits: limits(b), dt };
            let shared = (b.byte() % 2 == 0).then(|| Command::new(b.real(), b.real(), b.real()));
            Motion::Cooperative(Cooperative { mover, shared, brakes_after: b.byte() % 2 == 0 })
        }
    };
    Secondary::new(motion, b.real()).ok()
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let mut config = Config { dt: b.real(), horizon: b.real(), margin: b.real(), ..Config::default() };
    config.method = match b.byte() % 3 {
        0 => Method::Seed { steps: [usize::from(b.byte() % 12); 3] },
        1 => Method::Bisect { steps: [usize::from(b.byte() % 12), usize::from(b.byte() % 12), usize::from(b.byte() % 12)] },
        _ => Method::Paving { eps: b.real(), max_boxes: usize::from(b.byte()) * 16 },
    };
    config.time.max_slices = usize::from(b.byte() % 40);
    config.grid = usize::from(b.byte() % 20);
    config.refine = b.byte() % 2 == 0;
    let state = AgentState { position: vec3(&mut b), speed: b.real(), yaw: b.real(), pitch: b.real() };
    let agent = intervade::Agent { state, limits: limits(&mut b), radius: b.real() };
    let preferred = Command::new(b.real(), b.real(), b.real());
    let mut secondaries = Vec::new();
    while !b.is_empty() && secondaries.len() < 8 {
        secondaries.extend(secondary(&mut b, config.dt));
    }
    let mut ws = Workspace::<8, 4096>::new();
    let _ = decide(&agent, &preferred, &secondaries, &config, ws.buffers());
});
