//! Aging a measured state is sound: whatever an agent does within its limits over the age
//! (commands changing every small sub-step within its rates), its true state at the other
//! time lies in the aged box. Tried on random agents, ages both ways, and random motions.

mod common;

use common::Noise;
use intervade::{AgentState, Command, Limits, Vec3};
use intervade_swarm::Measured;

fn wrap_near(x: f64, centre: f64) -> f64 {
    use core::f64::consts::TAU;
    x - TAU * ((x - centre) / TAU).round()
}

#[test]
fn the_aged_box_contains_every_motion_within_the_limits() {
    let mut rng = Noise::new(2024);
    let mut u = move |lo: f64, hi: f64| lo + (hi - lo) * 0.5 * (rng.next() + 1.0);
    for case in 0..20_000 {
        let limits = Limits {
            speed_min: 0.0,
            speed_max: u(0.5, 3.0),
            accel_max: u(0.2, 5.0),
            yaw_rate_max: u(0.1, 3.0),
            pitch_rate_max: u(0.0, 1.0),
            pitch_max: u(0.2, 1.2),
        };
        let start = AgentState {
            position: Vec3::new(u(-50.0, 50.0), u(-50.0, 50.0), u(-5.0, 5.0)),
            speed: u(0.0, limits.speed_max),
            yaw: u(-3.1, 3.1),
            pitch: u(-limits.pitch_max, limits.pitch_max),
        };
        let age = u(0.0, 2.0);
        let backward = case % 4 == 0;
        let (t0, t1) = if backward { (age, 0.0) } else { (0.0, age) };
        let measured = Measured::exact(t0, &start);
        let aged = measured.aged(t1, &limits, limits.speed_max);
        // Integrate a random admissible motion over the age in small sub-steps.
        let (mut s, mut p) = (start, start.position);
        let n = 50;
        let h = age / n as f64;
        for _ in 0..n {
            s.speed = (s.speed + u(-1.0, 1.0) * limits.accel_max * h).clamp(limits.speed_min, limits.speed_max);
            s.yaw += u(-1.0, 1.0) * limits.yaw_rate_max * h;
            s.pitch = (s.pitch + u(-1.0, 1.0) * limits.pitch_rate_max * h).clamp(-limits.pitch_max, limits.pitch_max);
            // Backward in time, the motion runs the other way along the same velocities.
            let v = Command::new(s.speed, s.yaw, s.pitch).velocity();
            p = if backward { p - v * h } else { p + v * h };
        }
        let b = aged.position;
        assert!(b.contains(p), "case {case}: {p:?} outside {b:?}");
        assert!(aged.speed.contains(s.speed), "case {case}: speed");
        assert!(aged.yaw.contains(wrap_near(s.yaw, aged.yaw.mid())) || aged.yaw.contains(s.yaw), "case {case}: yaw");
        assert!(aged.pitch.contains(s.pitch), "case {case}: pitch");
    }
}
