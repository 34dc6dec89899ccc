"""The proved free set of a decision for rviz (visualization_msgs/MarkerArray, frame `map`):
green points at the one-step endpoints p + v(c)·dt of the centre and the corners of every
proved-free box of a paving of the same problem (the core's `decide` with method "paving",
given a cost so that it always computes the free set, against each neighbour within `RANGE`
as the random mover `sender_state` makes of its message, from the body's state: a picture
of the free set, not the node's decision, which is bisect's), and an arrow along the
command chosen, over one step (blue when proved free, red for a fallback)."""

from __future__ import annotations

import itertools
import math
from typing import Iterable, List, Tuple

import intervade as iv
import rospy
from geometry_msgs.msg import Point, Vector3
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

#: Neighbours farther than this (m) are left out of the picture.
RANGE = 4.0


def marker(kind: int, ns: str, stamp: rospy.Time, scale: Tuple[float, float, float], color: Tuple[float, ...], points: List[Point]) -> Marker:
    m = Marker(type=kind, ns=ns, id=0, action=Marker.ADD, points=points)
    m.header.frame_id, m.header.stamp = "map", stamp
    m.pose.orientation.w = 1.0
    m.scale, m.color = Vector3(*scale), ColorRGBA(*color)
    m.lifetime = rospy.Duration(0.5)
    return m


def free_set_markers(
    robot: iv.Robot, state: iv.AgentState, messages: Iterable[iv.Message], now: float, clock_offset: float,
    chosen: iv.Command, proved_free: bool, stamp: rospy.Time,
) -> MarkerArray:
    """The markers of a decision at `now` (the robot's clock) that chose `chosen`, from the
    body's `state` and the latest `messages`."""
    dt = robot.config.dt
    p = state.position
    secondaries = []
    for m in messages:
        seen, _ = iv.sender_state(m, now, dt, clock_offset)
        if math.dist(p, tuple(i.mid for i in seen.position)) < RANGE:
            secondaries.append(iv.Secondary.random(seen, m.limits, dt, m.radius))
    preferred = iv.Command.toward(p, robot.goal, robot.limits.speed_max, dt)
    config = iv.Config(method="paving", dt=dt, horizon=robot.config.horizon, max_boxes=64)
    agent = iv.Agent(state, robot.limits, robot.radius)
    # With a cost, the paving computes the free set even when the preferred command is free.
    paving = iv.decide(agent, preferred, secondaries, config, cost=lambda c: math.dist(c.velocity(), preferred.velocity()))
    commands = [b.center() for b in paving.free_boxes]
    commands += [iv.Command(*c) for b in paving.free_boxes for c in itertools.product(b.speed, b.yaw, b.pitch)]

    def end(c: iv.Command) -> Point:
        v = c.velocity()
        return Point(p[0] + v[0] * dt, p[1] + v[1] * dt, p[2] + v[2] * dt)

    blue, red = (0.1, 0.3, 1.0, 1.0), (1.0, 0.1, 0.1, 1.0)
    return MarkerArray(markers=[
        marker(Marker.POINTS, f"robot_{robot.id}/free_set", stamp, (0.02, 0.02, 0.0), (0.1, 0.8, 0.2, 0.8),
               [end(c) for c in commands]),
        marker(Marker.ARROW, f"robot_{robot.id}/command", stamp, (0.02, 0.04, 0.04), blue if proved_free else red,
               [Point(*p), end(chosen)]),
    ])
