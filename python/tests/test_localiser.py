"""The localiser against bodies that use every freedom their model gives them (twin of
crates/intervade-swarm/tests/localiser.rs): random 3D commands, measurement noise anywhere
in its bound, an execution error that varies within its declared bounds from instant to
instant. Every estimate must hold the true position; a body that breaks its declared error
must be able to escape it (the test can fail)."""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field
from typing import Dict, List, Tuple

import pytest

from intervade import Command, IntervadeError, Localiser, Measured

SUBSTEPS = 16
KEYS = ("delay", "speed", "heading", "position", "position_rate")


@dataclass
class Run:
    dt: float
    noise: float
    declared: Dict[str, float] = field(default_factory=dict)
    actual: Dict[str, float] = field(default_factory=dict)


def in_ball(rng: random.Random, r: float) -> List[float]:
    while True:
        v = [rng.uniform(-1.0, 1.0) for _ in range(3)]
        if sum(x * x for x in v) <= 1.0:
            return [x * r for x in v]


def velocity(speed: float, yaw: float, pitch: float) -> List[float]:
    return [speed * math.cos(pitch) * math.cos(yaw), speed * math.cos(pitch) * math.sin(yaw), speed * math.sin(pitch)]


def executed(rng: random.Random, c: Tuple[float, float, float], e: Dict[str, float]) -> List[float]:
    def err(b: float) -> float:
        return rng.uniform(-b, b) if b > 0.0 else 0.0

    speed = max(c[0] + err(e.get("speed", 0.0)), 0.0)
    h = e.get("heading", 0.0)
    return velocity(speed, c[1] + err(h), min(max(c[2] + err(h), -math.pi / 2), math.pi / 2))


def contains(box, p: List[float]) -> bool:
    return all(i.lo <= x <= i.hi for i, x in zip(box, p))


def run(r: Run, seed: int, steps: int) -> Tuple[int, float]:
    """Steps of one body: how many estimates missed the truth, and the estimate's mean width
    against the measurement's."""
    rng = random.Random(seed)
    localiser = Localiser(r.dt, r.declared)
    truth = [rng.uniform(-5.0, 5.0) for _ in range(3)]
    held = (0.0, 0.0, 0.0)
    missed, ratio = 0, 0.0
    for k in range(steps):
        centre = [x + rng.uniform(-r.noise, r.noise) for x in truth]
        b = r.noise * (1.0 + 1e-12)
        m = Measured(k * r.dt, [(x - b, x + b) for x in centre], held[0], held[1], held[2])
        estimate = localiser.localise(m)
        missed += not contains(estimate.position, truth)
        ratio += estimate.position[0].width / m.position[0].width
        if rng.random() < 0.3:
            command = (0.0, held[1], held[2])
        else:
            command = (rng.uniform(0.0, 3.0), rng.uniform(-3.1, 3.1), rng.uniform(-1.2, 1.2))
        localiser.executes(Command(*command))
        delay = rng.uniform(0.0, r.actual["delay"]) if r.actual.get("delay", 0.0) > 0.0 else 0.0
        h = r.dt / SUBSTEPS
        for i in range(SUBSTEPS):
            v = executed(rng, held if (i + 0.5) * h < delay else command, r.actual)
            truth = [x + vx * h for x, vx in zip(truth, v)]
        start = r.actual.get("position", 0.0)
        end = start + r.actual.get("position_rate", 0.0) * r.dt
        truth = [x + a - b for x, a, b in zip(truth, in_ball(rng, end), in_ball(rng, start))]
        held = command
    return missed, ratio / steps


def random_run(rng: random.Random) -> Run:
    highs = dict(zip(KEYS, (0.1, 0.3, 0.3, 0.05, 0.1)))
    declared = {k: (rng.uniform(0.0, hi) if rng.random() < 0.5 else 0.0) for k, hi in highs.items()}
    return Run(rng.choice((0.05, 0.125, 0.25)), rng.uniform(0.001, 0.2), declared, declared)


def test_every_estimate_holds_the_truth_under_any_execution_the_model_allows() -> None:
    rng = random.Random(7)
    for body in range(60):
        r = random_run(rng)
        missed, _ = run(r, body, 100)
        assert missed == 0, (body, r)


def test_without_error_a_body_is_tightly_known() -> None:
    missed, ratio = run(Run(0.125, 0.05), 1, 400)
    assert missed == 0
    assert ratio < 0.3, ratio


def test_a_body_that_breaks_its_declared_error_escapes_the_estimate() -> None:
    r = Run(0.125, 0.05, {}, {"speed": 0.3})
    assert sum(run(r, s, 200)[0] for s in range(20)) > 0


def test_bad_settings_and_measurements_are_errors_naming_the_field() -> None:
    with pytest.raises(IntervadeError) as e:
        Localiser(float("nan"))
    assert e.value.field == "dt"
    with pytest.raises(IntervadeError) as e:
        Localiser(0.125, {"speed": -1.0})
    assert e.value.field == "execution.speed"
    with pytest.raises(IntervadeError) as e:
        Localiser(0.125, {"sped": 1.0})
    assert e.value.field == "execution.sped"
