//! Bounded sensing (docs/design.md §4): measured = true + uniform noise within the bound on each
//! axis, given to the core as `measured ± bound` (which contains the true value), widened
//! by what the target's limits allow over the measurement's age when there is a delay.

use crate::config::Noise;
use crate::rng::{stream, Purpose};
use alloc::collections::VecDeque;
use intervade::secondary::SensedState;
use intervade::{AgentState, Command, IBox3, Interval, Limits, Vec3};
use rand::RngExt;

/// Past states of every agent, newest first (`at(0)` is now).
#[derive(Default)]
pub(crate) struct History {
    past: VecDeque<Vec<AgentState>>,
}

impl History {
    /// Records the states of this step, keeping `keep` (at least 1).
    pub(crate) fn push(&mut self, states: Vec<AgentState>, keep: usize) {
        self.past.push_front(states);
        self.past.truncate(keep.max(1));
    }

    /// States of `age` steps ago, or the oldest kept, and their actual age.
    pub(crate) fn at(&self, age: usize) -> (&[AgentState], usize) {
        let a = age.min(self.past.len() - 1);
        (&self.past[a], a)
    }
}

/// What an observer knows of one target this step.
pub(crate) struct Sensed {
    /// Point estimates (what ORCA and the potential field use).
    pub(crate) position: Vec3,
    pub(crate) velocity: Vec3,
    /// Sound boxes (what the interval methods use).
    pub(crate) state: SensedState,
    pub(crate) position_box: IBox3,
    pub(crate) velocity_box: IBox3,
}

/// Relative widening for rounding in the measurement arithmetic.
fn slack(x: f64) -> f64 {
    1e-9 * (1.0 + x.abs())
}

/// Senses `target` (with limits `limits` and speed bound `speed_bound`) from `observer`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn sense(
    history: &History,
    noise: &Noise,
    seed: u64,
    step: usize,
    observer: usize,
    target: usize,
    limits: &Limits,
    speed_bound: f64,
    dt: f64,
) -> Sensed {
    let (states, age) = history.at(noise.delay_steps);
    let s = states[target];
    let true_v = Command::new(s.speed, s.yaw, s.pitch).velocity();
    let (mut p, mut v) = (s.position, true_v);
    if noise.position > 0.0 || noise.velocity > 0.0 {
        let mut rng = stream(seed, Purpose::Noise, observer as u64, target as u64, step as u64);
        let mut jitter = |b: f64| if b > 0.0 { rng.random_range(-b..=b) } else { 0.0 };
        p = p + Vec3::new(jitter(noise.position), jitter(noise.position), jitter(noise.position));
        v = v + Vec3::new(jitter(noise.velocity), jitter(noise.velocity), jitter(noise.velocity));
    }
    let elapsed = age as f64 * dt;
    // Over the delay the target moved at most speed_bound · elapsed (a ball, inside the box).
    let spread = noise.position + speed_bound * elapsed;
    let position_box = widen(p, spread);
    let velocity_box = widen(v, noise.velocity);
    let mut state = if noise.velocity > 0.0 { from_velocity_box(v, noise.velocity, limits) } else { exact(&s) };
    state.position = position_box;
    // The target's command may have changed on each step of the delay.
    let k = elapsed;
    state.speed = grow(state.speed, limits.accel_max * k)
        .intersect(Interval::new_unchecked(limits.speed_min, limits.speed_max.max(limits.speed_min)))
        .unwrap_or(state.speed);
    state.yaw = grow(state.yaw, limits.yaw_rate_max * k);
    state.pitch = clip_pitch(grow(state.pitch, limits.pitch_rate_max * k));
    // Point estimate of the position now: extrapolated along the measured velocity.
    Sensed { position: p + v * elapsed, velocity: v, state, position_box, velocity_box }
}

fn widen(c: Vec3, r: f64) -> IBox3 {
    let w = |x: f64| Interval::new_unchecked(x - r - slack(x), x + r + slack(x));
    IBox3::new(w(c.x), w(c.y), w(c.z))
}

fn grow(i: Interval, r: f64) -> Interval {
    if r == 0.0 {
        return i;
    }
    Interval::new_unchecked(i.lo - r - slack(i.lo), i.hi + r + slack(i.hi))
}

fn clip_pitch(i: Interval) -> Interval {
    use core::f64::consts::FRAC_PI_2;
    Interval::new_unchecked(i.lo.max(-FRAC_PI_2), i.hi.min(FRAC_PI_2))
}

fn exact(s: &AgentState) -> SensedState {
    SensedState::exact(s)
}

/// Speed, yaw and pitch intervals that contain those of every velocity within `b` of `v`
/// on each axis (a ball of radius `√3 b`): the angle to `v` is at most `asin(r / |v|)`.
fn from_velocity_box(v: Vec3, b: f64, limits: &Limits) -> SensedState {
    use core::f64::consts::{FRAC_PI_2, PI};
    let r = 3f64.sqrt() * b * (1.0 + 1e-12);
    let speed = v.norm();
    let c = Command::from_velocity(v);
    let h = (v.x * v.x + v.y * v.y).sqrt();
    let rh = 2f64.sqrt() * b * (1.0 + 1e-12);
    let yaw_err = if h > rh { (rh / h).asin() + slack(1.0) } else { PI };
    let pitch = if speed > r {
        clip_pitch(grow(Interval::point(c.pitch), (r / speed).asin()))
    } else {
        Interval::new_unchecked(-limits.pitch_max.min(FRAC_PI_2), limits.pitch_max.min(FRAC_PI_2))
    };
    SensedState {
        position: IBox3::ZERO,
        speed: Interval::new_unchecked((speed - r - slack(speed)).max(0.0), speed + r + slack(speed)),
        yaw: Interval::new_unchecked(c.yaw - yaw_err, c.yaw + yaw_err),
        pitch,
    }
}
