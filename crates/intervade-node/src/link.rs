//! The one small interface every transport implements: send a payload to every other node,
//! receive what has arrived. Payloads are encoded messages (`codec.rs`).

use crate::error::NodeError;

/// A node's connection to the others.
pub trait Link {
    /// Sends `payload` to every other node (best effort: a transport may lose it).
    fn send(&mut self, payload: &[u8]) -> Result<(), NodeError>;
    /// The payloads that arrived by true time `now`, in arrival order.
    fn receive(&mut self, now: f64) -> Result<Vec<Vec<u8>>, NodeError>;
}

/// What a node sent and received (for the messages-per-second and bytes-per-message figures).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Traffic {
    /// Messages sent.
    pub sent: u64,
    /// Bytes sent (payloads).
    pub sent_bytes: u64,
    /// Messages received and kept by the fault injector.
    pub received: u64,
    /// Messages received and dropped by the fault injector.
    pub dropped: u64,
    /// Payloads that did not decode as a message.
    pub undecodable: u64,
}
