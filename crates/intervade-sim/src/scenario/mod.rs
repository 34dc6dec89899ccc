//! Scenarios: TOML files (`scenarios/*.toml`, fields in `crates/intervade-sim/docs/scenarios.md`), validated on
//! load, either an explicit list of agents or a generator; the standard ones are embedded.

mod builtin;
mod file;
mod generators;
mod layout;
mod resize;
mod start;
pub(crate) mod strict;
mod toml_error;
mod validate;

use crate::config::SimConfig;
use crate::error::ScenarioError;
use crate::simulation::Simulation;
use crate::spec::AgentSpec;
pub use generators::{fibonacci_sphere, min_spacing};

/// A scenario ready to run: settings, agents and a step budget.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Short name (`sphere`), reported in the metrics.
    pub name: String,
    /// One line on what it shows.
    pub description: String,
    /// Where it was read from (`scenarios/sphere.toml`, or `<builtin>/sphere.toml`).
    pub file: String,
    /// Run settings (method, seed, noise, ...): the CLI may override them before running.
    pub config: SimConfig,
    /// Agents, obstacles included, in id order.
    pub agents: Vec<AgentSpec>,
    /// Step budget of a run (`Simulation::run` stops earlier once all have arrived).
    pub max_steps: usize,
    /// The file's tables that made `agents` (`None` if not read from a file): what
    /// [`Scenario::with_agents`] generates anew.
    source: Option<file::AgentSource>,
    /// What the load found suspect but not invalid (see [`Scenario::warnings`]).
    warnings: Vec<ScenarioError>,
}

impl Scenario {
    /// Most agents a scenario holds, obstacles included: a layout's `count` (times its
    /// `flows`), its `obstacles`, the `[[agent]]` and `[[obstacle]]` lists, their total, and
    /// [`Scenario::with_agents`]. Checked before anything is generated.
    pub const MAX_AGENTS: usize = 1_000_000;
    /// Largest step budget of a file (`steps`).
    pub const MAX_STEPS: usize = 10_000_000;

    /// Names of the standard scenarios, embedded in the binary.
    pub const BUILTIN: &'static [&'static str] = builtin::NAMES;

    /// The embedded TOML text of a standard scenario.
    pub fn builtin_text(name: &str) -> Option<&'static str> {
        builtin::text(name)
    }

    /// A standard scenario by name, else a TOML file at that path.
    pub fn load(name_or_path: &str) -> Result<Self, ScenarioError> {
        if let Some(text) = builtin::text(name_or_path) {
            return Self::parse(&format!("<builtin>/{name_or_path}.toml"), text);
        }
        let text = std::fs::read_to_string(name_or_path).map_err(|e| {
            let known = Self::BUILTIN.join(", ");
            ScenarioError::new(name_or_path, "", format!("cannot read ({e}); standard scenarios: {known}"))
        })?;
        Self::parse(name_or_path, &text)
    }

    /// Parses and validates TOML text; `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<Self, ScenarioError> {
        let raw: file::ScenarioFile = toml::from_str(text).map_err(|e| toml_error::locate(file, text, &e))?;
        validate::build(file, raw)
    }

    /// What the load found suspect but not invalid, each located like an error (file, field,
    /// reason): agents that start in contact with each other or with an obstacle (at most one
    /// warning for each, naming the first pair and counting the others).
    pub fn warnings(&self) -> &[ScenarioError] {
        &self.warnings
    }

    /// A simulation with this scenario's settings and agents, not yet stepped.
    pub fn simulation(&self) -> Result<Simulation, ScenarioError> {
        let mut sim = Simulation::new(self.config.clone()).map_err(|e| ScenarioError::from_sim(&self.file, e))?;
        sim.set_scenario_name(&self.name);
        for (i, spec) in self.agents.iter().enumerate() {
            sim.add_agent(spec.clone()).map_err(|mut e| {
                if !e.field.starts_with("agents[") {
                    e.field = format!("agents[{i}].{}", e.field);
                }
                ScenarioError::from_sim(&self.file, e)
            })?;
        }
        Ok(sim)
    }
}
