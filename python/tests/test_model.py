"""The model classes: construction, conversion of arguments, read-back, unpacking."""

from __future__ import annotations

import math

import numpy as np
import pytest

import intervade as iv


def test_interval_forms() -> None:
    assert tuple(iv.Interval(1.0, 2.0)) == (1.0, 2.0)
    assert iv.Interval(3.0) == iv.Interval(3.0, 3.0)
    i = iv.Interval(-1, 1)
    assert i.width == pytest.approx(2.0) and i.width >= 2.0 and i.mid == 0.0 and i.contains(0.5) and not i.contains(1.5)
    assert repr(i) == "Interval(-1.0, 1.0)"
    # Wherever an interval is expected: an Interval, a number or a pair.
    for speed in (iv.Interval(0.5, 1.0), (0.5, 1.0), [0.5, 1.0], np.array([0.5, 1.0])):
        assert iv.CommandBox(speed, 0.0).speed == iv.Interval(0.5, 1.0)
    assert iv.CommandBox(1.0, 0.0).speed == iv.Interval(1.0)


def test_limits_state_agent() -> None:
    lim = iv.Limits(0.0, 2.0, 4.0, 1.5)
    assert (lim.speed_min, lim.speed_max, lim.accel_max, lim.yaw_rate_max, lim.pitch_rate_max, lim.pitch_max) == (
        0.0, 2.0, 4.0, 1.5, 0.0, 0.0)
    assert lim == iv.Limits(0.0, 2.0, 4.0, 1.5, 0.0, 0.0)
    h = iv.Limits.holonomic(2.0, 0.125)
    assert h.speed_max == 2.0 and h.yaw_rate_max * 0.125 >= math.pi
    for position in ((1, 2, 3), [1.0, 2.0, 3.0], np.array([1.0, 2.0, 3.0]), np.array([1, 2, 3], dtype=np.float32)):
        s = iv.AgentState(position, speed=1.0, yaw=0.5)
        assert s.position == (1.0, 2.0, 3.0) and s.speed == 1.0 and s.yaw == 0.5 and s.pitch == 0.0
    a = iv.Agent(iv.AgentState((0, 0, 0), 1.0), lim, 0.5)
    assert a.radius == 0.5 and a.limits == lim and a.state.speed == 1.0
    u = a.admissible(0.125)
    assert u == iv.CommandBox.admissible(a.state, lim, 0.125)
    assert (u.speed.lo, u.speed.hi) == (0.5, 1.5)
    assert math.isclose(u.yaw.hi, 1.5 * 0.125)
    assert "Agent(" in repr(a)


def test_command() -> None:
    c = iv.Command(2.0, math.pi / 2)
    speed, yaw, pitch = c
    assert (speed, yaw, pitch) == (2.0, math.pi / 2, 0.0)
    vx, vy, vz = c.velocity()
    assert math.isclose(vx, 0.0, abs_tol=1e-15) and math.isclose(vy, 2.0) and vz == 0.0
    t = iv.Command.toward((0, 0, 0), (10, 0, 0), 2.0, 0.125)
    assert t == iv.Command(2.0, 0.0, 0.0)
    # Arrives within a step, not beyond.
    assert iv.Command.toward((0, 0, 0), (0.1, 0, 0), 2.0, 0.125).speed == pytest.approx(0.8)
    assert iv.Command.from_velocity((0.0, 0.0, 1.0)).pitch == pytest.approx(math.pi / 2)


def test_command_box() -> None:
    b = iv.CommandBox((0.5, 1.5), (-0.2, 0.2), (0.0, 0.0))
    assert b.contains(iv.Command(1.0, 0.0)) and not b.contains(iv.Command(2.0, 0.0))
    # Yaw is compared modulo 2 pi.
    assert b.contains(iv.Command(1.0, 2 * math.pi))
    assert b.clamp(iv.Command(3.0, 0.5)) == iv.Command(1.5, 0.2, 0.0)
    assert b.center() == iv.Command(1.0, 0.0, 0.0)
    assert iv.CommandBox.point(iv.Command(1.0, 0.1)).speed == iv.Interval(1.0)


def test_sensed_state_and_secondaries() -> None:
    lim = iv.Limits(0.0, 2.0, 4.0, 1.5)
    s = iv.SensedState([(0.9, 1.1), 0.0, (-0.1, 0.1)], (0.8, 1.0), 3.1)
    assert s.position[0] == iv.Interval(0.9, 1.1) and s.yaw == iv.Interval(3.1)
    exact = iv.SensedState.exact(iv.AgentState((1, 0, 0), 1.0, 3.0))
    assert exact.position[0] == iv.Interval(1.0)
    made = [
        iv.Secondary.sphere((1, 0, 0), 0.5),
        iv.Secondary.aabb((1, 1, 1), (2, 2, 2)),
        iv.Secondary.constant_velocity((1, 0, 0), (-1, 0, 0), 0.5),
        iv.Secondary.constant_velocity([(0.9, 1.1), 0, 0], [(-1.1, -0.9), 0, 0], 0.5),
        iv.Secondary.waypoints([(0.0, (1, 0, 0)), (1.0, (0, 1, 0))], 0.5, tolerance=0.05),
        iv.Secondary.random(iv.AgentState((1, 0, 0), 1.0, math.pi), lim, 0.125, 0.5),
        iv.Secondary.random(s, lim, 0.125, 0.5),
        iv.Secondary.cooperative(s, lim, 0.125, 0.5),
        iv.Secondary.cooperative(s, lim, 0.125, 0.5, shared=iv.Command(1.0, 3.1)),
    ]
    assert [m.kind for m in made] == ["sphere", "aabb", "constant_velocity", "constant_velocity", "waypoints", "random",
                                      "random", "cooperative", "cooperative"]
    assert made[0].radius == 0.5 and made[1].radius == 0.0
    bx, by, bz = made[2].bounds(1.0)
    assert bx.lo <= 0.0 and bx.hi >= 1.0 and by.contains(0.0) and by.width < 1e-12
    assert all(repr(m).startswith("Secondary.") for m in made)


def test_config() -> None:
    c = iv.Config()
    assert (c.method, c.steps, c.strategy, c.fallback, c.dt, c.horizon, c.margin) == (
        "bisect", (8, 8, 8), "goal_directed", "max_clearance", 0.125, 0.125, 0.0)
    # The core's defaults (Config::default(), Method::DEFAULT_*), as the C ABI and CLI give them.
    assert (c.eps, c.max_boxes, c.time_slices, c.grid, c.refine, c.continuation) == (0.05, 256, 16, 5, True, "hold")
    # The horizon defaults to the step.
    assert iv.Config(dt=0.5).horizon == 0.5
    p = c.replace(method="paving", eps=0.1, max_boxes=64, strategy="fastest", fallback="brake")
    assert (p.method, p.eps, p.max_boxes, p.strategy, p.fallback) == ("paving", 0.1, 64, "fastest", "brake")
    assert iv.Config(**p.to_dict()) == p
    assert "method='paving'" in repr(p)
    for s in ("goal_directed", "fastest", "least_change", "most_clearance"):
        assert iv.Config(strategy=s).strategy == s
