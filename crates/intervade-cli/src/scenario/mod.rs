//! SCENARIO arguments: a standard scenario's name or a TOML file, with command-line
//! overrides (method, strategy, agents, seed, steps, continuation, horizon), resolved through
//! `intervade-sim`.

mod overrides;

pub use overrides::{parse_continuation, parse_fallback, parse_method, parse_strategy};

use crate::args::ScenarioArgs;
use crate::cli_error::{CliError, CliResult};
use intervade::{Continuation, Fallback};
use intervade_sim::{AgentKind, Scenario, ScenarioError};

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

/// The robots' longest stop (`intervade::stop_horizon`, the most over the cooperative
/// agents), `None` without robots; an error naming `--continuation` if one cannot stop.
fn longest_stop(scenario: &Scenario) -> CliResult<Option<f64>> {
    let c = &scenario.config;
    let mut longest: Option<f64> = None;
    for (i, a) in scenario.agents.iter().enumerate().filter(|(_, a)| matches!(a.kind, AgentKind::Cooperative)) {
        if a.limits.speed_min != 0.0 || a.limits.accel_max <= 0.0 {
            return Err(CliError::usage(
                "--continuation",
                format!(
                    "stop needs robots that can brake to rest (speed_min 0, accel_max > 0): agents[{i}] has \
                     speed_min {} and accel_max {}",
                    a.limits.speed_min, a.limits.accel_max
                ),
            ));
        }
        let stop = intervade::stop_horizon(&a.limits, c.dt, &c.interval.execution);
        longest = Some(longest.map_or(stop, |l| l.max(stop)));
    }
    Ok(longest)
}

/// Applies `--fallback`, `--continuation` and `--horizon`. Under `stop` the fallback is
/// `brake` (the core requires it), and the horizon must hold the robots' longest stop; left
/// to the scenario, a shorter one is lifted to that stop plus a step, what braking
/// neighbours need.
fn continuation_and_horizon(args: &ScenarioArgs, scenario: &mut Scenario) -> CliResult<()> {
    if let Some(h) = args.horizon {
        scenario.config.horizon = h;
        scenario.config.validate().map_err(|e| CliError::usage("--horizon", e.reason))?;
    }
    let fallback = args.fallback.as_deref().map(|f| parse_fallback("--fallback", f)).transpose()?;
    if let Some(f) = fallback {
        scenario.config.interval.fallback = f;
    }
    if let Some(name) = &args.continuation {
        scenario.config.interval.continuation = parse_continuation("--continuation", name)?;
    }
    if scenario.config.interval.continuation != Continuation::Stop {
        return Ok(());
    }
    if fallback.is_some_and(|f| f != Fallback::Brake) {
        return Err(CliError::usage("--fallback", "must be brake under the stop continuation (passive safety)"));
    }
    scenario.config.interval.fallback = Fallback::Brake;
    let Some(stop) = longest_stop(scenario)? else { return Ok(()) };
    let horizon = scenario.config.horizon;
    if args.horizon.is_some() {
        if horizon < stop {
            return Err(CliError::usage(
                "--horizon",
                format!(
                    "must hold the robots' longest stop under the stop continuation: at least {stop} s, got {horizon}"
                ),
            ));
        }
        return Ok(());
    }
    let wanted = stop + scenario.config.dt;
    if horizon < wanted {
        scenario.config.horizon = wanted;
        eprintln!(
            "intervade: --continuation stop: horizon lifted from {horizon} s to {wanted} s (2·dt + speed_max/accel_max \
             of the robots)"
        );
    }
    Ok(())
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
    continuation_and_horizon(args, &mut scenario)?;
    // What loads but deserves a look (agents that start in contact, inside an obstacle).
    for w in scenario.warnings() {
        eprintln!("intervade: warning: {w}");
    }
    Ok(scenario)
}
