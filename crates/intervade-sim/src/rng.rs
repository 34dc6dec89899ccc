//! Random streams keyed by what they are for, so results do not depend on thread scheduling.

use rand::rngs::Xoshiro256PlusPlus;
use rand::SeedableRng;

/// What a stream is used for (keeps streams of the same agent and step independent).
#[derive(Clone, Copy)]
pub(crate) enum Purpose {
    /// A random mover's command.
    Command = 1,
    /// Sensing noise of one observer on one target.
    Noise = 2,
    /// Priority of the cooperative protocol.
    Priority = 3,
    /// Scenario generators.
    Layout = 4,
    /// Perturbation of a preferred velocity.
    Perturbation = 5,
}

/// SplitMix64 finaliser: a bijective mix of 64 bits.
pub(crate) fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A 64-bit key from the run seed, a purpose and up to three integers.
pub(crate) fn key(seed: u64, purpose: Purpose, a: u64, b: u64, c: u64) -> u64 {
    mix(mix(mix(mix(seed ^ purpose as u64) ^ a) ^ b) ^ c)
}

/// A portable, reproducible generator for that key (Xoshiro256++ is documented as portable).
pub(crate) fn stream(seed: u64, purpose: Purpose, a: u64, b: u64, c: u64) -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(key(seed, purpose, a, b, c))
}
