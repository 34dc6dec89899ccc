"""Sensing from the engine: true positions and velocities with uniform noise strictly
inside declared per-axis bounds, given to the swarm as boxes of those bounds (`Measured`)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from intervade import Measured


@dataclass(frozen=True)
class Sensing:
    """Per-axis noise bounds: position (m), velocity (m/s)."""

    position: float = 0.01
    velocity: float = 0.02


def noisy(true: np.ndarray, bound: float, rng: np.random.Generator) -> np.ndarray:
    """`true` plus uniform noise within ±bound (1e-9 inside, so that rounding `true + noise`
    stays in the box)."""
    if bound <= 0.0:
        return true.copy()
    return true + rng.uniform(-(bound - 1e-9), bound - 1e-9, true.shape)


def mover_state(now: float, position: np.ndarray, velocity: np.ndarray, sensing: Sensing, speed_max: float) -> Measured:
    """A non-cooperative body's measured state: its position box and the speed interval of
    its measured velocity; any heading (it is declared holonomic, so heading does not
    bound its reach). The speed interval is cut at its declared `speed_max` (the swarm refuses
    a random mover sensed faster than its limits): a truth above it is outside the model,
    which the accounting would show as contacts nobody was covered for."""
    p, v = position, velocity
    s = float(np.linalg.norm(v))
    ds = math.sqrt(3.0) * sensing.velocity
    box = [(x - sensing.position, x + sensing.position) for x in p]
    return Measured(now, box, speed=(min(max(s - ds, 0.0), speed_max), min(s + ds, speed_max)), yaw=(-math.pi, math.pi), pitch=(-math.pi / 2, math.pi / 2))
