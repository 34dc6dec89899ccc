//! The TOML schema of a scenario file (every table rejects unknown fields, and is read from
//! a table only, never from an array by field order: `strict.rs`; see
//! `crates/intervade-sim/docs/scenarios.md`). Values are checked in `validate.rs`.

use super::strict::{optional_table, optional_tables, table, tables};
use crate::config::SimConfig;
use serde::Deserialize;

/// A whole scenario file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ScenarioFile {
    pub(crate) name: String,
    #[serde(default)]
    pub(crate) description: String,
    /// Step budget.
    #[serde(default = "default_steps")]
    pub(crate) steps: usize,
    /// `[config]`: the run's settings (`SimConfig`).
    #[serde(default, deserialize_with = "table")]
    pub(crate) config: SimConfig,
    /// `[agents]`: body and limits shared by generated and listed agents.
    #[serde(default, deserialize_with = "table")]
    pub(crate) agents: Body,
    /// `[movers]`: body and limits of the random movers and walkers, apart from `[agents]`.
    #[serde(default, deserialize_with = "table")]
    pub(crate) movers: Movers,
    /// `[layout]`: a generator.
    #[serde(default, deserialize_with = "optional_table")]
    pub(crate) layout: Option<Layout>,
    /// `[mix]`: which generated agents become random or predictable movers.
    #[serde(default, deserialize_with = "table")]
    pub(crate) mix: Mix,
    /// `[[agent]]`: explicit agents.
    #[serde(default, deserialize_with = "tables")]
    pub(crate) agent: Vec<Entry>,
    /// `[[obstacle]]`: static obstacles.
    #[serde(default, deserialize_with = "tables")]
    pub(crate) obstacle: Vec<ObstacleEntry>,
}

/// The tables of a file that make its agents, kept in the `Scenario` so that
/// `Scenario::with_agents` can generate them anew for another count.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct AgentSource {
    pub(crate) body: Body,
    pub(crate) movers: Movers,
    pub(crate) layout: Option<Layout>,
    pub(crate) mix: Mix,
    pub(crate) agent: Vec<Entry>,
    pub(crate) obstacle: Vec<ObstacleEntry>,
}

fn default_steps() -> usize {
    1000
}

/// Body and limits (radians, per second).
#[derive(Deserialize, Clone, Copy, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub(crate) struct Body {
    pub(crate) radius: f64,
    pub(crate) speed_min: f64,
    pub(crate) speed_max: f64,
    /// Holonomic robot (ORCA's): no turn-rate or acceleration limit (then the four limits
    /// below must be left out).
    pub(crate) holonomic: bool,
    /// Motion in the xy-plane only (pitch fixed at 0).
    pub(crate) planar: bool,
    pub(crate) accel_max: Option<f64>,
    pub(crate) yaw_rate_max: Option<f64>,
    pub(crate) pitch_rate_max: Option<f64>,
    pub(crate) pitch_max: Option<f64>,
}

impl Default for Body {
    fn default() -> Self {
        Self {
            radius: 0.5,
            speed_min: 0.0,
            speed_max: 2.0,
            holonomic: false,
            planar: false,
            accel_max: None,
            yaw_rate_max: None,
            pitch_rate_max: None,
            pitch_max: None,
        }
    }
}

/// The body and limits of the non-cooperative movers that have limits (random movers and
/// walkers, generated or listed): each key left out is `[agents]`'s, and so are `holonomic`
/// and `planar`.
#[derive(Deserialize, Clone, Copy, Default, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub(crate) struct Movers {
    pub(crate) radius: Option<f64>,
    pub(crate) speed_min: Option<f64>,
    pub(crate) speed_max: Option<f64>,
    pub(crate) accel_max: Option<f64>,
    pub(crate) yaw_rate_max: Option<f64>,
    pub(crate) pitch_rate_max: Option<f64>,
    pub(crate) pitch_max: Option<f64>,
}

impl Movers {
    /// The movers' body: `agents` with the keys given here replaced.
    pub(crate) fn body(&self, agents: &Body) -> Body {
        Body {
            radius: self.radius.unwrap_or(agents.radius),
            speed_min: self.speed_min.unwrap_or(agents.speed_min),
            speed_max: self.speed_max.unwrap_or(agents.speed_max),
            accel_max: self.accel_max.or(agents.accel_max),
            yaw_rate_max: self.yaw_rate_max.or(agents.yaw_rate_max),
            pitch_rate_max: self.pitch_rate_max.or(agents.pitch_rate_max),
            pitch_max: self.pitch_max.or(agents.pitch_max),
            ..*agents
        }
    }
}

/// A generator: `kind` and its parameters (unused ones are rejected by validation).
#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub(crate) struct Layout {
    pub(crate) kind: String,
    pub(crate) count: Option<usize>,
    pub(crate) radius: Option<f64>,
    pub(crate) flows: Option<usize>,
    pub(crate) spacing: Option<f64>,
    pub(crate) width: Option<f64>,
    pub(crate) length: Option<f64>,
    pub(crate) obstacles: Option<usize>,
    pub(crate) obstacle_radius: Option<f64>,
    pub(crate) box_fraction: Option<f64>,
    pub(crate) density: Option<f64>,
    /// Corridor: the fraction of `count` that are walkers crossing it (the rest are robots).
    pub(crate) walker_fraction: Option<f64>,
    /// Seed of the generator's own draws (independent of `config.seed`).
    #[serde(default)]
    pub(crate) seed: u64,
}

/// Turning generated agents into non-cooperative movers.
#[derive(Deserialize, Clone, Default, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub(crate) struct Mix {
    pub(crate) random_fraction: f64,
    pub(crate) predictable_fraction: f64,
    /// `waypoints` (default: start → goal, then still) or `constant_velocity` (forever).
    pub(crate) predictable_path: Option<String>,
    /// Speed of the predictable movers (default: half of `agents.speed_max`).
    pub(crate) predictable_speed: Option<f64>,
}

/// One explicit agent. Each kind takes its own fields only (`validate.rs`): `cooperative`
/// and `walker` position, goal; `random` position; `constant_velocity` position, velocity; `waypoints`
/// waypoints; `radius` for all, `speed` and `yaw` for the two limited kinds.
#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub(crate) struct Entry {
    /// `cooperative`, `random`, `walker`, `constant_velocity` or `waypoints`.
    pub(crate) kind: String,
    #[serde(default)]
    pub(crate) position: Option<[f64; 3]>,
    pub(crate) goal: Option<[f64; 3]>,
    pub(crate) velocity: Option<[f64; 3]>,
    #[serde(default, deserialize_with = "optional_tables")]
    pub(crate) waypoints: Option<Vec<WaypointEntry>>,
    /// Overrides `agents.radius` (`movers.radius` for `random` and `walker`).
    pub(crate) radius: Option<f64>,
    #[serde(default)]
    pub(crate) speed: Option<f64>,
    /// Start yaw (rad); default: toward the goal.
    pub(crate) yaw: Option<f64>,
}

/// A timed waypoint: absolute time (s, a multiple of `config.dt`) and position.
#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub(crate) struct WaypointEntry {
    pub(crate) t: f64,
    pub(crate) position: [f64; 3],
}

/// One static obstacle: `sphere` (center, radius) or `aabb` (min, max).
#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub(crate) struct ObstacleEntry {
    pub(crate) kind: String,
    pub(crate) center: Option<[f64; 3]>,
    pub(crate) radius: Option<f64>,
    pub(crate) min: Option<[f64; 3]>,
    pub(crate) max: Option<[f64; 3]>,
}
