//! The same swap in the synchronous simulator (`intervade_sim`): every robot hears every
//! neighbour at once, within priority rounds of one step. The reference the fleet's runs are
//! compared with.

use crate::error::NodeError;
use crate::swap::Swap;
use intervade_sim::{holonomic, AgentSpec, Metrics, Noise, SimConfig, Simulation};

/// Runs `swap` in the simulator with position noise `position_noise` (m), for at most `steps`.
pub fn run_synchronous(swap: &Swap, position_noise: f64, steps: usize) -> Result<Metrics, NodeError> {
    let sim_err = |e: intervade_sim::SimError| NodeError::new("simulator", e);
    let mut config = SimConfig::from_swarm(&swap.config());
    config.noise = Noise { position: position_noise, ..Noise::default() };
    config.goal_tolerance = swap.radius;
    let mut sim = Simulation::new(config).map_err(sim_err)?;
    let limits = holonomic(swap.speed, swap.dt);
    for id in 0..swap.robots {
        let start = swap.start(id);
        sim.add_agent(AgentSpec::cooperative(start, start * -1.0, swap.radius, limits)).map_err(sim_err)?;
    }
    sim.run(steps).map_err(sim_err)
}
