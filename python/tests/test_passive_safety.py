"""Passive safety (twin of crates/intervade/tests/passive_safety.rs): under
continuation="stop", a command proved free, followed by braking to rest, never meets a
secondary while the primary still moves, whatever the secondary does within its model:
random movers over stops of up to about 40 steps, driven at random or steered at the
primary as fast as their limits allow; braking neighbours, known movers and obstacles over
the whole horizon, rest included. Checked in continuous time."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import intervade as iv
from test_soundness import command_in, free_of_boxes, in_free_boxes, lerp, limits, secondary, unit
from truth import Rng, Truth, direction, min_distance, min_distance_linear, primary_path

COMMANDS_PER_PROBLEM = 40
MOTIONS_PER_COMMAND = 3


@st.composite
def stop_problem(draw):
    """A primary that can rest, stops of 1 to about 40 steps, a horizon of the longest stop or
    a little more, and secondaries as far as the stop reaches, mostly random movers."""
    dt = lerp(draw(unit), 0.05, 0.3)
    speed_max = lerp(draw(unit), 0.5, 2.5)
    stop_steps = lerp(draw(unit), 0.5, 40.0)
    drawn = draw(limits())
    lim = iv.Limits(0.0, speed_max, speed_max / (stop_steps * dt), drawn.yaw_rate_max, drawn.pitch_rate_max,
                    drawn.pitch_max)
    state = iv.AgentState((0.0, 0.0, 0.0), lerp(draw(unit), 0.0, speed_max), lerp(draw(unit), -3.2, 3.2),
                          lerp(draw(unit), -lim.pitch_max, lim.pitch_max))
    agent = iv.Agent(state, lim, lerp(draw(unit), 0.05, 0.6))
    needed = iv.Config(dt=dt).stop_horizon(lim)
    horizon = needed * lerp(draw(unit), 1.0, 1.3)
    reach = speed_max * horizon
    truths = draw(st.lists(secondary(dt, horizon, spread=3.0 + 2.0 * reach, movers_only=draw(st.booleans())),
                           min_size=1, max_size=4))
    return agent, dt, horizon, truths, draw(st.integers(0, 2**32 - 1))


def pursuit(t: Truth, rng: Rng, primary, horizon: float):
    """A random mover steered at the primary: each of its steps it turns as far as its rates
    allow toward where the primary's path is at the end of that step, and speeds up as far as
    they allow. None for any other secondary."""
    if t.kind != "random":
        return None
    lim, s, dt = t.limits, t.sensed, t.dt
    p = np.array([rng.range(*s["position"][i]) for i in range(3)])
    speed = min(max(rng.range(*s["speed"]), lim.speed_min), lim.speed_max)
    yaw, pitch = rng.range(*s["yaw"]), min(max(rng.range(*s["pitch"]), -lim.pitch_max), lim.pitch_max)

    def at(time: float):
        for t0, t1, p0, v in primary:
            if time <= t1:
                return p0 + v * (time - t0)
        t0, t1, p0, v = primary[-1]
        return p0 + v * (t1 - t0)

    pieces, step = [], 0
    while step * dt < horizon:
        t0, t1 = step * dt, min((step + 1) * dt, horizon)
        to = at(t1) - p
        want_yaw = math.atan2(to[1], to[0])
        want_pitch = math.asin(to[2] / max(float(np.linalg.norm(to)), 1e-12))
        turn = (want_yaw - yaw + math.pi) % (2 * math.pi) - math.pi
        yaw += min(max(turn, -lim.yaw_rate_max * dt), lim.yaw_rate_max * dt)
        pitch += min(max(want_pitch - pitch, -lim.pitch_rate_max * dt), lim.pitch_rate_max * dt)
        pitch = min(max(pitch, -lim.pitch_max), lim.pitch_max)
        speed = min(max(speed + lim.accel_max * dt, lim.speed_min), lim.speed_max)
        v = direction(yaw, pitch) * speed
        pieces.append((t0, t1, p, v))
        p = p + v * (t1 - t0)
        step += 1
    return pieces


def distance_to_pieces(primary, pieces) -> float:
    best = math.inf
    for s0, s1, q0, w in pieces:
        for t0, t1, p0, v in primary:
            a, b = max(t0, s0), min(t1, s1)
            if a <= b:
                best = min(best, min_distance_linear(p0 + v * (a - t0) - (q0 + w * (a - s0)), v - w, b - a))
    return best


def check(method: iv.Config, case) -> tuple[int, int]:
    """(proved-free samples checked, of which of stops past 16 steps)."""
    agent, dt, horizon, truths, seed = case
    rng = Rng(seed)
    config = method.replace(dt=dt, horizon=horizon, continuation="stop", fallback="brake")
    secondaries = [t.secondary for t in truths]
    u = agent.admissible(dt)
    preferred = command_in(rng, u)
    target = np.array(preferred.velocity())
    fast = iv.decide(agent, preferred, secondaries, config)
    d = iv.decide(agent, preferred, secondaries, config,
                  cost=lambda x: float(np.sum((np.array(x.velocity()) - target) ** 2)))
    drawn = [command_in(rng, u) for _ in range(COMMANDS_PER_PROBLEM)]
    drawn = [(c, in_free_boxes(d, c) if config.method == "paving" else free_of_boxes(d, c)) for c in drawn]
    samples = long = 0
    lim = agent.limits
    for c, proved in [(fast.command, fast.proved_free), (d.command, d.proved_free), *drawn]:
        if not proved:
            continue
        path = primary_path(np.array(agent.state.position), c, dt, horizon, (lim.accel_max, 0.0))
        moving = [piece for piece in path if np.linalg.norm(piece[3]) > 0.0]
        stop_steps = 1 + math.ceil(c.speed / (lim.accel_max * dt))
        for t in truths:
            # A mover that may do anything is kept clear of while the primary moves; a braking
            # neighbour, a known mover or an obstacle over the whole horizon.
            free_to_roam = t.kind == "random" or (t.kind == "cooperative" and not t.brakes_after)
            checked = moving if free_to_roam else path
            if not checked:
                continue
            dists = [min_distance(checked, t, rng, horizon) for _ in range(MOTIONS_PER_COMMAND)]
            chase = pursuit(t, rng, path, horizon)
            if chase is not None:
                dists.append(distance_to_pieces(checked, chase))
            reach = agent.radius + t.radius
            for dist in dists:
                assert dist >= reach - 1e-9, (
                    f"command {c} proved free by {config.method} under stop comes within {dist} < {reach} "
                    f"of {t.kind} {t.secondary} while moving"
                )
                samples += 1
                long += stop_steps > 16
    return samples, long


def run(method: iv.Config, examples: int, min_samples: int, min_long: int) -> None:
    total = [0, 0]

    @settings(max_examples=examples, derandomize=True, deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(stop_problem())
    def prop(case) -> None:
        for i, k in enumerate(check(method, case)):
            total[i] += k

    prop()
    print(f"{method.method} under stop: {total[0]} samples ({total[1]} of stops past 16 steps) over {examples} problems")
    assert total[0] >= min_samples, f"only {total[0]} proved-free samples checked (want {min_samples})"
    assert total[1] >= min_long, f"only {total[1]} samples of stops past 16 steps (want {min_long})"


def test_bisect_stops_are_never_touched_while_moving() -> None:
    run(iv.Config(method="bisect"), 250, 3000, 300)


def test_paving_stops_are_never_touched_while_moving() -> None:
    run(iv.Config(method="paving", eps=0.05, max_boxes=200), 120, 1500, 100)


def test_stop_refuses_what_cannot_rest() -> None:
    """Twin of the core's stop.rs unit tests: the horizon must hold the longest stop, the
    agent must be able to rest, and the fallback must continue the stop."""
    lim = iv.Limits(0.0, 2.0, 2.0, 2.0)
    needed = iv.Config(dt=0.125).stop_horizon(lim)
    assert needed == pytest.approx(1.125) and needed >= 1.125
    config = iv.Config(continuation="stop", fallback="brake", dt=0.125, horizon=needed)
    config.check_stop(lim)
    with pytest.raises(ValueError, match="config.horizon"):
        config.replace(horizon=1.0).check_stop(lim)
    with pytest.raises(ValueError, match="agent.limits.speed_min"):
        config.check_stop(iv.Limits(0.5, 2.0, 2.0, 2.0))
    with pytest.raises(ValueError, match="config.fallback"):
        iv.Config(continuation="stop", horizon=2.0)
    delayed = config.replace(execution={"delay": 0.1, "speed": 0.2})
    assert delayed.stop_horizon(lim) >= 0.1 + 0.125 + 2.2 / 2.0
