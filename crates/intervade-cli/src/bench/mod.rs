//! `intervade bench SCENARIO --agents 200,812 --methods bisect,orca --threads 1,2`: what a
//! step costs (docs/performance.md). Each size, thread count and method is one run of the
//! simulator without outputs, in a pool of that many threads; beside them, the ORCA crate's
//! own loop on the same agents (`intervade_sim::run_reference_orca`). CPU time is the
//! process's, all threads: what a user pays, not the median decision.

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
    /// `cpu_us_per_agent_step` over the reference's (`None` without it).
    vs_reference: Option<f64>,
}

impl Row {
    fn of(threads: usize, m: &Metrics) -> Self {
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
            vs_reference: None,
        }
    }
}

const COLUMNS: [&str; 14] = [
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
        let args = ScenarioArgs { scenario: a.scenario.clone(), agents, seed: None, steps: a.steps, strategy: None };
        let scenario = load(&args)?;
        name.clone_from(&scenario.name);
        for (threads, pool) in &pools {
            let reference = if a.no_reference {
                None
            } else {
                let r = pool.install(|| run_reference_orca(&scenario, scenario.max_steps)).map_err(scenario_error)?;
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
                let mut sim = s.simulation().map_err(scenario_error)?;
                let metrics = pool.install(|| sim.run(s.max_steps)).map_err(|e| CliError::failure(e.to_string()))?;
                let mut row = Row::of(*threads, &metrics);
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
    if let Some(dir) = &a.out {
        ensure_dir(dir)?;
        write_json(&dir.join("bench.json"), &rows)?;
        let md = format!("{header}\n\n{}", t.markdown());
        std::fs::write(dir.join("bench.md"), md).map_err(|e| CliError::failure(format!("{}: {e}", dir.display())))?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows).map_err(|e| CliError::failure(e.to_string()))?);
    } else {
        println!("{header}");
        print!("{}", t.render());
    }
    Ok(())
}
