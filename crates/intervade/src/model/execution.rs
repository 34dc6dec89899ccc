//! The declared execution error of a robot: how far its body may deviate from the command it
//! was given (`docs/guarantee.md`, "Execution error"). Like a secondary's limits, it is the
//! user's claim; a proof holds for every execution within it.

use super::CommandBox;
use crate::error::{non_negative, Error};
use crate::interval::{down, up, Interval};
use crate::real::{Real, FRAC_PI_2, PI};

/// Bounds of the execution error (all `>= 0`; all 0, the default, is exact execution).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct ExecutionError {
    /// Delay (s): a command reaches the body up to this late, and until then the body keeps
    /// its previous velocity (the state's speed, yaw and pitch).
    pub delay: Real,
    /// Speed error (m/s): `|actual − commanded speed| <= speed` at every instant.
    pub speed: Real,
    /// Heading error (rad): the actual yaw and pitch each within `± heading` of the commanded
    /// ones at every instant (the pitch within `[−π/2, π/2]`).
    pub heading: Real,
    /// Tracking tube at the decision (m): an extra deviation of the position, a ball of radius
    /// `position + position_rate·t` at time `t` after the decision.
    pub position: Real,
    /// Growth of the tracking tube (m/s).
    pub position_rate: Real,
}

impl ExecutionError {
    /// No error: the command is executed exactly.
    pub const ZERO: Self = Self { delay: 0.0, speed: 0.0, heading: 0.0, position: 0.0, position_rate: 0.0 };

    /// Checks every field (`field` names them under `prefix`, e.g. `config.execution`).
    pub fn validate(&self) -> Result<(), Error> {
        self.validate_as([
            "config.execution.delay",
            "config.execution.speed",
            "config.execution.heading",
            "config.execution.position",
            "config.execution.position_rate",
        ])
    }

    /// [`ExecutionError::validate`] naming the fields `names` (delay, speed, heading,
    /// position, position_rate): the same checks where the bound sits elsewhere (a
    /// cooperative neighbour's).
    pub fn validate_as(&self, names: [&'static str; 5]) -> Result<(), Error> {
        let values = [self.delay, self.speed, self.heading, self.position, self.position_rate];
        for (name, value) in names.into_iter().zip(values) {
            non_negative(name, value)?;
        }
        Ok(())
    }

    /// Whether every bound is 0: then no test changes, bit for bit.
    pub fn is_zero(&self) -> bool {
        *self == Self::ZERO
    }

    /// The commands the body may execute for commands of `b`: speeds `± speed` (at least 0),
    /// yaws and pitches `± heading` (the pitch within `[−π/2, π/2]`), rounded outward.
    pub fn widen(&self, b: &CommandBox) -> CommandBox {
        // Beyond π of heading error every yaw is possible: capped, so yaws stay near the box.
        let h = self.heading.min(PI);
        let widen = |i: Interval, e: Real| Interval::new_unchecked(down(i.lo - e), up(i.hi + e));
        let speed = widen(b.speed, self.speed);
        let pitch = widen(b.pitch, h);
        CommandBox {
            speed: Interval::new_unchecked(speed.lo.max(0.0), speed.hi),
            yaw: widen(b.yaw, h),
            pitch: Interval::new_unchecked(pitch.lo.max(-FRAC_PI_2), pitch.hi.min(FRAC_PI_2)),
        }
    }

    /// Upper bound (m) of how far the body may be, at any time of `[0, horizon]`, from a
    /// motion of the widened box (`widen`) starting now: the inflation of every contact
    /// distance. `speed_now` is the state's speed, `speed_hi` the widened box's greatest
    /// speed, `brakes` whether the continuation brakes.
    pub fn inflation(&self, speed_now: Real, speed_hi: Real, horizon: Real, brakes: bool) -> Real {
        // Tube: |deviation| <= position + position_rate·t <= position + position_rate·H.
        let tube = up(self.position + up(self.position_rate * horizon));
        // Delay δ <= delay: x(t) = x_w(t − δ) + δ·v0 and x_w(t) − x_w(t − δ) = ∫ v_w over δ,
        // so |x(t) − x_w(t)| <= δ·(|v0| + max |v_w|) <= delay·(speed_now + speed_hi).
        let delay = up(self.delay * up(speed_now + speed_hi));
        // Braking: the braking path of the widened speeds floors at speed_min, the body may go
        // `speed` faster than its floor: ∫ |ε| <= speed·H (holding, the widened box covers it).
        let floor = if brakes { up(self.speed * horizon) } else { 0.0 };
        up(up(tube + delay) + floor)
    }
}

#[cfg(test)]
mod tests {
    use super::ExecutionError;
    use crate::interval::Interval;
    use crate::model::CommandBox;
    use crate::real::{Real, FRAC_PI_2};

    #[test]
    fn widens_outward_within_physical_ranges() {
        let e = ExecutionError { speed: 0.5, heading: 0.2, ..ExecutionError::ZERO };
        let b = CommandBox {
            speed: Interval::new_unchecked(0.25, 1.0),
            yaw: Interval::point(0.0),
            pitch: Interval::point(1.5),
        };
        let w = e.widen(&b);
        assert_eq!(w.speed.lo, 0.0);
        assert!(w.speed.hi >= 1.5 && w.yaw.lo <= -0.2 && w.yaw.hi >= 0.2);
        assert!(w.pitch.lo <= 1.3 && w.pitch.hi == FRAC_PI_2);
    }

    #[test]
    fn inflation_bounds_each_term() {
        let e = ExecutionError { delay: 0.1, speed: 0.5, heading: 0.0, position: 0.2, position_rate: 0.3 };
        let exact: Real = 0.2 + 0.3 * 2.0 + 0.1 * (1.0 + 3.0);
        assert!(e.inflation(1.0, 3.0, 2.0, false) >= exact);
        assert!(e.inflation(1.0, 3.0, 2.0, true) >= exact + 0.5 * 2.0);
        // A zero bound inflates by rounding slack alone (unused: exact execution skips it).
        assert!(ExecutionError::ZERO.inflation(1.0, 3.0, 2.0, true) < 1e-30);
    }
}
