"""The one place where the physics world hands its measured execution-error bound to
intervade (the bound of `tracking.measure_tracking`, scaled): the core's declared
`ExecutionError` (`SwarmConfig(interval={"execution": ...})`, docs/guarantee.md "Execution
error"), which each robot's messages carry to its neighbours.

What is declared is the measured tube alone: `position` and `position_rate`, the deviation
of the true path from the commanded straight path from the true position at each command
(`tracking.py`: `E(τ)`). That deviation already holds the delay, the speed and the heading
errors' effect on the position, as measured, so the core is given `delay`, `speed` and
`heading` 0: declaring them too would count their effect twice (the measured speed and
heading errors include the step itself, right after a new command, and widening every
command box by them, up to 0.7 rad for the quadrotor, leaves little to prove).

Intruders are random movers within limits of their own; a body's true speed may exceed its
commanded top speed by the speed error, so the declared top speed of an intruder grows by
it."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict, Mapping

from intervade import Limits, SwarmConfig

from .errors import PhysicsError

FIELDS = ("delay", "speed", "heading", "position", "position_rate")


@dataclass(frozen=True)
class Declared:
    config: SwarmConfig
    #: The execution error declared to the core (the five fields of `FIELDS`).
    execution: Dict[str, float]
    #: How the swarm is told an intruder may move (random, holonomic).
    intruder_limits: Limits


def declared_config(base: SwarmConfig, bound: Mapping[str, float], scale: float, speed_max: float) -> Declared:
    """`base` with the tube of `bound` (the five fields of `FIELDS`) times `scale` declared as
    its execution error; `speed_max`: the robots' top speed (m/s)."""
    for name in FIELDS:
        x = bound.get(name)
        if not isinstance(x, (int, float)) or not math.isfinite(x) or x < 0:
            raise PhysicsError(f"bound.{name}", f"must be a finite number >= 0, got {x!r}")
    if not math.isfinite(scale) or scale < 0:
        raise PhysicsError("bound_scale", f"must be a finite number >= 0, got {scale!r}")
    b = {k: scale * float(bound[k]) for k in FIELDS}
    execution = {"delay": 0.0, "speed": 0.0, "heading": 0.0, "position": b["position"], "position_rate": b["position_rate"]}
    config = base.replace(interval={"execution": execution})
    return Declared(config, execution, Limits.holonomic(speed_max + b["speed"], base.dt))
