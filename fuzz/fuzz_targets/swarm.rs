//! The per-robot decision on arbitrary messages, movers and obstacles (what a robot receives
//! over a network it does not control), then the same through the façade: a decision or an
//! error naming a field, never a panic or a hang.
#![no_main]

#[path = "bytes.rs"]
mod bytes;

use bytes::Bytes;
use intervade::secondary::{Obstacle as Shape, SensedState};
use intervade::{Command, Continuation, ExecutionError, IBox3, Interval, Limits, Vec3};
use intervade_swarm::{holonomic, Measured, Message, Mover, MoverMotion, Obstacle, Robot, Surroundings, Swarm, SwarmConfig, Target};
use libfuzzer_sys::fuzz_target;

fn vec3(b: &mut Bytes) -> Vec3 {
    Vec3::new(b.real(), b.real(), b.real())
}

fn interval(b: &mut Bytes) -> Interval {
    let (x, w) = (b.real(), b.real());
    Interval::new_unchecked(x, x + w.abs())
}

fn measured(b: &mut Bytes) -> Measured {
    let position = IBox3::new(interval(b), interval(b), interval(b));
    Measured { time: b.real(), state: SensedState { position, speed: interval(b), yaw: interval(b), pitch: interval(b) } }
}

fn limits(b: &mut Bytes) -> Limits {
    if b.byte() % 2 == 0 {
        return holonomic(b.real().abs(), 0.125);
    }
    Limits { speed_min: b.real(), speed_max: b.real(), accel_max: b.real(), yaw_rate_max: b.real(), pitch_rate_max: b.real(), pitch_max: b.real() }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let mut config = SwarmConfig { horizon: 0.125 * f64::from(1 + b.byte() % 4), seed: u64::from(b.byte()), ..SwarmConfig::default() };
    config.interval.buffer = b.real();
    config.interval.continuation = [Continuation::Hold, Continuation::Brake, Continuation::Stop][usize::from(b.byte() % 3)];
    if config.interval.continuation == Continuation::Stop {
        config.interval.fallback = intervade::Fallback::Brake;
    }
    config.max_neighbours = 1 + usize::from(b.byte() % 16);
    let Ok(robot) = Robot::new(0, b.real(), limits(&mut b), Target::Goal(vec3(&mut b)), config) else { return };
    let own = measured(&mut b);
    let mut messages = Vec::new();
    let mut movers = Vec::new();
    let mut obstacles = Vec::new();
    let mut id = 1;
    while !b.is_empty() && id < 24 {
        match b.byte() % 3 {
            0 => {
                let command = (b.byte() % 2 == 0).then(|| Command::new(b.real(), b.real(), b.real()));
                let continuation = [Continuation::Hold, Continuation::Brake, Continuation::Stop][usize::from(b.byte() % 3)];
                let state = measured(&mut b);
                let execution = ExecutionError { delay: b.real(), speed: b.real(), heading: b.real(), position: b.real(), position_rate: b.real() };
                messages.push(Message { id, priority: u64::from(b.byte()), radius: b.real(), limits: limits(&mut b), state, command, continuation, execution });
            }
            1 => {
                let motion = MoverMotion::Random { state: measured(&mut b), limits: limits(&mut b) };
                movers.push(Mover { id, radius: b.real(), motion });
            }
            _ => obstacles.push(Obstacle { id, shape: Shape::Point(vec3(&mut b)), radius: b.real() }),
        }
        id += 1;
    }
    let around = Surroundings { messages: &messages, movers: &movers, obstacles: &obstacles };
    let now = b.real();
    let _ = robot.waiting_for(&own, &around, now);
    let _ = robot.decide(&own, &around, now);
    // The façade on the same robots (messages become agents with their states).
    let Ok(mut swarm) = Swarm::new(config) else { return };
    for m in &messages {
        let _ = swarm.add_agent(m.radius, m.limits, m.state, Target::Velocity(vec3(&mut b)));
    }
    for m in &movers {
        let _ = swarm.add_mover(m.radius, m.motion.clone());
    }
    let _ = swarm.decide(now);
});
