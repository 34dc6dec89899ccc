//! Bounded sensing (docs/design.md §4), the simulator's side: what the swarm is told each
//! step. Every agent's localisation is the true position plus uniform noise within the bound
//! on each axis, given as `measured ± bound` (which contains the truth). Non-cooperative
//! movers are sensed with position and velocity noise, `delay_steps` old; the swarm widens
//! old measurements by what the movers' limits allow over their age.

use crate::config::Noise;
use crate::rng::{stream, Purpose};
use crate::simulation::SimAgent;
use alloc::collections::VecDeque;
use intervade::secondary::SensedState;
use intervade::{AgentState, Command, IBox3, Interval, Limits, Vec3};
use intervade_swarm::Measured;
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

/// Relative widening for rounding in the measurement arithmetic.
fn slack(x: f64) -> f64 {
    1e-9 * (1.0 + x.abs())
}

/// Uniform noise within `bound` on each axis, keyed by (target, step).
fn jitter(noise: &Noise, seed: u64, target: usize, step: usize) -> (Vec3, Vec3) {
    if noise.position <= 0.0 && noise.velocity <= 0.0 {
        return (Vec3::ZERO, Vec3::ZERO);
    }
    let mut rng = stream(seed, Purpose::Noise.key(), target as u64, step as u64, 0);
    let mut draw = |b: f64| if b > 0.0 { rng.random_range(-b..=b) } else { 0.0 };
    let p = Vec3::new(draw(noise.position), draw(noise.position), draw(noise.position));
    let v = Vec3::new(draw(noise.velocity), draw(noise.velocity), draw(noise.velocity));
    (p, v)
}

/// What a cooperative agent knows of itself at `step` (and shares): its position within the
/// localisation bound, its speed and heading exactly (the command it holds).
pub(crate) fn localise(noise: &Noise, seed: u64, step: usize, a: &SimAgent, now: f64) -> Measured {
    let mut m = Measured::exact(now, &a.state);
    if noise.position > 0.0 {
        let p = a.state.position + jitter(noise, seed, a.id, step).0;
        m.state.position = widen(p, noise.position);
    }
    m
}

/// A non-cooperative mover's measurement: `delay_steps` old, with position and velocity
/// noise.
pub(crate) struct MoverReading {
    /// When it was measured (s).
    pub(crate) time: f64,
    /// Its position box.
    pub(crate) position: IBox3,
    /// Its velocity box.
    pub(crate) velocity: IBox3,
    /// Its state box (position, speed, yaw, pitch).
    pub(crate) state: SensedState,
}

/// Senses `target` (with `limits`) at `step`.
pub(crate) fn sense_mover(
    history: &History,
    noise: &Noise,
    seed: u64,
    step: usize,
    target: usize,
    limits: &Limits,
    dt: f64,
) -> MoverReading {
    let (states, age) = history.at(noise.delay_steps);
    let s = states[target];
    let measured_at = step - age;
    let (dp, dv) = jitter(noise, seed, target, measured_at);
    let p = s.position + dp;
    let v = Command::new(s.speed, s.yaw, s.pitch).velocity() + dv;
    let mut state =
        if noise.velocity > 0.0 { from_velocity_box(v, noise.velocity, limits) } else { SensedState::exact(&s) };
    // A speed beyond its declared range is not possible: the measurement is clipped to it.
    let speeds = Interval::new_unchecked(limits.speed_min, limits.speed_max.max(limits.speed_min));
    state.speed = state.speed.intersect(speeds).unwrap_or(state.speed);
    state.position = widen(p, noise.position);
    MoverReading { time: measured_at as f64 * dt, position: state.position, velocity: widen(v, noise.velocity), state }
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
