//! Method, strategy, continuation and fallback names from the command line.

use crate::cli_error::{CliError, CliResult};
use intervade::{Continuation, Fallback, Strategy};
use intervade_sim::MethodKind;

/// A method name (`bisect`, `potential-field`, ...); `flag` names the option in errors.
pub fn parse_method(flag: &str, name: &str) -> CliResult<MethodKind> {
    name.trim().parse::<MethodKind>().map_err(|e| CliError::usage(flag, e.reason))
}

/// A strategy name (`goal_directed`, `fastest`, `least_change`, `most_clearance`; `-` may
/// replace `_`).
pub fn parse_strategy(flag: &str, name: &str) -> CliResult<Strategy> {
    let snake = name.trim().replace('-', "_");
    serde_json::from_value(serde_json::Value::String(snake)).map_err(|_| {
        CliError::usage(
            flag,
            format!("unknown strategy `{name}` (goal_directed, fastest, least_change, most_clearance)"),
        )
    })
}

/// A continuation name (`hold`, `brake`, `stop`).
pub fn parse_continuation(flag: &str, name: &str) -> CliResult<Continuation> {
    serde_json::from_value(serde_json::Value::String(name.trim().to_string()))
        .map_err(|_| CliError::usage(flag, format!("unknown continuation `{name}` (hold, brake, stop)")))
}

/// A fallback name (`max_clearance`, `brake`; `-` may replace `_`).
pub fn parse_fallback(flag: &str, name: &str) -> CliResult<Fallback> {
    let snake = name.trim().replace('-', "_");
    serde_json::from_value(serde_json::Value::String(snake))
        .map_err(|_| CliError::usage(flag, format!("unknown fallback `{name}` (max_clearance, brake)")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse() {
        assert_eq!(parse_method("--method", "potential-field").unwrap(), MethodKind::PotentialField);
        assert!(parse_method("--method", "rrt").is_err());
        assert_eq!(parse_strategy("--strategy", "most-clearance").unwrap(), Strategy::MostClearance);
        assert!(parse_strategy("--strategy", "slowest").is_err());
        assert_eq!(parse_continuation("--continuation", "stop").unwrap(), Continuation::Stop);
        assert_eq!(parse_fallback("--fallback", "max-clearance").unwrap(), Fallback::MaxClearance);
        assert!(parse_fallback("--fallback", "hover").is_err());
        assert!(parse_continuation("--continuation", "coast").is_err());
    }
}
