//! `intervade simulate SCENARIO --out DIR`: one run, its metrics, trajectories, replay and
//! figures.

use crate::args::SimulateArgs;
use crate::cli_error::{CliError, CliResult};
use crate::run::{record_replay, run_with_progress, write_run_outputs};
use crate::scenario::{load, parse_method, scenario_error};
use intervade_sim::metrics_table;

/// Runs the command.
pub fn run(a: &SimulateArgs) -> CliResult<()> {
    let mut scenario = load(&a.scenario)?;
    if let Some(m) = &a.method {
        scenario.config.method = parse_method("--method", m)?;
    }
    scenario.config.record_trajectories = true;
    let method = scenario.config.method;
    let mut sim = scenario.simulation().map_err(scenario_error)?;
    record_replay(&a.out, &mut sim)?;
    let metrics = run_with_progress(&mut sim, scenario.max_steps, method.name())?;
    let title = format!("{} / {}", scenario.name, method.name());
    let files = write_run_outputs(&a.out, &title, &mut sim, &metrics)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&metrics).map_err(|e| CliError::failure(e.to_string()))?);
        return Ok(());
    }
    println!("scenario: {} ({}), seed {}", scenario.name, scenario.file, scenario.config.seed);
    print!("{}", metrics_table(core::slice::from_ref(&metrics)).render());
    for f in files {
        println!("wrote {}", f.display());
    }
    Ok(())
}
