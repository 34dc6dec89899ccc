//! Cooperative secondaries: they run intervade too and may share their chosen command.
//!
//! Protocol (docs/design.md §4, `docs/guarantee.md`): within a step, agents decide in rounds of
//! local priority; a neighbour that has already decided this step shares its command and
//! is predictable over `[0, dt]`, then random from the state that command leads to, or, with
//! `brakes_after`, braking (the protocol's contingency under `Continuation::Brake`). A
//! neighbour that has not decided yet is treated as random.

use super::random::{step_count, Reach, Span};
use super::RandomMover;
use crate::error::Error;
use crate::interval::Interval;
use crate::model::{direction_enclosure, BrakingPath, Command, CommandBox};
use crate::real::Real;

/// A cooperative neighbour: a random mover that may have shared this step's command.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Cooperative {
    /// Its sensed state, limits and step.
    pub mover: RandomMover,
    /// The command it chose for this step, if it has decided already.
    pub shared: Option<Command>,
    /// After the shared command's step it brakes (heading held, speed down by
    /// `accel_max·dt` a step to `speed_min`): the protocol's contingency, when every agent
    /// decides with `Continuation::Brake`. Otherwise, and without a shared command, it is
    /// random within its limits.
    pub brakes_after: bool,
}

impl Cooperative {
    /// Checks the mover and the shared command.
    pub fn validate(&self) -> Result<(), Error> {
        self.mover.validate()?;
        if let Some(c) = self.shared {
            Command::checked(c.speed, c.yaw, c.pitch).map_err(|e| Error::new("cooperative.shared", e.reason))?;
        }
        Ok(())
    }

    /// Its path when it has shared a command and brakes after it.
    pub fn braking_path(&self) -> Option<BrakingPath> {
        let c = self.shared.filter(|_| self.brakes_after)?;
        let b = CommandBox::point(c);
        let l = &self.mover.limits;
        let direction = direction_enclosure(b.yaw, b.pitch);
        Some(BrakingPath::new(self.mover.state.position, direction, b.speed, self.mover.dt, l.accel_max, l.speed_min))
    }

    /// Reachable sets up to `horizon`, into `out` (random after the shared step).
    pub fn reach_into(&self, horizon: Real, out: &mut Reach) -> Result<(), Error> {
        let Some(c) = self.shared else { return self.mover.reach_into(horizon, out) };
        let steps = step_count(horizon, self.mover.dt)?;
        // After step 0 it moves within its limits; the shared speed bounds step 0.
        let speed_max = self.mover.limits.speed_max.max(c.speed);
        let span = Span { dt: self.mover.dt, steps, horizon, speed_max };
        let shared_velocity = CommandBox::point(c).velocity_enclosure();
        // From step 1 on it is random again, from the speed and heading it committed to.
        let mut after = self.mover;
        after.state.speed = Interval::point(c.speed);
        after.state.yaw = Interval::point(c.yaw);
        after.state.pitch = Interval::point(c.pitch);
        let velocity = |k: usize| if k == 0 { shared_velocity } else { after.velocity_box(k - 1) };
        out.fill(self.mover.state.position, span, velocity);
        Ok(())
    }
}
