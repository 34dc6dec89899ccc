//! Errors: which field was wrong and why ([`SimError`], the swarm's); scenario errors also
//! name the file.

use core::fmt;

/// An invalid setting, agent or simulation request: the swarm's error type.
pub use intervade_swarm::SwarmError as SimError;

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
