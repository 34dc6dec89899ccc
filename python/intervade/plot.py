"""Plotting helpers (matplotlib; install with `pip install "intervade[plot]"`).

- `sectors`: sectors in the xy-plane and their overlap, like the report's Fig. 1 and 2;
- `free_set`: a decision in command space (yaw × speed boxes): the admissible box U, each
  secondary's collision box J (seed, bisect) or the proved-free boxes (paving), the
  preferred and the chosen command;
- `trajectories_3d`: trajectories of a run in 3D;
- `separation`: least separation ratio over time of one or several runs.

Each function draws on `ax` (a new figure's axes if None) and returns the axes.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, Dict, Iterable, Optional, Sequence, Union

import numpy as np

from ._native import Command, Decision, Sector
from ._simulate import SimResult

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes

_COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink", "tab:gray")


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError('intervade.plot needs matplotlib: pip install "intervade[plot]"') from e
    return plt


def _axes(ax: Optional["Axes"], projection: Optional[str] = None) -> "Axes":
    if ax is not None:
        return ax
    plt = _pyplot()
    fig = plt.figure()
    return fig.add_subplot(projection=projection) if projection else fig.add_subplot()


def sector_outline(sector: Sector, points: int = 64) -> np.ndarray:
    """The boundary of a sector's top view (xy-plane, pitch ignored) as an (n, 2) array:
    outer arc, then inner arc backwards (a closed polygon; a point or a segment if
    degenerate). A full turn (yaw span 2 pi) is drawn as a closed annulus outline."""
    ox, oy, _ = sector.origin
    r0, r1 = sector.range.lo, sector.range.hi
    a = np.linspace(sector.yaw.lo, sector.yaw.hi, max(points, 2))
    outer = np.column_stack([ox + r1 * np.cos(a), oy + r1 * np.sin(a)])
    inner = np.column_stack([ox + r0 * np.cos(a[::-1]), oy + r0 * np.sin(a[::-1])])
    return np.vstack([outer, inner, outer[:1]])


def sectors(
    items: Sequence[Sector],
    ax: Optional["Axes"] = None,
    *,
    labels: Optional[Sequence[str]] = None,
    colors: Optional[Sequence[str]] = None,
    alpha: float = 0.35,
    origins: bool = True,
    title: Optional[str] = None,
) -> "Axes":
    """Draws sectors in the xy-plane (top view), filled and translucent so that their
    overlap shows (the report's Fig. 1 and 2), with their apexes marked."""
    ax = _axes(ax)
    for i, s in enumerate(items):
        color = (colors or _COLORS)[i % len(colors or _COLORS)]
        xy = sector_outline(s)
        label = labels[i] if labels is not None and i < len(labels) else None
        ax.fill(xy[:, 0], xy[:, 1], color=color, alpha=alpha, label=label)
        ax.plot(xy[:, 0], xy[:, 1], color=color, linewidth=1.0)
        if origins:
            ax.plot([s.origin[0]], [s.origin[1]], marker="o", color=color, markersize=4)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if labels is not None:
        ax.legend(loc="best", fontsize="small")
    if title:
        ax.set_title(title)
    return ax


def _rect(ax: "Axes", yaw: Any, speed: Any, **style: Any) -> None:
    from matplotlib.patches import Rectangle

    w, h = yaw.hi - yaw.lo, speed.hi - speed.lo
    # Degenerate boxes (a line or a point) stay visible.
    ax.add_patch(Rectangle((yaw.lo, speed.lo), w, h, **style))


def free_set(
    decision: Decision,
    ax: Optional["Axes"] = None,
    *,
    preferred: Optional[Command] = None,
    degrees: bool = False,
    title: Optional[str] = None,
) -> "Axes":
    """Draws a decision in command space, yaw (x axis) × speed (y axis), pitch projected
    out: the admissible box U (outline), the collision boxes J of seed and bisect (red; the
    free set is U minus their union) or the proved-free boxes of a paving (green), the
    `preferred` command (x) and the chosen command (star: green if proved free, black if
    a fallback). On the fast path (`decision.preferred_free`) no free set was computed and
    only U and the command are drawn; pass a `cost` to `decide` to compute the free set."""
    from matplotlib.patches import Patch

    ax = _axes(ax)
    k = 180.0 / math.pi if degrees else 1.0

    class _Scaled:
        def __init__(self, i: Any, s: float) -> None:
            self.lo, self.hi = i.lo * s, i.hi * s

    u = decision.admissible
    _rect(ax, _Scaled(u.yaw, k), u.speed, fill=False, edgecolor="black", linewidth=1.5)
    handles = [Patch(fill=False, edgecolor="black", label="admissible U")]
    if decision.preferred_free:
        # Fast path: the preferred command was proved free and no free set was computed.
        handles.append(Patch(fill=False, edgecolor="none", label="fast path: free set not computed"))
    elif decision.free_boxes:
        for b in decision.free_boxes:
            _rect(ax, _Scaled(b.yaw, k), b.speed, facecolor="tab:green", alpha=0.4, edgecolor="darkgreen", linewidth=0.3)
        handles.append(Patch(facecolor="tab:green", alpha=0.4, label=f"proved free ({len(decision.free_boxes)} boxes)"))
    else:
        ax.add_patch(_full(u, k, facecolor="tab:green", alpha=0.15))
        for r in decision.results:
            if r.collision_box is not None:
                b = r.collision_box
                _rect(ax, _Scaled(b.yaw, k), b.speed, facecolor="tab:red", alpha=0.35, edgecolor="darkred")
        handles.append(Patch(facecolor="tab:green", alpha=0.15, label="free (U minus J)"))
        handles.append(Patch(facecolor="tab:red", alpha=0.35, label="collision box J"))
    if preferred is not None:
        ax.plot([u.clamp(preferred).yaw * k], [u.clamp(preferred).speed], "x", color="tab:blue", markersize=9,
                label="preferred")
    c = decision.command
    ax.plot([u.clamp(c).yaw * k], [c.speed], "*", color="tab:green" if decision.proved_free else "black",
            markersize=13, label="chosen" + ("" if decision.proved_free else f" ({decision.fallback})"))
    pad_y = 0.05 * max(u.yaw.hi - u.yaw.lo, 1e-3) * k
    pad_s = 0.05 * max(u.speed.hi - u.speed.lo, 1e-3)
    ax.set_xlim(u.yaw.lo * k - pad_y, u.yaw.hi * k + pad_y)
    ax.set_ylim(u.speed.lo - pad_s, u.speed.hi + pad_s)
    ax.set_xlabel("yaw (deg)" if degrees else "yaw (rad)")
    ax.set_ylabel("speed (m/s)")
    lines, names = ax.get_legend_handles_labels()
    ax.legend(handles=handles + lines, loc="best", fontsize="small")
    if title:
        ax.set_title(title)
    return ax


def _full(u: Any, k: float, **style: Any) -> Any:
    from matplotlib.patches import Rectangle

    return Rectangle((u.yaw.lo * k, u.speed.lo), (u.yaw.hi - u.yaw.lo) * k, u.speed.hi - u.speed.lo, **style)


def _trajectory_array(run: Union[SimResult, np.ndarray]) -> np.ndarray:
    t = run.trajectories if isinstance(run, SimResult) else np.asarray(run, dtype=float)
    if t.ndim != 3 or t.shape[2] != 3:
        raise ValueError(f"trajectories: expected shape (steps, agents, 3), got {t.shape}")
    return t


def trajectories_3d(
    run: Union[SimResult, np.ndarray],
    ax: Optional["Axes"] = None,
    *,
    agents: Optional[Iterable[int]] = None,
    title: Optional[str] = None,
) -> "Axes":
    """Draws trajectories in 3D: a `SimResult` (cooperative agents in colour, others grey,
    obstacles as points) or an array of shape (steps, agents, 3). `agents` selects ids."""
    ax = _axes(ax, projection="3d")
    t = _trajectory_array(run)
    kinds = run.kinds if isinstance(run, SimResult) else ["cooperative"] * t.shape[1]
    ids = range(t.shape[1]) if agents is None else list(agents)
    for n, j in enumerate(ids):
        kind = kinds[j]
        path = t[:, j, :]
        if kind in ("sphere", "aabb"):
            ax.scatter([path[0, 0]], [path[0, 1]], [path[0, 2]], color="black", marker="s", s=12)
            continue
        color = _COLORS[n % len(_COLORS)] if kind == "cooperative" else "0.6"
        ax.plot(path[:, 0], path[:, 1], path[:, 2], color=color, linewidth=0.8)
        ax.scatter([path[0, 0]], [path[0, 1]], [path[0, 2]], color=color, marker="o", s=6)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    if title:
        ax.set_title(title)
    return ax


def separation(
    runs: Union[SimResult, Dict[str, SimResult], Sequence[SimResult]],
    ax: Optional["Axes"] = None,
    *,
    title: Optional[str] = None,
) -> "Axes":
    """Draws the least separation ratio distance / (rho_i + rho_j) per step of one run, a
    {label: run} dict (e.g. from `compare`) or a list of runs, with the contact line at 1
    (below it, two bodies overlap)."""
    ax = _axes(ax)
    if isinstance(runs, SimResult):
        items = [(runs.method, runs)]
    elif isinstance(runs, dict):
        items = list(runs.items())
    else:
        items = [(r.method, r) for r in runs]
    for label, r in items:
        y = r.series["min_separation_ratio"]
        ax.plot(r.times[: len(y)], y, label=label, linewidth=1.0)
    ax.axhline(1.0, color="black", linestyle="--", linewidth=0.8, label="contact")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("min separation / (rho_i + rho_j)")
    ax.legend(loc="best", fontsize="small")
    if title:
        ax.set_title(title)
    return ax


__all__ = ["free_set", "sector_outline", "sectors", "separation", "trajectories_3d"]
