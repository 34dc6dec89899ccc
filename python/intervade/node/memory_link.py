"""An in-process transport for tests in virtual time (`crates/intervade-node/src/memory_link.rs`):
every node's sends go to every other node's queue at once (faults are added by `Faulty`, as
on a real transport)."""

from __future__ import annotations

from typing import List


class MemoryBus:
    """The queues of a group of nodes."""

    def __init__(self) -> None:
        self.queues: List[List[bytes]] = []

    def join(self) -> "MemoryLink":
        """A new node's link."""
        self.queues.append([])
        return MemoryLink(self, len(self.queues) - 1)


class MemoryLink:
    """One node's end of a `MemoryBus`."""

    def __init__(self, bus: MemoryBus, me: int) -> None:
        self.bus = bus
        self.me = me

    def send(self, payload: bytes) -> None:
        for k, q in enumerate(self.bus.queues):
            if k != self.me:
                q.append(payload)

    def receive(self, now: float) -> List[bytes]:
        q = self.bus.queues[self.me]
        out, q[:] = list(q), []
        return out
