"""Bisect's pieces (twin of crates/intervade/tests/pieces.rs, through `decide`): a collision
set of two separated regions gives pieces tighter than their hull, a wall filling the middle
of its box is not split, and the tests stay within the work bound of docs/embedded.md."""

from __future__ import annotations

import math

import intervade as iv

DT = 0.125
MAX_SPLITS = 3


def volume(b: iv.CommandBox) -> float:
    return (b.speed.hi - b.speed.lo) * (b.yaw.hi - b.yaw.lo)


def holonomic_behind() -> tuple[iv.Agent, list[iv.Secondary]]:
    lim = iv.Limits(0.0, 2.0, 2.0 / DT, 1.01 * math.pi / DT, 0.0, 0.0)
    return iv.Agent(iv.AgentState((0, 0, 0), 0.0), lim, 0.5), [iv.Secondary.sphere((-1.3, 0.0, 0.0), 0.5)]


def test_two_separated_regions_give_tight_pieces() -> None:
    agent, around = holonomic_behind()
    d = iv.decide(agent, iv.Command(2.0, math.pi / 2), around, iv.Config(horizon=4 * DT), cost=lambda c: 0.0)
    r = d.results[0]
    hull = r.collision_box
    assert (hull.yaw.lo, hull.yaw.hi) == (d.admissible.yaw.lo, d.admissible.yaw.hi)
    assert len(r.pieces) >= 2
    for p in r.pieces:
        assert hull.speed.lo <= p.speed.lo and p.speed.hi <= hull.speed.hi
        assert hull.yaw.lo <= p.yaw.lo and p.yaw.hi <= hull.yaw.hi
    assert sum(volume(p) for p in r.pieces) < 0.5 * volume(hull)


def test_a_box_filled_at_its_centre_is_not_split() -> None:
    lim = iv.Limits(0.0, 2.0, 4.0, 2.0, 0.0, 0.0)
    agent = iv.Agent(iv.AgentState((0, 0, 0), 1.0), lim, 0.3)
    wall = [iv.Secondary.aabb((0.5, -5.0, -1.0), (0.8, 5.0, 1.0))]
    d = iv.decide(agent, iv.Command(1.0, 0.0), wall, iv.Config(horizon=4 * DT), cost=lambda c: 0.0)
    assert d.results[0].collision_box is not None
    assert len(d.results[0].pieces) == 1


def test_the_tests_stay_within_the_work_bound() -> None:
    agent, around = holonomic_behind()
    steps = (8, 8, 8)
    config = iv.Config(horizon=4 * DT, steps=steps, refine=False)
    d = iv.decide(agent, iv.Command(2.0, math.pi / 2), around, config, cost=lambda c: 0.0)
    n = steps[0] + steps[1]  # pitch is a point for this robot
    assert len(d.results[0].pieces) >= 2
    assert d.tests <= (1 + 2 * MAX_SPLITS) * (1 + 2 * n) + MAX_SPLITS


def test_only_a_box_holding_the_focus_is_split() -> None:
    # Goal-directed, the preferred command (toward the sphere behind) is the focus: the hull
    # holding it is split, and into no more pieces than without a focus (a user cost).
    agent, around = holonomic_behind()
    blocked = iv.Command(2.0, math.pi)
    config = iv.Config(horizon=4 * DT)
    focused = iv.decide(agent, blocked, around, config)
    free = iv.decide(agent, blocked, around, config, cost=lambda c: 0.0)
    assert not focused.preferred_free and len(focused.results[0].pieces) >= 2
    assert len(focused.results[0].pieces) <= len(free.results[0].pieces)
    c = focused.command
    assert focused.proved_free and all(not p.contains(c) for p in focused.results[0].pieces)
