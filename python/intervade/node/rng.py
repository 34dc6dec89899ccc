"""The Rust node crate's random draws, bit for bit (u64 wrapping arithmetic): a Python node
given the same seeds draws the same noise, faults, clock offsets and phases as a Rust one."""

from __future__ import annotations

MASK = (1 << 64) - 1
GOLDEN = 0x9E37_79B9_7F4A_7C15


class XorShift:
    """xorshift64* from `seed` (`faults.rs` `Dice`, `node.rs` noise): `state = seed·φ | 1`."""

    def __init__(self, seed: int) -> None:
        self.state = ((seed * GOLDEN) & MASK) | 1

    def unit(self) -> float:
        """Uniform in [0, 1)."""
        x = self.state
        x ^= x >> 12
        x ^= (x << 25) & MASK
        x ^= x >> 27
        self.state = x
        return (((x * 0x2545_F491_4F6C_DD1D) & MASK) >> 11) / float(1 << 53)

    def signed(self) -> float:
        """Uniform in [-1, 1] (`node.rs` `unit`)."""
        return 2.0 * self.unit() - 1.0


def keyed_unit(seed: int, id: int, salt: int) -> float:
    """Uniform in [0, 1) keyed by (seed, id, salt) (`virtual_fleet.rs` `unit`)."""
    x = seed ^ ((id * GOLDEN) & MASK) ^ ((salt * 0xD1B5_4A32_D192_ED03) & MASK)
    x ^= x >> 33
    x = (x * 0xFF51_AFD7_ED55_8CCD) & MASK
    x ^= x >> 33
    return (x >> 11) / float(1 << 53)
