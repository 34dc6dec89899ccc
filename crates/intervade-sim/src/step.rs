//! One step (docs/design.md §7): every agent senses, decides, and all move in straight lines.

use crate::accounting::check_step;
use crate::accounting::StepCpu;
use crate::config::SimConfig;
use crate::error::SimError;
use crate::replay::{StepRecord, Verdict};
use crate::rng::{stream, Purpose};
use crate::simulation::{SimAgent, Simulation, StepReport};
use crate::spec::{AgentKind, Path, Walk};
use intervade::{Command, Vec3};
use intervade_swarm::{process_cpu_seconds, AgentDecision};
use rand::RngExt;
use std::time::Instant;

pub(crate) use crate::admit::admit;

/// A random mover's command: uniform over its admissible box (seeded by id and step).
fn random_command(c: &SimConfig, a: &SimAgent, step: usize) -> Command {
    let agent = intervade::Agent { state: a.state, limits: a.limits, radius: a.radius };
    let Ok(u) = agent.admissible(c.dt) else { return Command::new(a.state.speed, a.state.yaw, a.state.pitch) };
    let mut rng = stream(c.seed, Purpose::Command.key(), a.id as u64, step as u64, 0);
    let mut pick = |i: intervade::Interval| if i.width() > 0.0 { rng.random_range(i.lo..=i.hi) } else { i.lo };
    Command::new(pick(u.speed), pick(u.yaw), pick(u.pitch))
}

/// A walker's command: straight toward its end at top speed (arriving within a step), slowed
/// by the cosine of its heading error so that it turns on the spot rather than circling an
/// end its turn rate cannot aim at, clamped to its admissible box.
fn walker_command(c: &SimConfig, a: &SimAgent, walk: &Walk) -> Command {
    let agent = intervade::Agent { state: a.state, limits: a.limits, radius: a.radius };
    let Ok(u) = agent.admissible(c.dt) else { return Command::new(a.state.speed, a.state.yaw, a.state.pitch) };
    let wanted = Command::toward(a.state.position, walk.to, a.limits.speed_max, c.dt);
    let aligned = (a.state.yaw - wanted.yaw).cos().max(0.0);
    u.clamp(&Command::new(wanted.speed * aligned, wanted.yaw, wanted.pitch))
}

/// Where a predictable mover is at time `t`, and the velocity it holds over `[t, t + dt]`.
fn path_motion(path: &Path, start: Vec3, t: f64, dt: f64) -> (Vec3, Vec3) {
    match path {
        Path::ConstantVelocity(v) => (start + *v * t, *v),
        Path::Waypoints(points) => {
            let (a, b) = (intervade_swarm::path_position(points, t), intervade_swarm::path_position(points, t + dt));
            (a, (b - a) * (1.0 / dt))
        }
    }
}

/// The command of a non-cooperative agent this step.
fn scripted_command(c: &SimConfig, a: &SimAgent, step: usize, time: f64) -> Command {
    match &a.kind {
        AgentKind::Random => random_command(c, a, step),
        AgentKind::Walker(walk) => walker_command(c, a, walk),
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
    let cpu_start = process_cpu_seconds();
    if let Some(replay) = &mut sim.replay {
        let written = replay.start(&sim.config, &sim.scenario, &sim.agents);
        abandon_replay_on_error(sim, written)?;
    }
    let keep = sim.config.noise.delay_steps + 1;
    sim.history.push(sim.agents.iter().map(|a| a.state).collect(), keep);
    let c = &sim.config;
    let (step, time, dt) = (sim.steps_done, sim.time(), c.dt);
    crate::members::measure(&mut sim.swarm, c, &sim.agents, &mut sim.localisers, &sim.history, step, time)?;
    let cpu_sensed = process_cpu_seconds();
    let outcome = sim.swarm.decide(time)?;
    let cpu_decided = process_cpu_seconds();
    let mut decided: Vec<Option<&AgentDecision>> = vec![None; sim.agents.len()];
    for d in &outcome.decisions {
        decided[d.id as usize] = Some(d);
    }
    let commands: Vec<Command> = sim
        .agents
        .iter()
        .map(|a| decided[a.id].map_or_else(|| scripted_command(c, a, step, time), |d| d.command))
        .collect();
    let velocity: Vec<Vec3> = sim
        .agents
        .iter()
        .map(|a| match &a.kind {
            AgentKind::Predictable(path) => path_motion(path, a.start, time, dt).1,
            AgentKind::Static(_) => Vec3::ZERO,
            // A controlled agent's body moves by its command as actually executed.
            _ if decided[a.id].is_some() => c.actual_execution.executed(commands[a.id], c.seed, a.id, step).velocity(),
            _ => commands[a.id].velocity(),
        })
        .collect();
    for d in &outcome.decisions {
        sim.localisers[d.id as usize].executes(d.command)?;
    }
    let proved: Vec<bool> = decided.iter().map(|d| d.is_some_and(|d| d.proved_free)).collect();
    let cpu_moving = process_cpu_seconds();
    let in_force = sim.totals.kept_proofs.in_force(&decided, &velocity);
    let mut contacts = check_step(&sim.agents, &velocity, &in_force, dt, &sim.totals.contacts);
    // Only for a replay: closest neighbours measured before the move, as the contacts are.
    let observed = sim.replay.is_some().then(|| {
        let verdicts: Vec<Option<Verdict>> = decided.iter().map(|d| d.map(Verdict::of)).collect();
        (crate::replay::closest_neighbours(&sim.agents, &velocity, dt), verdicts)
    });
    sim.totals.kept_proofs.update(&decided, &velocity);
    let cpu_accounted = process_cpu_seconds();
    let report = StepReport {
        step,
        time: time + dt,
        rounds: outcome.rounds,
        collisions: contacts.new_collisions,
        guarantee_violations: contacts.violations,
        at_fault_contacts: contacts.at_fault,
        not_at_fault_contacts: contacts.not_at_fault,
        min_separation_ratio: contacts.min_separation,
        fallbacks: outcome.decisions.iter().filter(|d| d.fallback).count(),
        neighbour_cap_hits: outcome.decisions.iter().filter(|d| d.capped).count(),
        wall_time_s: 0.0,
    };
    let micros: Vec<f32> = outcome.decisions.iter().map(|d| d.micros).collect();
    let phases = outcome.cpu;
    crate::advance::advance(sim, &commands, &velocity, &proved);
    let decide_s = cpu_decided - cpu_sensed;
    let cpu = StepCpu {
        broad_phase_s: phases.broad_phase_s,
        protocol_s: phases.protocol_s,
        decisions_s: phases.decisions_s,
        // Sensing, the commands of the scripted movers, moving everyone, and what of
        // `decide` is outside its phases (collecting the entities).
        simulator_s: (cpu_sensed - cpu_start)
            + (cpu_moving - cpu_decided)
            + (process_cpu_seconds() - cpu_accounted)
            + (decide_s - phases.broad_phase_s - phases.protocol_s - phases.decisions_s).max(0.0),
        accounting_s: cpu_accounted - cpu_moving,
    };
    let pairs = core::mem::take(&mut contacts.pairs);
    let report = crate::advance::record(sim, &report, contacts, micros, cpu, started.elapsed().as_secs_f64())?;
    if let Some((closest, verdicts)) = observed {
        let record = StepRecord {
            step: step + 1,
            time: report.time,
            agents: &sim.agents,
            velocity: &velocity,
            verdicts: &verdicts,
            interval_method: sim.config.method.is_interval(),
            closest: &closest,
            contacts: &pairs,
        };
        let written = sim.replay.as_mut().map_or(Ok(()), |r| r.step(&record));
        abandon_replay_on_error(sim, written)?;
    }
    Ok(report)
}

/// `written`, after removing the replay file if it is an error: a file missing a line (or
/// holding half of one) would mislead.
fn abandon_replay_on_error(sim: &mut Simulation, written: Result<(), SimError>) -> Result<(), SimError> {
    if written.is_err() {
        if let Some(replay) = sim.replay.take() {
            replay.abandon();
        }
    }
    written
}
