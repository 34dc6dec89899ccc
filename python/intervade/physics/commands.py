"""Commands as velocities, and the scripted command sequences of the step responses: every
change one step of the planner's limits allows (speed by accel_max·dt, yaw by
yaw_rate_max·dt, pitch by pitch_rate_max·dt), held one step or longer."""

from __future__ import annotations

from typing import List

import numpy as np

from intervade import Limits


def velocity(command: np.ndarray) -> np.ndarray:
    """World velocities (N, 3) of commands (N, 3: speed, yaw, pitch)."""
    s, yaw, pitch = command[..., 0], command[..., 1], command[..., 2]
    return np.stack([s * np.cos(pitch) * np.cos(yaw), s * np.cos(pitch) * np.sin(yaw), s * np.sin(pitch)], axis=-1)


def step_script(limits: Limits, dt: float, planar: bool, hold: int) -> List[np.ndarray]:
    """Single largest steps from steady states, each then held `hold` steps: speed up from
    rest and from cruise, slow down, turn left and right at cruise and at rest, and (3D)
    pitch up and down. One command per step."""
    ds, dy, dp = limits.accel_max * dt, limits.yaw_rate_max * dt, limits.pitch_rate_max * dt
    cruise = limits.speed_max - ds
    out: List[np.ndarray] = []

    def held(c):
        out.extend([np.array(c, dtype=float)] * hold)

    held((0.0, 0.0, 0.0))
    held((ds, 0.0, 0.0))
    for s in np.arange(2 * ds, cruise + 1e-9, ds):  # ramp at the limit to cruise
        out.append(np.array((s, 0.0, 0.0)))
    held((cruise, 0.0, 0.0))
    held((cruise + ds, 0.0, 0.0))
    held((cruise, 0.0, 0.0))
    held((cruise, dy, 0.0))
    held((cruise, 0.0, 0.0))
    if not planar:
        held((cruise, 0.0, dp))
        held((cruise, 0.0, 0.0))
        held((cruise, 0.0, -dp))
        held((cruise, 0.0, 0.0))
    for s in np.arange(cruise - ds, -1e-9, -ds):  # brake at the limit
        out.append(np.array((max(s, 0.0), 0.0, 0.0)))
    held((0.0, 0.0, 0.0))
    held((0.0, -dy, 0.0))
    return out


def random_script(limits: Limits, dt: float, planar: bool, steps: int, seed: int) -> List[np.ndarray]:
    """`steps` commands, each one step of the limits from the last: every component moves by
    -max, 0 or +max at random (held within the speed and pitch ranges), so runs of
    same-signed steps (sustained acceleration, turns at the rate limit) and reversals occur."""
    rng = np.random.default_rng(seed)
    c = np.array((0.0, 0.0, 0.0))
    out = []
    size = np.array((limits.accel_max * dt, limits.yaw_rate_max * dt, 0.0 if planar else limits.pitch_rate_max * dt))
    for _ in range(steps):
        c = c + size * rng.choice((-1.0, 0.0, 1.0, 1.0), 3)  # biased up so it also moves fast
        c[0] = min(max(c[0], limits.speed_min), limits.speed_max)
        c[2] = min(max(c[2], -limits.pitch_max), limits.pitch_max)
        out.append(c.copy())
    return out
