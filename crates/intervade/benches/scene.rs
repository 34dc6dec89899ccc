//! The benchmark scene, shared by the criterion bench and the instruction-count example.

use intervade::{Agent, AgentState, Command, Limits, Secondary, Vec3};

pub const DT: f64 = 0.125;

pub fn limits() -> Limits {
    Limits::new(0.0, 2.0, 4.0, 2.0, 1.0, 0.5).unwrap()
}

pub fn agent() -> Agent {
    Agent::new(AgentState::new(Vec3::ZERO, 1.5, 0.0, 0.0).unwrap(), limits(), 0.5).unwrap()
}

/// Ten neighbours around a robot heading +x: random movers, constant-velocity movers,
/// spheres and a box, several of them close enough to constrain the command.
pub fn neighbours() -> Vec<(Vec3, Vec3)> {
    (0..10)
        .map(|i| {
            let a = 0.35 + i as f64 * 0.628;
            let r = 1.9 + 0.2 * i as f64;
            let p = Vec3::new(r * a.cos(), r * a.sin(), 0.1 * (i % 3) as f64);
            (p, Vec3::direction(a + 3.0, 0.0) * 1.0)
        })
        .collect()
}

pub fn secondaries() -> Vec<Secondary<'static>> {
    neighbours()
        .into_iter()
        .enumerate()
        .map(|(i, (p, v))| match i % 4 {
            0 | 1 => {
                let c = Command::from_velocity(v);
                Secondary::random(AgentState::new(p, c.speed, c.yaw, c.pitch).unwrap(), limits(), DT, 0.5).unwrap()
            }
            2 => Secondary::constant_velocity(p, v, 0.5).unwrap(),
            _ if i == 3 => Secondary::aabb(p - Vec3::new(0.2, 0.2, 0.2), p + Vec3::new(0.2, 0.2, 0.2)).unwrap(),
            _ => Secondary::sphere(p, 0.5).unwrap(),
        })
        .collect()
}
