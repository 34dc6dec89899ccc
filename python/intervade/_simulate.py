"""Runs of the simulator from Python: `simulate` one scenario with one method, `compare`
methods on the same scenario and seed, `metrics_table` of the runs. Thin helpers over
`Scenario`, `Simulation` and the native `_compare` and `_metrics_table` (the simulator's,
as for `intervade compare`)."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, List, Optional, Union

import numpy as np

from . import _native
from ._native import Metrics, Scenario, SimConfig, Simulation

#: Every method of the simulator, in the order of the comparison tables.
METHODS = ("seed", "bisect", "paving", "orca", "potential-field", "straight")


@dataclass(frozen=True)
class SimResult:
    """One run: its metrics and what was recorded.

    `trajectories` has shape (steps + 1, agents, 3): every agent's position at the start and
    after each step (only the start if `record_trajectories` was False). `series` maps
    "min_separation_ratio" (NaN where no pair was within range), "mean_decision_us",
    "wall_time_s", "rounds", "collisions" and "fallbacks" to (steps,) arrays. `kinds`,
    `radii` and `goals` describe the agents by id (`goals[i]` is NaN for agents without one);
    `aabbs` maps box obstacles' ids to their corners (min, max). `replay` is the path of the
    replay file written (`simulate(..., replay=PATH)`; `intervade.replay.load` reads it), else
    None.
    """

    scenario: str
    method: str
    metrics: Metrics
    dt: float
    trajectories: np.ndarray
    series: Dict[str, np.ndarray]
    kinds: List[str]
    radii: np.ndarray
    goals: np.ndarray
    aabbs: Dict[int, Any] = field(default_factory=dict)
    replay: Optional[str] = None

    @property
    def steps(self) -> int:
        """Steps run."""
        return int(self.metrics.steps)

    @property
    def times(self) -> np.ndarray:
        """Time (s) at the end of each step: shape (steps,)."""
        return self.dt * np.arange(1, len(self.series["wall_time_s"]) + 1)


ScenarioLike = Union[str, "os.PathLike[str]", Scenario]


def _scenario(scenario: ScenarioLike) -> Scenario:
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, (str, os.PathLike)):
        return Scenario.load(scenario)
    raise TypeError(f"scenario: expected a name, a path or a Scenario, got {type(scenario).__name__}")


def simulate(
    scenario: ScenarioLike,
    method: Optional[str] = None,
    *,
    steps: Optional[int] = None,
    seed: Optional[int] = None,
    record_trajectories: bool = True,
    replay: Optional[Union[str, "os.PathLike[str]"]] = None,
    **config: Any,
) -> SimResult:
    """Runs `scenario` (a standard name, a TOML path or a `Scenario`) with `method` (default:
    the scenario's) for at most `steps` steps (default: the scenario's budget; a run stops
    once every cooperative agent has reached its goal).

    `seed` and any other `SimConfig` keyword (`dt`, `horizon`, `strategy`, `noise={...}`,
    `interval={...}`, ...) override the scenario's settings. `replay` is a path to record the
    run's replay file to (docs/replay.md; `intervade.replay.load` reads it). Returns a
    `SimResult`.
    """
    sc = _scenario(scenario)
    changes: Dict[str, Any] = dict(config)
    changes["record_trajectories"] = record_trajectories
    if method is not None:
        changes["method"] = method
    if seed is not None:
        changes["seed"] = seed
    cfg: SimConfig = sc.config.replace(**changes)
    sim = sc.replace(config=cfg).simulation()
    budget = sc.max_steps if steps is None else steps
    if replay is not None:
        sim.record_replay(replay)
    metrics = sim.run(budget)
    return _result(sc.name, sim, metrics, replay=sim.finish_replay())


def _result(scenario: str, sim: Simulation, metrics: Metrics, replay: Optional[str] = None) -> SimResult:
    """The `SimResult` of a simulation that has run."""
    cfg = sim.config
    agents = sim.agents
    goals = np.array([a.goal if a.goal is not None else (np.nan,) * 3 for a in agents], dtype=float).reshape(-1, 3)
    return SimResult(
        scenario=scenario,
        method=cfg.method,
        metrics=metrics,
        dt=cfg.dt,
        trajectories=sim.trajectories(),
        series=dict(sim.series()),
        kinds=[a.kind for a in agents],
        radii=sim.radii(),
        goals=goals,
        aabbs={a.id: a.aabb_corners for a in agents if a.aabb_corners is not None},
        replay=replay,
    )


def compare(
    scenario: ScenarioLike,
    methods: Optional[Iterable[str]] = None,
    *,
    steps: Optional[int] = None,
    seed: Optional[int] = None,
    record_trajectories: bool = True,
    **config: Any,
) -> Dict[str, SimResult]:
    """Runs the same scenario and seed with each method (default: the simulator's
    comparison, bisect, orca, potential-field and straight, as `intervade compare`); returns
    {method: SimResult} in the order given (duplicates run once). Same keywords as
    `simulate`."""
    sc = _scenario(scenario)
    changes: Dict[str, Any] = dict(config)
    if seed is not None:
        changes["seed"] = seed
    if changes:
        sc = sc.replace(config=sc.config.replace(**changes))
    names = None if methods is None else list(methods)
    runs = _native._compare(sc, names, steps=steps, record_trajectories=record_trajectories)
    return {method: _result(sc.name, sim, metrics) for method, sim, metrics in runs}


def metrics_table(results: Union[Dict[str, SimResult], Iterable[Metrics]], *, markdown: bool = True) -> str:
    """The metrics of several runs as a table, one row per run with the columns of
    `intervade compare`: Markdown (default) or aligned plain text."""
    rows = [r.metrics for r in results.values()] if isinstance(results, dict) else list(results)
    return _native._metrics_table(rows, markdown=markdown)
