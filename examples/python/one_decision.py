"""One decision: a robot heading east, a random mover ahead, a static sphere to the side
(Python twin of `crates/intervade/examples/one_decision.rs`).

    python examples/python/one_decision.py [--plot free_set.png]

Prints the decision, then each secondary's inclusion test and collision box. Then a closer
mover (the core README's case), where full speed ahead is not provably safe, whose free set
the figure shows.
"""

from __future__ import annotations

import argparse
import math

import intervade as iv


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", metavar="PNG", help="draw the free set in command space (needs matplotlib)")
    args = parser.parse_args()

    limits = iv.Limits(0.0, 2.0, 4.0, 1.5, 0.0, 0.0)
    agent = iv.Agent(iv.AgentState((0.0, 0.0, 0.0), 1.0, 0.0, 0.0), limits, 0.5)
    other = iv.AgentState((1.6, 0.0, 0.0), 1.0, math.pi, 0.0)
    secondaries = [iv.Secondary.random(other, limits, 0.125, 0.5), iv.Secondary.sphere((0.0, 2.0, 0.0), 0.5)]
    config = iv.Config()
    preferred = iv.Command.toward(agent.state.position, (10.0, 0.0, 0.0), 2.0, config.dt)
    d = iv.decide(agent, preferred, secondaries, config)
    print(d)
    for s, r in zip(secondaries, d.results):
        print(f"{s.kind:<8} {r.test!s:<6} {r.collision_box}")

    # The core README's case: a mover 1.7 m ahead, horizon 0.25 s, a pillar to the side.
    other = iv.AgentState((1.7, 0.0, 0.0), 1.0, math.pi, 0.0)
    secondaries = [iv.Secondary.random(other, limits, 0.125, 0.5), iv.Secondary.sphere((0.6, 1.2, 0.0), 0.3)]
    config = iv.Config(horizon=0.25)
    d = iv.decide(agent, preferred, secondaries, config)
    print(d)
    assert d.proved_free and not d.preferred_free and d.command.speed < 1.5
    for s, r in zip(secondaries, d.results):
        print(f"{s.kind:<8} {r.test!s:<6} {r.collision_box}")
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        from intervade import plot

        ax = plot.free_set(d, preferred=preferred, degrees=True, title="mover 1.7 m ahead (bisect)")
        ax.figure.savefig(args.plot, dpi=100)
        print(f"wrote {args.plot}")


if __name__ == "__main__":
    main()
