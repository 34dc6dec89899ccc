//! What a run reports (docs/design.md §7): the summary, per-step series and decision timings.

use serde::{Deserialize, Serialize};

/// Summary of a run. JSON keys are the field names.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Method of the controlled agents (`bisect`, `orca`, ...).
    pub method: String,
    /// Scenario name (empty for a simulation built by hand).
    pub scenario: String,
    /// Moving agents (cooperative, random, predictable; obstacles excluded).
    pub agents: usize,
    /// Steps run.
    pub steps: usize,
    /// Collision episodes: a pair (at least one cooperative) whose distance falls below
    /// `rho_i + rho_j` during a step and was not in contact during the step before.
    pub collisions: usize,
    /// Pair-steps in collision that an involved cooperative agent's proof in force covered:
    /// its command this step was `proved_free`, or, under `continuation = "stop"`, it brakes
    /// on fallbacks since its last proved-free command and is not at rest yet (0 expected
    /// for bisect and paving).
    pub guarantee_violations: usize,
    /// Verdicts on the cooperative agents of each collision episode (one per cooperative
    /// agent in it, so two for a robot–robot episode): at fault, it was moving during the
    /// step the episode began (non-zero velocity over it).
    pub at_fault_contacts: usize,
    /// Not at fault: it was at rest during that step (hit while stopped).
    pub not_at_fault_contacts: usize,
    /// Least distance / (rho_i + rho_j) over pairs with a cooperative agent and over time;
    /// `null` if no such pair was ever within range.
    pub min_separation_ratio: Option<f64>,
    /// Fraction of cooperative agents that reached their goal.
    pub reached_fraction: f64,
    /// Cooperative agents that reached their goal.
    pub reached: usize,
    /// Time (s) at which the last agent that reached its goal reached it (0 if none).
    pub makespan_s: f64,
    /// Mean over agents that reached of path length / straight-line start–goal length
    /// (path counted up to the step it came within `goal_tolerance`, so slightly below 1 is
    /// possible for short trips); `null` if none reached.
    pub path_ratio: Option<f64>,
    /// Agent-steps whose interval decision used the fallback (empty free set).
    pub empty_free_set_steps: usize,
    /// Median time of one cooperative agent's decision (µs), measured per agent-step with
    /// `Instant` around building the secondaries and the method itself (the neighbourhood,
    /// found in the façade's broad phase, is in `cpu_us_broad_phase`).
    pub us_per_agent_step_median: f64,
    /// 99th percentile of the same (µs).
    pub us_per_agent_step_p99: f64,
    /// Wall time of the run's steps (s).
    pub wall_time_s: f64,
    /// What a user pays: the process's CPU time (all threads) per decision made (µs), over
    /// the whole step but the accounting: the sum of the four below.
    pub cpu_us_per_agent_step: f64,
    /// The façade's broad phase (seeing every message and mover, each robot's neighbourhood).
    pub cpu_us_broad_phase: f64,
    /// The façade's priority rounds' bookkeeping.
    pub cpu_us_protocol: f64,
    /// The decisions themselves.
    pub cpu_us_decisions: f64,
    /// The simulator's own work: sensing, the scripted movers, moving everyone, recording.
    pub cpu_us_simulator: f64,
    /// The continuous-time collision accounting, apart: a deployment does not pay it.
    pub cpu_us_accounting: f64,
    /// Agent-steps whose neighbour list was cut to `max_neighbours` (the farthest dropped).
    pub neighbour_cap_hits: usize,
    /// Most priority rounds used in one step (cooperative protocol; 1 for other methods).
    pub rounds_max: usize,
    /// Mean priority rounds per step.
    pub rounds_mean: f64,
}

impl Metrics {
    /// The metrics without the timing fields (median, p99, wall time, CPU), which vary from
    /// run to run: what determinism tests compare.
    pub fn without_timings(&self) -> Metrics {
        Metrics {
            us_per_agent_step_median: 0.0,
            us_per_agent_step_p99: 0.0,
            wall_time_s: 0.0,
            cpu_us_per_agent_step: 0.0,
            cpu_us_broad_phase: 0.0,
            cpu_us_protocol: 0.0,
            cpu_us_decisions: 0.0,
            cpu_us_simulator: 0.0,
            cpu_us_accounting: 0.0,
            ..self.clone()
        }
    }

    /// The names of the timing fields, which [`Metrics::without_timings`] zeroes.
    pub const TIMING_FIELDS: [&'static str; 9] = [
        "us_per_agent_step_median",
        "us_per_agent_step_p99",
        "wall_time_s",
        "cpu_us_per_agent_step",
        "cpu_us_broad_phase",
        "cpu_us_protocol",
        "cpu_us_decisions",
        "cpu_us_simulator",
        "cpu_us_accounting",
    ];
}

/// Per-step series, one entry per step, for plots.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StepSeries {
    /// Least separation ratio during the step (`None`: no pair within range).
    pub min_separation_ratio: Vec<Option<f64>>,
    /// Mean decision time per agent (µs).
    pub mean_decision_us: Vec<f64>,
    /// Wall time of the whole step (s).
    pub wall_time_s: Vec<f64>,
    /// Priority rounds used.
    pub rounds: Vec<usize>,
    /// New collision episodes.
    pub collisions: Vec<usize>,
    /// Decisions that used the fallback.
    pub fallbacks: Vec<usize>,
}

/// `q`-quantile (0..=1) by nearest rank; 0 for an empty slice. Reorders `values`.
pub fn quantile(values: &mut [f32], q: f64) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    let rank = ((values.len() - 1) as f64 * q).round() as usize;
    let (_, v, _) = values.select_nth_unstable_by(rank, f32::total_cmp);
    f64::from(*v)
}
