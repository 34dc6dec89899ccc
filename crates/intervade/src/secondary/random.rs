//! Random secondaries: anything their limits allow (DESIGN §4).
//!
//! During step `k` (time `[k dt, (k+1) dt]`) the mover's speed, yaw and pitch lie in the
//! sensed values widened by `(k+1)` steps of their rate limits, so its velocity lies in
//! the box `W_k = S_k · d(Ψ_k, Γ_k)`. Positions are then `B_k + (t - k dt) W_k`, with
//! `B_k = [q0] + dt Σ_{j<k} W_j`: sound for any velocity profile inside those bounds.

use super::Affine;
use crate::error::{positive, Error};
use crate::interval::{IBox3, Interval};
use crate::model::{validate_interval, Limits};
use crate::real::{Real, FRAC_PI_2};

/// Most steps of growth kept for one horizon (horizon `<= MAX_STEPS · dt`).
pub const MAX_STEPS: usize = 8;

/// A sensed state: every quantity may be an interval (bounded sensing error).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SensedState {
    /// Position box.
    pub position: IBox3,
    /// Speed interval.
    pub speed: Interval,
    /// Yaw interval.
    pub yaw: Interval,
    /// Pitch interval.
    pub pitch: Interval,
}

impl SensedState {
    /// Checks that every interval is finite and non-empty and the speed non-negative.
    pub fn validate(&self) -> Result<(), Error> {
        validate_interval("sensed.position.x", self.position.x)?;
        validate_interval("sensed.position.y", self.position.y)?;
        validate_interval("sensed.position.z", self.position.z)?;
        validate_interval("sensed.speed", self.speed)?;
        validate_interval("sensed.yaw", self.yaw)?;
        validate_interval("sensed.pitch", self.pitch)?;
        if self.speed.lo < 0.0 {
            return Err(Error::new("sensed.speed", "must be non-negative"));
        }
        if self.pitch.lo < -FRAC_PI_2 || self.pitch.hi > FRAC_PI_2 {
            return Err(Error::new("sensed.pitch", "must be within [-pi/2, pi/2]"));
        }
        Ok(())
    }
}

/// A mover that may do anything its limits allow from its sensed state.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RandomMover {
    /// What is known of its state now.
    pub state: SensedState,
    /// Its kinematic limits.
    pub limits: Limits,
    /// Its decision step (s): how often its command may change.
    pub dt: Real,
}

/// A random mover's reachable sets, step by step, up to the horizon.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reach {
    start: [IBox3; MAX_STEPS],
    velocity: [IBox3; MAX_STEPS],
    steps: usize,
    dt: Real,
}

impl RandomMover {
    /// Checks state, limits and step.
    pub fn validate(&self) -> Result<(), Error> {
        self.state.validate()?;
        self.limits.validate()?;
        positive("random.dt", self.dt)?;
        Ok(())
    }

    /// Velocity box during step `k`, `k + 1` steps of change away from the sensed state.
    pub fn velocity_box(&self, k: usize) -> IBox3 {
        let n = (k + 1) as Real * self.dt;
        let l = &self.limits;
        let grow = |i: Interval, r: Real| Interval::new_unchecked((i.lo - r * n).next_down(), (i.hi + r * n).next_up());
        let speed = clip(grow(self.state.speed, l.accel_max), l.speed_min, l.speed_max);
        let yaw = grow(self.state.yaw, l.yaw_rate_max);
        let pitch = clip(grow(self.state.pitch, l.pitch_rate_max), -l.pitch_max, l.pitch_max);
        crate::model::direction_enclosure(yaw, pitch).mul_interval(speed)
    }

    /// Reachable sets up to `horizon` (error if it needs more than [`MAX_STEPS`] steps).
    pub fn reach(&self, horizon: Real) -> Result<Reach, Error> {
        let mut r = Reach::EMPTY;
        self.reach_into(horizon, &mut r)?;
        Ok(r)
    }

    /// As [`RandomMover::reach`], into `out`.
    pub fn reach_into(&self, horizon: Real, out: &mut Reach) -> Result<(), Error> {
        let steps = step_count(horizon, self.dt)?;
        out.fill(self.state.position, self.dt, steps, |k| self.velocity_box(k));
        Ok(())
    }
}

/// Number of steps of length `dt` that cover `[0, horizon]`.
pub(crate) fn step_count(horizon: Real, dt: Real) -> Result<usize, Error> {
    // ceil(horizon / dt), rounded so that steps · dt >= horizon.
    let mut steps = crate::real::floor(horizon / dt) as usize;
    if (steps as Real) * dt < horizon {
        steps += 1;
    }
    if steps > MAX_STEPS {
        return Err(Error::new("horizon", "spans more than MAX_STEPS (8) steps of the secondary's dt"));
    }
    Ok(steps.max(1))
}

/// Clip an interval to `[lo, hi]`; if it lies outside, keep the nearest bound (the mover
/// cannot be outside its own limits, so this is where it must be).
fn clip(i: Interval, lo: Real, hi: Real) -> Interval {
    i.intersect(Interval::new_unchecked(lo, hi)).unwrap_or_else(|| {
        let b = if i.hi < lo { lo } else { hi };
        Interval::point(b)
    })
}

impl Reach {
    /// No step yet: to be filled.
    pub const EMPTY: Reach =
        Reach { start: [IBox3::ZERO; MAX_STEPS], velocity: [IBox3::ZERO; MAX_STEPS], steps: 1, dt: 1.0 };

    /// Reachable sets from `start` with velocity box `velocity(k)` during step `k`.
    pub(crate) fn fill(&mut self, start: IBox3, dt: Real, steps: usize, velocity: impl Fn(usize) -> IBox3) {
        (self.steps, self.dt) = (steps, dt);
        self.start[0] = start;
        let step = Interval::point(dt);
        for k in 0..steps {
            self.velocity[k] = velocity(k);
            if k + 1 < steps {
                self.start[k + 1] = self.start[k] + self.velocity[k].mul_interval(step);
            }
        }
    }

    /// Positions over `[t0, t1]`: the affine form of step `k` if the slice lies in one step,
    /// else the hull of the steps it spans.
    pub fn enclose(&self, t0: Real, t1: Real) -> Affine {
        let k0 = self.step_of(t0);
        let k1 = self.step_of(t1.next_down().max(t0));
        let within = |k: usize, t: Real| {
            // Offset into step k; the last step extends to the end of the horizon.
            let tau = Interval::point(t) - Interval::point(k as Real * self.dt);
            Interval::new_unchecked(tau.lo.max(0.0), tau.hi.max(0.0))
        };
        if k0 == k1 {
            let base = self.start[k0] + self.velocity[k0].mul_interval(within(k0, t0));
            return Affine { base, rate: self.velocity[k0] };
        }
        let mut hull = self.start[k0] + self.velocity[k0].mul_interval(within(k0, t0));
        for k in k0..=k1 {
            let tau_end = if k == k1 { within(k, t1) } else { Interval::point(self.dt) };
            let tau = Interval::new_unchecked(0.0, tau_end.hi);
            hull = hull.hull(self.start[k] + self.velocity[k].mul_interval(tau));
        }
        Affine::fixed(hull)
    }

    fn step_of(&self, t: Real) -> usize {
        // Truncation is floor for t >= 0; negative and NaN casts saturate to 0.
        ((t / self.dt) as usize).min(self.steps - 1)
    }
}
