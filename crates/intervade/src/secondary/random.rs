//! Random secondaries: anything their limits allow (docs/design.md §4).
//!
//! During step `k` (time `[k dt, (k+1) dt]`) the mover's speed, yaw and pitch lie in the
//! sensed values widened by `(k+1)` steps of their rate limits, so its velocity lies in
//! the box `W_k = S_k · d(Ψ_k, Γ_k)`. Positions are then `B_k + (t - k dt) W_k`, with
//! `B_k = [q0] + dt Σ_{j<k} W_j`: sound for any velocity profile inside those bounds.
//! Beyond [`MAX_STEPS`] steps the last kept step runs to the horizon with the velocity box of
//! the horizon's last step: the boxes only grow with `k`, so it holds every later one.

use super::Affine;
use crate::error::{positive, Error};
use crate::interval::{down, up, IBox3, Interval};
use crate::model::{validate_interval, Limits, Vec3};
use crate::real::{floor, fma, Real, FRAC_PI_2};

/// Steps of growth kept one by one; a longer horizon folds the rest into the last one.
pub const MAX_STEPS: usize = 16;

/// Most steps a horizon may span (a bound far past any use, that keeps step counts exact).
const MAX_HORIZON_STEPS: usize = 1 << 20;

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
        crate::error::yaw("sensed.yaw", self.yaw.lo)?;
        crate::error::yaw("sensed.yaw", self.yaw.hi)?;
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
    /// Widening (m, per axis) of the enclosures that reach past `steps·dt`, or 0 (see `fill`).
    sliver: Real,
}

impl RandomMover {
    /// Checks state, limits and step, and that the sensed state is one the limits allow up to
    /// a step of change (the rule of a controlled agent's state, `CommandBox::admissible`): a
    /// mover sensed beyond that breaks its declared limits, and its reach, clipped to them,
    /// would not hold it.
    pub fn validate(&self) -> Result<(), Error> {
        self.state.validate()?;
        self.limits.validate()?;
        positive("random.dt", self.dt)?;
        let l = &self.limits;
        // One step of change, rounded up: the test only refuses what is surely too far.
        let (speed_step, pitch_step) = (up(l.accel_max * self.dt), up(l.pitch_rate_max * self.dt));
        let (s, p) = (self.state.speed, self.state.pitch);
        if down(s.lo - speed_step) > l.speed_max || up(s.hi + speed_step) < l.speed_min {
            return Err(Error::new(
                "sensed.speed",
                "is farther from [speed_min, speed_max] than one step of accel_max",
            ));
        }
        if down(p.lo - pitch_step) > l.pitch_max || up(p.hi + pitch_step) < -l.pitch_max {
            return Err(Error::new(
                "sensed.pitch",
                "is farther from [-pitch_max, pitch_max] than one step of pitch_rate_max",
            ));
        }
        Ok(())
    }

    /// Velocity box during step `k`, `k + 1` steps of change away from the sensed state.
    pub fn velocity_box(&self, k: usize) -> IBox3 {
        // Upper bounds of (k + 1)·dt and of rate·(k + 1)·dt (rates are >= 0), so every grown
        // interval holds the exact one.
        let n = up((k + 1) as Real * self.dt);
        let l = &self.limits;
        let grow = |i: Interval, r: Real| {
            let change = up(r * n);
            Interval::new_unchecked(down(i.lo - change), up(i.hi + change))
        };
        let speed = clip(grow(self.state.speed, l.accel_max), l.speed_min, l.speed_max);
        let yaw = grow(self.state.yaw, l.yaw_rate_max);
        let pitch = clip(grow(self.state.pitch, l.pitch_rate_max), -l.pitch_max, l.pitch_max);
        crate::model::direction_enclosure(yaw, pitch).mul_interval(speed)
    }

    /// Reachable sets up to `horizon`, into `out`.
    pub fn reach_into(&self, horizon: Real, out: &mut Reach) -> Result<(), Error> {
        let steps = step_count(horizon, self.dt)?;
        let span = Span { dt: self.dt, steps, horizon, speed_max: self.limits.speed_max };
        out.fill(self.state.position, span, |k| self.velocity_box(k));
        Ok(())
    }
}

/// Number of steps of length `dt` that cover `[0, horizon]`, up to rounding: `steps·dt`
/// rounded is `>= horizon`, which may leave a sliver of the horizon past the exact `steps·dt`
/// (`Reach::fill` covers it).
pub(crate) fn step_count(horizon: Real, dt: Real) -> Result<usize, Error> {
    let steps = floor(horizon / dt);
    if steps.is_nan() || steps >= MAX_HORIZON_STEPS as Real {
        return Err(Error::new("horizon", "spans more than 2^20 steps of the secondary's dt"));
    }
    let mut steps = steps as usize;
    if (steps as Real) * dt < horizon {
        steps += 1;
    }
    Ok(steps.max(1))
}

/// The time span of a reach: `steps` steps of `dt` covering `[0, horizon]` (up to a rounding
/// sliver), and the mover's speed limit, which bounds its velocity in that sliver.
#[derive(Clone, Copy)]
pub(crate) struct Span {
    pub(crate) dt: Real,
    pub(crate) steps: usize,
    pub(crate) horizon: Real,
    pub(crate) speed_max: Real,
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
        Reach { start: [IBox3::ZERO; MAX_STEPS], velocity: [IBox3::ZERO; MAX_STEPS], steps: 1, dt: 1.0, sliver: 0.0 };

    /// Reachable sets from `start` with velocity box `velocity(k)` during step `k`.
    pub(crate) fn fill(&mut self, start: IBox3, span: Span, velocity: impl Fn(usize) -> IBox3) {
        let Span { dt, steps: needed, horizon, speed_max } = span;
        let steps = needed.min(MAX_STEPS);
        (self.steps, self.dt) = (steps, dt);
        self.start[0] = start;
        let step = Interval::point(dt);
        for k in 0..steps {
            self.velocity[k] = velocity(k);
            if k + 1 < steps {
                self.start[k + 1] = self.start[k] + self.velocity[k].mul_interval(step);
            }
        }
        if needed > steps {
            // Folded: the last kept step runs to the horizon (and past it, over the rounding
            // sliver, which lies in step `needed`) with the largest box of the steps it spans.
            self.velocity[steps - 1] = velocity(needed);
            self.sliver = 0.0;
            return;
        }
        // Rounding may leave a sliver `horizon − steps·dt > 0` (exact sign: one rounding) in
        // which the mover is already in step `steps`, its velocity bounded only by its speed
        // limit. Extrapolating the last step over it errs by at most sliver·(speed_max + |w|)
        // per axis (w in the last velocity box), which widens the enclosures that reach it.
        let excess = fma(-(steps as Real), dt, horizon);
        self.sliver = if excess > 0.0 {
            let w = self.velocity[steps - 1];
            up(up(excess) * up(speed_max + w.x.mag().max(w.y.mag()).max(w.z.mag())))
        } else {
            0.0
        };
    }

    /// Positions over `[t0, t1]`: the affine form of step `k` if the slice lies in one step,
    /// else the hull of the steps it spans.
    pub fn enclose(&self, t0: Real, t1: Real) -> Affine {
        let last = self.steps - 1;
        let k0 = self.locate(t0).0.min(last);
        // The step of the times just below t1: the one before t1's if t1 starts a step.
        let k1 = match self.locate(t1) {
            (k, true) if k > 0 => k - 1,
            (k, _) => k,
        };
        let k1 = k1.min(last).max(k0);
        let within = |k: usize, t: Real| {
            // Offset t − k·dt into step k, >= 0 in exact arithmetic (k is t's step, or the last
            // one before it); both roundings covered.
            let start = k as Real * self.dt;
            Interval::new_unchecked(down(t - up(start)).max(0.0), up(t - down(start)).max(0.0))
        };
        let sliver = if k1 == last { self.sliver } else { 0.0 };
        let widen = |b: IBox3| if sliver > 0.0 { b + IBox3::centered(Vec3::ZERO, sliver) } else { b };
        if k0 == k1 {
            let base = self.start[k0] + self.velocity[k0].mul_interval(within(k0, t0));
            return Affine { base: widen(base), rate: self.velocity[k0] };
        }
        let mut hull = self.start[k0] + self.velocity[k0].mul_interval(within(k0, t0));
        for k in k0..=k1 {
            let tau_end = if k == k1 { within(k, t1) } else { Interval::point(self.dt) };
            let tau = Interval::new_unchecked(0.0, tau_end.hi);
            hull = hull.hull(self.start[k] + self.velocity[k].mul_interval(tau));
        }
        Affine::fixed(widen(hull))
    }

    /// The step `k` holding time `t >= 0` in exact arithmetic, `k·dt <= t < (k + 1)·dt`
    /// (not capped to the last step), and whether `t = k·dt` exactly.
    fn locate(&self, t: Real) -> (usize, bool) {
        let dt = self.dt;
        let q = t / dt;
        // Truncation is floor for q >= 0; a negative or NaN q saturates to 0.
        let k = q as usize;
        let kf = k as Real;
        // q is within ε/2 (relative) of t/dt, so its floor is the exact one unless q lies that
        // close to an integer.
        let near = 2.0 * Real::EPSILON * q;
        if q - kf > near && (kf + 1.0) - q > near {
            return (k, false);
        }
        if t == 0.0 {
            return (0, true);
        }
        // Then exact comparisons decide: a fused multiply-add rounds once, so its sign is the
        // exact sign of k·dt − t (and it is 0 only if k·dt = t).
        let (at, next) = (fma(kf, dt, -t), fma(kf + 1.0, dt, -t));
        if k > 0 && at > 0.0 {
            (k - 1, fma(kf - 1.0, dt, -t) == 0.0)
        } else if next <= 0.0 {
            (k.saturating_add(1), next == 0.0)
        } else {
            (k, at == 0.0)
        }
    }
}
