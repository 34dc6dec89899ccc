"""Continuous-time accounting of a physics run, at the physics resolution: the rules of
`intervade.node.accounting` (the Rust fleet's), on paths sampled at every MuJoCo step.

Between two samples a body moves straight, so the least distance of a pair over each
piece is exact (closest approach of two linear motions). A pair is in contact on a piece
when its distance is below the sum of radii; a contact episode is a run of such pieces. An
episode is a guarantee violation when, on one of its pieces, a decision of either body
covers the pair (`AgentDecision.covers`: proved free, the other not taken as yielding) and
is in force (the body's last decision at or before the piece's start) and the piece starts
within that decision's horizon. Obstacles: a sphere is exact the same way; a box is checked
at the samples (a body moves a few mm between them)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence

import numpy as np

from .world import Box, Obstacle, Sphere


def segment_origin_distance(e0: np.ndarray, e1: np.ndarray) -> np.ndarray:
    """Least distance from the origin to the segments [e0, e1] (rows)."""
    d = e1 - e0
    dd = (d * d).sum(-1)
    t = np.clip(-(e0 * d).sum(-1) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    return np.linalg.norm(e0 + t[..., None] * d, axis=-1)


def box_distance(p: np.ndarray, box: Box) -> np.ndarray:
    """Distance from points (rows) to an axis-aligned box (0 inside)."""
    lo, hi = np.array(box.min), np.array(box.max)
    return np.linalg.norm(np.maximum(np.maximum(lo - p, p - hi), 0.0), axis=-1)


@dataclass
class Decisions:
    """Every decision of the run: `times` (K,) and, per decision step, `covers[k]` (A, E) bool:
    whether agent a's decision covers entity e (bodies first, in the world's order, then
    obstacles)."""

    agents: Sequence[int]  # body index of each cooperative agent
    horizon: float
    times: List[float] = field(default_factory=list)
    covers: List[np.ndarray] = field(default_factory=list)

    def in_force(self, t: np.ndarray) -> np.ndarray:
        """Index of the decision in force at each time `t` (-1: none yet)."""
        k = np.searchsorted(np.array(self.times), t + 1e-9, side="right") - 1
        return k


@dataclass
class Tally:
    collisions: int = 0
    violations: int = 0
    min_separation: float = float("inf")  # least distance / sum of radii
    episodes: List[Dict[str, object]] = field(default_factory=list)


def episodes(contact: np.ndarray, covered: np.ndarray) -> tuple:
    """Contact episodes (runs of True) and how many of them hold a covered piece."""
    if not contact.any():
        return 0, 0, []
    edges = np.diff(np.concatenate([[0], contact.astype(np.int8), [0]]))
    starts, ends = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]
    hit = [bool(covered[a:b].any()) for a, b in zip(starts, ends)]
    return len(starts), sum(hit), list(zip(starts.tolist(), ends.tolist(), hit))


def account(times: np.ndarray, paths: np.ndarray, radii: np.ndarray, obstacles: Sequence[Obstacle], decisions: Decisions, counted: Optional[Sequence[int]] = None) -> Tally:
    """`paths` (T, N, 3) at `times` (T,); `radii` (N,); `counted`: the bodies whose contacts
    count (default all; pairs of two uncounted bodies are skipped: intruders ignoring each
    other are not the swarm's)."""
    n = paths.shape[1]
    counted_set = set(range(n) if counted is None else counted)
    agent_of = {b: a for a, b in enumerate(decisions.agents)}
    k = decisions.in_force(times[:-1])
    dtimes = np.array(decisions.times + [np.inf])
    live = (k >= 0) & (times[:-1] < dtimes[np.maximum(k, 0)] + decisions.horizon)
    cov = np.stack(decisions.covers) if decisions.covers else np.zeros((1, len(decisions.agents), n + len(obstacles)), bool)

    def covered(body: int, entity: int) -> np.ndarray:
        a = agent_of.get(body)
        if a is None:
            return np.zeros(len(k), bool)
        return live & cov[np.maximum(k, 0), a, entity]

    out = Tally()
    for i in range(n):
        for j in range(i + 1, n):
            if i not in counted_set and j not in counted_set:
                continue
            rel = paths[:, j] - paths[:, i]
            d = segment_origin_distance(rel[:-1], rel[1:])
            total = radii[i] + radii[j]
            out.min_separation = min(out.min_separation, float(d.min() / total))
            c, v, eps = episodes(d < total, covered(i, j) | covered(j, i))
            out.collisions += c
            out.violations += v
            out.episodes += [{"a": i, "b": j, "time": float(times[s]), "violation": h} for s, _, h in eps]
    for o, obstacle in enumerate(obstacles):
        for i in sorted(counted_set):
            p = paths[:, i]
            if isinstance(obstacle, Sphere):
                d = segment_origin_distance(p[:-1] - obstacle.center, p[1:] - obstacle.center) - obstacle.radius
            else:
                e = box_distance(p, obstacle)
                d = np.minimum(e[:-1], e[1:])
            out.min_separation = min(out.min_separation, float(d.min() / radii[i]))
            c, v, eps = episodes(d < radii[i], covered(i, n + o))
            out.collisions += c
            out.violations += v
            out.episodes += [{"a": i, "obstacle": o, "time": float(times[s]), "violation": h} for s, _, h in eps]
    return out
