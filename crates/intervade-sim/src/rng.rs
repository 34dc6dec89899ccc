//! The simulator's random streams (the swarm's keyed generators, with the simulator's
//! purposes), so results do not depend on thread scheduling.

pub(crate) use intervade_swarm::rng::stream;

/// What a stream is used for (distinct from the swarm's purposes).
#[derive(Clone, Copy)]
pub(crate) enum Purpose {
    /// A random mover's command.
    Command = 1,
    /// Sensing noise of one target.
    Noise = 2,
    /// Scenario generators.
    Layout = 4,
    /// The actual execution error of a controlled agent's command.
    Execution = 5,
}

impl Purpose {
    pub(crate) fn key(self) -> u64 {
        self as u64
    }
}
