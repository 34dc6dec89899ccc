"""Scenarios of the physics world, as a spec (a dict of named fields, checked: an unknown
field, a wrong type, a negative or non-finite value is a `PhysicsError` naming the field)
and the layouts they build: the antipodal swap (a circle for ground robots, a sphere for
quadrotors), a crossing of two flows among static obstacles, and the swap with intruders
that drive straight through, ignoring everyone."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import Any, Dict, List, Mapping

import numpy as np

from .diffdrive import DiffDrive
from .errors import PhysicsError
from .quadrotor import Quadrotor
from .sensing import Sensing
from .world import Box, Effects, Model, Obstacle, Sphere

SCENARIOS = ("swap", "crossing", "intruders")
MODELS = {"diffdrive": DiffDrive, "quadrotor": Quadrotor}
METHODS = ("bisect", "orca", "potential-field")


@dataclass(frozen=True)
class Spec:
    """A run: what, with which model and method, for how long, and what differs from the
    model the bound was measured on (`effects`)."""

    scenario: str = "swap"
    model: str = "diffdrive"
    method: str = "bisect"
    robots: int = 8
    radius: float = 3.0  # m: the swap's circle or sphere; the crossing's half-length
    obstacles: int = 4  # crossing only
    intruders: int = 2  # intruders only
    duration: float = 40.0  # s of simulated time at most
    goal_radius: float = 0.15  # m: reached within this of the goal
    seed: int = 1
    bound_scale: float = 1.0  # the declared bound, times the measured one
    buffer: float = 0.1  # m: the swarm's interval.buffer (its clearance beyond the proof; its default)
    sensing: Sensing = field(default_factory=Sensing)
    effects: Effects = field(default_factory=Effects)

    def body(self) -> Model:
        return MODELS[self.model]()


def _number(name: str, x: Any, *, positive: bool = False, integer: bool = False) -> Any:
    if isinstance(x, bool) or not isinstance(x, (int, float)) or (integer and not isinstance(x, int)):
        raise PhysicsError(name, f"expected {'an integer' if integer else 'a number'}, got {type(x).__name__} {x!r}")
    if not math.isfinite(x):
        raise PhysicsError(name, f"must be finite, got {x!r}")
    if x < 0 or (positive and x == 0):
        raise PhysicsError(name, f"must be {'> 0' if positive else '>= 0'}, got {x!r}")
    return x


def _table(name: str, cls: type, value: Any, check) -> Any:
    if not isinstance(value, Mapping):
        raise PhysicsError(name, f"expected a table (dict) of fields, got {type(value).__name__}")
    known = {f.name for f in fields(cls)}
    for key in value:
        if key not in known:
            raise PhysicsError(f"{name}.{key}", f"unknown field (known: {', '.join(sorted(known))})")
    return cls(**{k: check(f"{name}.{k}", k, v) for k, v in value.items()})


def _effect(name: str, key: str, v: Any) -> Any:
    if key == "wind":
        if not isinstance(v, (list, tuple)) or len(v) != 3:
            raise PhysicsError(name, f"expected 3 numbers (N, world frame), got {v!r}")
        return tuple(_finite(f"{name}[{i}]", x) for i, x in enumerate(v))
    if key == "wind_start":
        return _finite(name, v)
    return _number(name, v, positive=(key == "strength"))


def _finite(name: str, x: Any) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
        raise PhysicsError(name, f"expected a finite number, got {x!r}")
    return float(x)


def parse(spec: Mapping[str, Any]) -> Spec:
    """A checked `Spec` from a dict (missing fields keep their defaults); errors name the
    field as `scenario.<field>`."""
    if not isinstance(spec, Mapping):
        raise PhysicsError("scenario", f"expected a table (dict) of fields, got {type(spec).__name__}")
    known = {f.name for f in fields(Spec)}
    out: Dict[str, Any] = {}
    for key, v in spec.items():
        name = f"scenario.{key}"
        if key not in known:
            raise PhysicsError(name, f"unknown field (known: {', '.join(sorted(known))})")
        if key in ("scenario", "model", "method"):
            choices = {"scenario": SCENARIOS, "model": tuple(MODELS), "method": METHODS}[key]
            if v not in choices:
                raise PhysicsError(name, f"expected one of {', '.join(choices)}, got {v!r}")
            out[key] = v
        elif key in ("robots", "obstacles", "intruders", "seed"):
            out[key] = _number(name, v, integer=True, positive=(key == "robots"))
        elif key == "sensing":
            out[key] = _table(name, Sensing, v, lambda n, k, x: float(_number(n, x)))
        elif key == "effects":
            out[key] = _table(name, Effects, v, lambda n, k, x: _effect(n, k, x))
        else:
            out[key] = float(_number(name, v, positive=key in ("radius", "duration", "goal_radius")))
    return replace(Spec(), **out)


@dataclass
class Layout:
    """Where everyone starts and goes: cooperative robots first, then intruders."""

    starts: np.ndarray  # (N, 3)
    goals: np.ndarray  # (N, 3)
    robots: int  # the first `robots` rows are cooperative
    obstacles: List[Obstacle]

    @property
    def yaws(self) -> np.ndarray:
        d = self.goals - self.starts
        return np.arctan2(d[:, 1], d[:, 0])


def fibonacci_sphere(n: int, r: float) -> np.ndarray:
    golden = math.pi * (3.0 - math.sqrt(5.0))
    z = 1.0 - 2.0 * (np.arange(n) + 0.5) / n
    h, a = np.sqrt(1.0 - z * z), golden * np.arange(n)
    return r * np.column_stack([h * np.cos(a), h * np.sin(a), z])


def layout(spec: Spec) -> Layout:
    """The scenario's starts, goals and obstacles. Quadrotors fly around a centre at
    `radius + 1` m above the floor; ground robots drive on it."""
    model, n, r = spec.body(), spec.robots, spec.radius
    centre = np.array([0.0, 0.0, 0.0 if model.planar else r + 1.0])
    obstacles: List[Obstacle] = []
    if spec.scenario in ("swap", "intruders"):
        if model.planar:
            a = 2.0 * math.pi * np.arange(n) / n
            p = r * np.column_stack([np.cos(a), np.sin(a), np.zeros(n)])
        else:
            p = fibonacci_sphere(n, r)
        starts, goals = centre + p, centre - p
    else:  # crossing: two perpendicular flows through the centre, robots 1 m apart in a flow
        a_count = (n + 1) // 2
        rows = []
        for flow, count in ((0, a_count), (1, n - a_count)):
            for i in range(count):
                lateral = (i - (count - 1) / 2.0) * 1.0
                s = np.array([-r, lateral, 0.0]) if flow == 0 else np.array([lateral, -r, 0.0])
                g = np.array([r, lateral, 0.0]) if flow == 0 else np.array([lateral, r, 0.0])
                rows.append((centre + s, centre + g))
        starts = np.array([s for s, _ in rows])
        goals = np.array([g for _, g in rows])
        # Pillars on a ring around the crossing, off the flows' centre lines.
        for k in range(spec.obstacles):
            ang = math.pi / 4 + 2.0 * math.pi * k / max(spec.obstacles, 1)
            c = centre + 1.6 * np.array([math.cos(ang), math.sin(ang), 0.0])
            if model.planar:
                obstacles.append(Box((c[0] - 0.2, c[1] - 0.2, -0.5), (c[0] + 0.2, c[1] + 0.2, 0.5)))
            else:
                obstacles.append(Sphere(tuple(c), 0.3))
    robots = len(starts)
    if spec.scenario == "intruders":
        extra_s, extra_g = [], []
        for i in range(spec.intruders):
            # Across the swap along a diameter between two robots' starts, each starting
            # 1.5 m further out than the last, so that they pass the centre one by one.
            ang = math.pi / n + math.pi * i / max(spec.intruders, 1)
            d = np.array([math.cos(ang), math.sin(ang), 0.0])
            extra_s.append(centre - (r + 1.0 + 1.5 * i) * d)
            extra_g.append(centre + (r + 1.0) * d)
        if extra_s:
            starts = np.vstack([starts, extra_s])
            goals = np.vstack([goals, extra_g])
    return Layout(starts, goals, robots, obstacles)
