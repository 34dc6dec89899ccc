"""Issue 10, the core's hardening as Python sees it (the twins of crates/intervade/tests/hardening.rs):
yaws beyond the core's MAX_YAW (2^20 rad) are refused by field, the paving budget has the
core's upper bound, a far goal keeps its preferred speed, and a paving whose boxes cannot be
halved returns at once instead of splitting them into copies of themselves."""

from __future__ import annotations

import math

import pytest

import intervade as iv

LIM = iv.Limits(0.0, 2.0, 4.0, 1.0, 0.0, 0.0)
MAX_YAW = 2.0**20


def robot(yaw: float = 0.0, limits: iv.Limits = LIM) -> iv.Agent:
    return iv.Agent(iv.AgentState((0, 0, 0), 1.0, yaw, 0.0), limits, 0.3)


# ---- item 7: yaws far beyond any use would collapse U's yaw range to a point ----


@pytest.mark.parametrize("yaw", [1e300, -1e300, MAX_YAW * 2])
def test_a_state_yaw_beyond_the_bound_is_refused(yaw: float) -> None:
    with pytest.raises(ValueError) as e:
        iv.AgentState((0, 0, 0), 1.0, yaw, 0.0)
    assert "state.yaw" in str(e.value) and "2^20" in str(e.value)


def test_a_command_yaw_beyond_the_bound_is_refused() -> None:
    # A command (the preferred one, a shared one) is checked where it is made.
    with pytest.raises(ValueError) as e:
        iv.Command(1.0, 1e300)
    assert "command.yaw" in str(e.value) and "2^20" in str(e.value)


def test_a_yaw_at_the_bound_keeps_the_yaw_range() -> None:
    for yaw in (MAX_YAW, -MAX_YAW):
        u = robot(yaw).admissible(0.01)
        assert u.yaw.hi - u.yaw.lo == pytest.approx(0.02, abs=1e-8)


# ---- item 7: a goal beyond ~1e154 m overflowed |goal - from|^2 into a speed of 0 ----


@pytest.mark.parametrize("goal", [(1e200, 0.0, 0.0), (0.0, -1e300, 0.0), (1.7e308, 1.7e308, 1.7e308)])
def test_toward_a_far_goal_keeps_the_speed(goal: tuple[float, float, float]) -> None:
    c = iv.Command.toward((0.0, 0.0, 0.0), goal, 2.0, 0.125)
    assert c.speed == 2.0
    scale = max(abs(g) for g in goal)
    direction = [g / scale for g in goal]
    norm = math.sqrt(sum(d * d for d in direction))
    v = c.velocity()
    assert sum(a * d for a, d in zip(v, direction)) / (2.0 * norm) == pytest.approx(1.0, abs=1e-12)


def test_from_velocity_does_not_overflow() -> None:
    c = iv.Command.from_velocity((1e200, 1e200, 1e200))
    assert c.speed == pytest.approx(1e200 * math.sqrt(3.0), rel=1e-15)
    assert c.pitch == pytest.approx(math.atan(1.0 / math.sqrt(2.0)), abs=1e-12)


# ---- items 4, 5: the paving budget is bounded; boxes that cannot be halved are leaves ----


@pytest.mark.parametrize("max_boxes", [2**20 + 1, 10**9, 2**62, 2**64 - 1])
def test_max_boxes_beyond_the_bound_is_refused(max_boxes: int) -> None:
    with pytest.raises((ValueError, OverflowError)) as e:
        iv.decide(robot(), iv.Command(1.0, 0.0), [], iv.Config(method="paving", max_boxes=max_boxes))
    if isinstance(e.value, ValueError) and not isinstance(e.value, OverflowError):
        assert "max_boxes" in str(e.value)


def test_a_paving_of_boxes_that_cannot_be_halved_returns_at_once() -> None:
    # A turn rate of almost nothing: U's yaw range is a few ulps wide; eps below the resolution.
    limits = iv.Limits(0.0, 2.0, 4.0, 1e-15, 0.0, 0.0)
    near = [iv.Secondary.sphere((0.55, 0.0, 0.0), 0.2)]
    config = iv.Config(method="paving", eps=5e-324, max_boxes=4096)
    d = iv.decide(robot(limits=limits), iv.Command(2.0, 0.0), near, config)
    assert d.paving is not None and d.paving.tested <= 4096


# ---- item 7: a random mover sensed beyond its own limits ----


def test_a_random_mover_sensed_beyond_its_limits_is_refused() -> None:
    # Twin of a_random_mover_sensed_beyond_its_limits_is_refused: one step of accel_max is
    # 0.5 m/s and of pitch_rate_max 0.25 rad; beyond that the mover breaks its limits.
    limits = iv.Limits(0.0, 2.0, 1.0, 1.0, 0.5, 0.3)
    at = (3.0, 0.0, 0.0)

    def mover(speed: object, pitch: object) -> iv.Secondary:
        return iv.Secondary.random(iv.SensedState(at, speed, 0.0, pitch), limits, 0.5, 0.3)

    mover(2.5, 0.0)
    mover(0.0, 0.55)
    for speed, pitch, field in [(50.0, 0.0, "sensed.speed"), ((2.6, 3.0), 0.0, "sensed.speed"), (1.0, -0.6, "sensed.pitch")]:
        with pytest.raises(ValueError) as e:
            mover(speed, pitch)
        assert e.value.field == field, str(e.value)  # type: ignore[attr-defined]
    with pytest.raises(ValueError) as e:
        iv.Secondary.random(iv.AgentState(at, 50.0, 0.0, 0.0), limits, 0.5, 0.3)
    assert e.value.field == "sensed.speed"  # type: ignore[attr-defined]


def test_toward_a_subnormal_distance_keeps_the_speed_limit() -> None:
    # Twin of toward_a_subnormal_distance_keeps_the_speed_limit (crates/intervade/tests/hardening.rs).
    start, goal = (2.068214e-317, 2.0641667e-317, 0.0), (0.0, 0.0, 2.4867138e-316)
    speed_max, dt = 4.8571168403438346e-33, 2.0665966e-317
    c = iv.Command.toward(start, goal, speed_max, dt)
    assert speed_max * (1 - 4 * 2.0**-52) <= c.speed <= speed_max * (1 + 4 * 2.0**-52)
    dx, dy, dz = ((g - f) * 1e300 for g, f in zip(goal, start))
    assert c.pitch == pytest.approx(math.atan(dz / math.hypot(dx, dy)), abs=1e-9)
