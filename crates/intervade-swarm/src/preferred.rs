//! The command an agent would take with nobody around.

use crate::entity::Target;
use intervade::{Command, Limits, Vec3};

/// Toward the target. A goal is approached at most at top speed, arriving within a step,
/// and slowly enough near it that the turning circle (diameter `2·speed/yaw rate`) fits in
/// the distance left: else a vehicle that cannot turn on the spot circles its goal forever.
pub(crate) fn preferred(target: &Target, position: Vec3, heading: (f64, f64), limits: &Limits, dt: f64) -> Command {
    match *target {
        Target::Goal(goal) => {
            let circling = limits.yaw_rate_max * (goal - position).norm() / 2.0;
            Command::toward(position, goal, limits.speed_max.min(circling), dt)
        }
        Target::Velocity(v) if v.norm() > 0.0 => Command::from_velocity(v),
        Target::Velocity(_) => Command::new(0.0, heading.0, heading.1),
        Target::Command(c) => c,
    }
}
