"""Soundness (twin of crates/intervade/tests/soundness.rs): no command that a sound method
proves free comes closer than the sum of radii to any admissible motion of any secondary,
checked in continuous time. Random problems (hypothesis, derandomized) hold every secondary
type, with intervals for sensed positions, velocities and states."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import intervade as iv
from truth import Rng, Truth, min_distance, primary_path

COMMANDS_PER_PROBLEM = 40
MOTIONS_PER_COMMAND = 3
# Decisions toward other random preferences per problem: they exercise bisect's refinement,
# whose choices lie inside collision boxes and are proved one by one.
REFINED_DECISIONS = 4
KINDS = ("sphere", "aabb", "constant_velocity", "waypoints", "random", "cooperative")

unit = st.floats(0.0, 1.0, allow_nan=False)


def lerp(u: float, lo: float, hi: float) -> float:
    return lo + (hi - lo) * u


@st.composite
def limits(draw) -> iv.Limits:
    speed_max = lerp(draw(unit), 0.5, 2.5)
    planar = draw(st.integers(0, 2)) == 0  # a third keep the pitch fixed (degenerate dimension)
    return iv.Limits(
        lerp(draw(unit), 0.0, 0.3 * speed_max),
        speed_max,
        lerp(draw(unit), 0.5, 10.0),
        lerp(draw(unit), 0.2, 30.0),
        0.0 if planar else lerp(draw(unit), 0.0, 4.0),
        0.0 if planar else lerp(draw(unit), 0.0, 1.3),
    )


def interval_around(draw, c: float, max_half: float):
    h = lerp(draw(unit), 0.0, max_half)
    return (c - h, c + h)


@st.composite
def secondary(draw, dt: float, horizon: float, spread: float = 3.0, movers_only: bool = False) -> Truth:
    """A secondary up to `spread` (m) away; with `movers_only`, a random or cooperative one."""
    kind = draw(st.sampled_from(KINDS[4:] if movers_only else KINDS))
    radius = lerp(draw(unit), 0.0, 0.6)
    dist = lerp(draw(unit), 0.3, spread)
    at = np.array(iv.Command(dist, lerp(draw(unit), -3.2, 3.2), lerp(draw(unit), -0.6, 0.6)).velocity())
    noise = 0.1
    if kind == "sphere":
        return Truth(kind, radius, iv.Secondary.sphere(at, radius), center=at)
    if kind == "aabb":
        half = np.array([lerp(draw(unit), 0.0, 0.4) for _ in range(3)])
        lo, hi = at - half, at + half
        return Truth(kind, 0.0, iv.Secondary.aabb(lo, hi), box=(lo, hi))
    if kind == "constant_velocity":
        v = [lerp(draw(unit), -2.0, 2.0) for _ in range(3)]
        position = [interval_around(draw, float(c), noise) for c in at]
        velocity = [interval_around(draw, c, 2 * noise) for c in v]
        s = iv.Secondary.constant_velocity(position, velocity, radius)
        return Truth(kind, radius, s, position=position, velocity=velocity)
    if kind == "waypoints":
        points = []
        for i in range(3):
            off = np.array([lerp(draw(unit), -0.5 * i, 0.5 * i) for _ in range(3)])
            points.append((horizon * i * 0.75, tuple(at + off)))
        tolerance = lerp(draw(unit), 0.0, 0.05)
        s = iv.Secondary.waypoints(points, radius, tolerance)
        return Truth(kind, radius, s, points=points, tolerance=tolerance)
    lim = draw(limits())
    speed = lerp(draw(unit), lim.speed_min, lim.speed_max)
    yaw = lerp(draw(unit), -3.2, 3.2)
    pitch = lerp(draw(unit), -lim.pitch_max, lim.pitch_max)
    sensed = {
        "position": [interval_around(draw, float(c), noise) for c in at],
        "speed": interval_around(draw, speed, noise),
        "yaw": interval_around(draw, yaw, noise),
        "pitch": interval_around(draw, pitch, noise),
    }
    sensed["speed"] = (max(sensed["speed"][0], 0.0), sensed["speed"][1])
    p = sensed["pitch"]
    clipped = (max(p[0], -lim.pitch_max), min(p[1], lim.pitch_max))
    sensed["pitch"] = clipped if clipped[0] <= clipped[1] else p
    state = iv.SensedState(sensed["position"], sensed["speed"], sensed["yaw"], sensed["pitch"])
    if kind == "random":
        s = iv.Secondary.random(state, lim, dt, radius)
        return Truth(kind, radius, s, sensed=sensed, limits=lim, dt=dt)
    u = iv.CommandBox.admissible(iv.AgentState(at, speed, yaw, pitch), lim, dt)
    shared = iv.Command(lerp(draw(unit), u.speed.lo, u.speed.hi), lerp(draw(unit), u.yaw.lo, u.yaw.hi),
                        lerp(draw(unit), u.pitch.lo, u.pitch.hi))
    brakes_after = draw(st.booleans())
    s = iv.Secondary.cooperative(state, lim, dt, radius, shared, brakes_after=brakes_after)
    return Truth(kind, radius, s, sensed=sensed, limits=lim, dt=dt, shared=shared, brakes_after=brakes_after)


@st.composite
def harsh_problem(draw):
    """The harsher mix (twin of crates/intervade/tests/common/harsh.rs): exact secondaries
    within reach, close, behind a primary that can turn about, both sides of a narrow gap,
    or crossing its path."""
    lim = draw(limits())
    dt = lerp(draw(unit), 0.05, 0.3)
    about = draw(st.integers(0, 2)) == 0
    if about:
        lim = iv.Limits(lim.speed_min, lim.speed_max, lim.accel_max, lerp(draw(unit), 0.75, 1.0) * math.pi / dt,
                        lim.pitch_rate_max, lim.pitch_max)
    state = iv.AgentState((0.0, 0.0, 0.0), lerp(draw(unit), lim.speed_min, lim.speed_max), lerp(draw(unit), -3.2, 3.2),
                          lerp(draw(unit), -lim.pitch_max, lim.pitch_max))
    agent = iv.Agent(state, lim, lerp(draw(unit), 0.05, 0.6))
    continuation = "brake" if draw(st.integers(0, 2)) == 0 else "hold"
    horizon = dt * draw(st.integers(1, 12 if continuation == "brake" else 3))
    u = agent.admissible(dt)
    reach, rho = u.speed.hi * horizon, agent.radius

    def heading():
        return lerp(draw(unit), u.yaw.lo, u.yaw.hi), lerp(draw(unit), u.pitch.lo, u.pitch.hi)

    def at(yaw: float, pitch: float, dist: float) -> np.ndarray:
        return np.array(iv.Command(dist, yaw, pitch).velocity())

    def sphere(c: np.ndarray, r: float) -> Truth:
        return Truth("sphere", r, iv.Secondary.sphere(c, r), center=c)

    truths = []
    for _ in range(draw(st.integers(1, 3))):
        r = lerp(draw(unit), 0.0, 0.6)
        dist = rho + r + reach * lerp(draw(unit), 0.1, 0.9)
        kind = draw(st.integers(0, 4 if about else 3))
        yaw, pitch = heading()
        if kind == 0:
            truths.append(sphere(at(yaw, pitch, dist), r))
        elif kind == 1:
            c = at(yaw, pitch, dist + 0.2)
            half = np.array([lerp(draw(unit), 0.05, 0.4) for _ in range(3)])
            truths.append(Truth("aabb", 0.0, iv.Secondary.aabb(c - half, c + half), box=(c - half, c + half)))
        elif kind == 2:
            gap = 2 * rho + lerp(draw(unit), 0.02, 0.5) * rho
            ahead, side = at(yaw, pitch, dist), at(yaw + math.pi / 2, 0.0, gap / 2 + r)
            truths += [sphere(ahead + side, r), sphere(ahead - side, r)]
        elif kind == 3:
            s, t = lerp(draw(unit), u.speed.lo, u.speed.hi), lerp(draw(unit), 0.2, 1.0) * horizon
            v = at(yaw + lerp(draw(unit), 0.5, 2.6), lerp(draw(unit), -0.3, 0.3), lerp(draw(unit), 0.5, 3.0))
            start = at(yaw, pitch, s * t) - v * t
            position, velocity = [(float(x), float(x)) for x in start], [(float(x), float(x)) for x in v]
            sec = iv.Secondary.constant_velocity(position, velocity, r)
            truths.append(Truth("constant_velocity", r, sec, position=position, velocity=velocity))
        else:
            truths.append(sphere(at(agent.state.yaw + math.pi + lerp(draw(unit), -0.3, 0.3), pitch, dist), r))
    return agent, dt, horizon, continuation, truths, draw(st.integers(0, 2**32 - 1))


@st.composite
def problem(draw):
    lim = draw(limits())
    state = iv.AgentState((0.0, 0.0, 0.0), lerp(draw(unit), lim.speed_min, lim.speed_max), lerp(draw(unit), -3.2, 3.2),
                          lerp(draw(unit), -lim.pitch_max, lim.pitch_max))
    agent = iv.Agent(state, lim, lerp(draw(unit), 0.05, 0.6))
    dt = lerp(draw(unit), 0.05, 0.3)
    # A third brake after the step, over up to 12 steps (to cover stops within the horizon,
    # and random reaches past their 8 kept steps).
    continuation = "brake" if draw(st.integers(0, 2)) == 0 else "hold"
    horizon = dt * draw(st.integers(1, 12 if continuation == "brake" else 3))
    truths = draw(st.lists(secondary(dt, horizon), min_size=1, max_size=4))
    return agent, dt, horizon, continuation, truths, draw(st.integers(0, 2**32 - 1))


def command_in(rng: Rng, u: iv.CommandBox) -> iv.Command:
    return iv.Command(rng.range(u.speed.lo, u.speed.hi), rng.range(u.yaw.lo, u.yaw.hi), rng.range(u.pitch.lo, u.pitch.hi))


def inside(j: iv.CommandBox, c: iv.Command) -> bool:
    """In the closed box (the core's `outside` negated, yaw unwrapped as U)."""
    return j.speed.contains(c.speed) and j.yaw.contains(c.yaw) and j.pitch.contains(c.pitch)


def free_of_boxes(d: iv.Decision, c: iv.Command) -> bool:
    """In U minus the union of the collision sets' pieces."""
    return all(not inside(j, c) for r in d.results for j in r.pieces)


def free_of_hulls(d: iv.Decision, c: iv.Command) -> bool:
    """In U minus the union of the collision boxes (the hulls of the pieces)."""
    return all(r.collision_box is None or not inside(r.collision_box, c) for r in d.results)


def in_free_boxes(d: iv.Decision, c: iv.Command) -> bool:
    return any(b.contains(c) for b in d.free_boxes)


def check(method: iv.Config, case) -> tuple[int, int, int]:
    """(proved-free samples checked, of which from refined choices, from split boxes)."""
    agent, dt, horizon, continuation, truths, seed = case
    rng = Rng(seed)
    config = method.replace(dt=dt, horizon=horizon, continuation=continuation)
    secondaries = [t.secondary for t in truths]
    u = agent.admissible(dt)
    preferred = command_in(rng, u)

    def toward(c: iv.Command):
        target = np.array(c.velocity())
        return lambda x: float(np.sum((np.array(x.velocity()) - target) ** 2))

    fast = iv.decide(agent, preferred, secondaries, config)
    # A user cost skips the fast path: the whole free set is computed and sampled.
    others = [iv.decide(agent, preferred, secondaries, config, cost=toward(command_in(rng, u)))
              for _ in range(REFINED_DECISIONS)]
    d = iv.decide(agent, preferred, secondaries, config, cost=toward(preferred))
    chosen = [(x.command, x.proved_free) for x in [fast, d, *others]]
    drawn = [command_in(rng, u) for _ in range(COMMANDS_PER_PROBLEM)]
    drawn = [(c, in_free_boxes(d, c) if config.method == "paving" else free_of_boxes(d, c)) for c in drawn]
    samples = refined = split = 0
    p = np.array(agent.state.position)
    lim = agent.limits
    brake = (lim.accel_max, lim.speed_min) if continuation == "brake" else None
    for c, proved in chosen + drawn:
        if not proved:
            continue
        by_refinement = config.method == "bisect" and not free_of_boxes(d, c)
        by_pieces = config.method == "bisect" and not by_refinement and not free_of_hulls(d, c)
        path = primary_path(p, c, dt, horizon, brake)
        for t in truths:
            for _ in range(MOTIONS_PER_COMMAND):
                dist = min_distance(path, t, rng, horizon)
                reach = agent.radius + t.radius
                assert dist >= reach - 1e-9, (
                    f"command {c} proved free by {config.method} ({continuation}) comes within {dist} < {reach} "
                    f"of {t.kind} {t.secondary}"
                )
                samples += 1
                refined += by_refinement
                split += by_pieces
    return samples, refined, split


def run(method: iv.Config, examples: int, min_samples: int, min_refined: int, min_split: int = 0,
        problems=problem) -> None:
    total = [0, 0, 0]

    @settings(max_examples=examples, derandomize=True, deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(problems())
    def prop(case) -> None:
        for i, k in enumerate(check(method, case)):
            total[i] += k

    prop()
    print(f"{method.method}: {total[0]} samples ({total[1]} from refined choices, {total[2]} from split boxes) "
          f"over {examples} problems")
    assert total[0] >= min_samples, f"only {total[0]} proved-free samples checked (want {min_samples})"
    assert total[1] >= min_refined, f"only {total[1]} samples from refined choices (want {min_refined})"
    assert total[2] >= min_split, f"only {total[2]} samples from split boxes (want {min_split})"


def test_bisect_never_proves_a_colliding_command_free() -> None:
    # Bisect's pieces now prove many of the commands inside hulls that only the refinement
    # proved before: fewer refined samples here, more in the harsher mix below.
    run(iv.Config(method="bisect", steps=(10, 10, 10)), 250, 5000, 25)


def test_bisect_split_boxes_never_prove_a_colliding_command_free() -> None:
    """Twin of the Rust test of that name: the harsher mix, where bisect splits its boxes."""
    run(iv.Config(method="bisect"), 250, 3000, 100, 100, problems=harsh_problem)
    run(iv.Config(method="paving", eps=0.05, max_boxes=200), 100, 1000, 0, problems=harsh_problem)


def test_paving_never_proves_a_colliding_command_free() -> None:
    run(iv.Config(method="paving", eps=0.05, max_boxes=200), 250, 5000, 0)


def test_truth_finds_collisions() -> None:
    """The oracle is not vacuous: a command straight into a sphere is found to collide."""
    sphere = Truth("sphere", 0.5, iv.Secondary.sphere((1.0, 0.0, 0.0), 0.5), center=np.array([1.0, 0.0, 0.0]))
    path = primary_path(np.zeros(3), iv.Command(1.0, 0.0, 0.0), 0.125, 1.0)
    d = min_distance(path, sphere, Rng(0), 1.0)
    assert math.isclose(d, 0.0, abs_tol=1e-12)


def test_exact_box_distance_matches_dense_sampling() -> None:
    """The exact box distance of the oracle against dense sampling of the segment."""
    from truth import min_distance_to_aabb

    g = np.random.default_rng(3)
    for _ in range(200):
        lo = g.uniform(-1, 0, 3)
        hi = lo + g.uniform(0, 1, 3)
        p, v = g.uniform(-3, 3, 3), g.uniform(-4, 4, 3)
        t = np.linspace(0.0, 1.0, 20001)[:, None]
        q = p + v * t
        sampled = np.min(np.linalg.norm(q - np.clip(q, lo, hi), axis=1))
        exact = min_distance_to_aabb(p, v, lo, hi, 1.0)
        assert exact <= sampled + 1e-12
        assert exact >= sampled - 1e-3
