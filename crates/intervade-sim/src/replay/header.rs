//! The replay file's first line: the format and its version, the run, its movers and its
//! obstacles (docs/replay.md). Values here are exact, not rounded.

use super::line::Rounding;
use super::{REPLAY_FORMAT, REPLAY_VERSION};
use crate::config::SimConfig;
use crate::simulation::SimAgent;
use crate::spec::{AgentKind, Shape};
use intervade::Vec3;
use serde::Serialize;

/// The header line.
#[derive(Serialize)]
pub(crate) struct Header<'a> {
    format: &'static str,
    version: u32,
    scenario: &'a str,
    method: &'static str,
    /// Whether the method proves its commands free (else every `proved` is -1).
    interval_method: bool,
    dt: f64,
    seed: u64,
    rounding: Rounding,
    /// The movers, in the order of every per-agent array of the step lines.
    agents: Vec<Mover>,
    obstacles: Vec<Obstacle>,
}

/// A mover as it starts.
#[derive(Serialize)]
struct Mover {
    id: usize,
    kind: &'static str,
    radius: f64,
    goal: Option<[f64; 3]>,
    start: [f64; 3],
    /// Heading at the start (rad).
    yaw: f64,
    pitch: f64,
}

/// A static obstacle, by its shape.
#[derive(Serialize)]
#[serde(tag = "shape", rename_all = "snake_case")]
enum Obstacle {
    Sphere { id: usize, center: [f64; 3], radius: f64 },
    Aabb { id: usize, min: [f64; 3], max: [f64; 3] },
}

fn xyz(v: Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

impl<'a> Header<'a> {
    /// The header of a run about to take its first step.
    pub(crate) fn new(config: &SimConfig, scenario: &'a str, agents: &[SimAgent]) -> Self {
        let obstacle = |a: &SimAgent| match a.kind {
            AgentKind::Static(Shape::Aabb { min, max }) => {
                Some(Obstacle::Aabb { id: a.id, min: xyz(min), max: xyz(max) })
            }
            AgentKind::Static(Shape::Sphere) => {
                Some(Obstacle::Sphere { id: a.id, center: xyz(a.state.position), radius: a.radius })
            }
            _ => None,
        };
        let mover = |a: &SimAgent| Mover {
            id: a.id,
            kind: a.kind.name(),
            radius: a.radius,
            goal: a.goal.map(xyz),
            start: xyz(a.start),
            yaw: a.state.yaw,
            pitch: a.state.pitch,
        };
        Self {
            format: REPLAY_FORMAT,
            version: REPLAY_VERSION,
            scenario,
            method: config.method.name(),
            interval_method: config.method.is_interval(),
            dt: config.dt,
            seed: config.seed,
            rounding: Rounding::OF_STEP_LINES,
            agents: agents.iter().filter(|a| !a.is_static()).map(mover).collect(),
            obstacles: agents.iter().filter_map(obstacle).collect(),
        }
    }
}
