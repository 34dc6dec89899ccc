//! One decision's problem: the primary, its prepared secondaries, and the tests on them.

use super::{Config, Continuation};
use crate::inclusion::{
    clearance_motion_secondary, still_positions, test_along_path, test_free_or_not, test_motion_secondary,
    test_remembering, BrakingMemo, PrimaryMotion, TimeBisection,
};
use crate::interval::{up, IBox3, Inclusion, Interval, SinCosMemo};
use crate::model::{
    direction_enclosure, direction_from, Agent, BrakingPath, Command, CommandBox, ExecutionError, Limits, Vec3,
};
use crate::real::Real;
use crate::secondary::Prepared;

/// Slices used to bound the clearance of one candidate command.
const CLEARANCE_SLICES: usize = 4;

/// The primary's motion for the commands of `b` under `config` (continuation and execution
/// error included): what the tests of a decision check.
pub fn primary_motion(agent: &Agent, b: &CommandBox, config: &Config) -> PrimaryMotion {
    let b = &executed(b, &config.execution);
    let direction = direction_enclosure(b.yaw, b.pitch);
    let p = agent.state.position;
    let then = config.continuation.brakes().then(|| braking_path(p, &agent.limits, b, direction, config.dt));
    let stops = config.continuation == Continuation::Stop;
    let rest_after = rest_after(stops, config.execution.delay, then.as_ref());
    PrimaryMotion { position: p, velocity: direction.mul_interval(b.speed), then, rest_after }
}

/// Under `Continuation::Stop` (`stops`), when the body is at rest on `then` (the braking path
/// of an executed box): its rest time, `delay` later (the body follows the command that late;
/// rounded up).
fn rest_after(stops: bool, delay: Real, then: Option<&BrakingPath>) -> Option<Real> {
    let path = then.filter(|_| stops)?;
    Some(if delay > 0.0 { up(path.rest_time() + delay) } else { path.rest_time() })
}

/// The contact distance the tests of [`primary_motion`] of box `b` use against a secondary
/// of `radius`: `rho + rho' + margin` rounded up, grown by the execution error's inflation
/// (`docs/guarantee.md`, "Execution error").
pub fn primary_reach(agent: &Agent, b: &CommandBox, config: &Config, radius: Real) -> Real {
    let speed_hi = executed(b, &config.execution).speed.hi;
    let reach = crate::model::contact_distance(agent.radius, radius, config.margin);
    inflated(reach, execution_inflation(agent, config, speed_hi))
}

/// The commands the body may execute for those of `b` (`ExecutionError::widen`): `b` itself,
/// untouched, when the execution is exact.
pub(crate) fn executed(b: &CommandBox, e: &ExecutionError) -> CommandBox {
    if e.is_zero() {
        *b
    } else {
        e.widen(b)
    }
}

/// How much every contact distance grows for the execution error of `config`, for commands
/// whose executed speeds are at most `speed_hi` (`ExecutionError::inflation`); `None` when
/// the execution is exact (then no distance changes, bit for bit).
pub(crate) fn execution_inflation(agent: &Agent, config: &Config, speed_hi: Real) -> Option<Real> {
    let e = &config.execution;
    let brakes = config.continuation.brakes();
    (!e.is_zero()).then(|| e.inflation(agent.state.speed, speed_hi, config.horizon, brakes))
}

/// A contact distance grown by the execution error's inflation, rounded up.
pub(crate) fn inflated(reach: Real, inflation: Option<Real>) -> Real {
    inflation.map_or(reach, |i| up(reach + i))
}

/// The braking path from `p` of box `b` (heading `direction`), held `hold` then braking.
fn braking_path(p: Vec3, l: &Limits, b: &CommandBox, direction: IBox3, hold: Real) -> BrakingPath {
    let start = IBox3::point(p);
    BrakingPath::new(start, direction, b.speed, hold, l.accel_max, l.speed_min)
}

/// The primary against its prepared secondaries, counting the tests it runs.
pub(crate) struct Problem<'a, 's> {
    pub(crate) position: Vec3,
    radius: Real,
    margin: Real,
    pub(crate) horizon: Real,
    time: TimeBisection,
    /// The step and the limits, when the agent brakes after the step (`Continuation::Brake`
    /// or `Stop`).
    braking: Option<(Real, Limits)>,
    /// Under `Continuation::Stop`: tests end once a box's commands are at rest.
    stops: bool,
    pub(crate) secondaries: &'a [Option<Prepared<'s>>],
    /// `U`: its tests are the ones a decision reports.
    admissible: CommandBox,
    pub(crate) tests: usize,
    /// Direction enclosure of the last (yaw, pitch) pair: bisection along speed reuses it.
    direction: Option<(Interval, Interval, IBox3)>,
    /// Sines and cosines of the last yaws and pitches: bisection along one of them keeps the
    /// other, and each of its boxes shares an end with the one before.
    yaw_trig: SinCosMemo,
    pitch_trig: SinCosMemo,
    /// The braking path along its direction per time slice, for the last speed interval
    /// (`Continuation::Brake` only: a kilobyte not to clear otherwise; held by reference, so
    /// that the problem is small to move).
    braking_memo: Option<&'a mut BrakingMemo>,
    /// The declared execution error, and the inflation of every contact distance it takes for
    /// the commands of `U` (`None`: exact execution, nothing widened).
    execution: ExecutionError,
    inflation: Option<Real>,
}

impl<'a, 's> Problem<'a, 's> {
    pub(crate) fn new(
        agent: &Agent,
        config: &Config,
        admissible: &CommandBox,
        secondaries: &'a [Option<Prepared<'s>>],
        braking_memo: Option<&'a mut BrakingMemo>,
    ) -> Self {
        Self {
            position: agent.state.position,
            radius: agent.radius,
            margin: config.margin,
            horizon: config.horizon,
            time: config.time,
            braking: config.continuation.brakes().then_some((config.dt, agent.limits)),
            stops: config.continuation == Continuation::Stop,
            secondaries,
            admissible: *admissible,
            tests: 0,
            direction: None,
            yaw_trig: SinCosMemo::new(),
            pitch_trig: SinCosMemo::new(),
            braking_memo,
            execution: config.execution,
            // Every box tested lies in U: U's greatest executed speed bounds theirs.
            inflation: execution_inflation(agent, config, executed(admissible, &config.execution).speed.hi),
        }
    }

    /// The contact distance with `s`, grown by the execution error's inflation.
    pub(crate) fn reach(&self, s: &Prepared) -> Real {
        inflated(crate::model::contact_distance(self.radius, s.radius, self.margin), self.inflation)
    }

    /// A lower bound of the contact distance with `s`, for proofs of a collision (of the
    /// commanded motion: `Problem::commanded_motion`).
    pub(crate) fn reach_lower(&self, s: &Prepared) -> Real {
        crate::model::contact_distance_lower(self.radius, s.radius, self.margin)
    }

    /// Enclosure of the headings `d(yaw, pitch)` of the commands of `b`.
    pub(crate) fn direction(&mut self, b: &CommandBox) -> IBox3 {
        match self.direction {
            Some((yaw, pitch, d)) if yaw == b.yaw && pitch == b.pitch => d,
            _ => {
                let d = direction_from(self.yaw_trig.sin_cos(b.yaw), self.pitch_trig.sin_cos(b.pitch));
                self.direction = Some((b.yaw, b.pitch, d));
                d
            }
        }
    }

    /// The motion of the commands the body may execute for those of `b`: what proofs test.
    pub(crate) fn motion(&mut self, b: &CommandBox) -> PrimaryMotion {
        let b = executed(b, &self.execution);
        self.commanded_motion(&b)
    }

    /// The motion of the commands of `b` as commanded (no execution error): what a proof of
    /// a certain collision tests, since a commanded motion that collides is also an
    /// executed one, so no box it drops could have been proved free.
    pub(crate) fn commanded_motion(&mut self, b: &CommandBox) -> PrimaryMotion {
        let direction = self.direction(b);
        let then = self.then(b, direction);
        let rest_after = rest_after(self.stops, self.execution.delay, then.as_ref());
        PrimaryMotion { position: self.position, velocity: direction.mul_interval(b.speed), then, rest_after }
    }

    /// The braking path of box `b` (heading `direction`), under `Continuation::Brake` or `Stop`.
    pub(crate) fn then(&self, b: &CommandBox, direction: IBox3) -> Option<BrakingPath> {
        self.braking.map(|(hold, limits)| braking_path(self.position, &limits, b, direction, hold))
    }

    /// The inclusion test of box `b` against secondary `j`. Its outcome is exact for `U`, the
    /// test a decision reports (`SecondaryResult::test`); of any other box seed and bisect ask
    /// only whether it is free, and a box not proved free may then be `Undecided` where the
    /// whole test would say `Colliding` (`test_free_or_not`).
    pub(crate) fn test_one(&mut self, b: &CommandBox, j: usize) -> Inclusion {
        // A culled secondary is free of every box: no motion to compute.
        if self.secondaries[j].is_none() {
            return Inclusion::Free;
        }
        let motion = self.motion(b);
        let exact = *b == self.admissible;
        self.test_motion(&motion, j, exact)
    }

    /// The test of `motion` against secondary `j`: exact, or (`exact` false) exact only in
    /// whether it is `Free`.
    pub(crate) fn test_motion(&mut self, motion: &PrimaryMotion, j: usize, exact: bool) -> Inclusion {
        let secondaries = self.secondaries;
        let Some(s) = &secondaries[j] else { return Inclusion::Free };
        self.tests += 1;
        let run = (self.reach(s), self.horizon, self.time);
        match self.braking_memo.as_deref_mut() {
            Some(memo) => test_remembering(motion, s, run, !exact, memo),
            // Holding the command: no braking path to remember.
            None if exact => test_motion_secondary(motion, s, run.0, run.1, run.2),
            None => test_free_or_not(motion, s, run.0, run.1, run.2),
        }
    }

    /// The paving's test of box `b` (motion `motion`) against secondary `j`: by path length
    /// when `j` does not move (`inclusion::test_along_path`: `Free` or `Undecided`), else the
    /// exact test.
    pub(crate) fn test_paving(&mut self, b: &CommandBox, motion: &PrimaryMotion, j: usize) -> Inclusion {
        let Some(s) = &self.secondaries[j] else { return Inclusion::Free };
        let Some(still) = still_positions(s, self.horizon) else { return self.test_motion(motion, j, true) };
        let (reach, radius) = (self.reach(s), s.radius);
        // The path of the executed commands: `motion` is theirs.
        let b = &executed(b, &self.execution);
        let direction = self.direction(b);
        self.tests += 1;
        test_along_path(motion, b, direction, (still, radius), reach, self.horizon, self.time)
    }

    /// Whether box `b` is proved free of every secondary `j` with `active(j)`, stopping at the
    /// first that is not.
    pub(crate) fn free_of(&mut self, b: &CommandBox, active: impl Fn(usize) -> bool) -> bool {
        let motion = self.motion(b);
        (0..self.secondaries.len()).filter(|&j| active(j)).all(|j| self.test_motion(&motion, j, false).is_free())
    }

    /// Lower bound of the smallest clearance of command `c` over all secondaries (m); stops
    /// early, returning a value `<= floor`, once it is known not to exceed `floor`.
    pub(crate) fn clearance(&self, c: &Command, floor: Real) -> Real {
        self.clearance_among(c, floor, |_| true)
    }

    /// [`Problem::clearance`] over the secondaries `j` with `which(j)` (`INFINITY` if none).
    pub(crate) fn clearance_among(&self, c: &Command, floor: Real, which: impl Fn(usize) -> bool) -> Real {
        // The executed commands, against contact distances grown by the inflation: so the
        // bound is the clearance of every execution within the declared error.
        let b = executed(&CommandBox::point(*c), &self.execution);
        let direction = direction_enclosure(b.yaw, b.pitch);
        let then = self.then(&b, direction);
        let rest_after = rest_after(self.stops, self.execution.delay, then.as_ref());
        let motion =
            PrimaryMotion { position: self.position, velocity: direction.mul_interval(b.speed), then, rest_after };
        let mut least = Real::INFINITY;
        let chosen = self.secondaries.iter().enumerate().filter(|&(j, _)| which(j));
        for s in chosen.filter_map(|(_, s)| s.as_ref()) {
            least = least.min(clearance_motion_secondary(&motion, s, self.reach(s), self.horizon, CLEARANCE_SLICES));
            if least <= floor {
                break;
            }
        }
        least
    }
}
