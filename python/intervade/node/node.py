"""A robot node: one robot deciding on board on its own clock (`docs/decentralised.md`), the
twin of `crates/intervade-node/src/node.rs`. It reads its body's state, keeps the last
message heard of each neighbour, decides with the asynchronous protocol
(`Robot.decide_asynchronous`), sends its message and applies its command to its body.
Nothing in it assumes that other nodes decide in lockstep: the caller says when to hear and
when to decide (a real-time loop, or a test's virtual time)."""

from __future__ import annotations

import dataclasses
from typing import Callable, Optional

from intervade import Command, Localiser, Measured, Message, Robot

from .body import Body, KinematicBody
from .codec import decode, encode
from .errors import NodeError
from .faults import Faulty
from .inbox import Inbox
from .node_settings import NodeSettings, check_settings
from .record import DecisionRecord, NodeLog
from .rng import XorShift
from .trajectory import Vec3, norm, sub


class RobotNode:
    """One robot (`robot`, whose target is a goal), its body and its link. `fleet`: robots in
    the fleet; it stays at rest, announcing, until it has heard from every other. The body is
    a `KinematicBody` at rest in `start` from true time `t0` facing its goal, unless `body`
    gives another one (a ROS robot's odometry and `cmd_vel`: `ros/intervade_ros`)."""

    def __init__(
        self,
        robot: Robot,
        fleet: int,
        start: Vec3,
        t0: float,
        link: Faulty,
        settings: NodeSettings,
        body: Optional[Body] = None,
    ) -> None:
        check_settings(settings, robot.config.dt)
        if robot.goal is None:
            raise NodeError("target", "a node drives to a goal")
        self.robot = robot
        self.fleet = fleet
        self.link = link
        self.settings = settings
        self.inbox = Inbox()
        self._noise = XorShift(settings.seed)
        self._log = NodeLog(robot.id, robot.radius, robot.goal, settings)
        yaw = Command.toward(start, robot.goal, 1.0, 1.0).yaw
        self.body: Body = body if body is not None else KinematicBody(t0, start, yaw)
        # What it knows of its position, each measurement intersected with the prediction;
        # only for a body that executes its commands as its settings declare (a ROS world may
        # apply a twist late, which its `slack` covers and the prediction would not).
        self._localiser = Localiser.of(robot.config) if self.body.slack == 0.0 else None
        # Its state at the start: what a lying node claims.
        self._start = (tuple(start), yaw)

    def clock(self, t: float) -> float:
        """Its clock at true time `t`."""
        return t + self.settings.own_offset

    def announce(self, t: float) -> None:
        """Sends its state (no command): the hand-shake before the start."""
        self.link.send(encode(self.robot.announce(self._measure(t))))

    def hear(self, t: float) -> None:
        """Takes in what has arrived by true time `t`."""
        for payload in self.link.receive(t):
            try:
                m = decode(payload)
            except NodeError:
                self.link.count_undecodable()
                continue
            if m.id != self.robot.id:
                self.inbox.hear(m)

    def is_ready(self) -> bool:
        """Whether it has heard from every other robot of the fleet (the hand-shake is over)."""
        return len(self.inbox) + 1 >= self.fleet

    def decide(self, t: float, expired: Optional[Callable[[], bool]] = None) -> Optional[DecisionRecord]:
        """Decides at true time `t` (its clock's reading then), applies the command, sends its
        message. Before the hand-shake is over it only announces itself, at rest: a robot that
        has not heard from everyone does not move, so nobody it could meet is unknown to it.
        With `expired`, a decision for which it says True once computed is dropped (nothing
        applied or sent, None returned): a body whose command must reach it within a bound
        of `t` (a ROS robot's actuation delay) is not given a late one."""
        self.hear(t)
        if not self.is_ready():
            self.announce(t)
            return None
        now = self.clock(t)
        own = self._measure(t)
        if self._localiser is not None:
            own = self._localiser.localise(own)
        decision, message = self.robot.decide_asynchronous(
            own, self.inbox.messages(), now=now, clock_offset=self.settings.clock_offset
        )
        if expired is not None and expired():
            return None
        applied = self._straight_to_goal(t) if self.settings.lie else decision.command
        if self.settings.lie:
            message = self._parked(now, message)
        self.body.apply(t, applied)
        if self._localiser is not None:
            self._localiser.executes(applied)
        self.link.send(encode(message))
        if self._log.reached_at is None and norm(sub(self.body.position_at(t), self._log.goal)) <= self.settings.tolerance:
            self._log.reached_at = t
        record = DecisionRecord.of(t, now, decision, applied)
        self._log.decisions.append(record)
        return record

    def is_home(self) -> bool:
        """Whether it has reached its goal."""
        return self._log.reached_at is not None

    def next_delivery(self) -> Optional[float]:
        """When its link next delivers a held message (true time), if any."""
        return self.link.next_delivery()

    def log(self) -> NodeLog:
        """Its log: path, decisions, arrival, traffic (a snapshot)."""
        log = self._log
        return NodeLog(
            log.id, log.radius, log.goal, log.settings, list(self.body.path), list(log.decisions),
            log.reached_at, dataclasses.replace(self.link.traffic), log.late_ticks,
        )

    def _measure(self, t: float) -> Measured:
        """Its measured state at true time `t`, stamped on its clock: the position within
        `position_noise` per axis, widened by the body's own bound on its position's error
        (`slack`), speed and heading exact."""
        truth = self.body.state_at(t)
        noise = self.settings.position_noise
        b = noise + self.body.slack
        if b <= 0.0:
            return Measured.exact(self.clock(t), truth.position, truth.speed, truth.yaw, truth.pitch)
        p = truth.position
        c = [p[0] + noise * self._noise.signed(), p[1] + noise * self._noise.signed(), p[2] + noise * self._noise.signed()]
        # The slack covers the rounding of the measurement's arithmetic.
        box = [(x - b - 1e-9 * (1.0 + abs(x)), x + b + 1e-9 * (1.0 + abs(x))) for x in c]
        return Measured(self.clock(t), box, truth.speed, truth.yaw, truth.pitch)

    def _parked(self, now: float, message: Message) -> Message:
        """`message` as a lying node sends it: parked at its start, stamped now, a stop."""
        position, yaw = self._start
        d = message.to_dict()
        d["state"] = self.robot.announce(Measured.exact(now, position, 0.0, yaw, 0.0)).to_dict()["state"]
        d["command"] = {"speed": 0.0, "yaw": yaw, "pitch": 0.0}
        return Message.from_dict(d)

    def _straight_to_goal(self, t: float) -> Command:
        return Command.toward(self.body.position_at(t), self._log.goal, self.robot.limits.speed_max, self.robot.config.dt)
