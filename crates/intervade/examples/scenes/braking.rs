//! A braking scene in the manner of `sphere-limited` (scenarios/sphere-limited.toml): a robot
//! of radius 1.5 m with a vehicle's limits, `Continuation::Brake` over a 2.25 s horizon, among
//! cooperative neighbours that have shared a command and brake after it, and two that have
//! not decided yet (random within their limits).

use intervade::secondary::{Cooperative, RandomMover, SensedState};
use intervade::{Agent, AgentState, Command, Config, Continuation, Limits, Motion, Secondary, Vec3};

pub const DT: f64 = 0.125;

pub fn limits() -> Limits {
    Limits::new(0.0, 2.0, 1.0, 1.0, 0.5, 60f64.to_radians()).unwrap()
}

pub fn agent() -> Agent {
    Agent::new(AgentState::new(Vec3::ZERO, 1.5, 0.0, 0.0).unwrap(), limits(), 1.5).unwrap()
}

/// The scenario's settings: braking continuation, horizon `2·dt + speed_max/accel_max`, the
/// library's defaults otherwise (8 bisection steps, 16 time slices).
pub fn config() -> Config {
    Config { horizon: 2.25, continuation: Continuation::Brake, ..Config::default() }
}

/// Eight neighbours 5.5 to 11.1 m away heading roughly at the robot; the last two (farthest)
/// have not decided yet.
pub fn secondaries() -> Vec<Secondary<'static>> {
    (0..8)
        .map(|i| {
            let a = 0.35 + i as f64 * 0.785;
            let r = 5.5 + 0.8 * i as f64;
            let p = Vec3::new(r * a.cos(), r * a.sin(), 0.2 * (i % 3) as f64);
            let c = Command::from_velocity(Vec3::direction(a + 3.0, 0.0) * 1.5);
            let state = AgentState::new(p, c.speed, c.yaw, c.pitch).unwrap();
            let mover = RandomMover { state: SensedState::exact(&state), limits: limits(), dt: DT };
            let shared = (i < 6).then_some(c);
            let motion = Motion::Cooperative(Cooperative {
                mover,
                shared,
                brakes_after: true,
                execution: intervade::ExecutionError::ZERO,
            });
            Secondary::new(motion, 1.5).unwrap()
        })
        .collect()
}
