//! Faults injected at the transport layer, on the receiving side: each message arrives
//! `latency` plus a uniform jitter in `[0, jitter]` after it was received from the wire, or is
//! lost with probability `loss`, independently for each receiver; jitter reorders them.

use crate::error::NodeError;
use crate::link::{Link, Traffic};
use serde::{Deserialize, Serialize};

/// Latency (s), jitter (s) and loss (probability) of every link.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Faults {
    /// Delay added to every message (s).
    pub latency: f64,
    /// Further uniform delay in `[0, jitter]` (s).
    pub jitter: f64,
    /// Probability that a message is lost.
    pub loss: f64,
}

impl Faults {
    /// Checks every field: finite, non-negative, `loss <= 1`.
    pub fn validate(&self) -> Result<(), NodeError> {
        for (field, x) in [("latency", self.latency), ("jitter", self.jitter), ("loss", self.loss)] {
            if !x.is_finite() || x < 0.0 {
                return Err(NodeError::new(format!("faults.{field}"), format!("must be finite and >= 0, got {x}")));
            }
        }
        if self.loss > 1.0 {
            return Err(NodeError::new("faults.loss", format!("must be at most 1, got {}", self.loss)));
        }
        Ok(())
    }
}

/// A link whose received messages suffer `faults`.
pub struct Faulty<L> {
    inner: L,
    faults: Faults,
    dice: Dice,
    /// Messages held back: (delivery time, payload).
    held: Vec<(f64, Vec<u8>)>,
    traffic: Traffic,
}

impl<L: Link> Faulty<L> {
    /// `inner` with `faults`, drawn from `seed`.
    pub fn new(inner: L, faults: Faults, seed: u64) -> Result<Self, NodeError> {
        faults.validate()?;
        Ok(Self {
            inner,
            faults,
            dice: Dice(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1),
            held: Vec::new(),
            traffic: Traffic::default(),
        })
    }

    /// What went through.
    pub fn traffic(&self) -> Traffic {
        self.traffic
    }

    /// Counts a payload that did not decode.
    pub fn count_undecodable(&mut self) {
        self.traffic.undecodable += 1;
    }

    /// When the next held message is due, if any.
    pub fn next_delivery(&self) -> Option<f64> {
        self.held.iter().map(|h| h.0).reduce(f64::min)
    }
}

impl<L: Link> Link for Faulty<L> {
    fn send(&mut self, payload: &[u8]) -> Result<(), NodeError> {
        self.traffic.sent += 1;
        self.traffic.sent_bytes += payload.len() as u64;
        self.inner.send(payload)
    }

    fn receive(&mut self, now: f64) -> Result<Vec<Vec<u8>>, NodeError> {
        for payload in self.inner.receive(now)? {
            if self.dice.unit() < self.faults.loss {
                self.traffic.dropped += 1;
                continue;
            }
            self.traffic.received += 1;
            let due = now + self.faults.latency + self.faults.jitter * self.dice.unit();
            self.held.push((due, payload));
        }
        let (mut due, later): (Vec<_>, Vec<_>) = self.held.drain(..).partition(|h| h.0 <= now);
        self.held = later;
        due.sort_by(|a, b| a.0.total_cmp(&b.0));
        Ok(due.into_iter().map(|h| h.1).collect())
    }
}

/// xorshift64*: uniform in `[0, 1)`.
struct Dice(u64);

impl Dice {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}
