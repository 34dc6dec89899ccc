//! The execution error the simulator applies to the controlled agents: how their bodies
//! actually deviate from their commands, apart from what they declare
//! (`config.interval.execution`, which their proofs cover, `docs/guarantee.md`, "Execution
//! error"). Actual within declared: no guarantee violation; beyond it (the negative control):
//! proofs no longer hold, and the accounting counts the violations.

use crate::error::SimError;
use crate::rng::{stream, Purpose};
use intervade::Command;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// Bounds of the actual error, drawn uniformly per agent and step (seeded) and held over the
/// step, so each step stays one straight piece, checked exactly by the accounting. The
/// declared delay and tracking tube have no actual counterpart here.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ActualExecution {
    /// Speed error bound (m/s): the speed moved is the commanded one `± speed` (`>= 0`).
    pub speed: f64,
    /// Heading error bound (rad): yaw and pitch moved are each the commanded ones `± heading`
    /// (the pitch within `[−π/2, π/2]`).
    pub heading: f64,
}

impl ActualExecution {
    /// Checks both bounds (`config.actual_execution.*`).
    pub fn validate(&self) -> Result<(), SimError> {
        intervade_swarm::speed("config.actual_execution.speed", self.speed)?;
        intervade_swarm::non_negative("config.actual_execution.heading", self.heading)
    }

    /// Whether both bounds are 0 (exact execution).
    pub fn is_zero(&self) -> bool {
        *self == Self::default()
    }

    /// The command agent `id`'s body executes for `c` at `step` (`c` itself without error).
    pub(crate) fn executed(&self, c: Command, seed: u64, id: usize, step: usize) -> Command {
        if self.is_zero() {
            return c;
        }
        let mut rng = stream(seed, Purpose::Execution.key(), id as u64, step as u64, 0);
        let mut draw = |b: f64| if b > 0.0 { rng.random_range(-b..=b) } else { 0.0 };
        let speed = (c.speed + draw(self.speed)).max(0.0);
        let yaw = c.yaw + draw(self.heading);
        let pitch = (c.pitch + draw(self.heading)).clamp(-core::f64::consts::FRAC_PI_2, core::f64::consts::FRAC_PI_2);
        Command::new(speed, yaw, pitch)
    }
}
