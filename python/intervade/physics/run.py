"""The loop: every control step dt, read each body's state from the engine, give the swarm
the measured states (cooperative robots; intruders as random movers; obstacles added once),
decide, and let each body's controller track its command over the physics steps; then
account for the recorded true paths in continuous time."""

from __future__ import annotations

import functools
import math
import time
from dataclasses import asdict, dataclass
from typing import Any, Dict, Optional

import numpy as np

from intervade import Measured, Swarm, SwarmConfig

from .accounting import Decisions, account
from .declare import declared_config
from .scenario import Layout, Spec, layout
from .sensing import mover_state, noisy
from .tracking import measure_tracking
from .world import Model, Sphere, World

DT = 0.125


def horizon(model: Model) -> float:
    """Long enough for a decision to prove its braking tail: 2·dt + speed_max/accel_max
    (`docs/swarm.md`, braking continuation), rounded up to whole steps."""
    steps = math.ceil((2.0 * DT + model.speed_max / model.accel_max) / DT - 1e-9)
    return steps * DT


def base_config(spec: Spec, model: Model) -> SwarmConfig:
    return SwarmConfig(dt=DT, horizon=horizon(model), method=spec.method, seed=spec.seed, interval={"continuation": "brake", "buffer": spec.buffer})


@functools.lru_cache(maxsize=None)
def measured_bound(model: Model) -> Dict[str, Any]:
    """`measure_tracking(model)`, once per process."""
    return measure_tracking(model, DT)


@dataclass
class Result:
    metrics: Dict[str, Any]
    times: np.ndarray  # (T,)
    paths: np.ndarray  # (T, N, 3)
    radii: np.ndarray
    layout: Layout


def toward(position: np.ndarray, goal: np.ndarray, speed: float, planar: bool) -> np.ndarray:
    """An intruder's command: straight at `goal`, at `speed` until within 5 cm."""
    d = goal - position
    if planar:
        d[2] = 0.0
    dist = float(np.linalg.norm(d))
    s = speed if dist > 0.05 else 0.0
    return np.array([s, math.atan2(d[1], d[0]), 0.0 if planar else math.atan2(d[2], math.hypot(d[0], d[1]))])


def run(spec: Spec, bound: Optional[Dict[str, Any]] = None, world_hook=None) -> Result:
    """Runs `spec`. `bound`: the declared execution-error bound before `spec.bound_scale`
    (default: the model's measured one). `world_hook(world, step)` is called before each
    step's decision (tests plant disturbances with it)."""
    model = spec.body()
    lay = layout(spec)
    if model.planar:
        lay.starts[:, 2] = lay.goals[:, 2] = model.height()
    bound = measured_bound(model) if bound is None else bound
    declared = declared_config(base_config(spec, model), bound, spec.bound_scale, model.speed_max)
    config = declared.config
    limits = model.limits()
    rng = np.random.default_rng(spec.seed)
    world = World(model, lay.starts, lay.yaws, lay.obstacles, spec.effects)
    n, robots = len(lay.starts), lay.robots
    swarm = Swarm(config)
    commands = np.column_stack([np.zeros(n), lay.yaws, np.zeros(n)])
    ids = [swarm.add_agent(model.radius, limits, Measured.exact(0.0, lay.starts[k], 0.0, lay.yaws[k], 0.0), goal=lay.goals[k]) for k in range(robots)]
    sense = spec.sensing
    movers = [
        swarm.add_random_mover(model.radius, mover_state(0.0, lay.starts[k], np.zeros(3), sense, declared.intruder_limits.speed_max), declared.intruder_limits)
        for k in range(robots, n)
    ]
    obstacle_ids = [
        swarm.add_sphere(o.center, o.radius) if isinstance(o, Sphere) else swarm.add_box(o.min, o.max) for o in lay.obstacles
    ]
    entities = ids + movers + obstacle_ids
    decisions = Decisions(agents=list(range(robots)), horizon=config.horizon)
    arrival = np.full(robots, np.nan)
    fallbacks = proved = decided = 0
    decide_s = 0.0
    steps = math.ceil(spec.duration / DT - 1e-9)
    start = time.perf_counter()
    for step in range(steps):
        now = step * DT
        assert world.time == now, (world.time, now)  # the engine's clock is the swarm's
        if world_hook is not None:
            world_hook(world, step)
        p, v = world.positions(), world.velocities()
        measured = noisy(p, sense.position, rng)
        swarm.set_states(ids, np.column_stack([measured[:robots], commands[:robots]]), now, position_bound=sense.position)
        for k, mid in zip(range(robots, n), movers):
            swarm.set_random_mover(mid, mover_state(now, measured[k], noisy(v[k], sense.velocity, rng), sense, declared.intruder_limits.speed_max), declared.intruder_limits)
        t0 = time.perf_counter()
        outcome = swarm.decide(now)
        decide_s += time.perf_counter() - t0
        commands[:robots] = outcome.commands()
        for k in range(robots, n):
            commands[k] = toward(p[k], lay.goals[k], 0.8 * model.speed_max, model.planar)
        decisions.times.append(now)
        decisions.covers.append(
            np.array([[e != ids[a] and d.covers(e) for e in entities] for a, d in enumerate(outcome.decisions)], dtype=bool)
        )
        fallbacks += int(outcome.fallback().sum())
        proved += int(outcome.proved_free().sum())
        decided += robots
        first = len(world.times)
        world.command(commands)
        world.advance(DT)
        window = np.stack(world.path[first - 1 :])[:, :robots]
        inside = np.linalg.norm(window - lay.goals[:robots], axis=2) <= spec.goal_radius
        fresh = np.isnan(arrival) & inside.any(axis=0)
        arrival[fresh] = np.array(world.times[first - 1 :])[inside.argmax(axis=0)[fresh]]
        if not np.isnan(arrival).any():
            break
    wall = time.perf_counter() - start
    times, paths = world.trajectory()
    radii = np.full(n, model.radius)
    tally = account(times, paths, radii, lay.obstacles, decisions, counted=range(robots))
    reached = int((~np.isnan(arrival)).sum())
    metrics = {
        "scenario": spec.scenario,
        "model": spec.model,
        "method": spec.method,
        "robots": robots,
        "intruders": n - robots,
        "obstacles": len(lay.obstacles),
        "seed": spec.seed,
        "bound_scale": spec.bound_scale,
        "buffer": spec.buffer,
        "bound": {k: bound[k] for k in ("delay", "speed", "heading", "position", "position_rate")},
        "declared_execution": declared.execution,
        "horizon": config.horizon,
        "sensing": asdict(sense),
        "effects": asdict(spec.effects),
        "steps": step + 1,
        "time": round(world.time, 6),
        "collisions": tally.collisions,
        "violations": tally.violations,
        "min_separation": tally.min_separation,
        "reached": reached / robots,
        "makespan": float(np.nanmax(arrival)) if reached == robots else None,
        "fallbacks": fallbacks,
        "proved_free": proved / decided if decided else 0.0,
        "decide_ms_per_step": 1e3 * decide_s / (step + 1),
        "wall_s": wall,
        "episodes": tally.episodes[:50],
    }
    return Result(metrics, times, paths, radii, lay)
