//! SCENARIO arguments: a standard scenario's name or a TOML file, with command-line
//! overrides (method, strategy, agents, seed, steps), resolved through `intervade-sim`.

mod overrides;

pub use overrides::{parse_method, parse_strategy};

use crate::args::ScenarioArgs;
use crate::cli_error::{CliError, CliResult};
use intervade_sim::{Scenario, ScenarioError};

/// A scenario error (bad file, field or value) as bad input, exit 2.
pub fn scenario_error(e: ScenarioError) -> CliError {
    CliError {
        file: Some(e.file),
        field: Some(e.field).filter(|f| !f.is_empty()),
        reason: e.reason,
        code: crate::cli_error::EXIT_BAD_INPUT,
    }
}

/// The scenario's label and TOML text.
fn scenario_text(name_or_path: &str) -> CliResult<(String, String)> {
    if let Some(text) = Scenario::builtin_text(name_or_path) {
        return Ok((format!("<builtin>/{name_or_path}.toml"), text.to_string()));
    }
    std::fs::read_to_string(name_or_path).map(|t| (name_or_path.to_string(), t)).map_err(|e| {
        let known = Scenario::BUILTIN.join(", ");
        CliError::input(
            std::path::Path::new(name_or_path),
            "",
            format!("cannot read ({e}); not a standard scenario either (standard: {known})"),
        )
    })
}

/// Loads the scenario with the overrides of `args` (the method is set by the caller).
pub fn load(args: &ScenarioArgs) -> CliResult<Scenario> {
    if args.agents == Some(0) {
        return Err(CliError::usage("--agents", "must be at least 1"));
    }
    let (file, text) = scenario_text(&args.scenario)?;
    let mut scenario = Scenario::parse(&file, &text).map_err(scenario_error)?;
    if let Some(n) = args.agents {
        // The simulator generates a `[layout]` anew with n agents, or keeps the first n.
        scenario = scenario.with_agents(n).map_err(scenario_error)?;
    }
    if let Some(seed) = args.seed {
        scenario.config.seed = seed;
    }
    if let Some(steps) = args.steps {
        // The bound of a file's `steps` (the trajectories of every step are kept).
        if steps == 0 || steps > Scenario::MAX_STEPS {
            return Err(CliError::usage(
                "--steps",
                format!(
                    "must be within 1..={} (the simulator's Scenario::MAX_STEPS), got {steps}",
                    Scenario::MAX_STEPS
                ),
            ));
        }
        scenario.max_steps = steps;
    }
    if let Some(s) = &args.strategy {
        scenario.config.strategy = parse_strategy("--strategy", s)?;
    }
    // What loads but deserves a look (agents that start in contact, inside an obstacle).
    for w in scenario.warnings() {
        eprintln!("intervade: warning: {w}");
    }
    Ok(scenario)
}
