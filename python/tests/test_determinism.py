"""The same scenario and seed give the same run (twin of crates/intervade-cli/tests/determinism.rs
and crates/intervade-sim/tests/determinism.rs): `simulate` twice in this process, and in fresh
interpreters with RAYON_NUM_THREADS=1 and 2, give identical metrics (timing fields aside) and
bit-identical trajectories, including agents that start at one point with one velocity
(ORCA's degenerate case, issue 10 item 6)."""

from __future__ import annotations

import hashlib
import json
import math
import os
import subprocess
import sys
from typing import Any, Dict

import numpy as np
import pytest

import intervade as iv

#: The coincident start is meant: the simulator's warning about agents that start in contact is
#: expected here.
pytestmark = pytest.mark.filterwarnings("ignore:.*starts in contact")

#: The timing fields of the metrics (what `Metrics.without_timings` zeroes): left out, and only they.
TIMING_FIELDS = (
    "us_per_agent_step_median",
    "us_per_agent_step_p99",
    "wall_time_s",
    "cpu_us_per_agent_step",
    "cpu_us_broad_phase",
    "cpu_us_protocol",
    "cpu_us_decisions",
    "cpu_us_simulator",
    "cpu_us_accounting",
)
#: The clock series, likewise.
TIMING_SERIES = ("mean_decision_us", "wall_time_s")

MIXED = """
name = "py-det-mixed"
steps = 120
[config]
dt = 0.125
horizon = 0.25
seed = 42
[config.noise]
position = 0.05
velocity = 0.05
delay_steps = 1
[agents]
radius = 0.5
speed_max = 2.0
holonomic = true
[layout]
kind = "swarm"
count = 24
density = 0.02
seed = 9
[mix]
random_fraction = 0.15
predictable_fraction = 0.1
[[obstacle]]
kind = "sphere"
center = [0.0, 0.0, 0.0]
radius = 1.0
[[obstacle]]
kind = "aabb"
min = [6.0, -1.0, -1.0]
max = [7.0, 1.0, 1.0]
"""


def coincident() -> str:
    """12 cooperative agents at rest at one point, bound for points spread on a sphere."""
    lines = [
        'name = "py-det-coincident"',
        "steps = 200",
        "[config]",
        "dt = 0.125",
        "horizon = 0.25",
        "seed = 5",
        "[agents]",
        "radius = 0.5",
        "speed_max = 2.0",
        "holonomic = true",
    ]
    n = 12
    for k in range(n):
        z = 1.0 - (2 * k + 1) / n
        r, phi = (1.0 - z * z) ** 0.5, k * 2.399963229728653
        goal = (8.0 * r * math.cos(phi), 8.0 * r * math.sin(phi), 8.0 * z)
        lines += ["[[agent]]", 'kind = "cooperative"', "position = [0.0, 0.0, 0.0]", "goal = [%r, %r, %r]" % goal]
    return "\n".join(lines) + "\n"


SCENARIOS = {"mixed": MIXED, "coincident": coincident()}
CASES = [(name, method) for name in SCENARIOS for method in ("bisect", "orca")]


def run(text: str, method: str) -> Dict[str, Any]:
    """One run: its metrics without timings (a dict), trajectories, series without timings."""
    r = iv.simulate(iv.Scenario.parse(text, "det.toml"), method)
    metrics = r.metrics.to_dict()
    for f in TIMING_FIELDS:
        del metrics[f]
    assert r.metrics.without_timings().to_dict() == {**metrics, **{f: 0.0 for f in TIMING_FIELDS}}
    series = {k: v for k, v in r.series.items() if k not in TIMING_SERIES}
    return {"metrics": metrics, "trajectories": r.trajectories, "series": series}


def digest(out: Dict[str, Any]) -> str:
    """A digest of a run, bit for bit."""
    h = hashlib.sha256(json.dumps(out["metrics"], sort_keys=True).encode())
    h.update(np.ascontiguousarray(out["trajectories"], dtype=np.float64).tobytes())
    for k in sorted(out["series"]):
        h.update(k.encode())
        h.update(np.ascontiguousarray(out["series"][k]).tobytes())
    return h.hexdigest()


CHILD = """
import sys
sys.path.insert(0, {here!r})
import test_determinism as t
print("digest", t.digest(t.run(t.SCENARIOS[{name!r}], {method!r})))
"""


@pytest.mark.parametrize("name,method", CASES)
def test_same_run_twice_in_one_process(name: str, method: str) -> None:
    a, b = run(SCENARIOS[name], method), run(SCENARIOS[name], method)
    assert a["metrics"] == b["metrics"]
    assert a["trajectories"].tobytes() == b["trajectories"].tobytes()
    assert a["series"].keys() == b["series"].keys()
    for k in a["series"]:
        assert a["series"][k].tobytes() == b["series"][k].tobytes(), k
    # The run did something.
    assert a["metrics"]["steps"] > 10 and a["trajectories"].shape[0] == a["metrics"]["steps"] + 1
    if name == "coincident":
        # All 66 pairs start in contact, and every agent gets away to its goal.
        assert a["metrics"]["collisions"] >= 66 and a["metrics"]["reached"] == 12, a["metrics"]


@pytest.mark.parametrize("name,method", CASES)
def test_same_run_in_other_processes_and_thread_counts(name: str, method: str) -> None:
    here = digest(run(SCENARIOS[name], method))
    code = CHILD.format(here=os.path.dirname(os.path.abspath(__file__)), name=name, method=method)
    for threads in ("1", "2"):
        env = dict(os.environ, RAYON_NUM_THREADS=threads)
        out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=False)
        assert out.returncode == 0, out.stderr
        lines = [line for line in out.stdout.splitlines() if line.startswith("digest ")]
        assert lines == [f"digest {here}"], f"{name}/{method} with {threads} thread(s): {out.stdout}"
