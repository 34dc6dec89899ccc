"""The declared execution error (docs/guarantee.md, "Execution error"): the Python twins of
crates/intervade/tests/execution_error.rs, crates/intervade-swarm/tests/execution.rs and
crates/intervade-sim/tests/execution_error.rs (fewer problems: Python is slower)."""

from __future__ import annotations

import math
from typing import Dict, List, Tuple

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

import intervade as iv
from test_soundness import command_in, free_of_boxes, in_free_boxes, problem
from scenario_text import planar_circle
from truth import Rng, direction, min_distance

FIELDS = ("delay", "speed", "heading", "position", "position_rate")
EXECUTIONS_PER_COMMAND = 3


def random_bound(rng: Rng, dt: float) -> Dict[str, float]:
    """Each field 0 a third of the time (so every subset of errors occurs)."""
    his = {"delay": dt, "speed": 0.4, "heading": 0.4, "position": 0.1, "position_rate": 0.3}
    return {k: 0.0 if int(rng.g.integers(3)) == 0 else rng.uniform(0.0, hi) for k, hi in his.items()}


def unit(rng: Rng) -> np.ndarray:
    while True:
        v = np.array([rng.uniform(-1.0, 1.0) for _ in range(3)])
        if 1e-3 < np.linalg.norm(v) <= 1.0:
            return v / np.linalg.norm(v)


def execution(rng: Rng, agent: iv.Agent, c: iv.Command, e: Dict[str, float], dt: float, horizon: float,
              continuation: str, scale: float) -> List[Tuple[float, float, np.ndarray, np.ndarray]]:
    """One execution of `c` within `scale` times the bound `e`: the state's velocity over a
    delay, then the commanded steps `delay` late with speed and heading errors constant on
    random pieces, and a tube deviation `a + t·b` on top (the checker's `executed_path`)."""
    e = {k: v * scale for k, v in e.items()}
    s, lim = agent.state, agent.limits
    steps = int(math.ceil(horizon / dt)) + 1
    speeds = [c.speed if (k == 0 or continuation != "brake") else max(c.speed - k * lim.accel_max * dt, lim.speed_min)
              for k in range(steps)]
    before = direction(s.yaw, s.pitch) * s.speed
    delay = min(rng.range(0.0, e["delay"]), horizon)
    cuts = {0.0, delay, horizon}
    cuts |= {delay + k * dt for k in range(1, steps) if delay + k * dt < horizon}
    cuts |= {rng.uniform(0.0, horizon) for _ in range(int(rng.g.integers(4)))}
    cuts = sorted(cuts)
    a = unit(rng) * rng.range(0.0, e["position"])
    b = unit(rng) * rng.range(0.0, e["position_rate"])
    at, path = np.array(s.position), []
    for t0, t1 in zip(cuts, cuts[1:]):
        if t1 <= delay:
            v = before
        else:
            k = min(max(int(math.floor((0.5 * (t0 + t1) - delay) / dt)), 0), steps - 1)
            err = lambda x: rng.range(-x, x)  # noqa: E731
            speed = max(speeds[k] + err(e["speed"]), 0.0)
            yaw, pitch = c.yaw + err(e["heading"]), c.pitch + err(e["heading"])
            v = direction(yaw, min(max(pitch, -math.pi / 2), math.pi / 2)) * speed
        path.append((t0, t1, at + a + b * t0, v + b))
        at = at + v * (t1 - t0)
    return path


def proved(rng: Rng, case, e: Dict[str, float]) -> Tuple[iv.Config, List[iv.Command]]:
    """Proved-free commands under bound `e`: the chosen ones, and drawn ones of a whole free set."""
    agent, dt, horizon, continuation, truths, _ = case
    method = "bisect" if int(rng.g.integers(2)) == 0 else "paving"
    config = iv.Config(method=method, max_boxes=200, dt=dt, horizon=horizon, continuation=continuation, execution=e)
    secondaries = [t.secondary for t in truths]
    u = agent.admissible(dt)
    preferred = command_in(rng, u)
    fast = iv.decide(agent, preferred, secondaries, config)
    target = np.array(preferred.velocity())
    whole = iv.decide(agent, preferred, secondaries, config,
                      cost=lambda x: float(np.sum((np.array(x.velocity()) - target) ** 2)))
    out = [d.command for d in (fast, whole) if d.proved_free]
    for _ in range(8):
        c = command_in(rng, u)
        if in_free_boxes(whole, c) if method == "paving" else free_of_boxes(whole, c):
            out.append(c)
    return config, out


def least_clearance(examples: int, scale: float) -> Tuple[float, int]:
    least, pairs = [math.inf], [0]

    @settings(max_examples=examples, derandomize=True, deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(problem())
    def prop(case) -> None:
        agent, dt, horizon, continuation, truths, seed = case
        rng = Rng(seed)
        e = random_bound(rng, dt)
        _, commands = proved(rng, case, e)
        for c in commands:
            for _ in range(EXECUTIONS_PER_COMMAND):
                path = execution(rng, agent, c, e, dt, horizon, continuation, scale)
                for t in truths:
                    clearance = min_distance(path, t, rng, horizon) - agent.radius - t.radius
                    assert scale > 1.0 or clearance >= -1e-9, (
                        f"{c} proved free under {e} comes {clearance} m into contact")
                    least[0] = min(least[0], clearance)
                    pairs[0] += 1

    prop()
    return least[0], pairs[0]


def test_no_execution_within_the_bound_collides() -> None:
    least, pairs = least_clearance(400, 1.0)
    print(f"{pairs} (execution, motion) pairs, least clearance {least:.3e} m")
    assert pairs >= 2_000, f"only {pairs} pairs checked"


def test_executions_beyond_the_bound_do_collide() -> None:
    least, _ = least_clearance(400, 4.0)
    assert least < 0.0, f"no contact found beyond the bound (least clearance {least})"


def test_a_bound_never_proves_more_than_exact_execution() -> None:
    checked = [0]

    @settings(max_examples=200, derandomize=True, deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(problem())
    def prop(case) -> None:
        agent, dt, _, _, truths, seed = case
        rng = Rng(seed)
        e = random_bound(rng, dt)
        config, commands = proved(rng, case, e)
        exact = config.replace(execution=None)
        for c in commands:
            d = iv.decide(agent, c, [t.secondary for t in truths], exact)
            assert d.proved_free, f"{c} proved under {e} but not without it"
            checked[0] += 1

    prop()
    assert checked[0] > 100, f"only {checked[0]} commands compared"


@pytest.mark.parametrize("name", FIELDS)
@pytest.mark.parametrize("bad", [math.nan, math.inf, -1.0])
def test_bad_bounds_are_named_errors(name: str, bad: float) -> None:
    with pytest.raises(iv.IntervadeError) as e:
        iv.Config(execution={name: bad})
    assert e.value.field == f"config.execution.{name}"
    with pytest.raises(iv.IntervadeError) as e:
        iv.SwarmConfig(interval={"execution": {name: bad}})
    assert e.value.field == f"config.interval.execution.{name}"


def test_config_keeps_the_bound() -> None:
    bound = {"delay": 0.05, "speed": 0.2, "heading": 0.1, "position": 0.03, "position_rate": 0.1}
    c = iv.Config(execution=bound)
    assert c.execution == bound and c.replace(margin=0.1).execution == bound
    assert iv.Config().execution == dict.fromkeys(FIELDS, 0.0)
    with pytest.raises(iv.IntervadeError) as e:
        iv.Config(execution={"colour": 1.0})
    assert e.value.field == "config.execution.colour"


# --- The protocol (crates/intervade-swarm/tests/execution.rs) --------------------------------

BOUND = {"delay": 0.05, "speed": 0.2, "heading": 0.1, "position": 0.03, "position_rate": 0.1}


def test_messages_carry_it_and_older_ones_read_as_zero() -> None:
    config = iv.SwarmConfig(interval={"execution": BOUND})
    robot = iv.Robot(0, 0.5, iv.Limits.holonomic(2.0, config.dt), goal=(5.0, 0.0, 0.0), config=config)
    own = iv.Measured.exact(0.0, (0.0, 0.0, 0.0))
    m = robot.announce(own)
    assert m.execution == BOUND
    assert iv.Message.from_dict(m.to_dict()) == m
    old = m.to_dict()
    del old["execution"]
    assert iv.Message.from_dict(old).execution == dict.fromkeys(FIELDS, 0.0)
    exact = iv.Robot(0, 0.5, iv.Limits.holonomic(2.0, 0.125), goal=(5.0, 0.0, 0.0)).announce(own)
    assert "execution" not in exact.to_dict(), "a zero bound keeps the old form"


def test_a_committed_sender_is_where_its_execution_may_take_it() -> None:
    g = np.random.default_rng(3)
    dt = 0.125
    lim = iv.Limits.holonomic(2.0, dt)
    config = iv.SwarmConfig(interval={"execution": BOUND})
    robot = iv.Robot(1, 0.5, lim, goal=(5.0, 0.0, 0.0), config=config)

    def at_bound(b: float) -> float:
        x = float(g.uniform(-1.0, 1.0))
        return b if x > 0.33 else -b if x < -0.33 else 3.0 * b * x

    for _ in range(2_000):
        p = tuple(float(x) for x in g.uniform(-1.0, 1.0, 3))
        state = iv.AgentState(p, float(g.uniform(0.0, 2.0)), float(g.uniform(-3, 3)), float(g.uniform(-0.5, 0.5)))
        c = iv.Command(float(g.uniform(0.0, 2.0)), float(g.uniform(-3, 3)), float(g.uniform(-0.5, 0.5)))
        own = iv.Measured.exact(0.0, p, state.speed, state.yaw, state.pitch)
        command = {"speed": c.speed, "yaw": c.yaw, "pitch": c.pitch}
        m = iv.Message.from_dict({**robot.announce(own).to_dict(), "command": command})
        age = dt * float(g.uniform(0.0, 1.0))
        seen, model = iv.sender_state(m, age, dt, 0.0)
        assert model == "committed"
        delay = min(abs(at_bound(BOUND["delay"])), age)
        before = direction(state.yaw, state.pitch) * state.speed
        speed = max(c.speed + at_bound(BOUND["speed"]), 0.0)
        pitch = min(max(c.pitch + at_bound(BOUND["heading"]), -math.pi / 2), math.pi / 2)
        executed = direction(c.yaw + at_bound(BOUND["heading"]), pitch) * speed
        dev = np.array(g.uniform(-1.0, 1.0, 3))
        dev = dev * abs(at_bound(BOUND["position"] + BOUND["position_rate"] * age)) / max(np.linalg.norm(dev), 1e-12)
        truth = np.array(p) + before * delay + executed * (age - delay) + dev
        b = seen.position
        for axis, x in zip(b, truth):
            assert axis.lo <= x <= axis.hi, f"{truth} outside {b}"


# --- The simulator (crates/intervade-sim/tests/execution_error.rs) ----------------------------


def run(declared: str, actual: str) -> iv.Metrics:
    text = f"""
name = "circle-execution"
[config]
horizon = 0.5
seed = 11
[config.interval.execution]
{declared}
[config.actual_execution]
{actual}
{planar_circle(20, 6.0)}"""
    sim = iv.Scenario.parse(text, "circle-execution.toml").simulation()
    return sim.run(100)


def test_actual_within_declared_violates_nothing() -> None:
    m = run("speed = 0.6\nheading = 0.4", "speed = 0.6\nheading = 0.4")
    assert m.guarantee_violations == 0
    assert m.min_separation_ratio is not None and m.min_separation_ratio < 3.0


def test_actual_beyond_declared_violates() -> None:
    assert run("", "speed = 1.0\nheading = 0.8").guarantee_violations > 0
