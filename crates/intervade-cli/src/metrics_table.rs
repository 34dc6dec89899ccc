//! The comparison table of runs: one row of metrics per method.

use crate::text_table::TextTable;
use intervade_sim::Metrics;

fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or_else(|| "-".to_string(), |v| format!("{v:.digits$}"))
}

/// Columns: the metrics of docs/design.md §7, µs per agent-step last.
pub fn metrics_table(rows: &[Metrics]) -> TextTable {
    let mut t = TextTable::new([
        "method",
        "agents",
        "steps",
        "collisions",
        "guarantee violations",
        "min sep ratio",
        "reached",
        "makespan (s)",
        "path ratio",
        "empty free set",
        "µs/agent-step median",
        "µs/agent-step p99",
        "wall (s)",
    ]);
    for m in rows {
        t.push([
            m.method.clone(),
            m.agents.to_string(),
            m.steps.to_string(),
            m.collisions.to_string(),
            m.guarantee_violations.to_string(),
            opt(m.min_separation_ratio, 3),
            format!("{:.1}%", 100.0 * m.reached_fraction),
            // No makespan when nobody arrived: the metric's 0 would read as instant arrival.
            opt((m.reached > 0).then_some(m.makespan_s), 2),
            opt(m.path_ratio, 3),
            m.empty_free_set_steps.to_string(),
            format!("{:.1}", m.us_per_agent_step_median),
            format!("{:.1}", m.us_per_agent_step_p99),
            format!("{:.2}", m.wall_time_s),
        ]);
    }
    t
}
