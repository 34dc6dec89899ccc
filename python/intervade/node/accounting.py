"""The fleet's continuous-time accounting (`crates/intervade-node/src/accounting.rs`, the
same rules), from every node's true path and decisions: contacts, guarantee violations,
arrivals.

Two paths are straight between the union of their breakpoints, so the least distance of a
pair over each such piece is exact (`moving_points_distance`). A pair is in contact on a
piece when it is below the sum of radii; a contact episode is a run of such pieces. A piece
in contact is a guarantee violation when a decision of either robot covers it: proved free,
applied as decided, in force (its last decision at or before the piece's start), and the
piece starts within that decision's horizon.

Each episode gives each of its two robots a verdict on the piece where it began: not at
fault if the robot was at rest, or if it moved under a decision covering the pair while the
other is the liar (`NodeSettings.lie`: it broke what its messages declared); at fault
otherwise."""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

from .record import NodeLog
from .trajectory import Vec3, add, dot, norm, scale, segment_at, sub


def cross(a: Vec3, b: Vec3) -> Vec3:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def segment_origin_distance(e0: Vec3, e1: Vec3) -> float:
    """Least distance from the origin to the segment [e0, e1] (the simulator's
    `closest_approach.rs`: the height of the triangle (0, e0, e1) when the nearest point is
    inside, else the nearer end)."""
    d = sub(e1, e0)
    ends = min(norm(e0), norm(e1))
    if dot(e0, d) < 0.0 and dot(e1, d) > 0.0:
        return min(norm(cross(e0, d)) / norm(d), ends)
    return ends


def moving_points_distance(p: Vec3, v: Vec3, q: Vec3, w: Vec3, dt: float) -> float:
    """Least distance during [0, dt] between p + t·v and q + t·w."""
    return segment_origin_distance(sub(q, p), sub(add(q, scale(w, dt)), add(p, scale(v, dt))))


@dataclass
class FleetOutcome:
    """What a fleet run shows (the Rust `FleetOutcome`'s fields)."""

    robots: int = 0
    collisions: int = 0
    violations: int = 0
    at_fault_contacts: int = 0
    not_at_fault_contacts: int = 0
    min_separation: float = math.inf
    reached: int = 0
    makespan: Optional[float] = None
    decisions: int = 0
    fallbacks: int = 0
    messages_per_robot_second: float = 0.0
    bytes_per_message: float = 0.0
    loss_seen: float = 0.0


def account(logs: Sequence[NodeLog], start: float, end: float, horizon: float) -> FleetOutcome:
    """Accounts for `logs`, run from true time `start` to `end`; `horizon`: the proofs' look-ahead."""
    out = FleetOutcome(robots=len(logs))
    for i, a in enumerate(logs):
        for b in logs[i + 1 :]:
            episodes, violations, at_fault, least = account_pair(a, b, start, end, horizon)
            out.collisions += episodes
            out.violations += violations
            out.at_fault_contacts += at_fault
            out.not_at_fault_contacts += 2 * episodes - at_fault
            out.min_separation = min(out.min_separation, least / (a.radius + b.radius))
    arrivals = [l.reached_at for l in logs if l.reached_at is not None]
    out.reached = len(arrivals)
    out.makespan = max(t - start for t in arrivals) if arrivals and len(arrivals) == len(logs) else None
    out.decisions = sum(len(l.decisions) for l in logs)
    out.fallbacks = sum(d.fallback for l in logs for d in l.decisions)
    sent = sum(l.traffic.sent for l in logs)
    kept = sum(l.traffic.received for l in logs)
    lost = sum(l.traffic.dropped for l in logs)
    robot_seconds = len(logs) * (end - start)
    out.messages_per_robot_second = sent / robot_seconds if robot_seconds > 0.0 else 0.0
    out.bytes_per_message = sum(l.traffic.sent_bytes for l in logs) / sent if sent else 0.0
    out.loss_seen = lost / (kept + lost) if kept + lost else 0.0
    return out


def account_pair(a: NodeLog, b: NodeLog, start: float, end: float, horizon: float) -> Tuple[int, int, int, float]:
    """One pair: contact episodes, episodes with a covered piece, verdicts at fault (of the
    two per episode), least distance."""
    cuts = sorted({start, end, *(s.time for s in a.path + b.path if start < s.time < end)})
    times_a, times_b = [s.time for s in a.path], [s.time for s in b.path]
    decided_a, decided_b = [d.time for d in a.decisions], [d.time for d in b.decisions]
    total = a.radius + b.radius
    episodes, violations, at_fault, least = 0, 0, 0, math.inf
    touching = covered = False
    for t0, t1 in zip(cuts, cuts[1:]):
        sa, sb = segment_at(a.path, t0, times_a), segment_at(b.path, t0, times_b)
        if sa is None or sb is None:
            continue
        d = moving_points_distance(sa.position_at(t0), sa.velocity, sb.position_at(t0), sb.velocity, t1 - t0)
        least = min(least, d)
        contact = d < total
        if contact and not touching:
            episodes += 1
            covered = False
            excused_a = b.settings.lie and covers(a, decided_a, b.id, t0, horizon)
            excused_b = a.settings.lie and covers(b, decided_b, a.id, t0, horizon)
            at_fault += int(norm(sa.velocity) > 0.0 and not excused_a) + int(norm(sb.velocity) > 0.0 and not excused_b)
        if contact and not covered and (covers(a, decided_a, b.id, t0, horizon) or covers(b, decided_b, a.id, t0, horizon)):
            covered = True
            violations += 1
        touching = contact
    return episodes, violations, at_fault, least


def covers(log: NodeLog, times: List[float], other: int, t: float, horizon: float) -> bool:
    """Whether `log`'s decision in force at `t` covers the pair with `other` (`times`: its
    decisions' times)."""
    i = bisect.bisect_right(times, t)
    if i == 0:
        return False
    d = log.decisions[i - 1]
    # A decision proves the command it decided, not another one applied (a lying node's).
    return (
        d.proved_free
        and d.applied == d.command
        and t < d.time + horizon
        and not any(k == other and model == "yielding" for k, model in d.against)
    )
