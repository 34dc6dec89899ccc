//! The methods a cooperative agent may run, behind one call (`decide`).

mod anticipation;
mod interval;
mod orca;
mod potential;
mod secondaries;

pub(crate) use interval::core_config;

use crate::config::{MethodKind, SimConfig};
use crate::error::SimError;
use crate::limits::clamp_velocity;
use crate::sensing::{sense, History, Sensed};
use crate::simulation::SimAgent;
use crate::spec::{AgentKind, Shape};
use intervade::secondary::Waypoint;
use intervade::{Agent, Command, Vec3};

/// What one decision produced.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Outcome {
    pub(crate) command: Command,
    pub(crate) proved_free: bool,
    pub(crate) fallback: bool,
    /// Wall time of the decision (µs), sensing included.
    pub(crate) micros: f32,
}

/// A cooperative agent's neighbourhood this step (ids, nearest first).
#[derive(Clone, Debug, Default)]
pub(crate) struct Near {
    /// Movers seen (within the interaction or the sensing range).
    pub(crate) movers: Vec<usize>,
    /// The movers within the interaction range: those a proof must cover.
    pub(crate) interacting: Vec<usize>,
    pub(crate) obstacles: Vec<usize>,
    /// The mover list was cut to `max_neighbours`, dropping an interacting mover.
    pub(crate) capped: bool,
}

/// Everything a decision reads (shared by the parallel decisions of a step).
pub(crate) struct Context<'a> {
    pub(crate) config: &'a SimConfig,
    pub(crate) agents: &'a [SimAgent],
    pub(crate) history: &'a History,
    pub(crate) step: usize,
    pub(crate) near: &'a [Near],
    /// Per predictable waypoint mover, its waypoints relative to now (`t = 0` is now).
    pub(crate) waypoints: &'a [Vec<Waypoint>],
}

impl Context<'_> {
    /// What agent `i` senses of agent `j`.
    pub(crate) fn sense(&self, i: usize, j: usize) -> Sensed {
        let t = &self.agents[j];
        let c = self.config;
        sense(self.history, &c.noise, c.seed, self.step, i, j, &t.limits, t.speed_bound, c.dt)
    }

    /// The velocity toward agent `i`'s goal: at most its top speed, arriving within a step,
    /// and slow enough near the goal that its turning circle (diameter `2·speed/yaw rate`)
    /// fits within the distance left: else a vehicle that cannot turn on the spot circles
    /// its goal forever.
    pub(crate) fn preferred(&self, i: usize) -> Command {
        let a = &self.agents[i];
        let goal = a.goal.unwrap_or(a.state.position);
        let circling = a.limits.yaw_rate_max * (goal - a.state.position).norm() / 2.0;
        Command::toward(a.state.position, goal, a.limits.speed_max.min(circling), self.config.dt)
    }

    /// The core's view of agent `i`.
    pub(crate) fn core_agent(&self, i: usize) -> Agent {
        let a = &self.agents[i];
        Agent { state: a.state, limits: a.limits, radius: a.radius }
    }
}

/// Agent `i`'s command for this step under the run's method; `shared` holds the commands
/// decided in earlier rounds (interval methods only).
///
/// `assume_yield`: cooperative neighbours without a shared command decide after `i` and are
/// modelled as braking (`UndecidedModel::Yield`), else as random.
pub(crate) fn decide(
    ctx: &Context,
    i: usize,
    shared: &[Option<Command>],
    assume_yield: bool,
) -> Result<Outcome, SimError> {
    let start = std::time::Instant::now();
    let dt = ctx.config.dt;
    let (command, proved_free, fallback) = match ctx.config.method {
        MethodKind::Seed | MethodKind::Bisect | MethodKind::Paving => interval::decide(ctx, i, shared, assume_yield)?,
        MethodKind::Orca => (clamp_velocity(&ctx.core_agent(i), orca::velocity(ctx, i, 0.0), dt), false, false),
        MethodKind::PotentialField => {
            (clamp_velocity(&ctx.core_agent(i), potential::velocity(ctx, i), dt), false, false)
        }
        MethodKind::Straight => (clamp_velocity(&ctx.core_agent(i), ctx.preferred(i).velocity(), dt), false, false),
    };
    let micros = start.elapsed().as_secs_f64() * 1e6;
    Ok(Outcome { command, proved_free, fallback, micros: micros as f32 })
}

/// Closest point of a static obstacle to `p`, and the obstacle's own radius.
pub(crate) fn obstacle_closest(o: &SimAgent, p: Vec3) -> (Vec3, f64) {
    match o.kind {
        AgentKind::Static(Shape::Aabb { min, max }) => {
            let c = Vec3::new(p.x.clamp(min.x, max.x), p.y.clamp(min.y, max.y), p.z.clamp(min.z, max.z));
            (c, 0.0)
        }
        _ => (o.state.position, o.radius),
    }
}
