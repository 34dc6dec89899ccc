//! One step (docs/design.md §7): every agent senses, decides, and all move in straight lines.

use crate::accounting::check_step;
use crate::config::SimConfig;
use crate::error::SimError;
use crate::methods::{self, Context, Outcome};
use crate::neighbourhood::neighbourhoods;
use crate::protocol::rounds;
use crate::rng::{stream, Purpose};
use crate::simulation::{SimAgent, Simulation, StepReport};
use crate::spec::{AgentKind, Path};
use intervade::{Command, Vec3};
use rand::RngExt;
use std::time::Instant;

pub(crate) use crate::admit::admit;

/// A random mover's command: uniform over its admissible box (seeded by id and step).
fn random_command(c: &SimConfig, a: &SimAgent, step: usize) -> Command {
    let agent = intervade::Agent { state: a.state, limits: a.limits, radius: a.radius };
    let Ok(u) = agent.admissible(c.dt) else { return Command::new(a.state.speed, a.state.yaw, a.state.pitch) };
    let mut rng = stream(c.seed, Purpose::Command, a.id as u64, step as u64, 0);
    let mut pick = |i: intervade::Interval| if i.width() > 0.0 { rng.random_range(i.lo..=i.hi) } else { i.lo };
    Command::new(pick(u.speed), pick(u.yaw), pick(u.pitch))
}

/// Where a predictable mover is at time `t`, and the velocity it holds over `[t, t + dt]`.
fn path_motion(path: &Path, start: Vec3, t: f64, dt: f64) -> (Vec3, Vec3) {
    match path {
        Path::ConstantVelocity(v) => (start + *v * t, *v),
        Path::Waypoints(points) => {
            let (a, b) = (crate::admit::position_at(points, t), crate::admit::position_at(points, t + dt));
            (a, (b - a) * (1.0 / dt))
        }
    }
}

/// The command of a non-cooperative agent this step.
fn scripted_command(c: &SimConfig, a: &SimAgent, step: usize, time: f64) -> Command {
    match &a.kind {
        AgentKind::Random => random_command(c, a, step),
        AgentKind::Predictable(path) => {
            let v = path_motion(path, a.start, time, c.dt).1;
            if v.norm() > 0.0 {
                Command::from_velocity(v)
            } else {
                Command::new(0.0, a.state.yaw, a.state.pitch)
            }
        }
        _ => Command::new(0.0, a.state.yaw, a.state.pitch),
    }
}

pub(crate) fn step(sim: &mut Simulation) -> Result<StepReport, SimError> {
    let started = Instant::now();
    let keep = sim.config.noise.delay_steps + 1;
    sim.history.push(sim.agents.iter().map(|a| a.state).collect(), keep);
    let c = &sim.config;
    let (step, time, dt) = (sim.steps_done, sim.time(), c.dt);
    let waypoints: Vec<_> = sim.agents.iter().map(|a| crate::admit::relative_waypoints(a, time, c.horizon)).collect();
    let near = neighbourhoods(c, &sim.agents);
    let ctx =
        Context { config: c, agents: &sim.agents, history: &sim.history, step, near: &near, waypoints: &waypoints };
    let members: Vec<usize> = sim.agents.iter().filter(|a| a.is_cooperative()).map(|a| a.id).collect();
    let interval = c.method.is_interval();
    let coop_neighbours: Vec<Vec<usize>> = near
        .iter()
        .map(|n| {
            if interval {
                n.interacting.iter().copied().filter(|&j| sim.agents[j].is_cooperative()).collect()
            } else {
                Vec::new()
            }
        })
        .collect();
    let max_rounds = if interval { c.max_rounds } else { 1 };
    let (outcomes, round_of, rounds_used) =
        rounds(sim.agents.len(), &members, &coop_neighbours, max_rounds, (c.seed, step), |i, shared, last| {
            let r = methods::decide(&ctx, i, shared, !last && c.undecided == crate::config::UndecidedModel::Yield);
            let s = &sim.agents[i].state;
            let command = r.as_ref().map_or(Command::new(s.speed, s.yaw, s.pitch), |o| o.command);
            (r, command)
        });
    let mut decided: Vec<Option<Outcome>> = Vec::with_capacity(outcomes.len());
    for o in outcomes {
        decided.push(o.transpose()?);
    }
    let commands: Vec<Command> = sim
        .agents
        .iter()
        .map(|a| decided[a.id].map_or_else(|| scripted_command(c, a, step, time), |o| o.command))
        .collect();
    let velocity: Vec<Vec3> = sim
        .agents
        .iter()
        .map(|a| match &a.kind {
            AgentKind::Predictable(path) => path_motion(path, a.start, time, dt).1,
            AgentKind::Static(_) => Vec3::ZERO,
            _ => commands[a.id].velocity(),
        })
        .collect();
    let proved: Vec<bool> = decided.iter().map(|o| o.is_some_and(|o| o.proved_free)).collect();
    let cover = crate::accounting::Cover { proved: &proved, round: &round_of, undecided: c.undecided };
    let contacts = check_step(&sim.agents, &velocity, &cover, dt, &sim.totals.contacts);
    let report = StepReport {
        step,
        time: time + dt,
        rounds: rounds_used,
        collisions: contacts.new_collisions,
        guarantee_violations: contacts.violations,
        min_separation_ratio: contacts.min_separation,
        fallbacks: decided.iter().flatten().filter(|o| o.fallback).count(),
        neighbour_cap_hits: near.iter().filter(|n| n.capped).count(),
        wall_time_s: 0.0,
    };
    let micros: Vec<f32> = decided.iter().flatten().map(|o| o.micros).collect();
    crate::advance::advance(sim, &commands, &velocity, &proved);
    crate::advance::record(sim, &report, contacts, micros, started.elapsed().as_secs_f64())
}
