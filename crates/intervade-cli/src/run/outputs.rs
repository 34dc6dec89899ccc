//! Files of one run in a directory: `metrics.json`, `trajectories.csv`, `series.csv`,
//! `replay.jsonl.gz` (written as the run steps, docs/replay.md) and the figures
//! `paths_top.png`, `paths_side.png`, `min_separation.png`, `decision_time.png`.

use crate::cli_error::{CliError, CliResult};
use crate::plot::{draw_paths, draw_series, ObstacleShape, PathsData, PathsView, Series, SeriesFigure};
use intervade_sim::{AgentKind, Metrics, Shape, Simulation};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Names of the files a run writes, in the order written.
pub struct RunFiles;

impl RunFiles {
    /// Summary metrics (the simulator's `Metrics`, JSON keys = field names).
    pub const METRICS: &'static str = "metrics.json";
    /// `step,agent,x,y,z`, step 0 = start.
    pub const TRAJECTORIES: &'static str = "trajectories.csv";
    /// Per-step series.
    pub const SERIES: &'static str = "series.csv";
    /// Every step of every mover, and the events (docs/replay.md).
    pub const REPLAY: &'static str = intervade_sim::REPLAY_FILE;
    /// Paths seen from above.
    pub const PATHS_TOP: &'static str = "paths_top.png";
    /// Paths seen from the side.
    pub const PATHS_SIDE: &'static str = "paths_side.png";
    /// Minimum separation ratio per step.
    pub const MIN_SEPARATION: &'static str = "min_separation.png";
    /// Mean decision time per agent, per step.
    pub const DECISION_TIME: &'static str = "decision_time.png";
}

/// Creates `dir` (and parents).
pub fn ensure_dir(dir: &Path) -> CliResult<()> {
    std::fs::create_dir_all(dir).map_err(|e| CliError::io(dir, &e))
}

/// Creates `dir` and starts recording the run's replay file there: call it before the
/// run, then [`write_run_outputs`] after it.
pub fn record_replay(dir: &Path, sim: &mut Simulation) -> CliResult<()> {
    ensure_dir(dir)?;
    sim.record_replay(dir.join(RunFiles::REPLAY)).map_err(|e| CliError::failure(e.to_string()))
}

fn create(path: &Path) -> CliResult<std::io::BufWriter<std::fs::File>> {
    std::fs::File::create(path).map(std::io::BufWriter::new).map_err(|e| CliError::io(path, &e))
}

/// Writes `value` as pretty JSON to `path`.
pub fn write_json(path: &Path, value: &impl serde::Serialize) -> CliResult<()> {
    let text = serde_json::to_string_pretty(value).map_err(|e| CliError::failure(e.to_string()))?;
    std::fs::write(path, text + "\n").map_err(|e| CliError::io(path, &e))
}

fn write_trajectories(path: &Path, sim: &Simulation) -> CliResult<()> {
    let mut w = create(path)?;
    let io = |e: std::io::Error| CliError::io(path, &e);
    writeln!(w, "step,agent,x,y,z").map_err(io)?;
    for (agent, positions) in sim.trajectories().iter().enumerate() {
        for (step, p) in positions.iter().enumerate() {
            writeln!(w, "{step},{agent},{},{},{}", p.x, p.y, p.z).map_err(io)?;
        }
    }
    w.flush().map_err(io)
}

fn write_series(path: &Path, sim: &Simulation) -> CliResult<()> {
    let s = sim.series();
    let dt = sim.config().dt;
    let mut w = create(path)?;
    let io = |e: std::io::Error| CliError::io(path, &e);
    writeln!(w, "step,time_s,min_separation_ratio,mean_decision_us,collisions,fallbacks,rounds,wall_time_s")
        .map_err(io)?;
    for k in 0..s.mean_decision_us.len() {
        let ratio = s.min_separation_ratio.get(k).copied().flatten().map(|r| r.to_string()).unwrap_or_default();
        let get = |v: &[usize]| v.get(k).copied().unwrap_or(0);
        writeln!(
            w,
            "{},{},{ratio},{},{},{},{},{}",
            k + 1,
            (k + 1) as f64 * dt,
            s.mean_decision_us[k],
            get(&s.collisions),
            get(&s.fallbacks),
            get(&s.rounds),
            s.wall_time_s.get(k).copied().unwrap_or(0.0)
        )
        .map_err(io)?;
    }
    w.flush().map_err(io)
}

/// The per-step minimum separation ratio as a series (steps with no pair in range are gaps).
pub fn min_separation_series(name: &str, sim: &Simulation) -> Series {
    let dt = sim.config().dt;
    let points = sim
        .series()
        .min_separation_ratio
        .iter()
        .enumerate()
        .map(|(k, r)| ((k + 1) as f64 * dt, r.unwrap_or(f64::NAN)))
        .collect();
    Series { name: name.to_string(), points }
}

/// The per-step mean decision time (µs per agent) as a series.
pub fn decision_time_series(name: &str, sim: &Simulation) -> Series {
    let dt = sim.config().dt;
    let points = sim.series().mean_decision_us.iter().enumerate().map(|(k, &us)| ((k + 1) as f64 * dt, us)).collect();
    Series { name: name.to_string(), points }
}

/// The minimum-separation figure of one or more runs.
pub fn min_separation_figure(title: &str, series: Vec<Series>) -> SeriesFigure {
    SeriesFigure {
        title: title.to_string(),
        x_desc: "time (s)".into(),
        y_desc: "min distance / (ρi + ρj)".into(),
        series,
        reference: Some((1.0, "contact (ratio 1)".into())),
    }
}

/// The decision-time figure of one or more runs.
pub fn decision_time_figure(title: &str, series: Vec<Series>) -> SeriesFigure {
    SeriesFigure {
        title: title.to_string(),
        x_desc: "time (s)".into(),
        y_desc: "mean decision time per agent (µs)".into(),
        series,
        reference: None,
    }
}

fn obstacle(p: intervade::Vec3, radius: f64, shape: &Shape) -> ObstacleShape {
    match shape {
        Shape::Sphere => ObstacleShape::Sphere { center: [p.x, p.y, p.z], radius },
        Shape::Aabb { min, max } => {
            ObstacleShape::Box { min: [min.x, min.y, min.z], max: [max.x, max.y, max.z], radius }
        }
    }
}

fn paths_data(sim: &Simulation) -> PathsData {
    let mut data = PathsData::default();
    for (agent, positions) in sim.agents().iter().zip(sim.trajectories()) {
        let pts: Vec<[f64; 3]> = positions.iter().map(|p| [p.x, p.y, p.z]).collect();
        match &agent.kind {
            AgentKind::Static(shape) => data.obstacles.push(obstacle(agent.state.position, agent.radius, shape)),
            AgentKind::Cooperative => data.cooperative.push(pts),
            _ => data.others.push(pts),
        }
    }
    data
}

/// Writes every file of a finished run into `dir` and completes its replay file (started
/// by [`record_replay`]); `title` heads the figures. Returns the paths written.
pub fn write_run_outputs(dir: &Path, title: &str, sim: &mut Simulation, metrics: &Metrics) -> CliResult<Vec<PathBuf>> {
    ensure_dir(dir)?;
    let at = |name: &str| dir.join(name);
    write_json(&at(RunFiles::METRICS), metrics)?;
    write_trajectories(&at(RunFiles::TRAJECTORIES), sim)?;
    write_series(&at(RunFiles::SERIES), sim)?;
    if sim.finish_replay().map_err(|e| CliError::failure(e.to_string()))?.is_none() {
        return Err(CliError::failure(format!("{}: the run was not recorded", at(RunFiles::REPLAY).display())));
    }
    let paths = paths_data(sim);
    draw_paths(&at(RunFiles::PATHS_TOP), &format!("{title}: paths (top view)"), PathsView::Top, &paths)?;
    draw_paths(&at(RunFiles::PATHS_SIDE), &format!("{title}: paths (side view)"), PathsView::Side, &paths)?;
    let sep = min_separation_figure(
        &format!("{title}: minimum separation"),
        vec![min_separation_series(&metrics.method, sim)],
    );
    draw_series(&at(RunFiles::MIN_SEPARATION), &sep)?;
    let time =
        decision_time_figure(&format!("{title}: decision time"), vec![decision_time_series(&metrics.method, sim)]);
    draw_series(&at(RunFiles::DECISION_TIME), &time)?;
    Ok([
        RunFiles::METRICS,
        RunFiles::TRAJECTORIES,
        RunFiles::SERIES,
        RunFiles::REPLAY,
        RunFiles::PATHS_TOP,
        RunFiles::PATHS_SIDE,
        RunFiles::MIN_SEPARATION,
        RunFiles::DECISION_TIME,
    ]
    .iter()
    .map(|n| at(n))
    .collect())
}
