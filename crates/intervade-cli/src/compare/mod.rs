//! `intervade compare SCENARIO --methods a,b,c`: the same scenario and seed with each
//! method, one table; `--out DIR` adds per-method files and `compare.json` / `compare.md`.

use crate::args::CompareArgs;
use crate::cli_error::{CliError, CliResult};
use crate::plot::draw_series;
use crate::run::{
    decision_time_figure, decision_time_series, ensure_dir, min_separation_figure, min_separation_series,
    record_replay, run_with_progress, write_json, write_run_outputs,
};
use crate::scenario::{load, parse_method, scenario_error};
use intervade_sim::{compare_with, distinct_methods, metrics_table, CompareOptions, MethodKind, Metrics};
use std::path::Path;

/// Combined files written by `--out`.
pub const COMPARE_JSON: &str = "compare.json";
/// The table as Markdown.
pub const COMPARE_MD: &str = "compare.md";
/// Minimum separation of every method.
pub const COMPARE_MIN_SEPARATION: &str = "compare_min_separation.png";
/// Decision time of every method.
pub const COMPARE_DECISION_TIME: &str = "compare_decision_time.png";

fn methods(names: &[String]) -> CliResult<Vec<MethodKind>> {
    let parsed: Vec<MethodKind> = names
        .iter()
        .filter(|n| !n.trim().is_empty())
        .map(|n| parse_method("--methods", n))
        .collect::<CliResult<_>>()?;
    let out = distinct_methods(&parsed);
    if out.is_empty() {
        return Err(CliError::usage("--methods", "must name at least one method"));
    }
    Ok(out)
}

/// Runs the command.
pub fn run(a: &CompareArgs) -> CliResult<()> {
    let methods = methods(&a.methods)?;
    let scenario = load(&a.scenario)?;
    let (mut separation, mut timing) = (Vec::new(), Vec::new());
    let options = CompareOptions { max_steps: None, record_trajectories: a.out.is_some() };
    // The simulator's comparison; each run here gets a progress bar and, with --out, its files.
    let rows: Vec<Metrics> = compare_with(&scenario, &methods, options, |m, s| {
        let mut sim = s.simulation().map_err(scenario_error)?;
        let run_dir = a.out.as_ref().map(|dir| dir.join(m.name()));
        if let Some(dir) = &run_dir {
            record_replay(dir, &mut sim)?;
        }
        let metrics = run_with_progress(&mut sim, s.max_steps, m.name())?;
        if let Some(dir) = &run_dir {
            write_run_outputs(dir, &format!("{} / {}", s.name, m.name()), &mut sim, &metrics)?;
            separation.push(min_separation_series(m.name(), &sim));
            timing.push(decision_time_series(m.name(), &sim));
        }
        Ok::<_, CliError>(metrics)
    })?;
    let table = metrics_table(&rows);
    let header = format!("scenario: {} ({}), seed {}", scenario.name, scenario.file, scenario.config.seed);
    if let Some(dir) = &a.out {
        write_combined(dir, &header, &scenario.name, &rows, &table.markdown(), separation, timing)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows).map_err(|e| CliError::failure(e.to_string()))?);
    } else {
        println!("{header}");
        print!("{}", table.render());
        if let Some(dir) = &a.out {
            println!("wrote {} and one directory per method", dir.join(COMPARE_MD).display());
        }
    }
    Ok(())
}

fn write_combined(
    dir: &Path,
    header: &str,
    name: &str,
    rows: &[Metrics],
    markdown: &str,
    separation: Vec<crate::plot::Series>,
    timing: Vec<crate::plot::Series>,
) -> CliResult<()> {
    ensure_dir(dir)?;
    write_json(&dir.join(COMPARE_JSON), &rows)?;
    let md = format!("# Comparison: {name}\n\n{header}\n\n{markdown}");
    let path = dir.join(COMPARE_MD);
    std::fs::write(&path, md).map_err(|e| CliError::io(&path, &e))?;
    draw_series(
        &dir.join(COMPARE_MIN_SEPARATION),
        &min_separation_figure(&format!("{name}: minimum separation"), separation),
    )?;
    draw_series(&dir.join(COMPARE_DECISION_TIME), &decision_time_figure(&format!("{name}: decision time"), timing))?;
    Ok(())
}
