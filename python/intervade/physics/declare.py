"""The one place where the physics world hands its measured execution-error bound to
intervade (the bound of `tracking.measure_tracking`, scaled).

Today the core knows no execution error, so the bound goes where it is sound with what
exists: each body strays from its commanded straight path by at most
`reach = position + position_rate·horizon + delay·2·speed_max` (the tube over the horizon,
and a delay in which the body may still move at the old velocity, up to 2·speed_max away
from the new one). Each cooperative robot is declared `reach` larger than its body: a pair
of robots then keeps `2·reach` more apart (both stray), a robot and an obstacle or an
intruder (a random mover, which cannot stray from its model) `reach`. This is a margin of
`2·reach` per pair, split per body, rather than the config's `margin` (one number added to
every pair): ORCA's proposal, by which the interval methods rank their choice, does not
see the margin and keeps proposing commands the margin refuses, so more decisions end
without a proof (measured on the 8 diff-drive robots of the 3 m circle swap, seed 1: with
the margin 77 fallback steps, 8 of 8 home in 30.4 s; with the radius no fallback, 38.1 s).
The speed and heading errors are not declared here: their effect on position is inside
the measured tube; the core will enclose them itself once `ExecutionError{delay, speed,
heading, position, position_rate}` exists in the interval config (then this function
passes the scaled bound there instead).

Intruders are random movers within limits of their own; a body's true speed may exceed its
commanded top speed by the speed error, so the declared top speed of an intruder grows by
it."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

from intervade import Limits, SwarmConfig

from .errors import PhysicsError

FIELDS = ("delay", "speed", "heading", "position", "position_rate")


@dataclass(frozen=True)
class Declared:
    config: SwarmConfig
    #: Added to each cooperative robot's body radius when it is given to the swarm (m).
    inflation: float
    #: How the swarm is told an intruder may move (random, holonomic).
    intruder_limits: Limits


def declared_config(base: SwarmConfig, bound: Mapping[str, float], scale: float, speed_max: float) -> Declared:
    """`base` with `bound` (the five fields of `FIELDS`) times `scale` declared; `speed_max`:
    the robots' top speed (m/s)."""
    for name in FIELDS:
        x = bound.get(name)
        if not isinstance(x, (int, float)) or not math.isfinite(x) or x < 0:
            raise PhysicsError(f"bound.{name}", f"must be a finite number >= 0, got {x!r}")
    if not math.isfinite(scale) or scale < 0:
        raise PhysicsError("bound_scale", f"must be a finite number >= 0, got {scale!r}")
    b = {k: scale * float(bound[k]) for k in FIELDS}
    reach = b["position"] + b["position_rate"] * base.horizon + b["delay"] * 2.0 * speed_max
    return Declared(base, reach, Limits.holonomic(speed_max + b["speed"], base.dt))
