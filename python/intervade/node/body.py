"""A simulated body that a node drives: the kinematic model the proof assumes (a command
applied at once and held), integrated exactly, in true time
(`crates/intervade-node/src/body.rs`). A physics engine or a real robot takes its place
behind the same two calls (`state_at`, `apply`)."""

from __future__ import annotations

from typing import List, Protocol

from intervade import AgentState, Command

from .trajectory import Segment, Vec3


class Body(Protocol):
    """What a node drives: its state now, a command to take at once, the path it was told
    to follow, and `slack`, a bound (m, per axis) on its position's error beyond the
    measurement noise (0 for the exact kinematic body)."""

    slack: float
    path: List[Segment]

    def state_at(self, t: float) -> AgentState: ...

    def position_at(self, t: float) -> Vec3: ...

    def apply(self, t: float, command: Command) -> None: ...


class KinematicBody:
    """A point robot that moves straight at its command's velocity."""

    #: Its position is exact.
    slack = 0.0

    def __init__(self, time: float, position: Vec3, yaw: float) -> None:
        """At rest at `position` facing `yaw`, from true time `time`."""
        self.command = Command(0.0, yaw, 0.0)
        self.path: List[Segment] = [Segment(time, tuple(position), (0.0, 0.0, 0.0))]  # type: ignore[arg-type]

    def state_at(self, t: float) -> AgentState:
        """Its exact state at true time `t` (at or after the last command)."""
        c = self.command
        return AgentState(self.position_at(t), c.speed, c.yaw, c.pitch)

    def position_at(self, t: float) -> Vec3:
        return self.path[-1].position_at(t)

    def apply(self, t: float, command: Command) -> None:
        """Takes `command` at true time `t` (not before the last one)."""
        position = self.position_at(max(t, self.path[-1].time))
        self.command = command
        self.path.append(Segment(t, position, command.velocity()))
