//! `intervade free PROBLEM.json`: one decision, its collision and free sets, its command.

mod figure;
mod report;
mod solve;
mod text;

use crate::cli_error::{CliError, CliResult};
use std::path::{Path, PathBuf};

/// Runs the command: prints the report (text or JSON) and writes the figure if asked.
pub fn run(file: &Path, json: bool, figure: Option<&PathBuf>) -> CliResult<()> {
    let problem = crate::problem::load_problem(file)?;
    let solved = solve::solve(&problem).map_err(|e| e.in_file(file))?;
    let shown = file.display().to_string();
    let report = report::build_report(&shown, &problem, &solved);
    if let Some(out) = figure {
        let title = format!("{shown}: {} decision", report.method);
        crate::plot::draw_decision(out, &figure::decision_figure(&title, &problem, &solved)).map_err(|e| {
            if e.code == crate::cli_error::EXIT_BAD_INPUT {
                e.in_file(file)
            } else {
                e
            }
        })?;
    }
    if json {
        let text = serde_json::to_string_pretty(&report).map_err(|e| CliError::failure(e.to_string()))?;
        println!("{text}");
    } else {
        print!("{}", text::render(&report));
        if let Some(out) = figure {
            println!("figure: {}", out.display());
        }
    }
    Ok(())
}
