"""The swarm façade (`Swarm`, the cooperative protocol of crates/intervade-swarm) driven from
Python: a noisy RVO2-3D Sphere swap integrated here (nothing from the simulator) with a
continuous-time collision check; the NumPy bulk path; settings; and the errors.

Rust twins in crates/intervade-swarm/tests/: `facade_noise.rs` (test_facade_noise_*),
`errors.rs` (test_errors_*)."""

from __future__ import annotations

import math
import threading
import time
from typing import List, Tuple

import numpy as np
import pytest

import intervade as iv

NAN = float("nan")


# --- the façade driven by a Python integrator with noise (twin: facade_noise.rs) ----------


def fibonacci_sphere(n: int, r: float) -> np.ndarray:
    """`n` points on the sphere of radius `r`: crates/intervade-sim/src/scenario/generators.rs
    `fibonacci_sphere`, ported (same operations, same order)."""
    golden = math.pi * (3.0 - math.sqrt(5.0))
    out = []
    for i in range(n):
        z = 1.0 - 2.0 * (i + 0.5) / n
        h = math.sqrt(1.0 - z * z)
        a = golden * i
        out.append((r * h * math.cos(a), r * h * math.sin(a), r * z))
    return np.array(out)


def velocities(commands: np.ndarray) -> np.ndarray:
    """(N, 3) velocities of (N, 3) commands (speed, yaw, pitch): speed · d(yaw, pitch)."""
    s, yaw, pitch = commands[:, 0], commands[:, 1], commands[:, 2]
    c = np.cos(pitch)
    return np.column_stack([s * c * np.cos(yaw), s * c * np.sin(yaw), s * np.sin(pitch)])


def contacts_over_step(p: np.ndarray, v: np.ndarray, radii: np.ndarray, dt: float) -> List[Tuple[int, int, float]]:
    """Pairs (i < j) whose linear motions p + v·t, t in [0, dt], come closer than r_i + r_j,
    with their least distance (exact closest approach of two linear motions). Only pairs
    within reach (start distance below r_i + r_j + (|v_i| + |v_j|)·dt) are examined."""
    speed = np.linalg.norm(v, axis=1)
    reach = radii[:, None] + radii[None, :] + (speed[:, None] + speed[None, :]) * dt
    d2 = ((p[:, None, :] - p[None, :, :]) ** 2).sum(-1)
    i, j = np.nonzero(np.triu(d2 < reach**2, 1))
    if len(i) == 0:
        return []
    dp, dv = p[j] - p[i], v[j] - v[i]
    vv = (dv * dv).sum(1)
    t = np.clip(-(dp * dv).sum(1) / np.where(vv > 0, vv, 1.0), 0.0, dt)
    t = np.where(vv > 0, t, 0.0)
    dist = np.linalg.norm(dp + dv * t[:, None], axis=1)
    hit = dist < radii[i] + radii[j]
    return list(zip(i[hit].tolist(), j[hit].tolist(), dist[hit].tolist()))


def test_facade_noise_sphere_swap_200_no_collision_every_robot_home() -> None:
    """RVO2-3D's Sphere with 200 holonomic robots (radius 1.5, top speed 2, dt = horizon =
    0.125) on a Fibonacci sphere of radius 100, each to its antipode; settings of
    scenarios/sphere.toml. Each step the test measures every position with uniform noise
    within ±0.02 m per axis and gives the swarm the box measured ± 0.02 (speed, yaw and
    pitch exact: the command each robot holds), decides, and moves each robot by its
    command's velocity · dt. No contact in continuous time, so no guarantee violation, and
    every robot reaches its antipode (within 1.5 m) within 1400 steps."""
    n, radius, dt, noise, tolerance = 200, 1.5, 0.125, 0.02, 1.5
    config = iv.SwarmConfig(dt=dt, horizon=dt, method="bisect", seed=1, interval={"time_slices": 8, "grid": 4})
    limits = iv.Limits.holonomic(2.0, dt)
    p = fibonacci_sphere(n, 100.0)
    goals = -p
    heading = goals - p
    yaw = np.arctan2(heading[:, 1], heading[:, 0])
    pitch = np.arctan2(heading[:, 2], np.hypot(heading[:, 0], heading[:, 1]))
    swarm = iv.Swarm(config)
    ids = np.array(
        [swarm.add_agent(radius, limits, iv.Measured.exact(0.0, p[k], 0.0, yaw[k], pitch[k]), goal=goals[k]) for k in range(n)],
        dtype=np.uint64,
    )
    assert ids.tolist() == swarm.agent_ids() == list(range(n))
    radii = np.full(n, radius)
    commands = np.column_stack([np.zeros(n), yaw, pitch])
    rng = np.random.default_rng(1)
    reached = np.zeros(n, dtype=bool)
    contacts = violations = 0
    decide_s = 0.0
    for step in range(1400):
        now = step * dt
        # Within ±0.02 (the 1e-9 keeps the rounding of `p + noise` inside the box).
        measured = p + rng.uniform(-(noise - 1e-9), noise - 1e-9, p.shape)
        swarm.set_states(ids, np.column_stack([measured, commands]), now, position_bound=noise)
        start = time.perf_counter()
        outcome = swarm.decide(now)
        decide_s += time.perf_counter() - start
        assert outcome.ids().tolist() == ids.tolist()
        commands = outcome.commands()
        v = velocities(commands)
        hits = contacts_over_step(p, v, radii, dt)
        if hits:
            decisions = outcome.decisions
            for i, j, _ in hits:
                contacts += 1
                violations += decisions[i].covers(int(ids[j])) or decisions[j].covers(int(ids[i]))
        p = p + v * dt
        reached |= np.linalg.norm(p - goals, axis=1) <= tolerance
        if reached.all():
            break
    steps = step + 1
    print(f"\nsphere swap, 200 robots: {steps} steps, decide {1e3 * decide_s / steps:.2f} ms/step")
    assert (contacts, violations) == (0, 0)
    assert reached.all(), f"{reached.sum()} of {n} home after {steps} steps"


def test_contact_check_finds_a_crossing_inside_the_step() -> None:
    """The check is continuous: two robots that pass through each other mid-step, ending
    apart, are a contact; robots that only come close are not."""
    p = np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 5.0, 0.0]])
    v = np.array([[16.0, 0.0, 0.0], [-16.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    hits = contacts_over_step(p, v, np.full(3, 0.5), 0.125)
    assert [(i, j) for i, j, _ in hits] == [(0, 1)] and hits[0][2] == 0.0
    assert contacts_over_step(p, np.zeros((3, 3)), np.full(3, 0.5), 0.125) == []


# --- the façade's API -------------------------------------------------------------------


def two_agents(config: iv.SwarmConfig = iv.SwarmConfig()) -> Tuple[iv.Swarm, int, int]:
    """The crate's doc example: two agents 10 m apart swapping."""
    swarm = iv.Swarm(config)
    limits = iv.Limits.holonomic(2.0, 0.125)
    a = swarm.add_agent(0.5, limits, iv.Measured.exact(0.0, (-5.0, 0.0, 0.0)), goal=(5.0, 0.0, 0.0))
    b = swarm.add_agent(0.5, limits, iv.Measured.exact(0.0, (5.0, 0.0, 0.0)), goal=(-5.0, 0.0, 0.0))
    return swarm, a, b


def test_facade_doc_example() -> None:
    swarm, a, b = two_agents()
    out = swarm.decide(0.0)
    assert all(d.proved_free for d in out.decisions)
    assert [d.id for d in out.decisions] == [a, b] == [0, 1]
    assert len(out) == 2 and out.rounds >= 1
    assert out.proved_free().tolist() == [True, True] and out.fallback().tolist() == [False, False]
    c = out.commands()
    assert c.shape == (2, 3) and c.dtype == np.float64
    assert tuple(c[0]) == tuple(out.decisions[0].command)
    # Toward the goals (+x, then -x); ORCA's proposal (10 s horizon) already slows them.
    assert out.decisions[0].command.velocity()[0] > 0.5 and out.decisions[1].command.velocity()[0] < -0.5


def test_facade_targets_movers_obstacles_and_removal() -> None:
    swarm, a, b = two_agents()
    limits = iv.Limits.holonomic(2.0, 0.125)
    m1 = swarm.add_random_mover(0.5, iv.Measured.exact(0.0, (0.0, 3.0, 0.0)), limits)
    m2 = swarm.add_constant_velocity_mover(0.5, 0.0, (0.0, -3.0, 0.0), ((-0.1, 0.1), (0.9, 1.1), 0.0))
    m3 = swarm.add_waypoint_mover(0.5, [(0.0, (3.0, 3.0, 0.0)), (10.0, (3.0, -3.0, 0.0))], 0.05)
    o1 = swarm.add_sphere((-2.0, 0.5, 0.0), 0.3)
    o2 = swarm.add_box((1.0, 1.0, -1.0), (2.0, 2.0, 1.0))
    assert [m1, m2, m3, o1, o2] == [2, 3, 4, 5, 6]
    assert swarm.agent_ids() == [a, b]
    swarm.set_preferred_velocity(a, (0.0, 1.0, 0.0))
    swarm.set_preferred_command(b, iv.Command(1.0, math.pi))
    swarm.set_constant_velocity_mover(m2, 0.5, (0.0, -2.5, 0.0), (0.0, 1.0, 0.0))
    swarm.set_random_mover(m1, iv.Measured.exact(0.5, (0.0, 3.0, 0.0)), limits)
    swarm.set_waypoint_mover(m3, [(0.0, (3.0, 3.0, 0.0))], 0.0)
    for k, x in ((a, -4.0), (b, 4.0)):
        swarm.set_state(k, iv.Measured(0.5, (x, 0.0, 0.0), speed=1.0, yaw=(0.0, 0.1)))
    out = swarm.decide(0.5)
    seen = {x.id: x.model for d in out.decisions for x in d.against}
    assert all(isinstance(d.against, list) for d in out.decisions)
    assert set(seen.values()) <= {"undecided", "yielding", "shared", "random", "constant_velocity", "waypoints", "obstacle"}
    assert swarm.robot(b).preferred_command == iv.Command(1.0, math.pi) and swarm.robot(a).goal is None
    assert swarm.state(a) == iv.Measured(0.5, (-4.0, 0.0, 0.0), speed=1.0, yaw=(0.0, 0.1))
    swarm.remove(b)
    assert swarm.agent_ids() == [a]
    assert [d.id for d in swarm.decide(0.5).decisions] == [a]
    # Ids are never reused.
    assert swarm.add_sphere((9.0, 9.0, 9.0), 1.0) == 7


def test_facade_bulk_states_equal_one_by_one() -> None:
    """`set_states` gives the same states as `set_state` with the box rounded outward."""
    swarm, a, b = two_agents()
    rows = np.array([[-4.0, 0.1, 0.0, 1.0, 0.2, 0.0], [4.0, -0.1, 0.0, 1.5, 3.0, 0.1]])
    swarm.set_states([a, b], rows, 0.125, position_bound=0.05)
    m = swarm.state(b)
    assert m.time == 0.125 and m.speed == iv.Interval(1.5) and m.yaw == iv.Interval(3.0) and m.pitch == iv.Interval(0.1)
    for got, x in zip(m.position, rows[1, :3]):
        assert got.lo <= x - 0.05 and got.hi >= x + 0.05 and got.width < 0.1 + 1e-12
    bulk = swarm.decide(0.125).commands()
    other, _, _ = two_agents()
    for k, r in zip((a, b), rows):
        other.set_state(k, iv.Measured(0.125, [(math.nextafter(x - 0.05, -math.inf), math.nextafter(x + 0.05, math.inf)) for x in r[:3]], r[3], r[4], r[5]))
    np.testing.assert_array_equal(other.decide(0.125).commands(), bulk)
    # Exact positions with the default bound; ids as a NumPy array.
    swarm.set_states(np.array([a, b], dtype=np.int64), rows, 0.25)
    assert swarm.state(a).position == tuple(iv.Interval(x) for x in rows[0, :3])


def sphere_swarm(n: int, r: float, config: iv.SwarmConfig = iv.SwarmConfig()) -> iv.Swarm:
    swarm = iv.Swarm(config)
    limits = iv.Limits.holonomic(2.0, config.dt)
    for x in fibonacci_sphere(n, r):
        swarm.add_agent(0.5, limits, iv.Measured.exact(0.0, x), goal=-x)
    return swarm


def test_facade_is_deterministic() -> None:
    one, two = sphere_swarm(300, 20.0, iv.SwarmConfig(seed=3)), sphere_swarm(300, 20.0, iv.SwarmConfig(seed=3))
    np.testing.assert_array_equal(one.decide(0.0).commands(), two.decide(0.0).commands())


def test_facade_releases_the_gil_while_deciding() -> None:
    """While a big swarm decides in a thread, the main thread keeps running Python code."""
    swarm = sphere_swarm(3000, 60.0)
    done = threading.Event()
    ticks = 0

    def work() -> None:
        for _ in range(3):
            swarm.decide(0.0)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        ticks += 1
    t.join()
    assert ticks > 1000, ticks


def test_swarm_config_round_trips_and_defaults() -> None:
    c = iv.SwarmConfig()
    assert c == iv.SwarmConfig(**c.to_dict())
    assert c.method == "bisect" and c.undecided == "yield" and c.interval["preference"] == "orca"
    d = c.replace(seed=7, interval={"grid": 3}, method="potential_field")
    assert d.seed == 7 and d.interval["grid"] == 3 and d.method == "potential-field"
    assert d.interval["time_slices"] == c.interval["time_slices"]
    assert iv.Swarm(d).config == d
    # The simulator's settings are the swarm's plus its own.
    sim = iv.SimConfig().to_dict()
    assert {k: sim[k] for k in c.to_dict()} == c.to_dict()


# --- errors (twin: errors.rs) -------------------------------------------------------------

LIM = iv.Limits.holonomic(2.0, 0.125)
AT = iv.Measured.exact(0.0, (0.0, 0.0, 0.0))


def field_of(call) -> str:
    with pytest.raises(iv.IntervadeError) as e:
        call()
    assert str(e.value).startswith(e.value.field) and e.value.reason in str(e.value)
    return e.value.field


def test_errors_invalid_values_name_the_field() -> None:
    """Errors name the entity by the id it would have had (a failed add takes no id)."""
    swarm = iv.Swarm()
    assert field_of(lambda: swarm.add_agent(NAN, LIM, AT)) == "agents[0].radius"
    assert field_of(lambda: swarm.add_agent(-1.0, LIM, AT)) == "agents[0].radius"
    assert field_of(lambda: swarm.add_agent(0.5, LIM, AT, goal=(0.0, NAN, 0.0))) == "agents[0].goal"
    assert field_of(lambda: swarm.add_agent(0.5, LIM, AT, goal=(1, 0, 0), preferred_velocity=(1, 0, 0))) == "target"
    assert field_of(lambda: swarm.add_agent(0.5, LIM, AT, preferred_command=(-1.0, 0.0, 0.0))) == "preferred_command"
    assert swarm.add_agent(0.5, LIM, AT) == 0
    assert field_of(lambda: swarm.add_sphere((0, 0, NAN), 1.0)) == "agents[1].obstacle.position"
    assert field_of(lambda: swarm.add_sphere((0, 0, 0), -1.0)) == "agents[1].radius"
    assert field_of(lambda: swarm.add_box((1, 1, 1), (0, 0, 0))) == "agents[1].obstacle.aabb"
    assert field_of(lambda: swarm.add_waypoint_mover(0.5, [])) == "agents[1].waypoints"
    assert field_of(lambda: swarm.add_waypoint_mover(0.5, [(1.0, (0, 0, 0)), (0.5, (1, 0, 0))])) == "agents[1].waypoints[1].t"
    assert field_of(lambda: swarm.add_constant_velocity_mover(0.5, 0.0, (0, 0, 0), (NAN, 0, 0))) == "velocity.x"
    assert field_of(lambda: swarm.add_random_mover(NAN, AT, LIM)) == "agents[1].radius"
    assert field_of(lambda: iv.Measured(NAN, (0, 0, 0))) == "measured.time"
    assert field_of(lambda: iv.Measured(0.0, (0, 0, 0), speed=(2.0, 1.0))) == "measured.speed"
    assert field_of(lambda: iv.Measured(0.0, (0, 0, 0), speed=-1.0)) == "measured.sensed.speed"
    assert field_of(lambda: iv.Measured.exact(0.0, (0, 0, 0), pitch=2.0)) == "measured.sensed.pitch"
    assert field_of(lambda: iv.Measured.exact(0.0, (0, NAN, 0))) == "measured.sensed.position.y"
    assert field_of(lambda: swarm.decide(NAN)) == "now"
    assert field_of(lambda: iv.Robot(-1, 0.5, LIM)) == "id"
    assert field_of(lambda: iv.Robot(0, -0.5, LIM)) == "radius"
    assert field_of(lambda: iv.Mover.waypoints(0, -1.0, [(0.0, (0, 0, 0))])) == "mover.radius"
    assert field_of(lambda: iv.Obstacle.sphere(0, (0, 0, 0), -1.0)) == "obstacle.radius"


def test_errors_unknown_config_fields_and_values() -> None:
    with pytest.raises(iv.IntervadeError) as e:
        iv.SwarmConfig(colour="red")
    assert e.value.field == "config.colour" and "unknown field `colour`" in e.value.reason
    with pytest.raises(iv.IntervadeError) as e:
        iv.SwarmConfig(interval={"gird": 4})
    assert e.value.field == "config.interval.gird" and "expected one of" in e.value.reason
    assert field_of(lambda: iv.SwarmConfig(method="warp")) == "config.method"
    assert field_of(lambda: iv.SwarmConfig(dt=-1.0)) == "config.dt"
    assert field_of(lambda: iv.SwarmConfig(dt=0.5, horizon=0.25)) == "config.horizon"
    assert field_of(lambda: iv.SwarmConfig(max_rounds=0)) == "config.max_rounds"
    assert field_of(lambda: iv.SwarmConfig().replace(interval={"grid": 0})) == "config.interval.grid"


def test_errors_unknown_and_removed_ids() -> None:
    swarm = iv.Swarm()
    a = swarm.add_agent(0.5, LIM, AT)
    o = swarm.add_sphere((5, 0, 0), 1.0)
    assert field_of(lambda: swarm.set_state(99, AT)) == "agents[99]"
    assert field_of(lambda: swarm.set_goal(99, (0, 0, 0))) == "agents[99]"
    assert field_of(lambda: swarm.set_state(o, AT)) == f"agents[{o}]"
    assert field_of(lambda: swarm.set_random_mover(a, AT, LIM)) == f"agents[{a}]"
    assert field_of(lambda: swarm.robot(o)) == f"agents[{o}]"
    assert field_of(lambda: swarm.remove(-1)) == "id"
    swarm.remove(a)
    for call in (lambda: swarm.set_state(a, AT), lambda: swarm.remove(a), lambda: swarm.set_preferred_velocity(a, (0, 0, 0))):
        with pytest.raises(iv.IntervadeError, match="no such agent") as e:
            call()
        assert e.value.field == f"agents[{a}]"
    b = swarm.add_agent(0.5, LIM, AT)
    rows = np.zeros((1, 6))
    assert field_of(lambda: swarm.set_states([a], rows, 0.0)) == "ids[0]"
    assert field_of(lambda: swarm.set_states([b, b], rows, 0.0)) == "states"
    assert field_of(lambda: swarm.set_states([-1], rows, 0.0)) == "ids[0]"
    assert field_of(lambda: swarm.set_states([b], rows, 0.0, position_bound=-1.0)) == "position_bound"
    bad = rows.copy()
    bad[0, 3] = -1.0
    assert field_of(lambda: swarm.set_states([b], bad, 0.0)) == "states[0].sensed.speed"
    # Nothing was set by the failed calls.
    assert swarm.state(b) == AT


BAD_TYPES = [
    ("config field", lambda: iv.SwarmConfig(dt="fast"), "config.dt"),
    ("config table", lambda: iv.SwarmConfig(interval=3), "config.interval"),
    ("position a string", lambda: iv.Measured(0.0, "abc"), "measured.position"),
    ("speed a string", lambda: iv.Measured(0.0, (0, 0, 0), speed="fast"), "measured.speed"),
    ("time a string", lambda: iv.Measured("now", (0, 0, 0)), "time"),
    ("limits not Limits", lambda: iv.Swarm().add_agent(0.5, "limits", AT), "limits"),
    ("state not Measured", lambda: iv.Swarm().add_agent(0.5, LIM, (0, 0, 0)), "state"),
    ("goal a number", lambda: iv.Swarm().add_agent(0.5, LIM, AT, goal=3.0), "goal"),
    ("radius a string", lambda: iv.Swarm().add_sphere((0, 0, 0), "big"), "radius"),
    ("waypoints a number", lambda: iv.Swarm().add_waypoint_mover(0.5, 3), "waypoints"),
    ("ids floats", lambda: iv.Swarm().set_states([0.5], np.zeros((1, 6)), 0.0), "ids"),
    ("states a string", lambda: iv.Swarm().set_states([0], "abc", 0.0), "states"),
    ("id a string", lambda: iv.Swarm().remove("a"), "id"),
    ("config not SwarmConfig", lambda: iv.Swarm(iv.Config()), "config"),
    ("messages not Messages", lambda: iv.Robot(0, 0.5, LIM).decide(AT, [1], now=0.0), "messages[0]"),
    ("movers not a sequence", lambda: iv.Robot(0, 0.5, LIM).decide(AT, movers=3, now=0.0), "movers"),
    ("message dict a list", lambda: iv.Message.from_dict([1, 2]), "message"),
]


@pytest.mark.parametrize("what,call,field", BAD_TYPES, ids=[b[0] for b in BAD_TYPES])
def test_errors_wrong_types_raise_type_errors_naming_the_field(what, call, field) -> None:
    with pytest.raises(TypeError) as e:
        call()
    text = " ".join([str(e.value), *getattr(e.value, "__notes__", [])])
    assert field in text, f"{what}: {text}"


def test_each_phase_reports_its_cpu_time() -> None:
    # Twin of each_phase_reports_its_cpu_time (crates/intervade-swarm/tests/cpu.rs).
    swarm, _, _ = two_agents()
    decided = 0.0
    for k in range(20):
        cpu = swarm.decide(0.125 * k).cpu
        assert set(cpu) == {"broad_phase_s", "protocol_s", "decisions_s"}
        assert all(0.0 <= x < 1.0 for x in cpu.values())
        decided += cpu["decisions_s"]
    assert decided > 0.0
