//! Applying a step: everyone moves in a straight line, then the totals and series are updated.

use crate::accounting::{StepContacts, StepCpu};
use crate::error::SimError;
use crate::simulation::{Simulation, StepReport};
use crate::spec::{AgentKind, Path};
use intervade::{Command, Vec3};

/// Moves every agent by `velocity · dt` (waypoint movers are put exactly on their path) and
/// updates goals reached, path lengths and the ends of walkers that reached theirs.
pub(crate) fn advance(sim: &mut Simulation, commands: &[Command], velocity: &[Vec3], proved: &[bool]) {
    let dt = sim.config.dt;
    let t_end = sim.time() + dt;
    let tolerance = sim.config.goal_tolerance;
    for a in &mut sim.agents {
        let i = a.id;
        let old = a.state.position;
        let new = match &a.kind {
            AgentKind::Predictable(Path::Waypoints(points)) => intervade_swarm::path_position(points, t_end),
            AgentKind::Static(_) => old,
            _ => old + velocity[i] * dt,
        };
        a.state.position = new;
        if !a.is_static() {
            let c = commands[i];
            a.state.speed = c.speed;
            // The core unwraps yaw around the current one; keep it in (-π, π] so it never drifts.
            a.state.yaw = wrap_angle(c.yaw);
            a.state.pitch = c.pitch;
            a.last_command = Some(c);
            a.last_proved_free = proved[i];
        }
        a.path_length += (new - old).norm();
        if let AgentKind::Walker(walk) = &mut a.kind {
            if (walk.to - new).norm() <= tolerance {
                core::mem::swap(&mut walk.from, &mut walk.to);
            }
        }
        if let (Some(goal), None) = (a.goal, a.reached_at) {
            if (goal - new).norm() <= tolerance {
                a.reached_at = Some(t_end);
                a.path_length_at_reach = Some(a.path_length);
            }
        }
    }
    if sim.config.record_trajectories {
        for a in &sim.agents {
            sim.trajectories[a.id].push(a.state.position);
        }
    }
}

/// `x` modulo 2π, in (-π, π].
fn wrap_angle(x: f64) -> f64 {
    use core::f64::consts::{PI, TAU};
    let y = x - TAU * ((x + PI) / TAU).floor();
    if y <= -PI {
        y + TAU
    } else {
        y
    }
}

/// Adds the step to the totals and series; returns its report.
pub(crate) fn record(
    sim: &mut Simulation,
    report: &StepReport,
    contacts: StepContacts,
    micros: Vec<f32>,
    cpu: StepCpu,
    wall_time_s: f64,
) -> Result<StepReport, SimError> {
    let t = &mut sim.totals;
    t.cpu.add(&cpu);
    t.agent_steps += micros.len();
    t.collisions += report.collisions;
    t.violations += report.guarantee_violations;
    t.at_fault += report.at_fault_contacts;
    t.not_at_fault += report.not_at_fault_contacts;
    t.min_separation = match (t.min_separation, report.min_separation_ratio) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    };
    t.fallbacks += report.fallbacks;
    t.cap_hits += report.neighbour_cap_hits;
    t.rounds_sum += report.rounds;
    t.rounds_max = t.rounds_max.max(report.rounds);
    t.wall_time_s += wall_time_s;
    t.contacts = contacts.contacts;
    let mean =
        if micros.is_empty() { 0.0 } else { micros.iter().map(|&m| f64::from(m)).sum::<f64>() / micros.len() as f64 };
    t.decision_us.extend(micros);
    let s = &mut sim.series;
    s.min_separation_ratio.push(report.min_separation_ratio);
    s.mean_decision_us.push(mean);
    s.wall_time_s.push(wall_time_s);
    s.rounds.push(report.rounds);
    s.collisions.push(report.collisions);
    s.fallbacks.push(report.fallbacks);
    sim.steps_done += 1;
    Ok(StepReport { wall_time_s, ..report.clone() })
}
