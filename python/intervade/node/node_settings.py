"""How a node measures, what it assumes of the clocks, and whether it lies
(`NodeSettings` and `check_settings` of `crates/intervade-node/src/node.rs`)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .errors import NodeError


@dataclass(frozen=True)
class NodeSettings:
    """`clock_offset`: bound on the difference between any two robots' clocks (s), what every
    decision assumes; `own_offset`: this node's clock minus true time (s, injected; every
    pair stays within `clock_offset` when each is within ±clock_offset/2);
    `position_noise`: half-width (m) of the box its position is measured in;
    `tolerance`: distance to the goal (m) at which it counts as home; `lie`: the negative
    control (it says it stays parked where it started, its messages carrying that state and a
    stop, but drives straight to its goal at top speed);
    `seed`: of its measurement noise."""

    clock_offset: float
    own_offset: float
    position_noise: float
    tolerance: float
    lie: bool
    seed: int


def check_settings(s: NodeSettings, dt: float) -> None:
    """Checks a node's settings against the protocol's step `dt`."""
    for field in ("clock_offset", "position_noise", "tolerance"):
        x = getattr(s, field)
        if not math.isfinite(x) or x < 0.0:
            raise NodeError(f"node.{field}", f"must be finite and >= 0, got {x}")
    if not math.isfinite(s.own_offset) or 2.0 * abs(s.own_offset) > s.clock_offset:
        raise NodeError(
            "node.own_offset",
            f"must be within ±clock_offset/2 = ±{s.clock_offset / 2.0} s, got {s.own_offset}",
        )
    if s.clock_offset >= dt:
        raise NodeError("node.clock_offset", f"must be below the step dt = {dt} s, got {s.clock_offset}")
