"""A body's true path: straight segments, each a velocity held from its start time (true
time, the fleet's clock without any offset). What the accounting checks
(`crates/intervade-node/src/trajectory.rs`)."""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from typing import Any, Dict, Optional, Sequence, Tuple

Vec3 = Tuple[float, float, float]


def add(a: Vec3, b: Vec3) -> Vec3:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a: Vec3, b: Vec3) -> Vec3:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(a: Vec3, k: float) -> Vec3:
    return (a[0] * k, a[1] * k, a[2] * k)


def dot(a: Vec3, b: Vec3) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a: Vec3) -> float:
    """Euclidean length; `math.hypot` where the squares underflow (as `Vec3::norm`)."""
    d = dot(a, a)
    return math.sqrt(d) if d >= 1e-290 else math.hypot(*a)


def vec_dict(v: Vec3) -> Dict[str, float]:
    """The serde form of an `intervade::Vec3`."""
    return {"x": v[0], "y": v[1], "z": v[2]}


def vec_of(d: Dict[str, Any]) -> Vec3:
    return (float(d["x"]), float(d["y"]), float(d["z"]))


@dataclass(frozen=True)
class Segment:
    """From `time` on (until the next segment) the body moves at `velocity` from `position`."""

    time: float
    position: Vec3
    velocity: Vec3

    def position_at(self, t: float) -> Vec3:
        """Position at `t` (`t >= time`)."""
        return add(self.position, scale(self.velocity, t - self.time))

    def to_dict(self) -> Dict[str, Any]:
        return {"time": self.time, "position": vec_dict(self.position), "velocity": vec_dict(self.velocity)}

    @staticmethod
    def from_dict(d: Dict[str, Any]) -> "Segment":
        return Segment(float(d["time"]), vec_of(d["position"]), vec_of(d["velocity"]))


def segment_at(path: Sequence[Segment], t: float, times: Optional[Sequence[float]] = None) -> Optional[Segment]:
    """The segment in force at `t` (the last one starting at or before it), if any; `times`:
    the segments' start times, if the caller keeps them."""
    i = bisect.bisect_right(times if times is not None else [s.time for s in path], t)
    return path[i - 1] if i > 0 else None
