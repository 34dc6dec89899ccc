//! Random decision problems with secondaries of every type, and their true motions.
//!
//! Drawn in `f64` and stored in the core's types (`real`: rounded once in the `f32` build);
//! whatever is derived from drawn values is derived from the stored ones, so the problem the
//! core sees and the one the checker reads back are the same numbers.

use super::rng::Rng;
use super::truth::{p3, primary_path, Segment};
use super::{real, wide};
use intervade::secondary::{ConstantVelocity, Cooperative, RandomMover, SensedState, Waypoint, Waypoints};
use intervade::{
    Agent, AgentState, Command, CommandBox, Continuation, ExecutionError, IBox3, Interval, Limits, Motion, Real,
    Secondary, Vec3,
};

/// What kinds of secondary a problem may contain.
#[derive(Clone, Copy)]
pub enum Mix {
    /// Every type, with sensing uncertainty.
    All,
    /// Static and predictable secondaries known exactly (the truth is then computable).
    Exact,
    /// Known exactly too, placed where collision sets split or leave narrow gaps (`harsh`).
    Harsh,
}

/// One secondary as generated: its model for the core, and enough to sample true motions.
pub enum Truth {
    Sphere(Vec3),
    Aabb(Vec3, Vec3),
    Linear {
        position: IBox3,
        velocity: IBox3,
    },
    Path {
        points: Vec<Waypoint>,
        tolerance: Real,
    },
    /// A random or cooperative mover; with `brakes_after`, it brakes after its shared step;
    /// a cooperative one executes its commands within `execution` (`truth`'s sampler).
    Random {
        mover: RandomMover,
        shared: Option<Command>,
        brakes_after: bool,
        execution: ExecutionError,
    },
}

pub struct Problem {
    pub agent: Agent,
    pub dt: Real,
    pub horizon: Real,
    /// What the primary does after the step (drawn: hold or brake).
    pub continuation: Continuation,
    pub truths: Vec<(Truth, Real)>,
}

/// Uniform in `[lo, hi]`, in the core's precision.
pub(super) fn uniform(rng: &mut Rng, lo: f64, hi: f64) -> Real {
    real(rng.uniform(lo, hi))
}

fn vec_in(rng: &mut Rng, r: f64) -> Vec3 {
    Vec3::new(uniform(rng, -r, r), uniform(rng, -r, r), uniform(rng, -r, r))
}

fn box_around(rng: &mut Rng, c: Vec3, max_half: f64) -> IBox3 {
    let h = |rng: &mut Rng| uniform(rng, 0.0, max_half);
    IBox3::new(Interval::centered(c.x, h(rng)), Interval::centered(c.y, h(rng)), Interval::centered(c.z, h(rng)))
}

pub(super) fn limits(rng: &mut Rng) -> Limits {
    let speed_max = uniform(rng, 0.5, 2.5);
    // A third are planar (pitch fixed at 0: a degenerate command dimension).
    let planar = rng.below(3) == 0;
    Limits::new(
        uniform(rng, 0.0, 0.3 * wide(speed_max)),
        speed_max,
        uniform(rng, 0.5, 10.0),
        uniform(rng, 0.2, 30.0),
        if planar { 0.0 } else { uniform(rng, 0.0, 4.0) },
        if planar { 0.0 } else { uniform(rng, 0.0, 1.3) },
    )
    .unwrap()
}

pub(super) fn state_within(rng: &mut Rng, position: Vec3, l: &Limits) -> AgentState {
    let pitch = uniform(rng, -wide(l.pitch_max), wide(l.pitch_max));
    let speed = uniform(rng, wide(l.speed_min), wide(l.speed_max));
    AgentState::new(position, speed, uniform(rng, -3.2, 3.2), pitch).unwrap()
}

impl Problem {
    pub fn random(rng: &mut Rng, mix: Mix) -> Problem {
        Self::random_at(rng, mix, 0.0)
    }

    /// A random problem around a random point up to `far` (m) from the origin on each axis,
    /// where the coordinates' rounding is coarse (in `f32`, 1 ulp is 4.9e-4 m at 5 km):
    /// proofs must cover it. `far = 0` draws no offset (the problems of [`Problem::random`]).
    pub fn random_at(rng: &mut Rng, mix: Mix, far: f64) -> Problem {
        let origin = if far > 0.0 { vec_in(rng, far) } else { Vec3::ZERO };
        if let Mix::Harsh = mix {
            return super::harsh::random(rng, origin);
        }
        let l = limits(rng);
        let state = state_within(rng, origin, &l);
        let agent = Agent::new(state, l, uniform(rng, 0.05, 0.6)).unwrap();
        let dt = uniform(rng, 0.05, 0.3);
        // Braking reaches further: up to 12 steps, to cover stops within the horizon (and
        // random reaches past their 8 kept steps, folded into the last).
        let (continuation, steps) = if rng.below(3) == 0 {
            (Continuation::Brake, 1 + rng.below(12))
        } else {
            (Continuation::Hold, 1 + rng.below(3))
        };
        let horizon = real(wide(dt) * steps as f64);
        let count = 1 + rng.below(4);
        let truths = (0..count).map(|_| random_truth(rng, mix, origin, dt, horizon, 3.0)).collect();
        Problem { agent, dt, horizon, continuation, truths }
    }

    /// A random problem under `Continuation::Stop`: a primary that can rest (`speed_min` 0),
    /// stops of 1 to about 40 steps (past the reach's `MAX_STEPS` kept steps), a horizon of
    /// the longest stop or a little more, and secondaries as far as the stop reaches, mostly
    /// random movers (and cooperative ones, half of them braking after their shared step).
    pub fn random_stop(rng: &mut Rng) -> Problem {
        let dt = uniform(rng, 0.05, 0.3);
        let speed_max = rng.uniform(0.5, 2.5);
        let stop_steps = rng.uniform(0.5, 40.0);
        let mut l = limits(rng);
        (l.speed_min, l.speed_max, l.accel_max) = (0.0, real(speed_max), real(speed_max / (stop_steps * wide(dt))));
        let state = state_within(rng, Vec3::ZERO, &l);
        let agent = Agent::new(state, l, uniform(rng, 0.05, 0.6)).unwrap();
        let needed = wide(intervade::stop_horizon(&l, dt, &ExecutionError::ZERO));
        let horizon = real(needed * rng.range(1.0, 1.3));
        let reach = speed_max * wide(horizon);
        let count = 1 + rng.below(4);
        let truths = (0..count)
            .map(|_| match rng.below(4) {
                0 => random_truth(rng, Mix::All, Vec3::ZERO, dt, horizon, 3.0 + reach),
                // A random or cooperative mover.
                _ => {
                    let k = 4 + rng.below(2);
                    random_mover(rng, k, Vec3::ZERO, dt, 3.0 + 2.0 * reach)
                }
            })
            .collect();
        Problem { agent, dt, horizon, continuation: Continuation::Stop, truths }
    }

    pub fn secondaries(&self) -> Vec<Secondary<'_>> {
        self.truths.iter().map(|(t, r)| Secondary::new(t.motion(), *r).unwrap()).collect()
    }

    pub fn admissible(&self) -> CommandBox {
        self.agent.admissible(self.dt).unwrap()
    }

    /// The primary's true path under `c` over the horizon, with the problem's continuation
    /// (the checker's f64 view of the same numbers: exact conversions).
    pub fn primary_path(&self, c: &Command) -> Vec<Segment> {
        let l = &self.agent.limits;
        let brake = self.continuation.brakes().then(|| (wide(l.accel_max), wide(l.speed_min)));
        primary_path(p3(self.agent.state.position), c, wide(self.dt), wide(self.horizon), brake)
    }
}

/// A secondary of `mix` up to `spread` (m) from `origin`.
fn random_truth(rng: &mut Rng, mix: Mix, origin: Vec3, dt: Real, horizon: Real, spread: f64) -> (Truth, Real) {
    let radius = uniform(rng, 0.0, 0.6);
    let dist = uniform(rng, 0.3, spread);
    let (yaw, pitch) = (uniform(rng, -3.2, 3.2), uniform(rng, -0.6, 0.6));
    let at = origin + Vec3::direction(yaw, pitch) * dist;
    let (kinds, noise) = match mix {
        Mix::All => (6, 0.1),
        Mix::Exact | Mix::Harsh => (3, 0.0),
    };
    let truth = match rng.below(kinds) {
        0 => Truth::Sphere(at),
        1 => {
            let half = vec_in(rng, 0.4);
            let half = Vec3::new(half.x.abs(), half.y.abs(), half.z.abs());
            Truth::Aabb(at - half, at + half)
        }
        2 => {
            let v = vec_in(rng, 2.0);
            Truth::Linear { position: box_around(rng, at, noise), velocity: box_around(rng, v, 2.0 * noise) }
        }
        3 => {
            let points = (0..3)
                .map(|i| Waypoint {
                    t: real(wide(horizon) * (i as f64) * 0.75),
                    position: at + vec_in(rng, 0.5 * i as f64),
                })
                .collect();
            Truth::Path { points, tolerance: uniform(rng, 0.0, 0.05) }
        }
        k => mover_at(rng, k, at, dt, noise),
    };
    (truth, radius)
}

/// A random mover (`k` 4) or a cooperative one (`k` 5, sharing a command, half of them
/// braking after it), up to `spread` (m) from `origin`, sensed with bounded noise.
fn random_mover(rng: &mut Rng, k: usize, origin: Vec3, dt: Real, spread: f64) -> (Truth, Real) {
    let radius = uniform(rng, 0.0, 0.6);
    let dist = uniform(rng, 0.3, spread);
    let (yaw, pitch) = (uniform(rng, -3.2, 3.2), uniform(rng, -0.6, 0.6));
    let at = origin + Vec3::direction(yaw, pitch) * dist;
    (mover_at(rng, k, at, dt, 0.1), radius)
}

/// A random mover (`k` 4) or a cooperative one (`k` 5) at `at`, sensed within `noise`.
fn mover_at(rng: &mut Rng, k: usize, at: Vec3, dt: Real, noise: f64) -> Truth {
    let l = limits(rng);
    let s = state_within(rng, at, &l);
    let state = SensedState {
        position: box_around(rng, s.position, noise),
        speed: Interval::centered(s.speed, uniform(rng, 0.0, noise)),
        yaw: Interval::centered(s.yaw, uniform(rng, 0.0, noise)),
        pitch: Interval::centered(s.pitch, uniform(rng, 0.0, noise)),
    };
    let mut state = state;
    state.speed.lo = state.speed.lo.max(0.0);
    state.pitch = state.pitch.intersect(Interval::new_unchecked(-l.pitch_max, l.pitch_max)).unwrap_or(state.pitch);
    let mover = RandomMover { state, limits: l, dt };
    let shared = (k == 5).then(|| {
        let u = CommandBox::admissible(&s, &l, dt).unwrap();
        let mut within = |i: Interval| uniform(rng, wide(i.lo), wide(i.hi));
        Command::new(within(u.speed), within(u.yaw), within(u.pitch))
    });
    let brakes_after = shared.is_some() && rng.below(2) == 0;
    Truth::Random { mover, shared, brakes_after, execution: ExecutionError::ZERO }
}

impl Truth {
    pub fn motion(&self) -> Motion<'_> {
        match self {
            Truth::Sphere(c) => Motion::Static(intervade::secondary::Obstacle::Point(*c)),
            Truth::Aabb(min, max) => Motion::Static(intervade::secondary::Obstacle::Aabb { min: *min, max: *max }),
            Truth::Linear { position, velocity } => {
                Motion::ConstantVelocity(ConstantVelocity { position: *position, velocity: *velocity })
            }
            Truth::Path { points, tolerance } => Motion::Waypoints(Waypoints::new(points, *tolerance).unwrap()),
            Truth::Random { mover, shared: None, .. } => Motion::Random(*mover),
            Truth::Random { mover, shared, brakes_after, execution } => Motion::Cooperative(Cooperative {
                mover: *mover,
                shared: *shared,
                brakes_after: *brakes_after,
                execution: *execution,
            }),
        }
    }
}
