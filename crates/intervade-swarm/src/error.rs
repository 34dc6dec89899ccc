//! The one error type of the swarm: which field was wrong and why.

use core::fmt;

/// An invalid setting, agent, state, message or request.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SwarmError {
    /// Offending field (dotted path), e.g. `agents[3].radius` or `config.dt`.
    pub field: String,
    /// Why, e.g. `must be non-negative`.
    pub reason: String,
}

impl SwarmError {
    /// An error for `field` with `reason`.
    pub fn new(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self { field: field.into(), reason: reason.into() }
    }

    /// The same error, its field under `prefix` (e.g. `agents[3]`; none if empty). The checks
    /// name fields relative to what they check and the caller prefixes them on error only:
    /// a check that passes formats nothing (it runs on every message, every step). An index
    /// joins without a dot: `waypoints` and `[2].t` make `waypoints[2].t`.
    pub fn under(mut self, prefix: &str) -> Self {
        if !prefix.is_empty() {
            let dot = if self.field.is_empty() || self.field.starts_with('[') { "" } else { "." };
            self.field = format!("{prefix}{dot}{}", self.field);
        }
        self
    }

    /// The core's error, its field prefixed by `prefix` (e.g. `agents[3]`).
    pub fn core(prefix: &str, e: intervade::Error) -> Self {
        let field = if prefix.is_empty() { e.field.to_string() } else { format!("{prefix}.{}", e.field) };
        Self::new(field, e.reason)
    }
}

impl fmt::Display for SwarmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.reason)
    }
}

impl core::error::Error for SwarmError {}
