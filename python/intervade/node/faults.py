"""Faults injected at the transport layer, on the receiving side
(`crates/intervade-node/src/faults.rs`, the same draws): each message arrives `latency` plus
a uniform jitter in `[0, jitter]` after it was received from the wire, or is lost with
probability `loss`, independently for each receiver; jitter reorders them."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List, Optional, Tuple

from .errors import NodeError
from .link import Link, Traffic
from .rng import XorShift


@dataclass(frozen=True)
class Faults:
    """Latency (s), jitter (s) and loss (probability) of every link."""

    latency: float = 0.0
    jitter: float = 0.0
    loss: float = 0.0

    def validate(self) -> None:
        """Every field finite and >= 0, `loss <= 1`."""
        for field in ("latency", "jitter", "loss"):
            x = getattr(self, field)
            if not math.isfinite(x) or x < 0.0:
                raise NodeError(f"faults.{field}", f"must be finite and >= 0, got {x}")
        if self.loss > 1.0:
            raise NodeError("faults.loss", f"must be at most 1, got {self.loss}")


class Faulty:
    """A link whose received messages suffer `faults`, drawn from `seed`."""

    def __init__(self, inner: Link, faults: Faults, seed: int) -> None:
        faults.validate()
        self.inner = inner
        self.faults = faults
        self._dice = XorShift(seed)
        self._held: List[Tuple[float, bytes]] = []
        self.traffic = Traffic()

    def count_undecodable(self) -> None:
        self.traffic.undecodable += 1

    def next_delivery(self) -> Optional[float]:
        """When the next held message is due, if any."""
        return min((h[0] for h in self._held), default=None)

    def send(self, payload: bytes) -> None:
        self.traffic.sent += 1
        self.traffic.sent_bytes += len(payload)
        self.inner.send(payload)

    def receive(self, now: float) -> List[bytes]:
        f = self.faults
        for payload in self.inner.receive(now):
            if self._dice.unit() < f.loss:
                self.traffic.dropped += 1
                continue
            self.traffic.received += 1
            self._held.append((now + f.latency + f.jitter * self._dice.unit(), payload))
        due = [h for h in self._held if h[0] <= now]
        self._held = [h for h in self._held if h[0] > now]
        due.sort(key=lambda h: h[0])
        return [h[1] for h in due]
