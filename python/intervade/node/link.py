"""The one small interface every transport implements: send a payload to every other node,
receive what has arrived (`crates/intervade-node/src/link.rs`). Payloads are encoded
messages (`codec.py`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Protocol


class Link(Protocol):
    """A node's connection to the others."""

    def send(self, payload: bytes) -> None:
        """Sends `payload` to every other node (best effort: a transport may lose it)."""

    def receive(self, now: float) -> List[bytes]:
        """The payloads that arrived by true time `now`, in arrival order."""


@dataclass
class Traffic:
    """What a node sent and received (the Rust `Traffic`, same JSON keys)."""

    sent: int = 0
    sent_bytes: int = 0
    received: int = 0
    dropped: int = 0
    undecodable: int = 0
