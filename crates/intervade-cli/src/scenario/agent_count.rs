//! `--agents N`: a generated scenario is regenerated with `N` agents (its `[layout]`
//! `count`, divided among `flows` where the layout has them); a listed one keeps its first
//! `N` moving agents. Obstacles are always kept.

use crate::cli_error::{CliError, CliResult};
use intervade_sim::{AgentKind, Scenario};

/// The scenario text with `layout.count` set for `n` agents in all (unchanged if the
/// scenario has no `[layout]`).
pub fn with_layout_count(file: &str, text: &str, n: usize) -> CliResult<String> {
    if n == 0 {
        return Err(CliError::usage("--agents", "must be at least 1"));
    }
    let mut doc: toml::Table = text.parse().map_err(|e: toml::de::Error| CliError {
        file: Some(file.to_string()),
        field: None,
        reason: format!("invalid TOML: {}", e.message()),
        code: crate::cli_error::EXIT_BAD_INPUT,
    })?;
    let Some(toml::Value::Table(layout)) = doc.get_mut("layout") else { return Ok(text.to_string()) };
    let flows = layout.get("flows").and_then(toml::Value::as_integer).filter(|&f| f > 0).unwrap_or(1) as usize;
    let count = n.div_ceil(flows);
    layout.insert("count".into(), toml::Value::Integer(count as i64));
    Ok(doc.to_string())
}

/// Keeps the first `n` moving (non-static) agents and every obstacle.
pub fn keep_moving_agents(s: &mut Scenario, n: usize) {
    let mut moving = 0;
    s.agents.retain(|a| {
        if matches!(a.kind, AgentKind::Static(_)) {
            return true;
        }
        moving += 1;
        moving <= n
    });
}
