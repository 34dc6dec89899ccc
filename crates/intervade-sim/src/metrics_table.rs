//! The comparison table of runs, once for the CLI and Python: one row of [`Metrics`] per run,
//! its columns and cell formatting here, rendered as aligned text or as Markdown.

use crate::Metrics;

/// A table of strings: a header row and data rows of the same width.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TextTable {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl TextTable {
    /// A table with these column titles.
    pub fn new<S: Into<String>>(header: impl IntoIterator<Item = S>) -> Self {
        Self { header: header.into_iter().map(Into::into).collect(), rows: Vec::new() }
    }

    /// Appends a row (missing cells are blank, extra cells are dropped).
    pub fn push<S: Into<String>>(&mut self, row: impl IntoIterator<Item = S>) {
        let mut r: Vec<String> = row.into_iter().map(Into::into).collect();
        r.resize(self.header.len(), String::new());
        self.rows.push(r);
    }

    /// The column titles.
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// The data rows.
    pub fn rows(&self) -> &[Vec<String>] {
        &self.rows
    }

    fn widths(&self) -> Vec<usize> {
        let mut w: Vec<usize> = self.header.iter().map(|h| h.chars().count()).collect();
        for r in &self.rows {
            for (i, c) in r.iter().enumerate() {
                w[i] = w[i].max(c.chars().count());
            }
        }
        w
    }

    /// Columns separated by two spaces, a dashed line under the header.
    pub fn render(&self) -> String {
        let w = self.widths();
        let line = |cells: &[String]| {
            let padded: Vec<String> = cells.iter().zip(&w).map(|(c, &n)| pad(c, n)).collect();
            padded.join("  ").trim_end().to_string()
        };
        let mut out = line(&self.header);
        out.push('\n');
        out.push_str(&w.iter().map(|&n| "-".repeat(n)).collect::<Vec<_>>().join("  "));
        out.push('\n');
        for r in &self.rows {
            out.push_str(&line(r));
            out.push('\n');
        }
        out
    }

    /// A GitHub-flavoured Markdown table.
    pub fn markdown(&self) -> String {
        let row = |cells: &[String]| format!("| {} |\n", cells.join(" | "));
        let mut out = row(&self.header);
        out.push_str(&row(&self.header.iter().map(|_| "---".to_string()).collect::<Vec<_>>()));
        for r in &self.rows {
            out.push_str(&row(r));
        }
        out
    }
}

fn pad(s: &str, width: usize) -> String {
    let n = s.chars().count();
    format!("{s}{}", " ".repeat(width.saturating_sub(n)))
}

/// Titles of the metrics table: the metrics of docs/design.md §7, then the timings: the
/// median and p99 of one decision's time, what a user pays (the process's CPU time per
/// agent-step over the whole step but the accounting), of which the decisions, and the
/// accounting's, apart.
pub const METRICS_COLUMNS: [&str; 18] = [
    "method",
    "agents",
    "steps",
    "collisions",
    "guarantee violations",
    "at fault",
    "not at fault",
    "min sep ratio",
    "reached",
    "makespan (s)",
    "path ratio",
    "empty free set",
    "µs/agent-step median",
    "µs/agent-step p99",
    "CPU µs/agent-step",
    "of it decisions",
    "accounting CPU µs",
    "wall (s)",
];

fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or_else(|| "-".to_string(), |v| format!("{v:.digits$}"))
}

/// The cells of one run, in the order of [`METRICS_COLUMNS`].
pub fn metrics_row(m: &Metrics) -> [String; 18] {
    [
        m.method.clone(),
        m.agents.to_string(),
        m.steps.to_string(),
        m.collisions.to_string(),
        m.guarantee_violations.to_string(),
        m.at_fault_contacts.to_string(),
        m.not_at_fault_contacts.to_string(),
        opt(m.min_separation_ratio, 3),
        format!("{:.1}%", 100.0 * m.reached_fraction),
        // No makespan when nobody arrived: the metric's 0 would read as instant arrival.
        opt((m.reached > 0).then_some(m.makespan_s), 2),
        opt(m.path_ratio, 3),
        m.empty_free_set_steps.to_string(),
        format!("{:.1}", m.us_per_agent_step_median),
        format!("{:.1}", m.us_per_agent_step_p99),
        format!("{:.1}", m.cpu_us_per_agent_step),
        format!("{:.1}", m.cpu_us_decisions),
        format!("{:.1}", m.cpu_us_accounting),
        format!("{:.2}", m.wall_time_s),
    ]
}

/// The table of several runs, one row each in order: `.render()` for a terminal,
/// `.markdown()` for a report.
pub fn metrics_table(rows: &[Metrics]) -> TextTable {
    let mut t = TextTable::new(METRICS_COLUMNS);
    for m in rows {
        t.push(metrics_row(m));
    }
    t
}

#[cfg(test)]
mod tests {
    use super::{metrics_table, TextTable, METRICS_COLUMNS};
    use crate::Metrics;

    #[test]
    fn aligns_columns() {
        let mut t = TextTable::new(["a", "bb"]);
        t.push(["ccc", "d"]);
        assert_eq!(t.render(), "a    bb\n---  --\nccc  d\n");
        assert_eq!(t.markdown(), "| a | bb |\n| --- | --- |\n| ccc | d |\n");
    }

    fn run(method: &str, reached: usize) -> Metrics {
        Metrics {
            method: method.into(),
            scenario: "s".into(),
            agents: 4,
            steps: 120,
            collisions: 0,
            guarantee_violations: 0,
            at_fault_contacts: 3,
            not_at_fault_contacts: 1,
            min_separation_ratio: Some(1.23456),
            reached_fraction: reached as f64 / 4.0,
            reached,
            makespan_s: 14.3,
            path_ratio: (reached > 0).then_some(1.0456),
            empty_free_set_steps: 3,
            us_per_agent_step_median: 12.34,
            us_per_agent_step_p99: 56.78,
            wall_time_s: 0.5,
            cpu_us_per_agent_step: 20.04,
            cpu_us_broad_phase: 3.0,
            cpu_us_protocol: 1.0,
            cpu_us_decisions: 15.55,
            cpu_us_simulator: 0.49,
            cpu_us_accounting: 7.25,
            neighbour_cap_hits: 0,
            rounds_max: 1,
            rounds_mean: 1.0,
        }
    }

    #[test]
    fn one_row_per_run_with_the_cell_formats() {
        let t = metrics_table(&[run("bisect", 4), run("straight", 0)]);
        assert_eq!(t.header(), METRICS_COLUMNS);
        let expect = |cells: [&str; 18]| cells.map(String::from).to_vec();
        let timings = ["12.3", "56.8", "20.0", "15.6", "7.2", "0.50"];
        let row = |head: [&str; 12]| {
            let mut cells = [""; 18];
            cells[..12].copy_from_slice(&head);
            cells[12..].copy_from_slice(&timings);
            expect(cells)
        };
        assert_eq!(
            t.rows(),
            [
                row(["bisect", "4", "120", "0", "0", "3", "1", "1.235", "100.0%", "14.30", "1.046", "3"]),
                row(["straight", "4", "120", "0", "0", "3", "1", "1.235", "0.0%", "-", "-", "3"]),
            ]
        );
        let md = t.markdown();
        assert_eq!(md.lines().count(), 4);
        assert!(md.starts_with("| method | agents | steps | collisions | guarantee violations | at fault |"), "{md}");
        assert!(md.contains("| straight | 4 | 120 | 0 | 0 | 3 | 1 | 1.235 | 0.0% | - | - |"), "{md}");
    }
}
