"""Runs of the simulator from Python: `simulate` one scenario with one method, `compare`
methods on the same scenario and seed. Thin helpers over `Scenario` and `Simulation`."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, List, Optional, Union

import numpy as np

from ._native import Metrics, Scenario, SimConfig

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
    `aabbs` maps box obstacles' ids to their corners (min, max).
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
    **config: Any,
) -> SimResult:
    """Runs `scenario` (a standard name, a TOML path or a `Scenario`) with `method` (default:
    the scenario's) for at most `steps` steps (default: the scenario's budget; a run stops
    once every cooperative agent has reached its goal).

    `seed` and any other `SimConfig` keyword (`dt`, `horizon`, `strategy`, `noise={...}`,
    `interval={...}`, ...) override the scenario's settings. Returns a `SimResult`.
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
    metrics = sim.run(budget)
    agents = sim.agents
    goals = np.array([a.goal if a.goal is not None else (np.nan,) * 3 for a in agents], dtype=float).reshape(-1, 3)
    return SimResult(
        scenario=sc.name,
        method=cfg.method,
        metrics=metrics,
        dt=cfg.dt,
        trajectories=sim.trajectories(),
        series=dict(sim.series()),
        kinds=[a.kind for a in agents],
        radii=sim.radii(),
        goals=goals,
        aabbs={a.id: a.aabb_corners for a in agents if a.aabb_corners is not None},
    )


def compare(
    scenario: ScenarioLike,
    methods: Iterable[str] = ("bisect", "paving", "orca", "potential-field", "straight"),
    *,
    steps: Optional[int] = None,
    seed: Optional[int] = None,
    record_trajectories: bool = True,
    **config: Any,
) -> Dict[str, SimResult]:
    """Runs the same scenario and seed with each method; returns {method: SimResult} in the
    order given (duplicates run once). Same keywords as `simulate`."""
    sc = _scenario(scenario)
    out: Dict[str, SimResult] = {}
    for m in methods:
        if m in out:
            continue
        out[m] = simulate(sc, m, steps=steps, seed=seed, record_trajectories=record_trajectories, **config)
    return out


_TABLE_COLUMNS = (
    ("method", "method"),
    ("collisions", "collisions"),
    ("guarantee_violations", "violations"),
    ("min_separation_ratio", "min sep"),
    ("reached_fraction", "reached"),
    ("makespan_s", "makespan (s)"),
    ("path_ratio", "path ratio"),
    ("empty_free_set_steps", "fallbacks"),
    ("us_per_agent_step_median", "µs/decision p50"),
    ("us_per_agent_step_p99", "p99"),
)


def metrics_table(results: Union[Dict[str, SimResult], Iterable[Metrics]]) -> str:
    """The main metrics of several runs as a Markdown table (one row per run)."""
    rows = [r.metrics for r in results.values()] if isinstance(results, dict) else list(results)

    def cell(v: Any) -> str:
        if v is None:
            return "-"
        if isinstance(v, float):
            return f"{v:.3g}"
        return str(v)

    header = "| " + " | ".join(title for _, title in _TABLE_COLUMNS) + " |"
    rule = "|" + "|".join("---" for _ in _TABLE_COLUMNS) + "|"
    body = ["| " + " | ".join(cell(getattr(m, key)) for key, _ in _TABLE_COLUMNS) + " |" for m in rows]
    return "\n".join([header, rule, *body])
