"""intervade's robots as processes, from Python: the twin of `crates/intervade-node`, pure
Python on top of `intervade.Robot.decide_asynchronous` (`docs/decentralised.md`). Each robot
decides on board on its own clock from the last message heard of each neighbour, over a
real transport; its messages are the Rust node's JSON on the Rust node's Zenoh keys, so
Python and Rust nodes share a fleet.

- `RobotNode`: one robot, its body (`KinematicBody`) and its link.
- Transports: `ZenohLink` (needs `eclipse-zenoh`: `pip install "intervade[node]"`) and
  `MemoryBus` (in process, for virtual time); `Faulty` injects latency, jitter and loss.
- The fleet: `Swap` (the scenario), `run_virtual` (every node in one process), the program
  `python -m intervade.node` (one robot over Zenoh, as the `intervade-node` binary), and
  `account` (the continuous-time accounting) for both.
"""

from __future__ import annotations

from .accounting import FleetOutcome, account, moving_points_distance
from .body import KinematicBody
from .codec import decode, encode
from .errors import NodeError
from .faults import Faults, Faulty
from .inbox import Inbox
from .link import Link, Traffic
from .memory_link import MemoryBus, MemoryLink
from .node import RobotNode
from .node_settings import NodeSettings, check_settings
from .record import DecisionRecord, NodeLog
from .swap import Swap
from .synchronous import run_synchronous
from .trajectory import Segment, segment_at
from .virtual_fleet import FleetRun, run_virtual
from .zenoh_link import ZenohLink, open_session, robots_key

__all__ = [
    "DecisionRecord",
    "Faults",
    "Faulty",
    "FleetOutcome",
    "FleetRun",
    "Inbox",
    "KinematicBody",
    "Link",
    "MemoryBus",
    "MemoryLink",
    "NodeError",
    "NodeLog",
    "NodeSettings",
    "RobotNode",
    "Segment",
    "Swap",
    "Traffic",
    "ZenohLink",
    "account",
    "check_settings",
    "decode",
    "encode",
    "moving_points_distance",
    "open_session",
    "robots_key",
    "run_synchronous",
    "run_virtual",
    "segment_at",
]
