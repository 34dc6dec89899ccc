"""One decision: the core README's case, paving boxes, strategies, fallbacks, and the
user-defined strategy (a Python cost over candidate commands)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import intervade as iv

LIM = iv.Limits(0.0, 2.0, 4.0, 1.5, 0.0, 0.0)
ROBOT = iv.Agent(iv.AgentState((0, 0, 0), 1.0, 0.0, 0.0), LIM, 0.5)


def readme_case():
    """crates/intervade/README.md: a random mover 1.7 m ahead and a pillar."""
    other = iv.AgentState((1.7, 0.0, 0.0), 1.0, math.pi, 0.0)
    around = [iv.Secondary.random(other, LIM, 0.125, 0.5), iv.Secondary.sphere((0.6, 1.2, 0.0), 0.3)]
    config = iv.Config(horizon=0.25)
    preferred = iv.Command.toward(ROBOT.state.position, (10.0, 0.0, 0.0), LIM.speed_max, config.dt)
    return around, config, preferred


def test_the_core_readme_decision() -> None:
    around, config, preferred = readme_case()
    d = iv.decide(ROBOT, preferred, around, config)
    assert not d.preferred_free
    assert d.proved_free and d.fallback is None
    assert d.command.speed < 1.5
    assert d.admissible == ROBOT.admissible(config.dt)
    assert len(d.results) == 2 and d.tests > 0
    assert d.results[0].test == iv.Inclusion.UNDECIDED and d.results[0].collision_box is not None
    assert d.results[1].collision_box is None
    assert not d.results[0].collision_box.contains(d.command)
    assert d.free_boxes == [] and d.paving is None


def test_fast_path_when_nobody_is_near() -> None:
    far = [iv.Secondary.sphere((50, 0, 0), 1.0)]
    preferred = iv.Command(1.5, 0.0)
    d = iv.decide(ROBOT, preferred, far)
    assert d.preferred_free and d.proved_free and d.command == preferred
    assert d.results[0].test == iv.Inclusion.FREE


def test_paving_free_boxes_hold_the_command() -> None:
    around, config, preferred = readme_case()
    d = iv.decide(ROBOT, preferred, around, config.replace(method="paving", eps=0.05, max_boxes=256))
    assert d.proved_free
    assert d.paving is not None and d.paving.free == len(d.free_boxes) > 0
    assert d.paving.tested <= 256
    assert any(b.contains(d.command) for b in d.free_boxes)
    u = d.admissible
    for b in d.free_boxes:
        assert u.speed.lo <= b.speed.lo <= b.speed.hi <= u.speed.hi


def test_paving_drops_boxes_proved_colliding_without_testing_them() -> None:
    """Twin of crates/intervade/tests/paving_colliding.rs: a pillar 1.5 m ahead that every
    admissible command runs into within 2 s costs the paving one test, not its budget."""
    pillar = [iv.Secondary.sphere((1.5, 0.0, 0.0), 0.3)]
    config = iv.Config(horizon=2.0, method="paving")
    d = iv.decide(ROBOT, iv.Command(1.0, 0.0), pillar, config)
    assert not d.proved_free and d.fallback is not None
    assert d.paving is not None and d.paving.free == 0 and d.paving.undecided == 0
    assert d.paving.colliding >= 1 and d.paving.tested <= 4


def test_seed_method_runs() -> None:
    around, config, preferred = readme_case()
    d = iv.decide(ROBOT, preferred, around, config.replace(method="seed", steps=(8, 8, 8)))
    assert isinstance(d.command, iv.Command)


def test_strategies_and_fallbacks() -> None:
    around, config, preferred = readme_case()
    goal = iv.decide(ROBOT, preferred, around, config)
    fastest = iv.decide(ROBOT, preferred, around, config.replace(strategy="fastest"))
    assert fastest.proved_free and fastest.command.speed >= goal.command.speed
    for s in ("least_change", "most_clearance"):
        assert iv.decide(ROBOT, preferred, around, config.replace(strategy=s)).proved_free
    # Boxed in: nothing is provably free, the fallback says so.
    trapped = [iv.Secondary.sphere((0.3, 0, 0), 0.5)]
    d = iv.decide(ROBOT, preferred, trapped, config.replace(fallback="brake"))
    assert not d.proved_free and d.fallback == "brake"
    assert d.command.speed == d.admissible.speed.lo
    d = iv.decide(ROBOT, preferred, trapped, config)
    assert not d.proved_free and d.fallback == "max_clearance"


def test_user_strategy_reproduces_goal_directed() -> None:
    """A cost equal to the built-in goal-directed one picks the same command (the user cost
    skips the fast path; here the fast path does not apply anyway)."""
    around, config, preferred = readme_case()
    target = np.array(preferred.velocity())
    calls = []

    def cost(c: iv.Command) -> float:
        assert isinstance(c, iv.Command)
        calls.append(c)
        return float(np.sum((np.array(c.velocity()) - target) ** 2))

    user = iv.decide(ROBOT, preferred, around, config, cost=cost)
    builtin = iv.decide(ROBOT, preferred, around, config)
    assert calls and user.proved_free
    assert user.command == builtin.command


def test_user_strategy_steers_the_choice() -> None:
    around, config, preferred = readme_case()
    slow = iv.decide(ROBOT, preferred, around, config, cost=lambda c: c.speed)
    left = iv.decide(ROBOT, preferred, around, config, cost=lambda c: -c.yaw)
    assert slow.proved_free and left.proved_free
    assert slow.command.speed == pytest.approx(slow.admissible.speed.lo)
    assert left.command.yaw > 0.0
    # Integers and NumPy floats are accepted as costs.
    assert iv.decide(ROBOT, preferred, around, config, cost=lambda c: int(c.speed * 10)).proved_free
    assert iv.decide(ROBOT, preferred, around, config, cost=lambda c: np.float64(c.speed)).proved_free


def test_secondaries_accept_any_iterable() -> None:
    around, config, preferred = readme_case()
    a = iv.decide(ROBOT, preferred, tuple(around), config)
    b = iv.decide(ROBOT, preferred, (s for s in around), config)
    assert a.command == b.command


def test_all_secondary_types_in_one_decision() -> None:
    lim = iv.Limits(0.0, 2.0, 4.0, 1.5, 1.0, 0.5)
    robot = iv.Agent(iv.AgentState((0, 0, 0), 1.0), lim, 0.3)
    sensed = iv.SensedState([(1.9, 2.1), (-0.1, 0.1), 0.0], (0.9, 1.1), (math.pi - 0.1, math.pi + 0.1), 0.0)
    around = [
        iv.Secondary.sphere((0, 2, 0), 0.5),
        iv.Secondary.aabb((-1, -3, -1), (1, -2, 1)),
        iv.Secondary.constant_velocity([(3, 3.2), 0, 0], [(-1.1, -0.9), 0, 0], 0.3),
        iv.Secondary.waypoints([(0.0, (0, 0, 2)), (1.0, (0, 0, 1))], 0.3, 0.05),
        iv.Secondary.random(sensed, lim, 0.125, 0.3),
        iv.Secondary.cooperative(sensed, lim, 0.125, 0.3, shared=iv.Command(1.0, math.pi)),
    ]
    for method in ("seed", "bisect", "paving"):
        d = iv.decide(robot, iv.Command(2.0, 0.0), around, iv.Config(method=method, horizon=0.5))
        assert len(d.results) == 6


def test_continuation_refine_and_brakes_after_defaults() -> None:
    c = iv.Config()
    assert c.continuation == "hold" and c.refine is True
    assert c.to_dict()["continuation"] == "hold" and c.to_dict()["refine"] is True
    state = iv.AgentState((2, 0, 0), 1.0, math.pi)
    assert iv.Secondary.cooperative(state, LIM, 0.125, 0.5).brakes_after is False
    assert iv.Secondary.cooperative(state, LIM, 0.125, 0.5, iv.Command(1.0, math.pi)).brakes_after is False
    assert iv.Secondary.random(state, LIM, 0.125, 0.5).brakes_after is None
    assert iv.Secondary.sphere((2, 0, 0), 0.5).brakes_after is None


def test_continuation_refine_and_brakes_after_round_trip() -> None:
    c = iv.Config(continuation="brake", refine=False, horizon=0.5)
    assert c.continuation == "brake" and c.refine is False
    d = c.to_dict()
    assert d["continuation"] == "brake" and d["refine"] is False
    assert iv.Config(**d) == c
    assert c != iv.Config(horizon=0.5)
    assert c.replace(continuation="hold", refine=True) == iv.Config(horizon=0.5)
    assert "continuation='brake'" in repr(c) and "refine=False" in repr(c)
    state = iv.AgentState((2, 0, 0), 1.0, math.pi)
    peer = iv.Secondary.cooperative(state, LIM, 0.125, 0.5, iv.Command(1.0, math.pi), brakes_after=True)
    assert peer.kind == "cooperative" and peer.brakes_after is True
    assert "brakes_after: true" in repr(peer)


def test_refinement_only_adds_tests_and_every_continuation_decides() -> None:
    around, config, preferred = readme_case()
    peer = iv.Secondary.cooperative(
        iv.AgentState((0.0, -1.5, 0.0), 1.0, math.pi / 2), LIM, 0.125, 0.5, iv.Command(1.0, math.pi / 2),
        brakes_after=True,
    )
    for continuation in ("hold", "brake"):
        for secondaries in (around, [*around, peer]):
            refined = iv.decide(ROBOT, preferred, secondaries, config.replace(continuation=continuation))
            plain = iv.decide(ROBOT, preferred, secondaries, config.replace(continuation=continuation, refine=False))
            for d in (refined, plain):
                assert d.proved_free != (d.fallback is not None), "never silently unproved"
                assert len(d.results) == len(secondaries)
            assert 0 < plain.tests <= refined.tests


def test_split_collision_sets_free_the_commands_their_hull_hides() -> None:
    """Twin of crates/intervade/tests/refine.rs: a sphere right behind a holonomic robot has
    a collision set split at yaw ±π, whose hull hides every fast sideways command; its pieces
    do not: with or without refine the preferred command (sideways, full speed) is taken."""
    dt = 0.125
    lim = iv.Limits(0.0, 2.0, 2.0 / dt, 1.01 * math.pi / dt, 0.0, 0.0)
    robot = iv.Agent(iv.AgentState((0, 0, 0), 0.0), lim, 0.5)
    behind = np.array([-1.3, 0.0, 0.0])
    around = [iv.Secondary.sphere(behind, 0.5)]
    sideways = iv.Command(2.0, math.pi / 2)
    horizon = 4 * dt
    target = np.array(sideways.velocity())

    def least_distance(c: iv.Command) -> float:
        v, p = np.array(c.velocity()), -behind
        t = min(max(-p.dot(v) / v.dot(v), 0.0), horizon) if v.dot(v) > 0 else 0.0
        return float(np.linalg.norm(p + v * t))

    def run(refine: bool) -> iv.Decision:
        cost = lambda c: float(np.sum((np.array(c.velocity()) - target) ** 2))  # noqa: E731
        return iv.decide(robot, sideways, around, iv.Config(horizon=horizon, refine=refine), cost=cost)

    with_refine, without = run(True), run(False)
    assert least_distance(sideways) > 1.0
    hull, pieces = with_refine.results[0].collision_box, with_refine.results[0].pieces
    assert (hull.yaw.lo, hull.yaw.hi) == (with_refine.admissible.yaw.lo, with_refine.admissible.yaw.hi)
    assert hull.contains(sideways)
    assert len(pieces) >= 2 and not any(p.contains(sideways) for p in pieces)
    assert with_refine.proved_free and without.proved_free
    assert with_refine.command == sideways and without.command == sideways
    assert with_refine.tests >= without.tests
    assert all(least_distance(d.command) >= 1.0 for d in (with_refine, without))


def _least_distance(c: iv.Command, centre: np.ndarray, horizon: float) -> float:
    """Least distance over [0, horizon] of the straight path under `c` from the origin."""
    v, p = np.array(c.velocity()), -centre
    t = min(max(-p.dot(v) / v.dot(v), 0.0), horizon) if v.dot(v) > 0 else 0.0
    return float(np.linalg.norm(p + v * t))


def test_fallback_keeps_off_the_wall_behind_a_mover() -> None:
    """Twin of crates/intervade/tests/fallback.rs: a pillar 0.2 m ahead, a random mover
    behind at full speed; nothing is provable, and the fallback does not run into the pillar
    to keep more room from the mover's worst case."""
    dt, lim = 0.125, iv.Limits(0.0, 2.0, 2.0, 2.0, 0.0, 0.0)
    robot = iv.Agent(iv.AgentState((0, 0, 0), 0.25), lim, 0.5)
    wall = np.array([1.2, 0.0, 0.0])
    mover = iv.AgentState((-1.3, 0.0, 0.0), 2.0)
    around = [iv.Secondary.sphere(wall, 0.5), iv.Secondary.random(mover, lim, dt, 0.5)]
    horizon = 4 * dt
    d = iv.decide(robot, iv.Command(2.0, 0.0), around, iv.Config(horizon=horizon))
    assert not d.proved_free and d.fallback == "max_clearance"
    assert _least_distance(iv.Command(0.0, 0.0), wall, horizon) >= 1.0
    assert _least_distance(d.command, wall, horizon) >= 1.0, d.command


def test_fallback_in_contact_turns_toward_the_preferred_heading() -> None:
    """Twin of crates/intervade/tests/fallback.rs: stopped within contact distance of a
    pillar ahead, it stays put and turns toward the preferred heading (left) as far as one
    step allows, instead of braking on its heading for good."""
    lim = iv.Limits(0.0, 2.0, 2.0, 2.0, 0.0, 0.0)
    robot = iv.Agent(iv.AgentState((0, 0, 0), 0.0), lim, 0.5)
    pillar = [iv.Secondary.sphere((0.9, 0.0, 0.0), 0.5)]
    d = iv.decide(robot, iv.Command(2.0, 2.5), pillar, iv.Config(horizon=0.5))
    assert not d.proved_free and d.fallback == "max_clearance"
    assert d.command.speed == 0.0
    assert d.command.yaw == d.admissible.yaw.hi
