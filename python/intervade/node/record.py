"""What a node writes down: its true path, every decision, its arrival and its traffic, in
the JSON of the Rust `NodeLog` (`crates/intervade-node/src/record.rs`), so that either
side's accounting reads either side's logs."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple

from intervade import AgentDecision, Command

from .link import Traffic
from .node_settings import NodeSettings
from .settings import from_mapping
from .trajectory import Segment, Vec3, vec_dict, vec_of

#: A command as (speed, yaw, pitch).
Triple = Tuple[float, float, float]


def command_dict(c: Triple) -> Dict[str, float]:
    return {"speed": c[0], "yaw": c[1], "pitch": c[2]}


def command_of(d: Dict[str, Any]) -> Triple:
    return (float(d["speed"]), float(d["yaw"]), float(d["pitch"]))


@dataclass
class DecisionRecord:
    """One decision of a node: true time, its clock then, the command decided (and
    announced), the command applied (differs only for a lying node), whether it was proved
    free or the fallback chose, the secondaries as (id, model), inclusion tests, wall time (µs)."""

    time: float
    clock: float
    command: Triple
    applied: Triple
    proved_free: bool
    fallback: bool
    against: List[Tuple[int, str]]
    tests: int
    micros: float

    @staticmethod
    def of(time: float, clock: float, d: AgentDecision, applied: Command) -> "DecisionRecord":
        against = [(a.id, a.model) for a in d.against]
        return DecisionRecord(
            time, clock, tuple(d.command), tuple(applied), d.proved_free, d.fallback, against, d.tests, d.micros
        )

    def to_dict(self) -> Dict[str, Any]:
        return {
            "time": self.time,
            "clock": self.clock,
            "command": command_dict(self.command),
            "applied": command_dict(self.applied),
            "proved_free": self.proved_free,
            "fallback": self.fallback,
            "against": [{"id": i, "model": m} for i, m in self.against],
            "tests": self.tests,
            "micros": self.micros,
        }

    @staticmethod
    def from_dict(d: Dict[str, Any]) -> "DecisionRecord":
        return DecisionRecord(
            float(d["time"]),
            float(d["clock"]),
            command_of(d["command"]),
            command_of(d["applied"]),
            bool(d["proved_free"]),
            bool(d["fallback"]),
            [(int(a["id"]), str(a["model"])) for a in d["against"]],
            int(d["tests"]),
            float(d["micros"]),
        )


@dataclass
class NodeLog:
    """A node's whole run."""

    id: int
    radius: float
    goal: Vec3
    settings: NodeSettings
    path: List[Segment] = field(default_factory=list)
    decisions: List[DecisionRecord] = field(default_factory=list)
    reached_at: Optional[float] = None
    traffic: Traffic = field(default_factory=Traffic)
    late_ticks: int = 0

    def to_dict(self) -> Dict[str, Any]:
        return {
            "id": self.id,
            "radius": self.radius,
            "goal": vec_dict(self.goal),
            "settings": dataclasses.asdict(self.settings),
            "path": [s.to_dict() for s in self.path],
            "decisions": [d.to_dict() for d in self.decisions],
            "reached_at": self.reached_at,
            "traffic": dataclasses.asdict(self.traffic),
            "late_ticks": self.late_ticks,
        }

    @staticmethod
    def from_dict(d: Dict[str, Any]) -> "NodeLog":
        return NodeLog(
            int(d["id"]),
            float(d["radius"]),
            vec_of(d["goal"]),
            from_mapping(NodeSettings, d["settings"], "settings", defaults=False),
            [Segment.from_dict(s) for s in d["path"]],
            [DecisionRecord.from_dict(x) for x in d["decisions"]],
            None if d["reached_at"] is None else float(d["reached_at"]),
            from_mapping(Traffic, d["traffic"], "traffic", defaults=False),
            int(d["late_ticks"]),
        )
