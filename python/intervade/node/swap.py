"""The fleet's scenario (`crates/intervade-node/src/swap.rs`): an antipodal swap in 3D,
RVO2-3D's Sphere in small. `robots` robots evenly spread on a sphere (a Fibonacci lattice)
each fly to the opposite point."""

from __future__ import annotations

import math
from dataclasses import dataclass

from intervade import Limits, Robot, SwarmConfig

from .errors import NodeError
from .trajectory import Vec3, scale


@dataclass(frozen=True)
class Swap:
    """Robots, radius of the sphere they start on (m), body radius (m), top speed (m/s,
    holonomic limits), step (s: every robot decides once per step on its own clock),
    look-ahead of the proof (s) and the seed of the priorities' hash (the Rust `Swap`'s JSON)."""

    robots: int = 30
    sphere_radius: float = 8.0
    radius: float = 0.4
    speed: float = 1.0
    dt: float = 0.125
    horizon: float = 0.25
    seed: int = 5

    def config(self) -> SwarmConfig:
        """The protocol's settings: bisect, the library's defaults otherwise."""
        return SwarmConfig(dt=self.dt, horizon=self.horizon, seed=self.seed)

    def start(self, id: int) -> Vec3:
        """Robot `id`'s start."""
        n = float(self.robots)
        golden = math.pi * (3.0 - math.sqrt(5.0))
        z = 1.0 - 2.0 * (id + 0.5) / n
        rho = math.sqrt(1.0 - z * z)
        phi = golden * id
        return scale((rho * math.cos(phi), rho * math.sin(phi), z), self.sphere_radius)

    def robot(self, id: int) -> Robot:
        """Robot `id` (its goal: the opposite point)."""
        if not 0 <= id < self.robots:
            raise NodeError("robot", f"id {id} is not below robots = {self.robots}")
        limits = Limits.holonomic(self.speed, self.dt)
        return Robot(id, self.radius, limits, goal=scale(self.start(id), -1.0), config=self.config())
