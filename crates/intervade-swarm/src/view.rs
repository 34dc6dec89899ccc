//! Everything one decision reads: the robot, its state now, what it sees and its
//! neighbourhood (shared by the proof, ORCA's proposal, the potential field and the choice).

use crate::config::SwarmConfig;
use crate::entity::{Id, Mover, Obstacle};
use crate::message::Message;
use crate::near::Near;
use crate::seen::{Seen, Source};
use intervade::secondary::SensedState;
use intervade::{Command, Limits, Vec3};

pub(crate) struct View<'a> {
    pub(crate) config: &'a SwarmConfig,
    pub(crate) now: f64,
    /// The step index of `now` (keys the priority and the perturbation).
    pub(crate) tick: u64,
    pub(crate) id: Id,
    pub(crate) radius: f64,
    pub(crate) limits: Limits,
    /// Its own state now (boxes), and the centre of its position box.
    pub(crate) own: SensedState,
    pub(crate) centre: Vec3,
    /// What the seen entries' sources index.
    pub(crate) messages: &'a [Message],
    pub(crate) movers: &'a [Mover],
    pub(crate) obstacles: &'a [Obstacle],
    pub(crate) near: &'a Near,
    /// The seen entries `near.kept` indexes.
    pub(crate) seen: &'a [Seen],
    pub(crate) preferred: Command,
}

impl View<'_> {
    /// Its own central velocity now.
    pub(crate) fn velocity(&self) -> Vec3 {
        crate::measured::central_velocity(&self.own)
    }

    /// The `k`-th mover kept (nearest first).
    pub(crate) fn kept(&self, k: usize) -> &Seen {
        &self.seen[self.near.kept[k]]
    }

    /// The movers kept, nearest first.
    pub(crate) fn kept_movers(&self) -> impl Iterator<Item = &Seen> {
        self.near.kept.iter().map(|&i| &self.seen[i])
    }

    /// Whether kept mover `k` is a cooperative neighbour (it sent messages).
    pub(crate) fn is_cooperative(&self, k: usize) -> bool {
        matches!(self.kept(k).source, Source::Message(_))
    }

    /// The command kept entry `k` shared for this step, if any.
    pub(crate) fn shared(&self, k: usize) -> Option<Command> {
        match self.kept(k).source {
            Source::Message(m) => self.messages[m].command.filter(|_| self.messages[m].is_fresh(self.now)),
            Source::Mover(_) => None,
        }
    }
}
