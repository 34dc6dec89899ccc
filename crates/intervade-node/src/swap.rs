//! The fleet's scenario: an antipodal swap in 3D, RVO2-3D's Sphere in small. `robots` robots
//! evenly spread on a sphere (a Fibonacci lattice) each fly to the opposite point.

use crate::error::NodeError;
use intervade::Vec3;
use intervade_swarm::{holonomic, Robot, SwarmConfig, Target};
use serde::{Deserialize, Serialize};

/// The swap's size, bodies, limits and the protocol's step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Swap {
    /// Robots.
    pub robots: usize,
    /// Radius of the sphere they start on (m).
    pub sphere_radius: f64,
    /// Body radius (m).
    pub radius: f64,
    /// Top speed (m/s); holonomic limits.
    pub speed: f64,
    /// Step (s): every robot decides once per step on its own clock.
    pub dt: f64,
    /// Look-ahead of the proof (s): a decision that comes late by less than `horizon − dt`
    /// is still covered by the last one.
    pub horizon: f64,
    /// Seed of the priorities' hash and ORCA's perturbation.
    pub seed: u64,
}

impl Default for Swap {
    fn default() -> Self {
        Self { robots: 30, sphere_radius: 8.0, radius: 0.4, speed: 1.0, dt: 0.125, horizon: 0.25, seed: 5 }
    }
}

impl Swap {
    /// The protocol's settings: bisect, the library's defaults otherwise.
    pub fn config(&self) -> SwarmConfig {
        SwarmConfig { dt: self.dt, horizon: self.horizon, seed: self.seed, ..SwarmConfig::default() }
    }

    /// Robot `id`'s start.
    pub fn start(&self, id: usize) -> Vec3 {
        let n = self.robots as f64;
        let golden = core::f64::consts::PI * (3.0 - 5f64.sqrt());
        let z = 1.0 - 2.0 * (id as f64 + 0.5) / n;
        let rho = (1.0 - z * z).sqrt();
        let phi = golden * id as f64;
        Vec3::new(rho * phi.cos(), rho * phi.sin(), z) * self.sphere_radius
    }

    /// Robot `id` (its goal: the opposite point).
    pub fn robot(&self, id: usize) -> Result<Robot, NodeError> {
        if id >= self.robots {
            return Err(NodeError::new("robot", format!("id {id} is not below robots = {}", self.robots)));
        }
        let limits = holonomic(self.speed, self.dt);
        Ok(Robot::new(id as u64, self.radius, limits, Target::Goal(self.start(id) * -1.0), self.config())?)
    }
}
