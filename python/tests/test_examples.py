"""Every example in examples/python/ runs (with its figures written to a temporary folder)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLES = ROOT / "examples" / "python"


def run(name: str, *args: str) -> str:
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, str(EXAMPLES / name), *args], cwd=ROOT, env=env, capture_output=True,
                       text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def test_every_example_is_tested() -> None:
    assert sorted(p.name for p in EXAMPLES.glob("*.py")) == ["batch.py", "one_decision.py", "simulate.py",
                                                             "table1.py"]


def test_table1(tmp_path) -> None:
    out = run("table1.py", "--plot", str(tmp_path / "t1.png"))
    assert "all cases match the report" in out and (tmp_path / "t1.png").stat().st_size > 0


def test_one_decision(tmp_path) -> None:
    out = run("one_decision.py", "--plot", str(tmp_path / "free.png"))
    assert "proved_free=True" in out and (tmp_path / "free.png").stat().st_size > 0


def test_simulate(tmp_path) -> None:
    out = run("simulate.py", "--plot", str(tmp_path))
    assert "| bisect |" in out and (tmp_path / "separation.png").exists() and (tmp_path / "trajectories.png").exists()


def test_batch() -> None:
    assert "decisions:" in run("batch.py")


@pytest.mark.parametrize("name", ["table1.py", "one_decision.py", "simulate.py", "batch.py"])
def test_examples_have_docstrings(name: str) -> None:
    text = (EXAMPLES / name).read_text()
    assert text.startswith('"""') and "python examples/python/" in text


def test_benchmark_script_smoke() -> None:
    """python/bench/bench_batch.py --quick runs and prints its table."""
    env = dict(os.environ, MPLBACKEND="Agg")
    script = ROOT / "python" / "bench" / "bench_batch.py"
    p = subprocess.run([sys.executable, str(script), "--quick"], cwd=ROOT, env=env, capture_output=True, text=True,
                       timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "| mutual: each agent vs the N-1 others (random movers) |" in p.stdout


@pytest.mark.parametrize("doc", ["python/README.md", "docs/python.md"])
def test_python_code_blocks_in_the_docs_run(doc: str) -> None:
    import re

    blocks = re.findall(r"```python\n(.*?)```", (ROOT / doc).read_text(), re.S)
    assert blocks
    for block in blocks:
        exec(compile(block, doc, "exec"), {})
