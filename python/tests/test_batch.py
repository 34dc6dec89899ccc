"""Batch decisions: the same commands as one decision per row, any numeric dtype or nested
lists accepted, the GIL released while Rust decides in parallel. A batch is a call of the
swarm façade (`Swarm`): rows are agents, secondaries its movers and obstacles."""

from __future__ import annotations

import math
import threading
import time

import numpy as np
import pytest

import intervade as iv

LIM = iv.Limits(0.0, 2.0, 2.0, 2.0)
CONFIG = iv.Config(horizon=0.5)


def circle(n: int, radius: float, columns: int = 10) -> np.ndarray:
    """n agents on a circle facing the centre, goals at the antipodes; values exact in float32."""
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    s = np.zeros((n, 10))
    s[:, 0], s[:, 1] = np.round(radius * np.cos(a) * 8) / 8, np.round(radius * np.sin(a) * 8) / 8
    s[:, 3] = 1.0
    s[:, 4] = np.round((a + np.pi) * 64) / 64
    s[:, 6] = 0.5
    s[:, 7], s[:, 8] = -s[:, 0], -s[:, 1]
    return s[:, :columns]


def toward_goal(position, goal, limits: iv.Limits, dt: float) -> iv.Command:
    """The preferred command of an agent with a goal (the swarm's): straight to it at up to
    speed_max, at most yaw_rate_max · distance / 2 so its turning circle fits."""
    distance = float(np.linalg.norm(np.asarray(goal, dtype=float) - np.asarray(position, dtype=float)))
    return iv.Command.toward(position, goal, min(limits.speed_max, limits.yaw_rate_max * distance / 2.0), dt)


def one_by_one(states: np.ndarray, extra=(), mutual=True, preferred=None, config=CONFIG):
    """Each row decided by `decide` against the extra secondaries and the other rows."""
    out = []
    for i, r in enumerate(states):
        state = iv.AgentState(r[:3], r[3], r[4], r[5])
        radius = r[6] if len(r) > 6 else 0.5
        agent = iv.Agent(state, LIM, radius)
        if len(r) == 10:
            pref = toward_goal(r[:3], r[7:10], LIM, config.dt)
        elif preferred is not None:
            pref = iv.Command(*preferred[i])
        else:
            pref = iv.Command(r[3], r[4], r[5])
        others = [] if not mutual else [
            iv.Secondary.random(iv.AgentState(q[:3], q[3], q[4], q[5]), LIM, config.dt, q[6] if len(q) > 6 else 0.5)
            for j, q in enumerate(states) if j != i]
        d = iv.decide(agent, pref, list(extra) + others, config)
        out.append(tuple(d.command))
    return np.array(out)


def test_batch_equals_one_decision_per_row() -> None:
    s = circle(24, 6.0)
    extra = [iv.Secondary.sphere((0.0, 0.0, 0.0), 1.0)]
    got = iv.decide_batch(s, LIM, CONFIG, secondaries=extra)
    assert got.shape == (24, 3) and got.dtype == np.float64
    np.testing.assert_array_equal(got, one_by_one(s, extra))


@pytest.mark.parametrize("columns", [6, 7, 10])
def test_column_layouts(columns: int) -> None:
    s = circle(12, 5.0, columns)
    np.testing.assert_array_equal(iv.decide_batch(s, LIM, CONFIG), one_by_one(s))


def test_preferred_commands_and_independent_rows() -> None:
    s = circle(10, 4.0, 7)
    preferred = np.column_stack([np.full(10, 2.0), s[:, 4], np.zeros(10)])
    got = iv.decide_batch(s, LIM, CONFIG, preferred=preferred, mutual=False)
    np.testing.assert_array_equal(got, one_by_one(s, mutual=False, preferred=preferred))
    # Nobody around: each row takes its preferred command, clamped to its admissible box.
    assert np.all(got[:, 0] <= 2.0)


def test_goal_columns_slow_near_the_goal() -> None:
    """With goal columns the preferred command is the swarm's: top speed far from the goal,
    `yaw_rate_max · distance / 2` within 2 speed_max / yaw_rate_max of it (here 2 m), so the
    turning circle fits (else a vehicle that cannot turn on the spot circles its goal)."""
    s = circle(8, 4.0)
    s[:, 3] = 0.5  # speeds 0.25 to 0.75 one step away
    s[:, 7:10] = s[:, 0:3] + np.array([0.5, -0.25, 0.0])  # goals 0.56 m away
    got = iv.decide_batch(s, LIM, CONFIG, mutual=False)
    np.testing.assert_array_equal(got, one_by_one(s, mutual=False))
    distance = math.hypot(0.5, 0.25)
    for r, c in zip(s, got):
        want = iv.Command.toward(r[:3], r[7:10], LIM.yaw_rate_max * distance / 2.0, CONFIG.dt)
        assert tuple(c) == tuple(iv.decide(iv.Agent(iv.AgentState(r[:3], r[3], r[4], r[5]), LIM, r[6]), want, [], CONFIG).command)
        assert c[0] == want.speed == pytest.approx(distance) and want.speed < LIM.speed_max


def test_every_secondary_type_maps_to_the_swarm() -> None:
    """Spheres and boxes become the swarm's obstacles; constant-velocity, waypoint and random
    movers its movers: a batch against them equals one decision per row against them."""
    s = circle(12, 5.0)
    lim = LIM
    extra = [
        iv.Secondary.sphere((0.0, 0.0, 0.0), 1.0),
        iv.Secondary.aabb((4.0, -1.0, -1.0), (4.5, 1.0, 1.0)),
        iv.Secondary.constant_velocity((-3.5, 3.0, 0.0), ((0.9, 1.1), (-0.1, 0.1), 0.0), 0.4),
        iv.Secondary.waypoints([(0.0, (3.0, 3.5, 0.0)), (0.25, (3.0, 3.0, 0.0)), (1.0, (2.0, 2.0, 0.0))], 0.3, 0.05),
        iv.Secondary.random(iv.AgentState((-3.0, -3.5, 0.0), 1.0, 0.5), lim, CONFIG.dt, 0.3),
        iv.Secondary.cooperative(iv.AgentState((0.0, -4.2, 0.0), 1.0), lim, CONFIG.dt, 0.3),
    ]
    for mutual in (True, False):
        got, proved, _ = iv.decide_batch(s, lim, CONFIG, secondaries=extra, mutual=mutual, return_flags=True)
        np.testing.assert_array_equal(got, one_by_one(s, extra, mutual=mutual))
        assert proved.any()


def test_secondaries_the_swarm_cannot_take_are_refused() -> None:
    s = circle(4, 5.0)
    shared = iv.Secondary.cooperative(iv.AgentState((0.0, 0.0, 0.0)), LIM, CONFIG.dt, 0.5, iv.Command(1.0, 0.0))
    with pytest.raises(iv.IntervadeError) as e:
        iv.decide_batch(s, LIM, CONFIG, secondaries=[iv.Secondary.sphere((9, 9, 9), 1.0), shared])
    assert e.value.field == "secondaries[1].shared"
    other_dt = iv.Secondary.random(iv.AgentState((0.0, 0.0, 0.0)), LIM, 0.25, 0.5)
    with pytest.raises(iv.IntervadeError) as e:
        iv.decide_batch(s, LIM, CONFIG, secondaries=[other_dt], mutual=False)
    assert e.value.field == "secondaries[0].dt" and "config.dt" in e.value.reason


def test_batch_is_the_facade() -> None:
    """A batch equals a `Swarm` with the documented settings: one round, undecided
    neighbours random, the preferred command given (no ORCA, no look-ahead, no buffer), no
    sensing range; rows in order, then the secondaries."""
    s = circle(20, 5.0)
    extra = [iv.Secondary.sphere((0.0, 0.0, 0.0), 1.0), iv.Secondary.constant_velocity((0.0, 4.0, 0.0), (0.0, -1.0, 0.0), 0.4)]
    config = iv.SwarmConfig(
        dt=CONFIG.dt, horizon=CONFIG.horizon, margin=CONFIG.margin, method=CONFIG.method, strategy=CONFIG.strategy,
        max_rounds=1, undecided="random", max_neighbours=len(s) + len(extra), sensing_range=0.0,
        interval={"steps": list(CONFIG.steps), "grid": CONFIG.grid, "fallback": CONFIG.fallback,
                  "time_slices": CONFIG.time_slices, "buffer": 0.0, "refine": CONFIG.refine, "anticipation": 0.0,
                  "preference": "goal", "continuation": CONFIG.continuation})
    swarm = iv.Swarm(config)
    for r in s:
        swarm.add_agent(r[6], LIM, iv.Measured.exact(0.0, r[:3], r[3], r[4], r[5]), goal=r[7:10])
    swarm.add_sphere((0.0, 0.0, 0.0), 1.0)
    swarm.add_constant_velocity_mover(0.4, 0.0, (0.0, 4.0, 0.0), (0.0, -1.0, 0.0))
    out = swarm.decide(0.0)
    assert out.rounds == 1
    np.testing.assert_array_equal(iv.decide_batch(s, LIM, CONFIG, secondaries=extra), out.commands())


def test_dtype_and_container_conversion() -> None:
    s = circle(16, 5.0)
    ref = iv.decide_batch(s, LIM, CONFIG)
    for other in (s.astype(np.float32), s.tolist(), [tuple(r) for r in s], np.asfortranarray(s),
                  np.hstack([s, s])[:, :10], s.astype(np.longdouble)):
        np.testing.assert_array_equal(iv.decide_batch(other, LIM, CONFIG), ref)
    ints = np.zeros((2, 6), dtype=np.int32)
    ints[1, 0] = 10
    assert iv.decide_batch(ints, LIM).shape == (2, 3)


def test_flags_and_determinism() -> None:
    s = circle(32, 6.0)
    c, proved, fallback = iv.decide_batch(s, LIM, CONFIG, return_flags=True)
    assert proved.dtype == np.bool_ and fallback.dtype == np.bool_ and proved.shape == (32,)
    assert np.all(proved | fallback)
    c2 = iv.decide_batch(s, LIM, CONFIG)
    np.testing.assert_array_equal(c, c2)


def test_paving_in_batch() -> None:
    s = circle(8, 4.0)
    cfg = iv.Config(method="paving", horizon=0.5, max_boxes=64)
    np.testing.assert_array_equal(iv.decide_batch(s, LIM, cfg), one_by_one(s, config=cfg))


def test_empty_batch() -> None:
    assert iv.decide_batch(np.zeros((0, 6)), LIM).shape == (0, 3)


def test_gil_is_released_while_rust_decides() -> None:
    """While a large batch runs in a thread, the main thread keeps running Python code."""
    s = circle(1000, 150.0)
    done = threading.Event()
    ticks = 0

    def work() -> None:
        for _ in range(3):
            iv.decide_batch(s, LIM, CONFIG)
        done.set()

    t = threading.Thread(target=work)
    start = time.perf_counter()
    t.start()
    while not done.is_set():
        ticks += 1
    t.join()
    elapsed = time.perf_counter() - start
    # With the GIL held for the whole call the loop could hardly run at all.
    assert ticks > 1000, (ticks, elapsed)


def test_rust_timing_entry_point() -> None:
    s = circle(50, 10.0)
    times = iv._native._batch_rust_seconds(s, LIM, CONFIG, repeats=3)
    assert len(times) == 3 and all(t > 0 for t in times)
