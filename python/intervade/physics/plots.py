"""Pictures of a run from its recorded true paths (matplotlib, no renderer): a top view,
and for flying bodies a side view too; contacts are red dots."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .world import Sphere


def top_view(result, path: Path, title: str) -> Path:
    """Writes `result`'s paths as a PNG at `path` (small: ~50-100 kB)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lay, paths = result.layout, result.paths[::10]
    flying = result.metrics["model"] == "quadrotor"
    views = [(0, 1, "x (m)", "y (m)")] + ([(0, 2, "x (m)", "z (m)")] if flying else [])
    fig, axes = plt.subplots(1, len(views), figsize=(4.2 * len(views), 4.6), dpi=80, squeeze=False)
    for ax, (a, b, la, lb) in zip(axes[0], views):
        for o in lay.obstacles:
            if isinstance(o, Sphere):
                ax.add_patch(plt.Circle((o.center[a], o.center[b]), o.radius, color="0.6"))
            else:
                ax.add_patch(plt.Rectangle((o.min[a], o.min[b]), o.max[a] - o.min[a], o.max[b] - o.min[b], color="0.6"))
        for k in range(paths.shape[1]):
            colour = "tab:blue" if k < lay.robots else "tab:orange"
            ax.plot(paths[:, k, a], paths[:, k, b], color=colour, lw=0.8)
            ax.plot(lay.starts[k, a], lay.starts[k, b], "o", color=colour, ms=3)
            ax.plot(lay.goals[k, a], lay.goals[k, b], "x", color=colour, ms=4)
        times = result.times
        for e in result.metrics["episodes"]:
            i = int(np.searchsorted(times, e["time"]))
            p = result.paths[i, e["a"]]
            ax.plot(p[a], p[b], "o", color="red" if e["violation"] else "crimson", ms=4, mfc="none" if not e["violation"] else "red")
        ax.set_aspect("equal")
        ax.set_xlabel(la)
        ax.set_ylabel(lb)
        ax.grid(alpha=0.3)
    m = result.metrics
    fig.suptitle(f"{title}\ncontacts {m['collisions']}, violations {m['violations']}, reached {m['reached']:.0%}", fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path
