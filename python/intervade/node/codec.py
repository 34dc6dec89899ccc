"""The wire format of a message: JSON of `intervade_swarm::Message` (its serde form, the
same as `crates/intervade-node/src/codec.rs`), so that Rust and Python nodes share a fleet."""

from __future__ import annotations

import functools

from intervade import IntervadeError, Message

from .errors import NodeError


def encode(m: Message) -> bytes:
    """The payload of `m` (compact JSON, byte for byte the Rust codec's)."""
    return m.to_json()


def decode(payload: bytes) -> Message:
    """The message of a payload, checked: every field finite and consistent."""
    return _decode(bytes(payload))


# Decoding is a pure function of the payload and a `Message` is immutable: in one process
# (the virtual fleet) every node receives the same payload and it is parsed once, not once
# per receiver (parsing takes most of a Python node's time).
@functools.lru_cache(maxsize=4096)
def _decode(payload: bytes) -> Message:
    try:
        return Message.from_json(payload)
    except (ValueError, TypeError, IntervadeError) as e:
        raise NodeError("payload", e) from e
