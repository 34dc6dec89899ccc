"""The per-robot decision (`Robot`, crates/intervade-swarm): robots deciding on board from
`Message`s give the swarm façade's commands bit for bit when the rounds are run by hand;
messages survive `to_dict` / `from_dict` (and JSON) exactly.

Rust twin in crates/intervade-swarm/tests/: `robot_equals_facade.rs`
(test_robot_equals_facade_*)."""

from __future__ import annotations

import json
import math
from typing import Dict, List, Tuple

import numpy as np
import pytest

import intervade as iv

from test_swarm import fibonacci_sphere, velocities

DT = 0.125
LIM = iv.Limits.holonomic(2.0, DT)


def decision_key(d: iv.AgentDecision) -> Tuple:
    """Everything of a decision but its wall time."""
    return (d.id, tuple(d.command), d.proved_free, d.fallback, d.round, [(a.id, a.model) for a in d.against], d.capped, d.tests)


def rounds_by_hand(
    robots: Dict[int, iv.Robot],
    own: Dict[int, iv.Measured],
    movers: List[iv.Mover],
    obstacles: List[iv.Obstacle],
    now: float,
    config: iv.SwarmConfig,
) -> Tuple[Dict[int, iv.AgentDecision], Dict[int, int], int]:
    """The protocol's rounds with robots and messages: every robot announces; each round,
    the robots whose `waiting_for` list has all decided decide with every message delivered,
    then publish their messages. In the last allowed round everyone left decides, without
    taking undecided neighbours as yielding (the façade's last round). Returns the decisions,
    the round each was taken in and the rounds used."""
    board = {k: r.announce(own[k]) for k, r in robots.items()}
    waiting = {k: r.waiting_for(own[k], list(board.values()), movers, obstacles, now=now) for k, r in robots.items()}
    decided: Dict[int, iv.AgentDecision] = {}
    rounds = 0
    while len(decided) < len(robots):
        rounds += 1
        last = rounds >= config.max_rounds
        ready = [k for k in robots if k not in decided and (last or all(w in decided for w in waiting[k]))]
        messages = list(board.values())
        for k in ready:
            if last:
                d, m = robots[k].decide_in_round(own[k], messages, movers, obstacles, now=now, assume_yield=False)
            else:
                d, m = robots[k].decide(own[k], messages, movers, obstacles, now=now)
            assert d.round == 1 and m.command == d.command and m.state.time == now
            decided[k] = (d, rounds)
            board[k] = m
    return {k: d for k, (d, _) in decided.items()}, {k: r for k, (_, r) in decided.items()}, rounds


@pytest.mark.parametrize("undecided", ["yield", "random"])
def test_robot_equals_facade_tight_antipodal_swap(undecided: str) -> None:
    """40 robots on a sphere of radius 5 m swapping to their antipodes around a sphere
    obstacle, with a constant-velocity mover crossing; positions measured within ±0.02 m.
    For 30 steps, the rounds run by hand with `Robot`s give the façade's decisions: same
    commands (bit for bit), proofs, fallbacks, rounds and secondaries."""
    n, radius, noise = 40, 0.5, 0.02
    config = iv.SwarmConfig(dt=DT, horizon=0.5, seed=5, undecided=undecided)
    p = fibonacci_sphere(n, 5.0)
    goals = -p
    swarm = iv.Swarm(config)
    for k in range(n):
        assert swarm.add_agent(radius, LIM, iv.Measured.exact(0.0, p[k]), goal=goals[k]) == k
    obstacle = swarm.add_sphere((0.0, 0.0, 0.0), 1.0)
    mover_at, mover_v = np.array([-8.0, 0.5, 0.0]), np.array([1.0, 0.0, 0.0])
    mover = swarm.add_constant_velocity_mover(0.4, 0.0, mover_at, mover_v)
    robots = {k: iv.Robot(k, radius, LIM, goal=goals[k], config=config) for k in range(n)}
    assert all(swarm.robot(k).goal == tuple(goals[k]) for k in range(n))
    obstacles = [iv.Obstacle.sphere(obstacle, (0.0, 0.0, 0.0), 1.0)]
    rng = np.random.default_rng(7)
    commands = np.zeros((n, 3))
    most_rounds = 0
    shared = 0
    for step in range(30):
        now = step * DT
        measured = p + rng.uniform(-(noise - 1e-9), noise - 1e-9, p.shape)
        own = {
            k: iv.Measured(now, [(x - noise, x + noise) for x in measured[k]], commands[k, 0], commands[k, 1], commands[k, 2])
            for k in range(n)
        }
        for k in range(n):
            swarm.set_state(k, own[k])
        at = mover_at + mover_v * now
        swarm.set_constant_velocity_mover(mover, now, at, mover_v)
        movers = [iv.Mover.constant_velocity(mover, 0.4, now, at, mover_v)]
        outcome = swarm.decide(now)
        by_hand, round_of, rounds = rounds_by_hand(robots, own, movers, obstacles, now, config)
        assert rounds == outcome.rounds
        for d in outcome.decisions:
            mine = by_hand[d.id]
            assert round_of[d.id] == d.round
            # Robots decide in round 1 of their own; the façade numbers its rounds.
            assert decision_key(mine)[:4] == decision_key(d)[:4]
            assert decision_key(mine)[5:] == decision_key(d)[5:]
        most_rounds = max(most_rounds, outcome.rounds)
        shared += sum(a.model == "shared" for d in outcome.decisions for a in d.against)
        commands = outcome.commands()
        p = p + velocities(commands) * DT
    # The swap is tight enough that robots wait for each other and read shared commands.
    assert most_rounds >= 4 and shared > 100
    assert any(a.model == "obstacle" for d in outcome.decisions for a in d.against)


def test_robot_alone_and_its_messages() -> None:
    config = iv.SwarmConfig(seed=2)
    r = iv.Robot(3, 0.5, LIM, goal=(10.0, 0.0, 0.0), config=config)
    assert (r.id, r.radius, r.limits, r.config, r.goal) == (3, 0.5, LIM, config, (10.0, 0.0, 0.0))
    assert r.preferred_velocity is None and r.preferred_command is None
    own = iv.Measured.exact(0.25, (0.0, 0.0, 0.0), 1.0)
    hello = r.announce(own)
    assert hello.command is None and hello.id == 3 and hello.priority == r.priority(0.25) and hello.state == own
    assert r.priority(0.25) == iv.Robot(3, 0.5, LIM, config=config).priority(0.25) != r.priority(0.375)
    assert r.waiting_for(own, now=0.25) == []
    d, m = r.decide(own, [hello], now=0.25)
    assert d.proved_free and d.id == 3 and d.round == 1 and d.against == [] and d.covers(99)
    assert m.command == d.command and m.state.time == 0.25 and m.continuation == "hold"
    # Heading +x toward the goal, at top speed (nobody around).
    assert d.command.velocity()[0] > 1.99
    r.set_preferred_velocity((0.0, 1.0, 0.0))
    assert r.goal is None and r.preferred_velocity == (0.0, 1.0, 0.0)
    r.set_preferred_command(iv.Command(0.5, 1.0))
    assert r.preferred_command == iv.Command(0.5, 1.0)
    # ORCA proposes (f32, with its tiny seeded perturbation), the proof keeps it.
    c = r.decide(own, now=0.25)[0].command
    assert c.speed == pytest.approx(0.5, abs=1e-2) and c.yaw == pytest.approx(1.0, abs=1e-2)
    r.set_goal((0.0, 0.0, 0.0))
    assert r.decide(own, now=0.25)[0].command.speed < 1e-2


def test_robot_waits_for_a_higher_priority_neighbour() -> None:
    config = iv.SwarmConfig()
    a, b = iv.Robot(0, 0.5, LIM, goal=(5, 0, 0), config=config), iv.Robot(1, 0.5, LIM, goal=(-5, 0, 0), config=config)
    # 1.4 m apart: within reach of each other over the horizon (1 m of radii + 2 · 2 m/s · 0.125 s).
    sa, sb = iv.Measured.exact(0.0, (-0.7, 0.0, 0.0)), iv.Measured.exact(0.0, (0.7, 0.0, 0.0))
    ma, mb = a.announce(sa), b.announce(sb)
    assert ma.priority != mb.priority
    first, second = (a, b) if ma.priority > mb.priority else (b, a)
    s_first, s_second = (sa, sb) if first is a else (sb, sa)
    assert first.waiting_for(s_first, [ma, mb], now=0.0) == []
    assert second.waiting_for(s_second, [ma, mb], now=0.0) == [first.id]
    d1, m1 = first.decide(s_first, [ma, mb], now=0.0)
    assert [x.model for x in d1.against] == ["yielding"] and not d1.covers(second.id)
    d2, _ = second.decide(s_second, [m1], now=0.0)
    assert [x.model for x in d2.against] == ["shared"] and d2.covers(first.id)
    assert second.waiting_for(s_second, [m1], now=0.0) == []


# --- Message round trips ------------------------------------------------------------------


def test_message_round_trips_through_dicts_and_json() -> None:
    r = iv.Robot(7, 0.5, LIM, goal=(3.0, 1.0, 0.5), config=iv.SwarmConfig(seed=2**63 + 11, interval={"continuation": "brake"}))
    own = iv.Measured(1.0 / 3.0, [(0.1, 0.2), (-0.3, -0.1), 0.7], speed=(0.5, 0.5 + 1e-12), yaw=math.pi / 7, pitch=(0.1, 0.2))
    hello = r.announce(own)
    d, m = r.decide(own, [hello], now=0.375)
    assert m.command is not None and m.continuation == "brake"
    for msg in (hello, m):
        as_dict = msg.to_dict()
        assert set(as_dict) == {"id", "priority", "radius", "limits", "state", "command", "continuation"}
        back = iv.Message.from_dict(as_dict)
        assert back == msg
        assert iv.Message.from_dict(json.loads(json.dumps(as_dict))) == msg
        assert back.state.position == msg.state.position and back.priority == msg.priority
    assert hello.to_dict()["command"] is None
    assert iv.Message.from_dict(m.to_dict()).command == d.command


def test_message_from_dict_rejects_what_is_not_a_message() -> None:
    d = iv.Robot(1, 0.5, LIM).announce(iv.Measured.exact(0.0, (0, 0, 0))).to_dict()
    with pytest.raises(iv.IntervadeError) as e:
        iv.Message.from_dict({**d, "colour": "red"})
    assert e.value.field == "message.colour"
    with pytest.raises(iv.IntervadeError) as e:
        iv.Message.from_dict({**d, "radius": -1.0})
    assert e.value.field == "message.radius"
    bad = json.loads(json.dumps(d))
    bad["state"]["state"]["speed"] = {"lo": 1.0, "hi": 0.5}
    with pytest.raises(iv.IntervadeError) as e:
        iv.Message.from_dict(bad)
    assert e.value.field.startswith("message.state")
    missing = dict(d)
    del missing["limits"]
    with pytest.raises(iv.IntervadeError, match="missing field `limits`"):
        iv.Message.from_dict(missing)
    with pytest.raises(TypeError, match="message.id"):
        iv.Message.from_dict({**d, "id": "seven"})
