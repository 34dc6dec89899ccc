//! Errors of a node, a transport or a fleet: the field (or part) and the reason.

use core::fmt;

/// What went wrong, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct NodeError {
    /// The setting, message or part at fault (`zenoh`, `fleet.robots`, …).
    pub field: String,
    /// Why.
    pub reason: String,
}

impl NodeError {
    /// An error of `field`.
    pub fn new(field: impl Into<String>, reason: impl fmt::Display) -> Self {
        Self { field: field.into(), reason: reason.to_string() }
    }
}

impl fmt::Display for NodeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.reason)
    }
}

impl std::error::Error for NodeError {}

impl From<intervade_swarm::SwarmError> for NodeError {
    fn from(e: intervade_swarm::SwarmError) -> Self {
        Self::new("decision", e)
    }
}
