//! `intervade bench SCENARIO --agents 200,812 --methods bisect,orca --threads 1,2`: what a
//! step costs (docs/performance.md). Each size, thread count and method is one run of the
//! simulator without outputs, in a pool of that many threads; beside them, the ORCA crate's
//! own loop on the same agents (`intervade_sim::run_reference_orca`). CPU time is the
//! process's, all threads: what a user pays, not the median decision. Each row also gives the
//! wall time of a step against the scenario's `dt` (real time when at most 1) and the peak
//! memory; over several sizes, the growth exponent of the CPU time per step.

mod growth;
mod memory;

use crate::args::{BenchArgs, ScenarioArgs};
use crate::cli_error::{CliError, CliResult};
use crate::run::{ensure_dir, write_json};
use crate::scenario::{load, parse_method, scenario_error};
use intervade_sim::{compare_scenario, run_reference_orca, CompareOptions, MethodKind, Metrics, TextTable};

/// The reference loop's name in the table.
const REFERENCE: &str = "orca-crate";

/// One row: a run's costs, and its ratio to the reference of the same size and threads.
#[derive(Clone, Debug, serde::Serialize)]
struct Row {
    agents: usize,
    threads: usize,
    method: String,
    steps: usize,
    reached_fraction: f64,
    cpu_us_per_agent_step: f64,
    cpu_us_decisions: f64,
    cpu_us_broad_phase: f64,
    cpu_us_protocol: f64,
    cpu_us_simulator: f64,
    cpu_us_accounting: f64,
    us_per_agent_step_median: f64,
    us_per_agent_step_p99: f64,
    wall_time_s: f64,
    /// Wall time of a step (ms), and over the scenario's `dt` (real time when `<= 1`).
    wall_ms_per_step: f64,
    wall_per_dt: f64,
    /// Peak resident memory of the run (MB; `None` where not measured).
    peak_mb: Option<f64>,
    /// `cpu_us_per_agent_step` over the reference's (`None` without it).
    vs_reference: Option<f64>,
}

impl Row {
    fn of(threads: usize, dt: f64, m: &Metrics, peak_mb: Option<f64>) -> Self {
        let (wall_ms_per_step, wall_per_dt) = per_step(m.wall_time_s, m.steps, dt);
        Row {
            agents: m.agents,
            threads,
            method: m.method.clone(),
            steps: m.steps,
            reached_fraction: m.reached_fraction,
            cpu_us_per_agent_step: m.cpu_us_per_agent_step,
            cpu_us_decisions: m.cpu_us_decisions,
            cpu_us_broad_phase: m.cpu_us_broad_phase,
            cpu_us_protocol: m.cpu_us_protocol,
            cpu_us_simulator: m.cpu_us_simulator,
            cpu_us_accounting: m.cpu_us_accounting,
            us_per_agent_step_median: m.us_per_agent_step_median,
            us_per_agent_step_p99: m.us_per_agent_step_p99,
            wall_time_s: m.wall_time_s,
            wall_ms_per_step,
            wall_per_dt,
            peak_mb,
            vs_reference: None,
        }
    }
}

/// The wall time of a step (ms) of a run of `steps` in `wall_s`, and over `dt`.
fn per_step(wall_s: f64, steps: usize, dt: f64) -> (f64, f64) {
    let ms = 1e3 * wall_s / steps.max(1) as f64;
    (ms, ms / (1e3 * dt))
}

const COLUMNS: [&str; 17] = [
    "agents",
    "threads",
    "method",
    "steps",
    "reached",
    "CPU µs/agent-step",
    "decisions",
    "broad phase",
    "protocol",
    "simulator",
    "accounting",
    "µs median",
    "µs p99",
    "wall ms/step",
    "× dt",
    "peak MB",
    "× orca-crate",
];

fn table(rows: &[Row]) -> TextTable {
    let mut t = TextTable::new(COLUMNS);
    let f1 = |x: f64| format!("{x:.1}");
    for r in rows {
        let reference = r.method == REFERENCE;
        let or_dash = |x: f64| if reference { "-".to_string() } else { f1(x) };
        t.push([
            r.agents.to_string(),
            r.threads.to_string(),
            r.method.clone(),
            r.steps.to_string(),
            format!("{:.1}%", 100.0 * r.reached_fraction),
            f1(r.cpu_us_per_agent_step),
            or_dash(r.cpu_us_decisions),
            or_dash(r.cpu_us_broad_phase),
            or_dash(r.cpu_us_protocol),
            or_dash(r.cpu_us_simulator),
            or_dash(r.cpu_us_accounting),
            or_dash(r.us_per_agent_step_median),
            or_dash(r.us_per_agent_step_p99),
            format!("{:.2}", r.wall_ms_per_step),
            format!("{:.3}", r.wall_per_dt),
            r.peak_mb.map_or_else(|| "-".to_string(), |m| format!("{m:.0}")),
            r.vs_reference.map_or_else(|| "-".to_string(), |x| format!("{x:.2}")),
        ]);
    }
    t
}

fn pool(threads: usize) -> CliResult<rayon::ThreadPool> {
    if !(1..=1024).contains(&threads) {
        return Err(CliError::usage("--threads", format!("must be within 1..=1024, got {threads}")));
    }
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| CliError::failure(e.to_string()))
}

/// Runs the command.
pub fn run(a: &BenchArgs) -> CliResult<()> {
    let methods: Vec<MethodKind> = a.methods.iter().map(|m| parse_method("--methods", m)).collect::<CliResult<_>>()?;
    let pools: Vec<(usize, rayon::ThreadPool)> =
        a.threads.iter().map(|&t| pool(t).map(|p| (t, p))).collect::<CliResult<_>>()?;
    let sizes: Vec<Option<usize>> =
        if a.agents.is_empty() { vec![None] } else { a.agents.iter().map(|&n| Some(n)).collect() };
    let mut rows = Vec::new();
    let mut name = String::new();
    for &agents in &sizes {
        let args = ScenarioArgs {
            scenario: a.scenario.clone(),
            agents,
            seed: None,
            steps: a.steps,
            strategy: None,
            continuation: None,
            horizon: None,
            fallback: None,
        };
        let scenario = load(&args)?;
        name.clone_from(&scenario.name);
        for (threads, pool) in &pools {
            let reference = if a.no_reference {
                None
            } else {
                memory::reset_peak();
                let r = pool.install(|| run_reference_orca(&scenario, scenario.max_steps)).map_err(scenario_error)?;
                let (wall_ms_per_step, wall_per_dt) = per_step(r.wall_time_s, r.steps, scenario.config.dt);
                let row = Row {
                    agents: r.agents,
                    threads: *threads,
                    method: REFERENCE.to_string(),
                    steps: r.steps,
                    reached_fraction: r.reached as f64 / r.agents.max(1) as f64,
                    cpu_us_per_agent_step: r.cpu_us_per_agent_step,
                    cpu_us_decisions: 0.0,
                    cpu_us_broad_phase: 0.0,
                    cpu_us_protocol: 0.0,
                    cpu_us_simulator: 0.0,
                    cpu_us_accounting: 0.0,
                    us_per_agent_step_median: 0.0,
                    us_per_agent_step_p99: 0.0,
                    wall_time_s: r.wall_time_s,
                    wall_ms_per_step,
                    wall_per_dt,
                    peak_mb: memory::peak_mb(),
                    vs_reference: Some(1.0),
                };
                eprintln!(
                    "bench: {} agents, {threads} thread(s), {REFERENCE}: {:.1} µs",
                    r.agents, r.cpu_us_per_agent_step
                );
                rows.push(row);
                Some(r.cpu_us_per_agent_step)
            };
            for &m in &methods {
                let s = compare_scenario(&scenario, m, CompareOptions { max_steps: None, record_trajectories: false });
                memory::reset_peak();
                let mut sim = s.simulation().map_err(scenario_error)?;
                let metrics = pool.install(|| sim.run(s.max_steps)).map_err(|e| CliError::failure(e.to_string()))?;
                drop(sim);
                let mut row = Row::of(*threads, scenario.config.dt, &metrics, memory::peak_mb());
                row.vs_reference = reference.filter(|&r| r > 0.0).map(|r| row.cpu_us_per_agent_step / r);
                eprintln!(
                    "bench: {} agents, {threads} thread(s), {}: {:.1} µs",
                    row.agents,
                    m.name(),
                    row.cpu_us_per_agent_step
                );
                rows.push(row);
            }
        }
    }
    let t = table(&rows);
    let header =
        format!("bench: scenario {name}; CPU µs per agent-step (the process's, all threads), accounting apart");
    let growth = growth_lines(&rows);
    if let Some(dir) = &a.out {
        ensure_dir(dir)?;
        write_json(&dir.join("bench.json"), &rows)?;
        let md = format!("{header}\n\n{}{growth}", t.markdown());
        std::fs::write(dir.join("bench.md"), md).map_err(|e| CliError::failure(format!("{}: {e}", dir.display())))?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows).map_err(|e| CliError::failure(e.to_string()))?);
    } else {
        println!("{header}");
        print!("{}{growth}", t.render());
    }
    Ok(())
}

/// One line per method and thread count run at two sizes or more: the exponent of the CPU
/// time per step against the agents.
fn growth_lines(rows: &[Row]) -> String {
    let mut out = String::new();
    let mut seen: Vec<(&str, usize)> = Vec::new();
    for r in rows {
        let key = (r.method.as_str(), r.threads);
        if seen.contains(&key) {
            continue;
        }
        seen.push(key);
        let runs: Vec<&Row> = rows.iter().filter(|x| (x.method.as_str(), x.threads) == key).collect();
        let points: Vec<(f64, f64)> =
            runs.iter().map(|x| (x.agents as f64, x.cpu_us_per_agent_step * x.agents as f64)).collect();
        if let Some(b) = growth::exponent(&points) {
            let (lo, hi) = (runs.iter().map(|x| x.agents).min(), runs.iter().map(|x| x.agents).max());
            let (lo, hi) = (lo.unwrap_or(0), hi.unwrap_or(0));
            out += &format!("\ngrowth: {}, {} thread(s): CPU per step ∝ N^{b:.2} (N = {lo}..{hi})", key.0, key.1);
        }
    }
    if !out.is_empty() {
        out.push('\n');
    }
    out
}
