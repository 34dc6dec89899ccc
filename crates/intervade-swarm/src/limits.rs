//! Limits helpers: the holonomic robot of the sphere case, expressed in the unicycle model.

use intervade::{Limits, Vec3};

/// Limits of a holonomic robot (like ORCA's) in the core's unicycle model: turn rates so large
/// that one step covers ±π in yaw and the whole pitch range, `pitch_max = π/2`, and
/// `accel_max = speed_max / dt` so any speed in `[0, speed_max]` is one step away.
pub fn holonomic(speed_max: f64, dt: f64) -> Limits {
    use core::f64::consts::{FRAC_PI_2, PI};
    Limits {
        speed_min: 0.0,
        speed_max,
        accel_max: speed_max / dt,
        // A little above π/dt so rounding never makes the range fall short of ±π.
        yaw_rate_max: 1.01 * PI / dt,
        pitch_rate_max: 1.01 * PI / dt,
        pitch_max: FRAC_PI_2,
    }
}

/// The admissible command closest to `velocity` (per dimension of the admissible box), for
/// the methods that output a velocity (ORCA, potential field, straight). A null velocity
/// keeps the current heading and brakes as hard as allowed.
pub fn clamp_velocity(agent: &intervade::Agent, velocity: Vec3, dt: f64) -> intervade::Command {
    let s = &agent.state;
    let Ok(u) = agent.admissible(dt) else {
        return intervade::Command::new(s.speed, s.yaw, s.pitch);
    };
    let wanted = if velocity.norm() > 0.0 {
        intervade::Command::from_velocity(velocity)
    } else {
        intervade::Command::new(0.0, s.yaw, s.pitch)
    };
    u.clamp(&wanted)
}
