//! Random decision problems with secondaries of every type, and their true motions.

use super::rng::Rng;
use intervade::secondary::{ConstantVelocity, Cooperative, RandomMover, SensedState, Waypoint, Waypoints};
use intervade::{Agent, AgentState, Command, CommandBox, IBox3, Interval, Limits, Motion, Secondary, Vec3};

/// What kinds of secondary a problem may contain.
#[derive(Clone, Copy)]
pub enum Mix {
    /// Every type, with sensing uncertainty.
    All,
    /// Static and predictable secondaries known exactly (the truth is then computable).
    Exact,
}

/// One secondary as generated: its model for the core, and enough to sample true motions.
pub enum Truth {
    Sphere(Vec3),
    Aabb(Vec3, Vec3),
    Linear { position: IBox3, velocity: IBox3 },
    Path { points: Vec<Waypoint>, tolerance: f64 },
    Random { mover: RandomMover, shared: Option<Command> },
}

pub struct Problem {
    pub agent: Agent,
    pub dt: f64,
    pub horizon: f64,
    pub truths: Vec<(Truth, f64)>,
}

fn vec_in(rng: &mut Rng, r: f64) -> Vec3 {
    Vec3::new(rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r))
}

fn box_around(rng: &mut Rng, c: Vec3, max_half: f64) -> IBox3 {
    let h = |rng: &mut Rng| rng.uniform(0.0, max_half);
    IBox3::new(Interval::centered(c.x, h(rng)), Interval::centered(c.y, h(rng)), Interval::centered(c.z, h(rng)))
}

fn limits(rng: &mut Rng) -> Limits {
    let speed_max = rng.uniform(0.5, 2.5);
    // A third are planar (pitch fixed at 0: a degenerate command dimension).
    let planar = rng.below(3) == 0;
    Limits::new(
        rng.uniform(0.0, 0.3 * speed_max),
        speed_max,
        rng.uniform(0.5, 10.0),
        rng.uniform(0.2, 30.0),
        if planar { 0.0 } else { rng.uniform(0.0, 4.0) },
        if planar { 0.0 } else { rng.uniform(0.0, 1.3) },
    )
    .unwrap()
}

fn state_within(rng: &mut Rng, position: Vec3, l: &Limits) -> AgentState {
    let pitch = rng.uniform(-l.pitch_max, l.pitch_max);
    AgentState::new(position, rng.uniform(l.speed_min, l.speed_max), rng.uniform(-3.2, 3.2), pitch).unwrap()
}

impl Problem {
    pub fn random(rng: &mut Rng, mix: Mix) -> Problem {
        let l = limits(rng);
        let agent = Agent::new(state_within(rng, Vec3::ZERO, &l), l, rng.uniform(0.05, 0.6)).unwrap();
        let dt = rng.uniform(0.05, 0.3);
        let horizon = dt * (1 + rng.below(3)) as f64;
        let count = 1 + rng.below(4);
        let truths = (0..count).map(|_| random_truth(rng, mix, dt, horizon)).collect();
        Problem { agent, dt, horizon, truths }
    }

    pub fn secondaries(&self) -> Vec<Secondary<'_>> {
        self.truths.iter().map(|(t, r)| Secondary::new(t.motion(), *r).unwrap()).collect()
    }

    pub fn admissible(&self) -> CommandBox {
        self.agent.admissible(self.dt).unwrap()
    }
}

fn random_truth(rng: &mut Rng, mix: Mix, dt: f64, horizon: f64) -> (Truth, f64) {
    let radius = rng.uniform(0.0, 0.6);
    let dist = rng.uniform(0.3, 3.0);
    let at = Vec3::direction(rng.uniform(-3.2, 3.2), rng.uniform(-0.6, 0.6)) * dist;
    let kinds = match mix {
        Mix::All => 6,
        Mix::Exact => 3,
    };
    let noise = match mix {
        Mix::All => 0.1,
        Mix::Exact => 0.0,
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
                .map(|i| Waypoint { t: horizon * (i as f64) * 0.75, position: at + vec_in(rng, 0.5 * i as f64) })
                .collect();
            Truth::Path { points, tolerance: rng.uniform(0.0, 0.05) }
        }
        k => {
            let l = limits(rng);
            let s = state_within(rng, at, &l);
            let state = SensedState {
                position: box_around(rng, s.position, noise),
                speed: Interval::centered(s.speed, rng.uniform(0.0, noise)),
                yaw: Interval::centered(s.yaw, rng.uniform(0.0, noise)),
                pitch: Interval::centered(s.pitch, rng.uniform(0.0, noise)),
            };
            let mut state = state;
            state.speed.lo = state.speed.lo.max(0.0);
            state.pitch =
                state.pitch.intersect(Interval::new_unchecked(-l.pitch_max, l.pitch_max)).unwrap_or(state.pitch);
            let mover = RandomMover { state, limits: l, dt };
            let shared = (k == 5).then(|| {
                let u = CommandBox::admissible(&s, &l, dt).unwrap();
                Command::new(
                    rng.uniform(u.speed.lo, u.speed.hi),
                    rng.uniform(u.yaw.lo, u.yaw.hi),
                    rng.uniform(u.pitch.lo, u.pitch.hi),
                )
            });
            Truth::Random { mover, shared }
        }
    };
    (truth, radius)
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
            Truth::Random { mover, shared: None } => Motion::Random(*mover),
            Truth::Random { mover, shared } => Motion::Cooperative(Cooperative { mover: *mover, shared: *shared }),
        }
    }
}
