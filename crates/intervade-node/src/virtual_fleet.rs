//! A fleet in one process and in virtual time: the same nodes, the same fault injector and
//! the same accounting as the fleet of processes, on an in-memory transport. Every node
//! decides once per step on its own clock, at its own phase: never in lockstep.

use crate::accounting::{account, FleetOutcome};
use crate::error::NodeError;
use crate::faults::{Faults, Faulty};
use crate::memory_link::{MemoryBus, MemoryLink};
use crate::node::{check_settings, NodeSettings, RobotNode};
use crate::record::NodeLog;
use crate::swap::Swap;
use serde::{Deserialize, Serialize};

/// What a fleet run is given besides the swap.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FleetRun {
    /// Faults of every link.
    pub faults: Faults,
    /// Bound on any two clocks' difference (s); each node's offset is drawn within ±half.
    pub clock_offset: f64,
    /// Half-width of the position measurement (m).
    pub position_noise: f64,
    /// A robot that lies (the negative control), if any.
    pub liar: Option<usize>,
    /// Stop after this long (s) if not everyone is home.
    pub time_limit: f64,
    /// Seed of phases, offsets, noise and faults.
    pub seed: u64,
}

impl Default for FleetRun {
    fn default() -> Self {
        Self {
            faults: Faults::default(),
            clock_offset: 0.0,
            position_noise: 0.01,
            liar: None,
            time_limit: 120.0,
            seed: 1,
        }
    }
}

impl FleetRun {
    /// Checks every field against `swap`: the faults, the liar's id, the time limit, and each
    /// node's settings (`check_settings`: the clock offset below the step, …).
    pub fn validate(&self, swap: &Swap) -> Result<(), NodeError> {
        self.faults.validate()?;
        if let Some(id) = self.liar.filter(|&id| id >= swap.robots) {
            return Err(NodeError::new("run.liar", format!("robot {id} is not below robots = {}", swap.robots)));
        }
        if !(self.time_limit.is_finite() && self.time_limit > 0.0) {
            return Err(NodeError::new("run.time_limit", format!("must be finite and > 0, got {}", self.time_limit)));
        }
        for id in 0..swap.robots {
            check_settings(&self.node(swap, id).0, swap.dt)?;
            swap.robot(id)?;
        }
        Ok(())
    }

    /// Node `id`'s settings: its clock offset and decision phase (s) drawn from the seed.
    pub fn node(&self, swap: &Swap, id: usize) -> (NodeSettings, f64) {
        let draw = |salt: u64| unit(self.seed, id as u64, salt);
        let settings = NodeSettings {
            clock_offset: self.clock_offset,
            own_offset: 0.5 * self.clock_offset * (2.0 * draw(1) - 1.0),
            position_noise: self.position_noise,
            tolerance: swap.radius,
            lie: self.liar == Some(id),
            seed: self.seed ^ ((id as u64) << 32),
        };
        (settings, swap.dt * draw(2))
    }
}

/// Runs `swap` under `run` in virtual time: the outcome and every node's log.
pub fn run_virtual(swap: &Swap, run: &FleetRun) -> Result<(FleetOutcome, Vec<NodeLog>), NodeError> {
    run.validate(swap)?;
    let bus = MemoryBus::default();
    let mut nodes: Vec<RobotNode<MemoryLink>> = Vec::with_capacity(swap.robots);
    let mut next = Vec::with_capacity(swap.robots);
    for id in 0..swap.robots {
        let (settings, phase) = run.node(swap, id);
        let link = Faulty::new(bus.join(), run.faults, run.seed.wrapping_add(1000 + id as u64))?;
        nodes.push(RobotNode::new(swap.robot(id)?, swap.robots, swap.start(id), 0.0, link, settings)?);
        // Its first decision at its clock's first tick after the start: phase + k·dt.
        next.push(swap.dt + phase - settings.own_offset);
    }
    for n in &mut nodes {
        n.announce(0.0)?;
    }
    // Until the hand-shake is over a node only announces itself, at rest (`RobotNode::decide`).
    let mut end = 0.0;
    while end < run.time_limit {
        let (i, &t) = next.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1)).unwrap_or_else(|| unreachable!());
        nodes[i].decide(t)?;
        next[i] = t + swap.dt;
        end = t;
        if nodes.iter().all(RobotNode::is_home) {
            break;
        }
    }
    let logs: Vec<NodeLog> = nodes.iter().map(RobotNode::log).collect();
    Ok((account(&logs, 0.0, end, swap.horizon), logs))
}

/// Uniform in `[0, 1)` keyed by (seed, id, salt).
fn unit(seed: u64, id: u64, salt: u64) -> f64 {
    let mut x = seed ^ id.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ salt.wrapping_mul(0xD1B5_4A32_D192_ED03);
    x ^= x >> 33;
    x = x.wrapping_mul(0xFF51_AFD7_ED55_8CCD);
    x ^= x >> 33;
    (x >> 11) as f64 / (1u64 << 53) as f64
}
