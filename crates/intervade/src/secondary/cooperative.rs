//! Cooperative secondaries: they run intervade too and may share their chosen command.
//!
//! Protocol (docs/design.md §4, `docs/guarantee.md`): within a step, agents decide in rounds of
//! local priority; a neighbour that has already decided this step shares its command and
//! is predictable over `[0, dt]`, then random from the state that command leads to, or, with
//! `brakes_after`, braking (the protocol's contingency under `Continuation::Brake`). A
//! neighbour that has not decided yet is treated as random.
//!
//! Its declared execution error (`execution`, `docs/guarantee.md`, "Execution error") widens
//! all of it: the shared command to the box its executions may take (joined, while its delay
//! may last, with the velocity it had), its limits and the random model's state by the speed
//! and heading errors, its position by the tracking tube over the horizon, and a braking path
//! by the whole inflation of `ExecutionError::inflation`. Zero changes nothing, bit for bit.

use super::random::{step_count, Reach, Span};
use super::{RandomMover, ReachBall};
use crate::error::Error;
use crate::interval::{down, up, IBox3};
use crate::model::{direction_enclosure, BrakingPath, Command, CommandBox, ExecutionError, Vec3};
use crate::real::{Real, FRAC_PI_2};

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
    /// Its declared execution error: how far its body may deviate from its commands (zero,
    /// the default: it executes them exactly).
    #[cfg_attr(feature = "serde", serde(default))]
    pub execution: ExecutionError,
}

impl Cooperative {
    /// Checks the mover and the shared command.
    pub fn validate(&self) -> Result<(), Error> {
        self.mover.validate()?;
        self.execution.validate_as([
            "cooperative.execution.delay",
            "cooperative.execution.speed",
            "cooperative.execution.heading",
            "cooperative.execution.position",
            "cooperative.execution.position_rate",
        ])?;
        if let Some(c) = self.shared {
            Command::checked(c.speed, c.yaw, c.pitch).map_err(|e| Error::new("cooperative.shared", e.reason))?;
        }
        Ok(())
    }

    /// Its path over `[0, horizon]` when it has shared a command and brakes after it.
    pub fn braking_path(&self, horizon: Real) -> Option<BrakingPath> {
        let c = self.shared.filter(|_| self.brakes_after)?;
        let b = self.executed(&CommandBox::point(c));
        let l = &self.mover.limits;
        let direction = direction_enclosure(b.yaw, b.pitch);
        let mut start = self.mover.state.position;
        if !self.execution.is_zero() {
            // Delay, tube and the speed error past its braking floor, as for the primary.
            let r = self.execution.inflation(self.mover.state.speed.hi, b.speed.hi, horizon, true);
            start = start + IBox3::centered(Vec3::ZERO, r);
        }
        Some(BrakingPath::new(start, direction, b.speed, self.mover.dt, l.accel_max, l.speed_min))
    }

    /// Where its speed alone keeps it (the broad phase's and the fast path's bound): its
    /// shared command may be faster than its limit (it is held one step), its delay may hold
    /// its sensed speed, its speed error and its tube's growth add to the speed, and the tube
    /// at the decision to the position.
    pub(crate) fn reach_ball(&self) -> ReachBall {
        let shared = self.shared.map_or(0.0, |s| s.speed);
        let speed = self.mover.limits.speed_max.max(shared);
        let e = &self.execution;
        if e.is_zero() {
            return ReachBall { position: self.mover.state.position, speed };
        }
        let speed = up(up(speed.max(self.mover.state.speed.hi) + e.speed) + e.position_rate);
        ReachBall { position: self.mover.state.position + IBox3::centered(Vec3::ZERO, e.position), speed }
    }

    /// Reachable sets up to `horizon`, into `out` (random after the shared step).
    pub fn reach_into(&self, horizon: Real, out: &mut Reach) -> Result<(), Error> {
        let Some(c) = self.shared else { return self.executing(self.mover, horizon).reach_into(horizon, out) };
        let steps = step_count(horizon, self.mover.dt)?;
        let shared = self.executed(&CommandBox::point(c));
        // After step 0 it moves within its (executed) limits; the shared speed bounds step 0.
        let after_limits = self.executing(self.mover, horizon);
        let delay = self.execution.delay;
        let mut speed_max = after_limits.limits.speed_max.max(shared.speed.hi);
        if delay > 0.0 {
            speed_max = speed_max.max(self.mover.state.speed.hi);
        }
        let span = Span { dt: self.mover.dt, steps, horizon, speed_max };
        let shared_velocity = shared.velocity_enclosure();
        // From step 1 on it is random again, from the speed and heading it committed to (as
        // executed: the errors widen the committed state, its limits widened alike).
        let mut after = after_limits;
        after.state.speed = shared.speed;
        after.state.yaw = shared.yaw;
        after.state.pitch = shared.pitch;
        // While its delay may last (steps starting no later than it), the velocity it had.
        let s = &self.mover.state;
        let before = direction_enclosure(s.yaw, s.pitch).mul_interval(s.speed);
        let velocity = |k: usize| {
            let v = if k == 0 { shared_velocity } else { after.velocity_box(k - 1) };
            if delay > 0.0 && down(k as Real * self.mover.dt) <= delay {
                v.hull(before)
            } else {
                v
            }
        };
        out.fill(after_limits.state.position, span, velocity);
        Ok(())
    }

    /// The commands its body may execute for those of `b` (`b` itself when exact).
    fn executed(&self, b: &CommandBox) -> CommandBox {
        if self.execution.is_zero() {
            *b
        } else {
            self.execution.widen(b)
        }
    }

    /// `mover` as its execution error lets it move over `[0, horizon]`: sensed speed, yaw and
    /// pitch widened by the errors (so its delay, which holds them, is inside), its limits
    /// likewise (a body may run `speed` past them), its position by the tube at `horizon`.
    fn executing(&self, mut mover: RandomMover, horizon: Real) -> RandomMover {
        let e = &self.execution;
        if e.is_zero() {
            return mover;
        }
        let state = CommandBox { speed: mover.state.speed, yaw: mover.state.yaw, pitch: mover.state.pitch };
        let state = e.widen(&state);
        (mover.state.speed, mover.state.yaw, mover.state.pitch) = (state.speed, state.yaw, state.pitch);
        let tube = up(e.position + up(e.position_rate * horizon));
        mover.state.position = mover.state.position + IBox3::centered(Vec3::ZERO, tube);
        let l = &mut mover.limits;
        l.speed_min = down(l.speed_min - e.speed).max(0.0);
        l.speed_max = up(l.speed_max + e.speed);
        l.pitch_max = up(l.pitch_max + e.heading.min(FRAC_PI_2)).min(FRAC_PI_2);
        mover
    }
}
