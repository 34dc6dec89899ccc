//! The bare ORCA crate's own cost: the loop a user of `dodgy_3d` (RVO2-3D's Rust port) writes
//! without intervade, on a scenario's cooperative agents, as the benchmark's reference
//! (`intervade bench`, docs/performance.md). Each step: a grid over the positions, each
//! agent's nearest `orca.max_neighbours` within `sensing_range` (RVO2's neighborDist; the
//! crate has no neighbour search of its own, RVO2-3D has a kd-tree), its preferred velocity
//! (`speed_max` toward the goal, slowing to arrive in one step), ORCA's velocity, then
//! everyone moves. No limits but the speed, no perturbation, no sensing, no accounting.

use crate::spec::AgentKind;
use crate::{Scenario, ScenarioError};
use dodgy_3d::{Agent, AvoidanceOptions, Vec3 as G};
use intervade::Vec3;
use intervade_swarm::grid::Grid;
use intervade_swarm::process_cpu_seconds;
use rayon::prelude::*;
use std::borrow::Cow;

/// What a reference run cost and did.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ReferenceOrcaRun {
    /// Agents (the scenario's cooperative ones).
    pub agents: usize,
    /// Steps run (until everyone is within `goal_tolerance` of its goal, or the budget).
    pub steps: usize,
    /// Agents within `goal_tolerance` of their goal at the end.
    pub reached: usize,
    /// The process's CPU time (all threads) per agent-step (µs).
    pub cpu_us_per_agent_step: f64,
    /// Wall time of the steps (s).
    pub wall_time_s: f64,
}

fn g(v: Vec3) -> G {
    G::new(v.x as f32, v.y as f32, v.z as f32)
}

/// Runs the reference loop on `scenario`'s agents for at most `max_steps` steps. Only
/// cooperative agents: a scenario with movers or obstacles is refused (ORCA's reference has
/// none).
pub fn run_reference_orca(scenario: &Scenario, max_steps: usize) -> Result<ReferenceOrcaRun, ScenarioError> {
    let c = &scenario.config;
    if let Some(k) = scenario.agents.iter().position(|a| !matches!(a.kind, AgentKind::Cooperative)) {
        let reason = "the reference ORCA loop runs cooperative agents only (no movers, no obstacles)";
        return Err(ScenarioError::new(&scenario.file, format!("agents[{k}]"), reason));
    }
    let agents = &scenario.agents;
    let goals: Vec<Vec3> = agents.iter().map(|a| a.goal.unwrap_or(a.position)).collect();
    let mut position: Vec<Vec3> = agents.iter().map(|a| a.position).collect();
    let mut velocity: Vec<Vec3> = vec![Vec3::ZERO; agents.len()];
    let (dt, range, k) = (c.dt, c.sensing_range, c.orca.max_neighbours);
    let options = AvoidanceOptions { time_horizon: c.orca.time_horizon as f32 };
    let reached = |p: &[Vec3]| p.iter().zip(&goals).filter(|(p, g)| (**g - **p).norm() <= c.goal_tolerance).count();
    let (cpu, wall) = (process_cpu_seconds(), std::time::Instant::now());
    let mut steps = 0;
    while steps < max_steps && reached(&position) < agents.len() {
        let grid = Grid::build(&position, 0..position.len(), range);
        let next: Vec<Vec3> = (0..agents.len())
            .into_par_iter()
            .map(|i| {
                let p = position[i];
                let mut near: Vec<(f64, usize)> = Vec::new();
                grid.for_each_near(p, range, |j| {
                    let d = position[j] - p;
                    if j != i && d.dot(d) <= range * range {
                        near.push((d.dot(d), j));
                    }
                });
                if near.len() > k && k > 0 {
                    near.select_nth_unstable_by(k - 1, |a, b| a.0.total_cmp(&b.0));
                }
                near.truncate(k);
                let neighbours: Vec<Cow<Agent>> = near
                    .iter()
                    .map(|&(_, j)| {
                        let a = Agent {
                            position: g(position[j] - p),
                            velocity: g(velocity[j]),
                            radius: agents[j].radius as f32,
                            avoidance_responsibility: 1.0,
                        };
                        Cow::Owned(a)
                    })
                    .collect();
                let me = Agent {
                    position: G::ZERO,
                    velocity: g(velocity[i]),
                    radius: agents[i].radius as f32,
                    avoidance_responsibility: 1.0,
                };
                let to_goal = goals[i] - p;
                let distance = to_goal.norm();
                let speed = agents[i].limits.speed_max.min(distance / dt);
                let preferred = if distance > 0.0 { to_goal * (speed / distance) } else { Vec3::ZERO };
                let top = agents[i].limits.speed_max as f32;
                let v = me.compute_avoiding_velocity(&neighbours, g(preferred), top, dt as f32, &options);
                Vec3::new(f64::from(v.x), f64::from(v.y), f64::from(v.z))
            })
            .collect();
        for (p, v) in position.iter_mut().zip(&next) {
            *p = *p + *v * dt;
        }
        velocity = next;
        steps += 1;
    }
    let agent_steps = (agents.len() * steps).max(1) as f64;
    Ok(ReferenceOrcaRun {
        agents: agents.len(),
        steps,
        reached: reached(&position),
        cpu_us_per_agent_step: (process_cpu_seconds() - cpu) * 1e6 / agent_steps,
        wall_time_s: wall.elapsed().as_secs_f64(),
    })
}
