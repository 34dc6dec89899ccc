"""The matplotlib helpers draw without errors on the Agg backend and return their axes."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import intervade as iv  # noqa: E402
from intervade import plot  # noqa: E402


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def test_sectors_and_outline() -> None:
    p = iv.Sector((0, 0, 0), (0.5, 1.0), (0.0, math.pi / 2))
    s = iv.Sector((2, 0, 0), (0.5, 2.0), (0.0, math.pi))
    xy = plot.sector_outline(p, points=10)
    assert xy.shape == (21, 2)
    assert np.allclose(np.hypot(xy[:10, 0], xy[:10, 1]), 1.0)
    ax = plot.sectors([p, s], labels=["primary", "secondary"], title="Table 1, case 2")
    assert len(ax.patches) == 2 and ax.get_title() == "Table 1, case 2"


def decision(method: str, **kw) -> tuple:
    lim = iv.Limits(0.0, 2.0, 4.0, 1.5)
    robot = iv.Agent(iv.AgentState((0, 0, 0), 1.0), lim, 0.5)
    around = [iv.Secondary.random(iv.AgentState((1.7, 0, 0), 1.0, math.pi), lim, 0.125, 0.5)]
    pref = iv.Command(2.0, 0.0)
    return iv.decide(robot, pref, around, iv.Config(method=method, horizon=0.25), **kw), pref


@pytest.mark.parametrize("method", ["bisect", "paving"])
def test_free_set(method: str) -> None:
    d, pref = decision(method)
    ax = plot.free_set(d, preferred=pref, degrees=True)
    assert ax.get_xlabel() == "yaw (deg)" and len(ax.patches) >= 2
    # On the fast path there is no free set to draw, only U.
    d, pref = decision("bisect", cost=None)
    far = iv.decide(iv.Agent(iv.AgentState((0, 0, 0), 1.0), iv.Limits(0, 2, 4, 1.5), 0.5), pref,
                    [iv.Secondary.sphere((40, 0, 0), 1.0)])
    assert far.preferred_free
    ax = plot.free_set(far)
    assert len(ax.patches) == 1


def test_trajectories_and_separation() -> None:
    runs = iv.compare("table1", ["bisect", "straight"], steps=5)
    ax = plot.trajectories_3d(runs["bisect"], title="t")
    assert ax.name == "3d"
    ax = plot.trajectories_3d(np.zeros((4, 2, 3)), agents=[1])
    assert len(ax.lines) == 1
    with pytest.raises(ValueError, match="shape"):
        plot.trajectories_3d(np.zeros((4, 2)))
    ax = plot.separation(runs)
    assert len(ax.lines) == 3  # two runs and the contact line
    assert len(plot.separation(runs["bisect"]).lines) == 2
    assert len(plot.separation(list(runs.values())).lines) == 3
