//! The wire format of a message: JSON of `intervade_swarm::Message` (its serde form), so that
//! a Python or ROS node reads it with any JSON library.

use crate::error::NodeError;
use intervade_swarm::Message;

/// The payload of `m`.
pub fn encode(m: &Message) -> Vec<u8> {
    serde_json::to_vec(m).unwrap_or_else(|e| unreachable!("a message always serialises: {e}"))
}

/// The message of a payload, checked: every field finite and consistent.
pub fn decode(payload: &[u8]) -> Result<Message, NodeError> {
    let m: Message = serde_json::from_slice(payload).map_err(|e| NodeError::new("message", e))?;
    m.validate("message")?;
    Ok(m)
}
