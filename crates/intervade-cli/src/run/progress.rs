//! Steps a simulation to the end with a progress bar on stderr (hidden when stderr is not
//! a terminal, e.g. in CI or when redirected).

use crate::cli_error::{CliError, CliResult};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use intervade_sim::{Metrics, Simulation};
use std::io::IsTerminal;

/// Runs until every cooperative agent has arrived or `max_steps` steps; `label` prefixes
/// the bar (e.g. the method).
pub fn run_with_progress(sim: &mut Simulation, max_steps: usize, label: &str) -> CliResult<Metrics> {
    let bar = ProgressBar::with_draw_target(Some(max_steps as u64), target());
    let style = ProgressStyle::with_template("{prefix:>16} [{bar:40}] {pos}/{len} steps {elapsed_precise} (eta {eta})")
        .map(|s| s.progress_chars("=> "))
        .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar.set_prefix(label.to_string());
    for _ in 0..max_steps {
        if sim.all_reached() {
            break;
        }
        sim.step().map_err(|e| CliError::failure(format!("simulation step {} failed: {e}", sim.steps_done())))?;
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(sim.metrics())
}

fn target() -> ProgressDrawTarget {
    if std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    }
}
