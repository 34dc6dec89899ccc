//! `intervade table1`: the report's Table 1 computed by the geometric test, beside the
//! sound interval test's verdict on the same sectors.

mod evaluate;
mod vectors;

pub use vectors::{vectors, Case};

use crate::cli_error::{CliError, CliResult};
use intervade_sim::TextTable;
use serde::Serialize;

/// One row of `table1 --json`: the vector's fields with `result` computed by the geometric
/// test, plus `interval_result`.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// Inputs and the computed geometric result (same keys as the vectors).
    #[serde(flatten)]
    pub case: Case,
    /// The interval test's verdict on the swept motions (see docs/cli.md).
    pub interval_result: String,
}

fn verdict(r: &Result<intervade::Inclusion, intervade::Error>) -> String {
    match r {
        Ok(i) => i.as_str().to_string(),
        Err(e) => format!("error: {e}"),
    }
}

fn sector_text(s: &vectors::SectorSpec) -> String {
    format!("[{}, {}] m × [{}°, {}°]", s.range[0], s.range[1], s.yaw_deg[0], s.yaw_deg[1])
}

/// Runs the command.
pub fn run(json: bool) -> CliResult<()> {
    let v = vectors();
    let mut rows = Vec::new();
    let mut failure = None;
    let mut table = TextTable::new([
        "case",
        "secondary at",
        "primary sector",
        "secondary sector",
        "report",
        "geometric",
        "interval",
    ]);
    for (i, case) in v.cases.iter().enumerate() {
        let e = evaluate::evaluate(case);
        if let Err(err) = &e.geometric {
            failure.get_or_insert_with(|| format!("geometric test failed on case {}: {err}", i + 1));
        }
        let geometric = verdict(&e.geometric);
        let interval = verdict(&e.interval);
        let o = case.secondary_origin;
        table.push([
            (i + 1).to_string(),
            format!("({}, {}, {})", o[0], o[1], o[2]),
            sector_text(&case.primary),
            sector_text(&case.secondary),
            case.result.clone(),
            geometric.clone(),
            interval.clone(),
        ]);
        rows.push(Row { case: Case { result: geometric, ..case.clone() }, interval_result: interval });
    }
    if json {
        if let Some(f) = failure {
            return Err(CliError::failure(f));
        }
        println!("{}", serde_json::to_string_pretty(&rows).map_err(|e| CliError::failure(e.to_string()))?);
        return Ok(());
    }
    println!("Table 1 ({})", v.source);
    println!("{}", v.convention);
    print!("{}", table.render());
    println!("report: the seed report's value; geometric: intervade::inclusion::test_sector_sector;");
    println!("interval: the sound test on the same sectors as motions over [0, 1 s], radii 0 (its 0 means");
    println!("every command collides, so it differs from the report's 0 = containment; docs/design.md §3).");
    match failure {
        Some(f) => Err(CliError::failure(f)),
        None => Ok(()),
    }
}
