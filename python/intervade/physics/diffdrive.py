"""A differential-drive ground robot: its MJCF (a chassis, two hinge-jointed wheels driven
by torque-limited velocity servos, two low-friction casters) and its controller, which
tracks intervade's (speed, yaw) command: heading error → turn rate, speed → forward wheel
speed, both clipped to what the motors give.

A diff-drive robot cannot move sideways: a command's yaw is a heading to turn to. The
planner's limits (`limits()`) are set below what the body can do, so a command one step
away is reachable within a fraction of the step (measured by `tracking.py`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from intervade import Limits


@dataclass(frozen=True)
class DiffDrive:
    """Geometry, motors and controller gains of the ground robot (SI units)."""

    radius: float = 0.2  # the chassis' radius: the body radius intervade is told
    wheel_radius: float = 0.05
    track: float = 0.34  # distance between the wheels
    mass: float = 2.0
    wheel_speed_max: float = 30.0  # rad/s: the servos' ctrlrange
    torque_max: float = 0.25  # N·m per wheel: the servos' forcerange
    kv: float = 0.6  # N·m per rad/s: the servos' gain
    heading_gain: float = 12.0  # 1/s: turn rate per radian of heading error
    turn_rate_max: float = 4.0  # rad/s the controller asks at most
    # The planner's limits: below the body's (speed 0.6 m/s at the wheels' 30 rad/s is not
    # the cap: the torque limit and the turn share of the wheel speed are).
    speed_max: float = 0.5
    accel_max: float = 1.0
    yaw_rate_max: float = 1.5

    kind = "diffdrive"
    planar = True

    def limits(self) -> Limits:
        return Limits(0.0, self.speed_max, self.accel_max, self.yaw_rate_max)

    def height(self) -> float:
        """Height of the body's centre above the floor (the wheels' axle)."""
        return self.wheel_radius

    def mjcf_body(self, name: str, position: np.ndarray, yaw: float) -> str:
        r, rw, half = self.radius, self.wheel_radius, self.track / 2.0
        caster = 0.02
        x, y = position[0], position[1]
        wheel = lambda side, sy: (  # noqa: E731
            f'<body name="{name}_{side}" pos="0 {sy * half:.4f} 0">'
            f'<joint name="{name}_{side}" type="hinge" axis="0 1 0" damping="0.002"/>'
            f'<geom type="cylinder" size="{rw} 0.012" euler="90 0 0" mass="0.15" friction="1.2 0.01 0.0001"/>'
            "</body>"
        )
        casters = "".join(
            f'<geom type="sphere" size="{caster}" pos="{sx * (r - 0.04):.4f} 0 {caster - rw:.4f}" mass="0.05" '
            # Priority: the caster's low friction, not the floor's, rules their contact.
            f'priority="1" friction="0.01 0.0001 0.00001"/>'
            for sx in (1.0, -1.0)
        )
        return (
            f'<body name="{name}" pos="{x:.6f} {y:.6f} {rw}" euler="0 0 {yaw:.6f}">'
            f'<freejoint name="{name}"/>'
            f'<geom type="cylinder" size="{r} 0.025" mass="{self.mass}" rgba="0.2 0.4 0.8 1"/>'
            f"{casters}{wheel('left', 1.0)}{wheel('right', -1.0)}</body>"
        )

    def mjcf_actuators(self, name: str, strength: float) -> str:
        """Velocity servos; `strength` scales their gain and torque (a weaker motor)."""
        return "".join(
            f'<velocity name="{name}_{side}" joint="{name}_{side}" kv="{self.kv * strength}" '
            f'ctrlrange="-{self.wheel_speed_max} {self.wheel_speed_max}" '
            f'forcelimited="true" forcerange="-{self.torque_max * strength} {self.torque_max * strength}"/>'
            for side in ("left", "right")
        )

    def control(self, command: np.ndarray, yaw: np.ndarray) -> np.ndarray:
        """Wheel speed targets (N, 2: left, right) for commands (N, 3: speed, yaw, pitch)
        and the bodies' headings (N,). Forward speed falls with the cosine of the heading
        error (none beyond 90°: it turns first), turn rate is proportional to it; the turn
        keeps its share of the wheel speed when the sum would exceed the servos' range."""
        error = np.angle(np.exp(1j * (command[:, 1] - yaw)))
        turn = np.clip(self.heading_gain * error, -self.turn_rate_max, self.turn_rate_max)
        forward = command[:, 0] * np.maximum(np.cos(error), 0.0)
        spin = turn * self.track / 2.0 / self.wheel_radius
        room = np.maximum(self.wheel_speed_max - np.abs(spin), 0.0)
        roll = np.clip(forward / self.wheel_radius, -room, room)
        return np.column_stack([roll - spin, roll + spin])
