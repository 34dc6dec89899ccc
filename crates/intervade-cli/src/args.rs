//! The command line (clap derive). Reference: docs/cli.md.

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// Guaranteed collision avoidance for groups of 3D robots by interval analysis.
///
/// Exit codes: 0 success, 1 failure (e.g. an output not writable), 2 bad input (unknown
/// field, wrong type, out-of-range value, missing file, unknown method or scenario).
#[derive(Debug, Parser)]
#[command(name = "intervade", version, about, long_about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// The seed report's Table 1, computed by the geometric test (and the interval test).
    Table1 {
        /// Print a JSON list of cases (the vectors' keys, `result` computed).
        #[arg(long)]
        json: bool,
    },
    /// One decision: collision sets, free set and chosen command for a JSON problem.
    Free {
        /// The problem file (format: docs/cli.md).
        problem: PathBuf,
        /// Print the result as JSON.
        #[arg(long)]
        json: bool,
        /// Also draw the command space beside the sectors in space, as a PNG.
        #[arg(long, value_name = "OUT.png")]
        figure: Option<PathBuf>,
    },
    /// Run one scenario with one method; write metrics, trajectories and figures.
    Simulate(SimulateArgs),
    /// Run one scenario with several methods on the same seed; print one table.
    Compare(CompareArgs),
    /// What a step costs: CPU per agent-step by phase, for several sizes, methods and thread
    /// counts, beside the ORCA crate's own loop; one table.
    Bench(BenchArgs),
}

/// Scenario selection shared by `simulate` and `compare`.
#[derive(Debug, Args)]
pub struct ScenarioArgs {
    /// A scenario file (`.toml`) or a standard scenario's name.
    pub scenario: String,
    /// Number of agents (overrides the scenario's).
    #[arg(long)]
    pub agents: Option<usize>,
    /// Random seed (overrides the scenario's).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Number of steps (overrides the scenario's).
    #[arg(long)]
    pub steps: Option<usize>,
    /// Strategy of the interval methods (goal_directed, fastest, least_change, most_clearance).
    #[arg(long)]
    pub strategy: Option<String>,
    /// What the interval methods assume after the step: hold, brake or stop (passive safety;
    /// it also sets interval.fallback = brake and, without --horizon, lifts a shorter horizon
    /// to 2·dt + speed_max/accel_max of the robots).
    #[arg(long, value_name = "hold|brake|stop")]
    pub continuation: Option<String>,
    /// Look-ahead of the interval methods in seconds (overrides the scenario's).
    #[arg(long, value_name = "S")]
    pub horizon: Option<f64>,
    /// What an interval method does when no command is proved free (overrides the scenario's;
    /// `stop` requires brake).
    #[arg(long, value_name = "max_clearance|brake")]
    pub fallback: Option<String>,
}

/// `intervade simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Scenario and overrides.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Method: bisect, seed, paving, orca, potential-field or straight.
    #[arg(long)]
    pub method: Option<String>,
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Print the metrics as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// `intervade compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// Scenario and overrides.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Comma-separated methods (default: the simulator's comparison, as Python's `compare`).
    #[arg(long, value_delimiter = ',', default_value = DEFAULT_COMPARE_METHODS.as_str())]
    pub methods: Vec<String>,
    /// Write per-method figures and compare.json / compare.md here.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the rows as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `intervade bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// A scenario file (`.toml`) or a standard scenario's name.
    pub scenario: String,
    /// Comma-separated agent counts (default: the scenario's).
    #[arg(long, value_delimiter = ',')]
    pub agents: Vec<usize>,
    /// Comma-separated methods.
    #[arg(long, value_delimiter = ',', default_value = "bisect,orca")]
    pub methods: Vec<String>,
    /// Comma-separated thread counts (each run in a pool of that many threads).
    #[arg(long, value_delimiter = ',', default_value = "1")]
    pub threads: Vec<usize>,
    /// Step budget of every run (default: the scenario's).
    #[arg(long)]
    pub steps: Option<usize>,
    /// Leave out the ORCA crate's own loop (the reference; cooperative scenarios only).
    #[arg(long)]
    pub no_reference: bool,
    /// Write bench.md and bench.json here.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the rows as JSON.
    #[arg(long)]
    pub json: bool,
}

/// The simulator's default methods of a comparison, comma-separated.
static DEFAULT_COMPARE_METHODS: std::sync::LazyLock<String> = std::sync::LazyLock::new(|| {
    intervade_sim::DEFAULT_COMPARE_METHODS.iter().map(|m| m.name()).collect::<Vec<_>>().join(",")
});
