"""Simulations: two robots head-on with a pillar between them, built by hand with the
`Simulation` façade (twin of the `intervade_sim` crate's doc example), then the standard
`table1` scenario with several methods (twin of `intervade compare table1`).

    python examples/python/simulate.py [--plot DIR]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import intervade as iv


def head_on() -> iv.Metrics:
    """Two cooperative robots swapping places past a sphere, bisect method."""
    sim = iv.Simulation(iv.SimConfig(method="bisect"))
    limits = iv.Limits.holonomic(2.0, 0.125)
    a = sim.add_agent(iv.AgentSpec.cooperative((-5.0, 0.0, 0.0), (5.0, 0.0, 0.0), 0.5, limits))
    sim.add_agent(iv.AgentSpec.cooperative((5.0, 0.0, 0.0), (-5.0, 0.0, 0.0), 0.5, limits))
    sim.add_agent(iv.AgentSpec.sphere((0.0, 3.0, 0.0), 1.0))
    metrics = sim.run(200)
    assert metrics.guarantee_violations == 0
    print(f"head-on: agent {a} at {sim.agents[a].state.position}, {metrics.steps} steps, "
          f"{metrics.collisions} collisions, reached {metrics.reached}/{2}")
    print("trajectories:", sim.trajectories().shape, "(steps + 1, agents, 3)")
    return metrics


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", metavar="DIR", help="write trajectory and separation figures (needs matplotlib)")
    args = parser.parse_args()
    head_on()
    results = iv.compare("table1", ["bisect", "paving", "orca", "straight"], seed=1)
    print(iv.metrics_table(results))
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        from intervade import plot

        out = Path(args.plot)
        out.mkdir(parents=True, exist_ok=True)
        ax = plot.trajectories_3d(results["bisect"], title="table1 / bisect")
        ax.figure.savefig(out / "trajectories.png", dpi=100)
        ax = plot.separation(results, title="table1: least separation")
        ax.figure.savefig(out / "separation.png", dpi=100)
        print(f"wrote {out}/trajectories.png and {out}/separation.png")


if __name__ == "__main__":
    main()
