"""A fleet in one process and in virtual time (`crates/intervade-node/src/virtual_fleet.rs`,
the same draws): the same nodes, fault injector and accounting as the fleet of processes, on
an in-memory transport. Every node decides once per step on its own clock, at its own
phase: never in lockstep."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Optional, Tuple

from .accounting import FleetOutcome, account
from .faults import Faults, Faulty
from .memory_link import MemoryBus
from .node import RobotNode
from .node_settings import NodeSettings
from .record import NodeLog
from .rng import MASK, keyed_unit
from .swap import Swap


@dataclass(frozen=True)
class FleetRun:
    """What a fleet run is given besides the swap (the Rust `FleetRun`'s JSON): faults of
    every link, the bound on any two clocks' difference (s; each node's offset is drawn
    within ±half), the half-width of the position measurement (m), a robot that lies (the
    negative control) if any, the time limit (s) and the seed of phases, offsets, noise and
    faults."""

    faults: Faults = field(default_factory=Faults)
    clock_offset: float = 0.0
    position_noise: float = 0.01
    liar: Optional[int] = None
    time_limit: float = 120.0
    seed: int = 1

    def node(self, swap: Swap, id: int) -> Tuple[NodeSettings, float]:
        """Node `id`'s settings and decision phase (s), drawn from the seed."""
        settings = NodeSettings(
            clock_offset=self.clock_offset,
            own_offset=0.5 * self.clock_offset * (2.0 * keyed_unit(self.seed, id, 1) - 1.0),
            position_noise=self.position_noise,
            tolerance=swap.radius,
            lie=self.liar == id,
            seed=self.seed ^ ((id << 32) & MASK),
        )
        return settings, swap.dt * keyed_unit(self.seed, id, 2)

    def link_seed(self, id: int) -> int:
        """The seed of node `id`'s fault injector."""
        return (self.seed + 1000 + id) & MASK


def run_virtual(swap: Swap, run: FleetRun) -> Tuple[FleetOutcome, List[NodeLog]]:
    """Runs `swap` under `run` in virtual time: the outcome and every node's log."""
    bus = MemoryBus()
    nodes: List[RobotNode] = []
    next_at: List[float] = []
    for id in range(swap.robots):
        settings, phase = run.node(swap, id)
        link = Faulty(bus.join(), run.faults, run.link_seed(id))
        nodes.append(RobotNode(swap.robot(id), swap.robots, swap.start(id), 0.0, link, settings))
        # Its first decision at its clock's first tick after the start: phase + k·dt.
        next_at.append(swap.dt + phase - settings.own_offset)
    for n in nodes:
        n.announce(0.0)
    # Until the hand-shake is over a node only announces itself, at rest (`RobotNode.decide`).
    end = 0.0
    while end < run.time_limit:
        t = min(next_at)
        i = next_at.index(t)
        nodes[i].decide(t)
        next_at[i] = t + swap.dt
        end = t
        if all(n.is_home() for n in nodes):
            break
    logs = [n.log() for n in nodes]
    return account(logs, 0.0, end, swap.horizon), logs
