"""The MuJoCo physics world (`intervade.physics`, docs/physics.md): small runs of each model
with bisect and the measured bound (no contact, no violation), the tracking measurement
contains fresh responses, the accounting catches a planted violation, and bad input to the
entry point names the field and exits non-zero."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("mujoco")

from intervade import SwarmConfig  # noqa: E402
from intervade.node.accounting import moving_points_distance  # noqa: E402
from intervade.physics import PhysicsError, declared_config, parse, run  # noqa: E402
from intervade.physics.accounting import Decisions, account, segment_origin_distance  # noqa: E402
from intervade.physics.cli import main  # noqa: E402
from intervade.physics.commands import random_script  # noqa: E402
from intervade.physics.run import DT, measured_bound  # noqa: E402
from intervade.physics.scenario import MODELS  # noqa: E402
from intervade.physics.tracking import deviations, run_script  # noqa: E402
from intervade.physics.world import TIMESTEP, Sphere  # noqa: E402

SMALL = {
    "diffdrive": {"model": "diffdrive", "robots": 4, "radius": 1.2, "duration": 7.0},
    "quadrotor": {"model": "quadrotor", "robots": 6, "radius": 1.5, "duration": 5.0},
}


@pytest.mark.parametrize("model", sorted(SMALL))
def test_small_swap_bisect_measured_bound_no_contact_no_violation(model: str) -> None:
    """A few robots swapping through the middle, each tracking bisect's proved-free commands
    on the engine's dynamics, with the measured bound declared: they come close (within 1.5
    times the distance the proof keeps: radii, the declared growth of each, the swarm's
    0.1 m buffer) and never touch."""
    result = run(parse({**SMALL[model], "method": "bisect"}))
    m = result.metrics
    assert (m["collisions"], m["violations"]) == (0, 0), m["episodes"]
    tube = m["declared_execution"]["position"]
    assert tube > 0.0 and m["proved_free"] > 0.9
    # They met: the least distance came within reach of a contact.
    radius = MODELS[model]().radius
    kept = 2 * radius + 2 * tube + 0.1
    assert m["min_separation"] * 2 * radius < 1.5 * kept
    # They moved toward their goals on the engine's dynamics (one may still be detouring).
    start = np.linalg.norm(result.layout.starts[: m["robots"]] - result.layout.goals[: m["robots"]], axis=1)
    end = np.linalg.norm(result.paths[-1, : m["robots"]] - result.layout.goals[: m["robots"]], axis=1)
    assert np.mean(start - end) > 1.0


@pytest.mark.parametrize("model", sorted(MODELS))
def test_measured_bound_contains_fresh_responses(model: str) -> None:
    """The declared tube (measured maxima × the safety factor) contains the deviation of a
    response it was not measured on (another random sequence of the planner's largest
    steps), and its speed error envelope holds too."""
    body = MODELS[model]()
    bound = measured_bound(body)
    assert bound["position"] > 0.0 and bound["delay"] > 0.0 and bound["speed"] > 0.0
    t, p, v, h, c = run_script(body, random_script(body.limits(), DT, body.planar, 120, seed=99), DT)
    worst = deviations(t, p, c, DT)
    tau = np.arange(len(worst)) * TIMESTEP
    ok = ~np.isnan(worst)
    assert ok.sum() > 50
    assert (worst[ok] <= bound["position"] + bound["position_rate"] * tau[ok]).all()
    assert np.max(np.abs(np.linalg.norm(v, axis=1) - c[:, 0])) <= bound["speed"]
    # Not vacuous: the response does deviate from the commanded path by a visible part of the bound.
    assert np.nanmax(worst) > 0.2 * bound["position"]


def test_accounting_catches_a_planted_violation() -> None:
    """Two ground robots swapping head-on under bisect; a push of 100 N drives one into the
    other while their decisions are proved free: the contact is counted and, being covered
    by a proof, is a guarantee violation. Without the push: neither."""
    spec = parse({"model": "diffdrive", "robots": 2, "radius": 1.0, "duration": 5.0, "method": "bisect"})

    def push(world, step):
        if step == 8:
            p = world.positions()
            world.push(0, 100.0 * (p[1] - p[0]) / np.linalg.norm(p[1] - p[0]), 0.6)

    clean = run(spec).metrics
    pushed = run(spec, world_hook=push).metrics
    assert (clean["collisions"], clean["violations"]) == (0, 0)
    assert pushed["collisions"] >= 1 and pushed["violations"] >= 1, pushed["episodes"]


def test_a_bound_below_the_truth_shows_up_as_violations() -> None:
    """The negative control on the engine's dynamics: the quadrotor swap with nothing declared
    and no buffer, under 300 ms of extra actuation delay (the truth far outside the declared
    bound): robots touch while their proofs claim otherwise, and the accounting says so. With
    the delay and no error declared but the swarm's buffer on, the margins absorb it."""
    base = {"model": "quadrotor", "scenario": "swap", "method": "bisect", "bound_scale": 0.0, "effects": {"delay": 0.3}}
    under = run(parse({**base, "buffer": 0.0})).metrics
    assert under["violations"] >= 1 and under["collisions"] >= under["violations"], under["episodes"]
    buffered = run(parse(base)).metrics
    assert (buffered["collisions"], buffered["violations"]) == (0, 0), buffered["episodes"]


def test_accounting_rules() -> None:
    """The least distance of two linear motions is the node accounting's; a contact is a
    violation only when a decision in force, within its horizon, covers the pair."""
    rng = np.random.default_rng(3)
    for _ in range(200):
        p, v, q, w = (tuple(rng.normal(size=3)) for _ in range(4))
        dt = 0.01
        e0 = np.subtract(q, p)
        e1 = e0 + dt * (np.subtract(w, v))
        assert math.isclose(segment_origin_distance(e0[None], e1[None])[0], moving_points_distance(p, v, q, w, dt), rel_tol=1e-9, abs_tol=1e-12)
    # Two bodies crossing through each other at t = 1 (along x and along y); one sphere
    # obstacle on body 0's way at t = 2.
    times = np.arange(0.0, 3.0001, TIMESTEP)
    zero = np.zeros_like(times)
    a = np.column_stack([times - 1.0, zero, zero])
    b = np.column_stack([zero, 1.0 - times, zero])
    paths = np.stack([a, b], axis=1)
    radii = np.array([0.2, 0.2])
    obstacle = [Sphere((1.0, 0.0, 0.0), 0.1)]

    def decisions(covering: bool, horizon: float = 0.5) -> Decisions:
        d = Decisions(agents=[0, 1], horizon=horizon)
        for k in range(0, 25):
            d.times.append(k * 0.125)
            d.covers.append(np.full((2, 3), covering))
        return d

    covered = account(times, paths, radii, obstacle, decisions(True))
    assert (covered.collisions, covered.violations) == (2, 2)
    free = account(times, paths, radii, obstacle, decisions(False))
    assert (free.collisions, free.violations) == (2, 0)
    # Decisions stop at 3.0 s of 0.125 s steps: contacts at 1 s and 2 s are within the horizon;
    # with no decision before them, nothing covers them.
    late = decisions(True)
    late.times, late.covers = late.times[20:], late.covers[20:]
    assert account(times, paths, radii, obstacle, late).violations == 0


def test_declared_bound_adapter() -> None:
    base = SwarmConfig(dt=0.125, horizon=0.75)
    bound = {"delay": 0.05, "speed": 0.2, "heading": 0.3, "position": 0.04, "position_rate": 0.1}
    one, two = declared_config(base, bound, 1.0, 0.5), declared_config(base, bound, 2.0, 0.5)
    # The tube goes to the core; the rest is inside the measured tube already.
    tube = {"delay": 0.0, "speed": 0.0, "heading": 0.0, "position": 0.04, "position_rate": 0.1}
    assert one.config.interval["execution"] == pytest.approx(tube) == one.execution
    assert two.config.interval["execution"] == pytest.approx({k: 2 * v for k, v in tube.items()})
    assert one.config.replace(interval={"execution": dict.fromkeys(tube, 0.0)}) == base
    assert one.intruder_limits.speed_max == pytest.approx(0.7)
    assert declared_config(base, bound, 0.0, 0.5).config == base
    with pytest.raises(PhysicsError) as e:
        declared_config(base, {**bound, "position": -1.0}, 1.0, 0.5)
    assert e.value.field == "bound.position"
    with pytest.raises(PhysicsError) as e:
        declared_config(base, bound, float("nan"), 0.5)
    assert e.value.field == "bound_scale"


@pytest.mark.parametrize(
    "spec, field",
    [
        ({"radis": 3.0}, "scenario.radis"),
        ({"radius": -1.0}, "scenario.radius"),
        ({"duration": float("nan")}, "scenario.duration"),
        ({"robots": 0}, "scenario.robots"),
        ({"robots": 2.5}, "scenario.robots"),
        ({"model": "tank"}, "scenario.model"),
        ({"effects": {"strenght": 0.8}}, "scenario.effects.strenght"),
        ({"effects": {"wind": [1.0, 2.0]}}, "scenario.effects.wind"),
        ({"effects": {"delay": -0.05}}, "scenario.effects.delay"),
        ({"sensing": {"position": float("inf")}}, "scenario.sensing.position"),
        ({"sensing": [0.01]}, "scenario.sensing"),
    ],
)
def test_bad_scenario_fields_name_the_field(spec, field, capsys) -> None:
    with pytest.raises(PhysicsError) as e:
        parse(spec)
    assert e.value.field == field
    assert main(["run", "--spec", json.dumps(spec)]) == 2
    assert f"error: {field}:" in capsys.readouterr().err


def test_entry_point_exits_non_zero_naming_the_field() -> None:
    for args, field in ((["--spec", '{"radius": -2}'], "scenario.radius"), (["--spec", "{not json"], "--spec"), (["--spec", '{"radius": NaN}'], "scenario.radius")):
        done = subprocess.run([sys.executable, "-m", "intervade.physics", "run", *args], capture_output=True, text=True, timeout=60)
        assert done.returncode == 2 and f"error: {field}:" in done.stderr, done.stderr
