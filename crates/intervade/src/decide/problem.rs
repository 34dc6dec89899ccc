//! One decision's problem: the primary, its prepared secondaries, and the tests on them.

use super::{Config, Continuation};
use crate::inclusion::{clearance_motion_secondary, test_motion_secondary, PrimaryMotion, TimeBisection};
use crate::interval::{IBox3, Inclusion, Interval};
use crate::model::{direction_enclosure, Agent, BrakingPath, Command, CommandBox, Limits, Vec3};
use crate::real::Real;
use crate::secondary::Prepared;

/// Slices used to bound the clearance of one candidate command.
const CLEARANCE_SLICES: usize = 4;

/// The primary's motion for the commands of `b` under `config` (continuation included): what
/// the tests of a decision check.
pub fn primary_motion(agent: &Agent, b: &CommandBox, config: &Config) -> PrimaryMotion {
    let direction = direction_enclosure(b.yaw, b.pitch);
    let p = agent.state.position;
    let then =
        (config.continuation == Continuation::Brake).then(|| braking_path(p, &agent.limits, b, direction, config.dt));
    PrimaryMotion { position: p, velocity: direction.mul_interval(b.speed), then }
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
    /// The step and the limits, when the agent brakes after the step (`Continuation::Brake`).
    braking: Option<(Real, Limits)>,
    pub(crate) secondaries: &'a [Option<Prepared<'s>>],
    pub(crate) tests: usize,
    /// Direction enclosure of the last (yaw, pitch) pair: bisection along speed reuses it.
    direction: Option<(Interval, Interval, IBox3)>,
}

impl<'a, 's> Problem<'a, 's> {
    pub(crate) fn new(agent: &Agent, config: &Config, secondaries: &'a [Option<Prepared<'s>>]) -> Self {
        Self {
            position: agent.state.position,
            radius: agent.radius,
            margin: config.margin,
            horizon: config.horizon,
            time: config.time,
            braking: (config.continuation == Continuation::Brake).then_some((config.dt, agent.limits)),
            secondaries,
            tests: 0,
            direction: None,
        }
    }

    pub(crate) fn reach(&self, s: &Prepared) -> Real {
        crate::model::contact_distance(self.radius, s.radius, self.margin)
    }

    pub(crate) fn motion(&mut self, b: &CommandBox) -> PrimaryMotion {
        let direction = match self.direction {
            Some((yaw, pitch, d)) if yaw == b.yaw && pitch == b.pitch => d,
            _ => {
                let d = direction_enclosure(b.yaw, b.pitch);
                self.direction = Some((b.yaw, b.pitch, d));
                d
            }
        };
        PrimaryMotion {
            position: self.position,
            velocity: direction.mul_interval(b.speed),
            then: self.then(b, direction),
        }
    }

    /// The braking path of box `b` (heading `direction`), under `Continuation::Brake`.
    pub(crate) fn then(&self, b: &CommandBox, direction: IBox3) -> Option<BrakingPath> {
        self.braking.map(|(hold, limits)| braking_path(self.position, &limits, b, direction, hold))
    }

    /// The inclusion test of box `b` against secondary `j`.
    pub(crate) fn test_one(&mut self, b: &CommandBox, j: usize) -> Inclusion {
        let motion = self.motion(b);
        self.test_motion(&motion, j)
    }

    pub(crate) fn test_motion(&mut self, motion: &PrimaryMotion, j: usize) -> Inclusion {
        let Some(s) = &self.secondaries[j] else { return Inclusion::Free };
        self.tests += 1;
        test_motion_secondary(motion, s, self.reach(s), self.horizon, self.time)
    }

    /// The test of box `b` against each secondary in turn, written by `record`, stopping
    /// (and returning false) at the first that is not free.
    pub(crate) fn test_each_until_not_free(
        &mut self,
        b: &CommandBox,
        mut record: impl FnMut(usize, Inclusion),
    ) -> bool {
        let motion = self.motion(b);
        for j in 0..self.secondaries.len() {
            let t = self.test_motion(&motion, j);
            record(j, t);
            if !t.is_free() {
                return false;
            }
        }
        true
    }

    /// Whether box `b` is proved free of every secondary `j` with `active(j)`, stopping at the
    /// first that is not.
    pub(crate) fn free_of(&mut self, b: &CommandBox, active: impl Fn(usize) -> bool) -> bool {
        let motion = self.motion(b);
        (0..self.secondaries.len()).filter(|&j| active(j)).all(|j| self.test_motion(&motion, j).is_free())
    }

    /// Lower bound of the smallest clearance of command `c` over all secondaries (m); stops
    /// early, returning a value `<= floor`, once it is known not to exceed `floor`.
    pub(crate) fn clearance(&self, c: &Command, floor: Real) -> Real {
        let b = CommandBox::point(*c);
        let direction = direction_enclosure(b.yaw, b.pitch);
        let then = self.then(&b, direction);
        let motion = PrimaryMotion { position: self.position, velocity: direction.mul_interval(b.speed), then };
        let mut least = Real::INFINITY;
        for s in self.secondaries.iter().flatten() {
            least = least.min(clearance_motion_secondary(&motion, s, self.reach(s), self.horizon, CLEARANCE_SLICES));
            if least <= floor {
                break;
            }
        }
        least
    }
}
