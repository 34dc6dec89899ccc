"""Localisation in simulation (docs/guarantee.md, "Localisation"), twin of
crates/intervade-sim/tests/localisation.rs: 40 robots swap on a circle with ±5 cm of
position noise under passive safety. Measured afresh each step the crowd jams; with each
measurement intersected with the prediction everyone gets home, and nothing is violated,
also when the robots execute their commands with the error they declare."""

from __future__ import annotations

import intervade as iv
from scenario_text import planar_circle

STOP = 'horizon = 1.5\n[config.interval]\ncontinuation = "stop"\nfallback = "brake"'


def run(config: str, noise: str, execution: str, steps: int) -> iv.Metrics:
    text = f"""
name = "jam"
[config]
dt = 0.125
seed = 1
goal_tolerance = 0.5
{config}
[config.interval.execution]
{execution}
[config.actual_execution]
{execution}
[config.noise]
position = 0.05
{noise}
{planar_circle(40, 12.0)}"""
    return iv.Scenario.parse(text, "jam.toml").simulation().run(steps)


def test_contracted_localisation_gets_a_noisy_crowd_home_that_measurement_alone_jams() -> None:
    contracted = run(STOP, "", "", 400)
    assert (contracted.collisions, contracted.guarantee_violations) == (0, 0), contracted
    assert contracted.reached == 40, contracted
    measured = run(STOP, 'localisation = "measured"', "", 100)
    assert measured.guarantee_violations == 0, measured
    assert measured.empty_free_set_steps > 20 * max(contracted.empty_free_set_steps, 1), (measured, contracted)


def test_contracted_localisation_keeps_every_proof_under_the_declared_execution_error() -> None:
    m = run("horizon = 0.5", "", "speed = 0.3\nheading = 0.2", 300)
    assert m.guarantee_violations == 0, m
    assert m.reached >= 20 and m.min_separation_ratio < 1.5, m
