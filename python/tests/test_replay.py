"""The replay file (docs/replay.md) from Python (twin of crates/intervade-sim/tests/replay.rs):
`simulate(..., replay=PATH)` writes it, `intervade.replay.load` reads it back as the
simulator saw the run, a bare interpreter with no intervade reads it with gzip and json
alone or with a copy of replay.py, and a malformed file is refused with its line and why."""

from __future__ import annotations

import gzip
import json
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any, Dict, List

import numpy as np
import pytest

import intervade as iv
from intervade import replay
from scenario_text import planar_circle

#: Two robots driven head-on by `straight` (so they collide), a mover at constant velocity,
#: a sphere and a box.
HEAD_ON = """
name = "head-on"
steps = 60
[config]
method = "straight"
[agents]
radius = 0.5
speed_max = 2.0
holonomic = true
[[agent]]
kind = "cooperative"
position = [-5.0, 0.0, 0.0]
goal = [5.0, 0.0, 0.0]
[[agent]]
kind = "cooperative"
position = [5.0, 0.0, 0.0]
goal = [-5.0, 0.0, 0.0]
[[agent]]
kind = "constant_velocity"
position = [-6.0, 6.0, 0.0]
velocity = [1.0, 0.0, 0.5]
radius = 0.25
[[obstacle]]
kind = "sphere"
center = [0.0, -4.0, 0.0]
radius = 1.0
[[obstacle]]
kind = "aabb"
min = [3.0, 3.0, -1.0]
max = [4.0, 4.0, 1.0]
"""


@pytest.fixture(scope="module")
def head_on(tmp_path_factory: pytest.TempPathFactory) -> Dict[str, Any]:
    path = tmp_path_factory.mktemp("replay") / "replay.jsonl.gz"
    result = iv.simulate(iv.Scenario.parse(HEAD_ON, "head-on.toml"), replay=path)
    return {"path": path, "result": result}


def test_a_head_on_collision_is_in_the_replay_as_the_simulator_saw_it(head_on: Dict[str, Any]) -> None:
    result, path = head_on["result"], head_on["path"]
    assert result.replay == str(path)
    m = result.metrics
    assert m.collisions >= 1, "straight drives them into each other"
    r = replay.load(path)
    assert (r.version, r.scenario, r.method, r.dt, r.interval_method) == (1, "head-on", "straight", 0.125, False)
    assert [(a.id, a.kind) for a in r.agents] == [(0, "cooperative"), (1, "cooperative"), (2, "constant_velocity")]
    assert (r.agents[0].goal, r.agents[2].goal, r.agents[2].radius) == ((5.0, 0.0, 0.0), None, 0.25)
    sphere, box = r.obstacles
    assert (sphere.shape, sphere.center, sphere.radius) == ("sphere", (0.0, -4.0, 0.0), 1.0)
    assert (box.shape, box.min, box.max) == ("aabb", (3.0, 3.0, -1.0), (4.0, 4.0, 1.0))

    assert r.steps == m.steps == len(r.time), "one line per step"
    assert np.allclose(np.asarray(r.time), 0.125 * np.arange(1, r.steps + 1))
    movers = [a.id for a in r.agents]
    written = np.asarray(r.position).reshape(r.steps, len(movers), 3)
    truth = result.trajectories[1:, movers, :]
    assert np.max(np.abs(written - truth)) <= 0.0005 + 1e-12, "positions within the 1 mm rounding"
    proved = np.asarray(r.proved).reshape(r.steps, -1)
    fallback = np.asarray(r.fallback).reshape(r.steps, -1)
    assert (proved == -1).all(), "straight proves nothing"
    assert (fallback == [0, 0, -1]).all(), "the robots decide and never fall back; the mover does not decide"

    assert {e.kind for e in r.events} == {"contact"}, "no violation without a proof, no fallback"
    for e in r.events:
        assert e.agents == (0, 1)
        closest = [r.at(e.step, k) for k in (0, 1)]
        assert (closest[0].closest, closest[1].closest) == (1, 0), "each is the other's closest in contact"
        assert all(c.closest_ratio < 1.0 for c in closest), "in contact, the ratio is below 1"
    new = [e for e in r.events if e.new]
    assert len(new) == m.collisions
    assert sum(len(e.at_fault) for e in new) == m.at_fault_contacts


def test_proved_and_fallback_flags_are_the_decisions(tmp_path: Path) -> None:
    # A crowd that jams, so that some decisions fall back (tests/faults.rs's circle).
    text = f'name = "jam"\nsteps = 80\n[config]\nhorizon = 1.5\nseed = 11\n{planar_circle(20, 6.0)}'
    sim = iv.Scenario.parse(text, "jam.toml").simulation()
    path = tmp_path / "jam.jsonl.gz"
    sim.record_replay(path)
    expected = []
    for _ in range(80):
        report = sim.step()
        expected.append(([int(a.last_proved_free) for a in sim.agents], report.fallbacks))
    metrics = sim.metrics()
    assert sim.finish_replay() == str(path)
    r = replay.load(path)
    assert r.interval_method and r.steps == 80
    n = len(r.agents)
    for step, (proved, fallbacks) in enumerate(expected, start=1):
        row = slice((step - 1) * n, step * n)
        assert list(r.proved[row]) == proved
        assert list(r.fallback[row]).count(1) == fallbacks
    fell_back = [e for e in r.events if e.kind == "fallback"]
    assert metrics.empty_free_set_steps > 0, "the crowd jams"
    assert sum(len(e.agents) for e in fell_back) == metrics.empty_free_set_steps
    assert all(r.at(e.step, r.column(i)).fallback == 1 for e in fell_back for i in e.agents)


def test_a_replay_is_asked_for_before_the_first_step(tmp_path: Path) -> None:
    sim = iv.Scenario.parse(HEAD_ON, "head-on.toml").simulation()
    assert sim.finish_replay() is None, "nothing recorded unless asked"
    sim.step()
    with pytest.raises(iv.IntervadeError) as e:
        sim.record_replay(tmp_path / "late.jsonl.gz")
    assert (e.value.field, e.value.reason) == ("replay", "must be asked for before the first step")
    with pytest.raises(iv.IntervadeError, match="no-such-dir"):
        iv.Scenario.parse(HEAD_ON).simulation().record_replay(tmp_path / "no-such-dir" / "r.jsonl.gz")


#: Run by a bare interpreter (-I -S: no site-packages, so no intervade and no numpy): the
#: file read with gzip and json alone, then with a copy of replay.py.
BARE = """
import gzip, importlib.util, json, sys
assert importlib.util.find_spec("intervade") is None, "intervade is importable"
path, copy = sys.argv[1], sys.argv[2]
with gzip.open(path, "rt") as f:
    header, *steps = [json.loads(line) for line in f]
assert (header["format"], header["version"]) == ("intervade-replay", 1)
spec = importlib.util.spec_from_file_location("replay", copy)
module = importlib.util.module_from_spec(spec)
sys.modules["replay"] = module
spec.loader.exec_module(module)
r = module.load(path)
print(json.dumps({"steps": len(steps), "first": steps[0]["position"][:3], "loaded": r.steps,
                  "contacts": sum(e.kind == "contact" for e in r.events)}))
"""


def test_it_loads_without_intervade(head_on: Dict[str, Any], tmp_path: Path) -> None:
    copy = tmp_path / "replay.py"
    shutil.copy(replay.__file__, copy)
    out = subprocess.run(
        [sys.executable, "-I", "-S", "-c", BARE, str(head_on["path"]), str(copy)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    seen = json.loads(out.stdout)
    r = replay.load(head_on["path"])
    assert (seen["steps"], seen["loaded"]) == (r.steps, r.steps)
    assert seen["first"] == list(r.position[:3])
    assert seen["contacts"] == sum(e.kind == "contact" for e in r.events) > 0


def _lines(path: Path) -> List[str]:
    with gzip.open(path, "rt") as f:
        return f.read().splitlines()


def _write(path: Path, lines: List[str]) -> Path:
    with gzip.open(path, "wt") as f:
        f.write("".join(line + "\n" for line in lines))
    return path


def _edit(line: str, **changes: Any) -> str:
    value = json.loads(line)
    value.update(changes)
    return json.dumps(value)


def test_a_malformed_file_is_refused_with_its_line_and_why(head_on: Dict[str, Any], tmp_path: Path) -> None:
    good = head_on["path"]
    lines = _lines(good)
    header, step1, step2 = lines[0], lines[1], lines[2]
    data = good.read_bytes()
    (tmp_path / "truncated.gz").write_bytes(data[: len(data) // 2])
    (tmp_path / "plain.jsonl").write_text(header + "\n")
    cases = {
        "truncated.gz": r"line \d+: the file ends inside its gzip stream \(truncated\)",
        "plain.jsonl": r"line 1: not a valid gzip stream",
        "empty.gz": r"line 1: the file is empty: no header",
        "other.gz": r"line 1: format: expected 'intervade-replay', got \"other\": not an intervade replay",
        "v2.gz": r"line 1: version: this reader reads version 1, the file is version 2",
        "no_agents.gz": r"line 1: agents: missing",
        "short.gz": r"line 3: position: expected 9 values \(the header's movers\), got 8",
        "gap.gz": r"line 3: step: expected 2 \(steps follow one another from 1\), got 3",
        "flag.gz": r"line 2: proved: values must lie in -1..1",
        "text.gz": r"line 2: velocity: expected numbers only",
        "event.gz": r"line 2: events\[0\].kind: expected one of contact, violation, fallback, got \"bump\"",
        "cut.gz": r"line 2: not JSON",
    }
    no_agents = json.loads(header)
    del no_agents["agents"]
    short = json.loads(step2)
    short["position"] = short["position"][:8]
    _write(tmp_path / "empty.gz", [])
    _write(tmp_path / "other.gz", [_edit(header, format="other")])
    _write(tmp_path / "v2.gz", [_edit(header, version=2), step1])
    _write(tmp_path / "no_agents.gz", [json.dumps(no_agents)])
    _write(tmp_path / "short.gz", [header, step1, json.dumps(short)])
    _write(tmp_path / "gap.gz", [header, step1, _edit(step2, step=3)])
    _write(tmp_path / "flag.gz", [header, _edit(step1, proved=[2, -1, -1])])
    _write(tmp_path / "text.gz", [header, _edit(step1, velocity=["fast"] * 9)])
    _write(tmp_path / "event.gz", [header, _edit(step1, events=[{"kind": "bump", "agents": [0, 1]}])])
    _write(tmp_path / "cut.gz", [header, step1[: len(step1) // 2]])
    for name, message in cases.items():
        with pytest.raises(replay.ReplayError, match=message) as e:
            replay.load(tmp_path / name)
        assert str(e.value).startswith(str(tmp_path / name)), "the error names the file"
