//! The last message heard from each neighbour: a newer stamp replaces an older one, so
//! messages that arrive out of order never roll a neighbour back.

use intervade_swarm::{Id, Message};
use std::collections::BTreeMap;

/// Latest message per sender.
#[derive(Clone, Debug, Default)]
pub struct Inbox {
    latest: BTreeMap<Id, Message>,
}

impl Inbox {
    /// Keeps `m` if it is newer than what was heard from its sender.
    pub fn hear(&mut self, m: Message) {
        let slot = self.latest.entry(m.id).or_insert(m);
        if slot.stamp() < m.stamp() {
            *slot = m;
        }
    }

    /// Senders heard from.
    pub fn len(&self) -> usize {
        self.latest.len()
    }

    /// Whether nobody was heard from.
    pub fn is_empty(&self) -> bool {
        self.latest.is_empty()
    }

    /// The latest messages, by sender id.
    pub fn messages(&self) -> Vec<Message> {
        self.latest.values().copied().collect()
    }
}
