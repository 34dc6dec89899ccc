//! Random streams keyed by what they are for, so results do not depend on thread scheduling.
//! Purposes are small integers, distinct across the crates that draw streams (the swarm uses
//! [`PRIORITY`], [`PERTURBATION`] and 6 for ORCA's coincident pairs, `orca.rs`; the simulator
//! its own).

use rand::rngs::Xoshiro256PlusPlus;
use rand::SeedableRng;

/// Purpose of the protocol's priorities.
pub const PRIORITY: u64 = 3;
/// Purpose of the perturbation of ORCA's preferred velocity.
pub const PERTURBATION: u64 = 5;

/// SplitMix64 finaliser: a bijective mix of 64 bits.
pub fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A 64-bit key from the run seed, a purpose and up to three integers.
pub fn key(seed: u64, purpose: u64, a: u64, b: u64, c: u64) -> u64 {
    mix(mix(mix(mix(seed ^ purpose) ^ a) ^ b) ^ c)
}

/// A portable, reproducible generator for that key (Xoshiro256++ is documented as portable).
pub fn stream(seed: u64, purpose: u64, a: u64, b: u64, c: u64) -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(key(seed, purpose, a, b, c))
}
