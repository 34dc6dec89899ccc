"""The same swap in the synchronous simulator (`intervade.Simulation`,
`crates/intervade-node/src/synchronous.rs`): every robot hears every neighbour at once,
within priority rounds of one step. The reference the fleet's runs are compared with."""

from __future__ import annotations

from intervade import AgentSpec, Limits, Metrics, SimConfig, Simulation

from .swap import Swap
from .trajectory import scale


def run_synchronous(swap: Swap, position_noise: float, steps: int) -> Metrics:
    """Runs `swap` in the simulator with position noise `position_noise` (m), for at most `steps`."""
    config = SimConfig(
        dt=swap.dt, horizon=swap.horizon, seed=swap.seed, noise={"position": position_noise}, goal_tolerance=swap.radius
    )
    sim = Simulation(config)
    limits = Limits.holonomic(swap.speed, swap.dt)
    for id in range(swap.robots):
        start = swap.start(id)
        sim.add_agent(AgentSpec.cooperative(start, scale(start, -1.0), swap.radius, limits))
    return sim.run(steps)
