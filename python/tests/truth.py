"""Random decision problems with secondaries of every type, true motions their models admit,
and exact continuous-time distances: the Python twin of the core's tests/common/."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np

import intervade as iv

Vec = np.ndarray


def min_distance_linear(dp: Vec, dv: Vec, duration: float) -> float:
    """Smallest |dp + t dv| for t in [0, duration] (exact, clamped stationary point)."""
    a = float(dv @ dv)
    t = 0.0 if a == 0.0 else min(max(-float(dp @ dv) / a, 0.0), duration)
    return float(np.linalg.norm(dp + dv * t))


def direction(yaw: float, pitch: float) -> Vec:
    """d(yaw, pitch) = (cos p cos y, cos p sin y, sin p)."""
    return np.array([math.cos(pitch) * math.cos(yaw), math.cos(pitch) * math.sin(yaw), math.sin(pitch)])


class Rng:
    """Uniform draws where a third land exactly on a bound (extremes break enclosures)."""

    def __init__(self, seed: int) -> None:
        self.g = np.random.default_rng(seed)

    def range(self, lo: float, hi: float) -> float:
        k = int(self.g.integers(6))
        if k == 0:
            return lo
        if k == 1:
            return hi
        return lo + (hi - lo) * float(self.g.random())

    def uniform(self, lo: float, hi: float) -> float:
        return float(self.g.uniform(lo, hi))


@dataclass
class Truth:
    """One secondary: its model for the core, and what its true motions may be."""

    kind: str
    radius: float
    secondary: iv.Secondary
    # Parameters of the true motions, by kind.
    center: Optional[Vec] = None
    box: Optional[Tuple[Vec, Vec]] = None
    position: Optional[Sequence[Tuple[float, float]]] = None
    velocity: Optional[Sequence[Tuple[float, float]]] = None
    points: Optional[List[Tuple[float, Tuple[float, float, float]]]] = None
    tolerance: float = 0.0
    sensed: Optional[dict] = None
    limits: Optional[iv.Limits] = None
    dt: float = 0.0
    shared: Optional[iv.Command] = None
    # A cooperative mover that brakes after its shared step (the protocol's contingency).
    brakes_after: bool = False


def segments_of(truth: Truth, rng: Rng, horizon: float) -> List[Tuple[float, float, Vec, Vec]]:
    """A true motion as straight pieces (t0, t1, position at t0, velocity)."""
    k = truth.kind
    if k == "sphere":
        return [(0.0, horizon, truth.center, np.zeros(3))]
    if k == "constant_velocity":
        p = np.array([rng.range(*i) for i in truth.position])
        v = np.array([rng.range(*i) for i in truth.velocity])
        return [(0.0, horizon, p, v)]
    if k == "waypoints":
        off = np.array([rng.range(-1.0, 1.0) for _ in range(3)]) * truth.tolerance
        cuts = [0.0] + [t for t, _ in truth.points if 0.0 < t < horizon] + [horizon]
        out = []
        for a, b in zip(cuts, cuts[1:]):
            pa, pb = position_at(truth.points, a), position_at(truth.points, b)
            out.append((a, b, pa + off, (pb - pa) / (b - a)))
        return out
    # Random and cooperative movers.
    s, lim, dt = truth.sensed, truth.limits, truth.dt
    clip = lambda i, lo, hi: (max(i[0], lo), min(i[1], hi))  # noqa: E731
    p = np.array([rng.range(*i) for i in s["position"]])
    speed = rng.range(*clip(s["speed"], lim.speed_min, lim.speed_max))
    yaw = rng.range(*s["yaw"])
    pitch = rng.range(*clip(s["pitch"], -lim.pitch_max, lim.pitch_max))
    out = []
    step = 0
    while step * dt < horizon:
        if step == 0 and truth.shared is not None:
            speed, yaw, pitch = truth.shared.speed, truth.shared.yaw, truth.shared.pitch
        elif truth.brakes_after:
            speed = max(speed - lim.accel_max * dt, lim.speed_min)
        else:
            speed = min(max(speed + rng.range(-1, 1) * lim.accel_max * dt, lim.speed_min), lim.speed_max)
            yaw += rng.range(-1, 1) * lim.yaw_rate_max * dt
            pitch = min(max(pitch + rng.range(-1, 1) * lim.pitch_rate_max * dt, -lim.pitch_max), lim.pitch_max)
        t0, t1 = step * dt, min((step + 1) * dt, horizon)
        v = direction(yaw, pitch) * speed
        out.append((t0, t1, p, v))
        p = p + v * (t1 - t0)
        step += 1
    return out


def position_at(points, t: float) -> Vec:
    """Position on the piecewise-linear path of timed waypoints at time t."""
    ts = [w[0] for w in points]
    if t <= ts[0]:
        return np.array(points[0][1], dtype=float)
    for (ta, pa), (tb, pb) in zip(points, points[1:]):
        if ta <= t < tb:
            pa, pb = np.array(pa, dtype=float), np.array(pb, dtype=float)
            return pa + (pb - pa) * ((t - ta) / (tb - ta))
    return np.array(points[-1][1], dtype=float)


def min_distance_to_aabb(p: Vec, v: Vec, lo: Vec, hi: Vec, horizon: float) -> float:
    """Least distance over [0, horizon] from p + t v to the box [lo, hi], exactly: between
    the times the point crosses a face plane, the squared distance is one quadratic in t."""
    cuts = {0.0, horizon}
    for i in range(3):
        if abs(v[i]) > 1e-300:
            for b in (lo[i], hi[i]):
                t = (b - p[i]) / v[i]
                if 0.0 < t < horizon:
                    cuts.add(t)
    cuts = sorted(cuts)
    best = math.inf
    for a, b in zip(cuts, cuts[1:] or cuts):
        m = 0.5 * (a + b)
        # On this piece each axis is either inside its slab or beyond one fixed face.
        qa = qb = 0.0
        for i in range(3):
            x = p[i] + v[i] * m
            face = lo[i] if x < lo[i] else hi[i] if x > hi[i] else None
            if face is not None:
                d0 = p[i] - face
                qa, qb = qa + v[i] * v[i], qb + d0 * v[i]
        ts = [a, b] + ([-qb / qa] if qa > 0.0 and a < -qb / qa < b else [])
        for t in ts:
            q = p + v * t
            best = min(best, float(np.linalg.norm(q - np.clip(q, lo, hi))))
    return best


def primary_path(p: Vec, c: iv.Command, dt: float, horizon: float, brake=None) -> List[Tuple[float, float, Vec, Vec]]:
    """The primary's true path under command c from p: held over the horizon, or, with
    brake = (accel, speed_min), held one step and then slower by accel·dt a step down to
    speed_min, heading held (commands are held a step)."""
    v = np.array(c.velocity())
    if brake is None:
        return [(0.0, horizon, p, v)]
    accel, speed_min = brake
    d, speed, out, step = direction(c.yaw, c.pitch), c.speed, [], 0
    while step * dt < horizon:
        if step > 0:
            speed = max(speed - accel * dt, speed_min)
        t0, t1 = step * dt, min((step + 1) * dt, horizon)
        out.append((t0, t1, p, d * speed))
        p = p + d * (speed * (t1 - t0))
        step += 1
    return out


def min_distance(primary, truth: Truth, rng: Rng, horizon: float) -> float:
    """Least distance over the primary's path (pieces from `primary_path`) and one true
    motion of the secondary (its surface for a box, its centre otherwise), piece by piece."""
    if truth.kind == "aabb":
        lo, hi = truth.box
        return min(min_distance_to_aabb(p0, v, lo, hi, t1 - t0) for t0, t1, p0, v in primary)
    best = math.inf
    for s0, s1, q0, w in segments_of(truth, rng, horizon):
        for t0, t1, p0, v in primary:
            a, b = max(t0, s0), min(t1, s1)
            if a <= b:
                best = min(best, min_distance_linear(p0 + v * (a - t0) - (q0 + w * (a - s0)), v - w, b - a))
    return best
