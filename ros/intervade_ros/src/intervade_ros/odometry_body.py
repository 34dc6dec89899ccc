"""A ROS robot as a node's body: its state from its odometry (nav_msgs/Odometry), its
command sent as a body-frame geometry_msgs/Twist on `cmd_vel` (`frames.py`).

The command reaches the body a little after the decision (the actuation delay, at most
`actuation_delay`): until then the body holds its previous velocity, so its path differs
from the one announced by at most 2·speed_max·actuation_delay per axis. That is its
`slack`, which the node adds to the box its position is measured in."""

from __future__ import annotations

import threading
from typing import List, Optional, Tuple

from geometry_msgs.msg import Twist, Vector3
from nav_msgs.msg import Odometry

from intervade import AgentState, Command
from intervade.node import Segment

from .frames import Quaternion, Vec3, body_velocity, matrix, rotate


class OdometryBody:
    """The body behind `odometry` (true time = stamp − `epoch`) and `cmd_vel` (a rospy
    Publisher); `speed_max`, `actuation_delay`: the bound behind `slack`."""

    def __init__(self, cmd_vel, epoch: float, speed_max: float, actuation_delay: float, yaw: float) -> None:
        self._cmd_vel = cmd_vel
        self._epoch = epoch
        self._lock = threading.Lock()
        self._odometry: Optional[Tuple[float, Vec3, Quaternion, Vec3]] = None
        self.slack = 2.0 * speed_max * actuation_delay
        self.command = Command(0.0, yaw, 0.0)
        self.path: List[Segment] = []

    def on_odometry(self, msg: Odometry) -> None:
        """Keeps the latest odometry: time, position, orientation, world-frame velocity."""
        p, o, v = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist.linear
        q = (o.x, o.y, o.z, o.w)
        world = rotate(matrix(q), (v.x, v.y, v.z))
        with self._lock:
            self._odometry = (msg.header.stamp.to_sec() - self._epoch, (p.x, p.y, p.z), q, world)

    def has_odometry(self) -> bool:
        with self._lock:
            return self._odometry is not None

    def position_at(self, t: float) -> Vec3:
        """Its position at `t` from its last odometry, moved on at the velocity it reported."""
        with self._lock:
            stamp, p, _, v = self._odometry  # type: ignore[misc]
        return (p[0] + v[0] * (t - stamp), p[1] + v[1] * (t - stamp), p[2] + v[2] * (t - stamp))

    def state_at(self, t: float) -> AgentState:
        c = self.command
        return AgentState(self.position_at(t), c.speed, c.yaw, c.pitch)

    def apply(self, t: float, command: Command) -> None:
        """Sends `command` on cmd_vel: its velocity in the body frame of the odometry's
        orientation, no rotation."""
        with self._lock:
            q = self._odometry[2]  # type: ignore[index]
        v = body_velocity(command.velocity(), q)
        self._cmd_vel.publish(Twist(linear=Vector3(*v), angular=Vector3(0.0, 0.0, 0.0)))
        self.path.append(Segment(t, self.position_at(t), command.velocity()))
        self.command = command
