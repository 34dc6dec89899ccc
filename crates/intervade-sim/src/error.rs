//! Errors: which field was wrong and why; scenario errors also name the file.

use core::fmt;

/// An invalid setting, agent or simulation request.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SimError {
    /// Offending field (dotted path), e.g. `agents[3].radius` or `config.dt`.
    pub field: String,
    /// Why, e.g. `must be non-negative`.
    pub reason: String,
}

impl SimError {
    /// An error for `field` with `reason`.
    pub fn new(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self { field: field.into(), reason: reason.into() }
    }

    /// The core's error, its field prefixed by `prefix` (e.g. `agents[3]`).
    pub fn core(prefix: &str, e: intervade::Error) -> Self {
        let field = if prefix.is_empty() { e.field.to_string() } else { format!("{prefix}.{}", e.field) };
        Self::new(field, e.reason)
    }
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.reason)
    }
}

impl core::error::Error for SimError {}

/// A scenario that could not be read, parsed or validated.
///
/// Displays as `scenarios/foo.toml: agents.radius: must be non-negative`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError {
    /// The file (path as given, or `<builtin>/NAME.toml` for an embedded scenario).
    pub file: String,
    /// Offending field (dotted path), empty when the whole file is concerned.
    pub field: String,
    /// Why.
    pub reason: String,
}

impl ScenarioError {
    /// An error in `file` at `field`.
    pub fn new(file: impl Into<String>, field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self { file: file.into(), field: field.into(), reason: reason.into() }
    }

    /// A simulation error, located in `file`.
    pub fn from_sim(file: &str, e: SimError) -> Self {
        Self::new(file, e.field, e.reason)
    }
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.field.is_empty() {
            write!(f, "{}: {}", self.file, self.reason)
        } else {
            write!(f, "{}: {}: {}", self.file, self.field, self.reason)
        }
    }
}

impl core::error::Error for ScenarioError {}
