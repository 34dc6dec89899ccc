//! Where a body is a little later: the position box of a sensed state after it executes a
//! command for `tau <= dt` seconds, within its declared execution error. A robot intersects
//! its next measurement with it (`intervade_swarm::Localiser`, `docs/guarantee.md`,
//! "Localisation"): the estimate stays inside both, so it holds the truth whenever each does.

use super::SensedState;
use crate::interval::{up, IBox3, Interval};
use crate::model::{CommandBox, ExecutionError, Vec3};
use crate::real::Real;

impl SensedState {
    /// The box holding the position `tau` seconds on of every body whose position is in this
    /// state's box, executing a command of `command` within `execution` (`tau >= 0`, at most
    /// the step the command is held). Sound for any velocity the model allows at each
    /// instant: the displacement is the integral of the velocity, so `tau` times a point of
    /// the (convex) velocity box.
    pub fn predicted_position(&self, command: &CommandBox, tau: Real, execution: &ExecutionError) -> IBox3 {
        let executed = |b: CommandBox| if execution.is_zero() { b } else { execution.widen(&b) };
        let mut velocity = executed(*command).velocity_enclosure();
        if execution.delay > 0.0 {
            // While the delay lasts the body keeps the velocity it had, as executed.
            let held = CommandBox { speed: self.speed, yaw: self.yaw, pitch: self.pitch };
            velocity = velocity.hull(executed(held).velocity_enclosure());
        }
        let moved = self.position + velocity.mul_interval(Interval::point(tau));
        // The tube moves the body off its path by d(t), |d(t)| <= position + position_rate·t,
        // and the box held the body, not the path: |d(tau) − d(0)| <= 2·position + rate·tau.
        let tube = up(up(2.0 * execution.position) + up(execution.position_rate * tau));
        if tube == 0.0 {
            moved
        } else {
            moved + IBox3::centered(Vec3::ZERO, tube)
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::interval::{IBox3, Interval};
    use crate::model::{Command, CommandBox, ExecutionError, Vec3};
    use crate::real::Real;
    use crate::secondary::SensedState;

    fn state(position: IBox3, speed: Real, yaw: Real) -> SensedState {
        SensedState { position, speed: Interval::point(speed), yaw: Interval::point(yaw), pitch: Interval::point(0.0) }
    }

    #[test]
    fn an_exact_command_moves_the_box_by_its_displacement() {
        let s = state(IBox3::centered(Vec3::new(1.0, 2.0, 0.0), 0.05), 1.0, 0.0);
        let c = Command::new(2.0, 0.5, 0.0);
        let p = s.predicted_position(&CommandBox::point(c), 0.125, &ExecutionError::ZERO);
        let centre = Vec3::new(1.0, 2.0, 0.0) + c.velocity() * 0.125;
        assert!(p.contains(centre + Vec3::new(0.05, -0.05, 0.0) * 0.999), "{p:?}");
        // Only rounding wider than the box it started as (a few ulps of the coordinates).
        let ulps = 16.0 * Real::EPSILON * 3.0;
        assert!((p.x.width() - 0.1).abs() < ulps && (p.y.width() - 0.1).abs() < ulps, "{p:?}");
    }

    #[test]
    fn a_delayed_body_may_still_move_as_it_did() {
        let s = state(IBox3::point(Vec3::ZERO), 2.0, 0.0);
        let stop = CommandBox::point(Command::new(0.0, 0.0, 0.0));
        let exact = s.predicted_position(&stop, 0.125, &ExecutionError::ZERO);
        // Stopped at once: only rounding wide.
        assert!(exact.contains(Vec3::ZERO) && exact.norm2_upper() < 1e-20, "{exact:?}");
        let delayed = ExecutionError { delay: 0.05, ..ExecutionError::ZERO };
        let p = s.predicted_position(&stop, 0.125, &delayed);
        // Going on at 2 m/s for the whole delay, 0.1 m, is inside.
        assert!(p.contains(Vec3::new(0.1, 0.0, 0.0)), "{p:?}");
    }

    #[test]
    fn the_tube_widens_it_by_its_radius_at_tau_and_at_the_start() {
        let s = state(IBox3::point(Vec3::ZERO), 0.0, 0.0);
        let rest = CommandBox::point(Command::new(0.0, 0.0, 0.0));
        let e = ExecutionError { position: 0.02, position_rate: 0.1, ..ExecutionError::ZERO };
        let p = s.predicted_position(&rest, 0.5, &e);
        // 2·0.02 + 0.1·0.5 = 0.09.
        assert!(p.contains(Vec3::new(0.09, -0.09, 0.09)) && !p.contains(Vec3::new(0.091, 0.0, 0.0)), "{p:?}");
    }
}
