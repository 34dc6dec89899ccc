"""The tracking error of a model's controller, measured on step responses in the engine:
scripted commands of the sizes the planner can ask in one step (`commands.py`), each given
at a step boundary and then held, on one body alone.

For each command `c_k` given at `t_k` and held until the next change, the deviation
`e_k(τ) = |p(t_k + τ) − p(t_k) − τ·v(c_k)|` of the true path from the commanded straight
path (from the true position at `t_k`, which the swarm is told within the sensing bound).
`E(τ)`, its maximum over all k, is enclosed by a tube `position + position_rate·τ`: the
slope of the least-squares line (not negative), then the least offset over every sample.
Also: the delay until a response starts (its velocity has moved 10% of the way toward the
new command; on the single steps from steady states: in the random sequence the body is
still answering the previous step, and its motion toward an earlier command is not a
delay), and the speed and heading error envelopes (heading: of the body for a ground
robot, of the velocity for a quadrotor moving at 20% of top speed or more). Every figure is
the measured maximum times `SAFETY`."""

from __future__ import annotations

from typing import Dict, List, Sequence

import numpy as np

from .commands import random_script, step_script, velocity
from .world import TIMESTEP, Model, World

#: Measured maxima are multiplied by this before being declared.
SAFETY = 1.5
#: How far the tube is measured (s): a command held this long after a single step.
TUBE_SPAN = 1.0


def run_script(model: Model, script: Sequence[np.ndarray], dt: float, height: float = 2.0):
    """One body from rest following `script` (one command per step): times (T,), true
    positions (T, 3), velocities (T, 3), headings (T,), the command in force (T, 3)."""
    world = World(model, np.array([[0.0, 0.0, height]]), np.array([0.0]))
    times, pos, vel, head, cmd = [world.time], [world.positions()[0]], [world.velocities()[0]], [world.headings()[0]], [world.commands[0]]
    for c in script:
        world.command(c[None, :])
        for _ in range(int(round(dt / TIMESTEP))):
            world.step()
            times.append(world.time)
            pos.append(world.positions()[0])
            vel.append(world.velocities()[0])
            head.append(world.headings()[0])
            cmd.append(c)
    return np.array(times), np.array(pos), np.array(vel), np.array(head), np.array(cmd)


def deviations(times, pos, cmd, span: float) -> np.ndarray:
    """E(τ) on the physics grid, τ = 0 .. span: the largest deviation from the commanded
    straight path over every held command (NaN where no command is held that long)."""
    n = int(round(span / TIMESTEP)) + 1
    worst = np.full(n, np.nan)
    # Start of each held command: where the command in force changes (the first sample of
    # a new command is the step after it was given; its window starts one sample before).
    changes = [0] + [i - 1 for i in range(1, len(cmd)) if not np.array_equal(cmd[i], cmd[i - 1])]
    ends = changes[1:] + [len(cmd) - 1]
    for start, end in zip(changes, ends):
        c = cmd[start + 1] if start + 1 < len(cmd) else cmd[start]
        k = min(end - start, n - 1)
        tau = times[start : start + k + 1] - times[start]
        e = np.linalg.norm(pos[start : start + k + 1] - pos[start] - tau[:, None] * velocity(c), axis=1)
        worst[: k + 1] = np.fmax(worst[: k + 1], e)
    return worst


def tube(worst: np.ndarray) -> Dict[str, float]:
    """position + position_rate·τ enclosing E(τ) (NaNs skipped)."""
    tau = np.arange(len(worst)) * TIMESTEP
    ok = ~np.isnan(worst)
    slope = max(float(np.polyfit(tau[ok], worst[ok], 1)[0]), 0.0)
    return {"position": float(np.max(worst[ok] - slope * tau[ok])), "position_rate": slope}


def delays(times, vel, cmd) -> List[float]:
    """For each change of command: time until the velocity has moved 10% of the way."""
    out = []
    for i in range(1, len(cmd)):
        if np.array_equal(cmd[i], cmd[i - 1]):
            continue
        dv = velocity(cmd[i]) - velocity(cmd[i - 1])
        size = float(np.linalg.norm(dv))
        if size < 1e-6:
            continue
        base = vel[i - 1]
        j = i
        while j < len(cmd) and np.array_equal(cmd[j], cmd[i]) and np.dot(vel[j] - base, dv) / size < 0.1 * size:
            j += 1
        if j < len(cmd) and np.array_equal(cmd[j], cmd[i]):
            out.append(float(times[j] - times[i - 1]))
    return out


def measure_tracking(model: Model, dt: float = 0.125, seed: int = 1, random_steps: int = 400) -> Dict[str, float]:
    """The declared execution-error bound of `model`'s controller: delay (s), speed (m/s),
    heading (rad), position (m), position_rate (m/s), each the measured maximum times
    `SAFETY`; also `safety`, the raw maxima under `measured` and E(τ) at a few τ under
    `deviation`."""
    limits = model.limits()
    hold = int(round(TUBE_SPAN / dt))
    runs = [
        run_script(model, step_script(limits, dt, model.planar, hold), dt),
        run_script(model, random_script(limits, dt, model.planar, random_steps, seed), dt),
    ]
    # The random sequence changes its command every step or two: no NaN below dt.
    worst = np.fmax.reduce([deviations(t, p, c, TUBE_SPAN) for t, p, v, h, c in runs])
    speed = heading = 0.0
    delay: List[float] = []
    for i, (t, p, v, h, c) in enumerate(runs):
        speed = max(speed, float(np.max(np.abs(np.linalg.norm(v, axis=1) - c[:, 0]))))
        if model.planar:
            heading = max(heading, float(np.max(np.abs(np.angle(np.exp(1j * (h - c[:, 1])))))))
        else:
            moving = (c[:, 0] >= 0.2 * limits.speed_max) & (np.linalg.norm(v, axis=1) > 1e-6)
            u, w = velocity(c[moving]), v[moving]
            cos = (u * w).sum(1) / (np.linalg.norm(u, axis=1) * np.linalg.norm(w, axis=1))
            heading = max(heading, float(np.max(np.arccos(np.clip(cos, -1.0, 1.0)))) if moving.any() else 0.0)
        if i == 0:
            delay += delays(t, v, c)
    measured = {"delay": max(delay), "speed": speed, "heading": heading, **tube(worst)}
    out = {k: SAFETY * x for k, x in measured.items()}
    out["safety"] = SAFETY
    out["measured"] = measured  # type: ignore[assignment]
    # E(τ) at a few times (s -> m), for the record.
    out["deviation"] = {f"{tau:g}": float(worst[int(round(tau / TIMESTEP))]) for tau in (0.025, 0.0625, 0.125, 0.25, 0.5, 0.75)}  # type: ignore[assignment]
    return out
