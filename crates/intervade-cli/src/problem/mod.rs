//! The JSON problem of `intervade free`: schema, checks, and conversion to the core.

mod checks;
mod config_build;
mod limits_build;
mod primary_build;
mod schema;
mod secondary_build;
mod secondary_schema;

pub use schema::ProblemInput;
pub use secondary_build::OwnedSecondary;

use crate::cli_error::{CliError, CliResult};
use intervade::{Agent, Command, Config, Vec3};
use std::path::Path;

/// Where the preferred command came from.
#[derive(Clone, Copy, Debug)]
pub enum Preference {
    /// Given as a command.
    Command,
    /// Toward this goal at up to `speed_max`.
    Goal(Vec3),
}

/// A checked problem, ready for the core.
#[derive(Clone, Debug)]
pub struct Problem {
    /// The primary.
    pub agent: Agent,
    /// Its preferred command.
    pub preferred: Command,
    /// How the preferred command was given.
    pub preference: Preference,
    /// Obstacles and other agents.
    pub secondaries: Vec<OwnedSecondary>,
    /// Settings.
    pub config: Config,
}

/// Reads and checks `file`.
pub fn load_problem(file: &Path) -> CliResult<Problem> {
    let input: ProblemInput = crate::input::read_json_file(file)?;
    build_problem(&input).map_err(|e| e.in_file(file))
}

/// Checks a parsed problem and converts it.
pub fn build_problem(p: &ProblemInput) -> CliResult<Problem> {
    let config = config_build::build_config(&p.config)?;
    let agent = primary_build::build_primary("primary", &p.primary)?;
    agent.admissible(config.dt).map_err(|e| checks::core_error("primary", e))?;
    let (preferred, preference) = match (&p.preferred, p.goal) {
        (Some(_), Some(_)) => return Err(CliError::field("goal", "give `preferred` or `goal`, not both")),
        (None, None) => return Err(CliError::field("preferred", "is required (or give `goal`)")),
        (Some(c), None) => (primary_build::build_command("preferred", c)?, Preference::Command),
        (None, Some(g)) => {
            let goal = Vec3::new(g[0], g[1], g[2]);
            (Command::toward(agent.state.position, goal, agent.limits.speed_max, config.dt), Preference::Goal(goal))
        }
    };
    let secondaries = p
        .secondaries
        .iter()
        .enumerate()
        .map(|(i, s)| secondary_build::build_secondary(i, s, config.dt))
        .collect::<CliResult<Vec<_>>>()?;
    for (i, s) in secondaries.iter().enumerate() {
        s.secondary().prepare(config.horizon).map_err(|e| {
            CliError::field(
                "config.horizon",
                format!("secondaries[{i}]: {} ({}: horizon / dt of a random mover must be <= 16)", e.reason, e.field),
            )
        })?;
    }
    Ok(Problem { agent, preferred, preference, secondaries, config })
}
