"""A quadrotor: its MJCF (a rigid body on a free joint, one thrust along its z axis and
three body torques, each a motor on a site with a torque or thrust limit) and its cascaded
controller: the command (speed, yaw, pitch) is a world-frame velocity vector; a velocity
loop asks an acceleration, which with gravity and the known drag gives a thrust vector;
its direction (tilt clipped) and a fixed heading are the attitude the geometric attitude
loop (Lee et al.'s SO(3) error) tracks with body torques. Gravity is on; the world applies
a linear drag (`drag` N per m/s)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from intervade import Limits

GRAVITY = 9.81


@dataclass(frozen=True)
class Quadrotor:
    """Body, actuators and controller gains (SI units)."""

    radius: float = 0.2  # the collision sphere: the body radius intervade is told
    mass: float = 1.0
    inertia: tuple = (0.01, 0.01, 0.018)
    thrust_max: float = 20.0  # N (about 2 g)
    torque_max: float = 0.5  # N·m on each axis
    drag: float = 0.3  # N per m/s, linear, applied by the world
    velocity_gain: float = 6.0  # 1/s
    accel_ctrl_max: float = 6.0  # m/s² the velocity loop asks at most
    tilt_max: float = 0.6  # rad
    attitude_gain: float = 4.0  # N·m per rad (J·ω_n², ω_n = 20 rad/s)
    rate_gain: float = 0.4  # N·m per rad/s (2·ζ·J·ω_n, ζ = 1)
    # The planner's limits (a 3D unicycle inside what the body does: speed changes of
    # accel_max·dt and turns of rate·dt per step).
    speed_max: float = 1.0
    accel_max: float = 1.5
    yaw_rate_max: float = 1.5
    pitch_rate_max: float = 1.5
    pitch_max: float = 1.3

    kind = "quadrotor"
    planar = False

    def limits(self) -> Limits:
        return Limits(0.0, self.speed_max, self.accel_max, self.yaw_rate_max, self.pitch_rate_max, self.pitch_max)

    def height(self) -> float:
        """Not on the floor: positions are the scenario's."""
        return 0.0

    def mjcf_body(self, name: str, position: np.ndarray, yaw: float) -> str:
        x, y, z = position
        ix, iy, iz = self.inertia
        return (
            f'<body name="{name}" pos="{x:.6f} {y:.6f} {z:.6f}">'
            f'<freejoint name="{name}"/>'
            f'<inertial pos="0 0 0" mass="{self.mass}" diaginertia="{ix} {iy} {iz}"/>'
            f'<geom type="sphere" size="{self.radius}" mass="0" rgba="0.8 0.3 0.2 1"/>'
            f'<site name="{name}_c" pos="0 0 0"/></body>'
        )

    def mjcf_actuators(self, name: str, strength: float) -> str:
        """Thrust and roll, pitch, yaw torques; `strength` scales their limits (weaker rotors)."""
        t, q = self.thrust_max * strength, self.torque_max * strength
        axes = (("thrust", "0 0 1 0 0 0", f"0 {t}"), ("roll", "0 0 0 1 0 0", f"-{q} {q}"),
                ("pitch", "0 0 0 0 1 0", f"-{q} {q}"), ("yaw", "0 0 0 0 0 1", f"-{q} {q}"))
        return "".join(
            f'<motor name="{name}_{a}" site="{name}_c" gear="{g}" ctrllimited="true" ctrlrange="{r}"/>'
            for a, g, r in axes
        )

    def control(self, command: np.ndarray, velocity: np.ndarray, rotation: np.ndarray, rate: np.ndarray) -> np.ndarray:
        """Actuator inputs (N, 4: thrust, 3 torques) for commands (N, 3), world velocities
        (N, 3), rotations (N, 3, 3: body to world) and body rates (N, 3)."""
        s, yaw, pitch = command[:, 0], command[:, 1], command[:, 2]
        target = s[:, None] * np.column_stack([np.cos(pitch) * np.cos(yaw), np.cos(pitch) * np.sin(yaw), np.sin(pitch)])
        accel = self.velocity_gain * (target - velocity)
        norm = np.linalg.norm(accel, axis=1, keepdims=True)
        accel *= np.minimum(1.0, self.accel_ctrl_max / np.maximum(norm, 1e-12))
        force = self.mass * (accel + np.array([0.0, 0.0, GRAVITY])) + self.drag * velocity
        z_des = force / np.linalg.norm(force, axis=1, keepdims=True)
        # Clip the tilt: keep the horizontal part's direction, at most tilt_max from up.
        horizontal = np.linalg.norm(z_des[:, :2], axis=1)
        tilt = np.arctan2(horizontal, z_des[:, 2])
        over = tilt > self.tilt_max
        if over.any():
            k = np.sin(self.tilt_max) / np.maximum(horizontal[over], 1e-12)
            z_des[over, :2] *= k[:, None]
            z_des[over, 2] = np.cos(self.tilt_max)
        body_z = rotation[:, :, 2]
        thrust = np.clip((force * body_z).sum(1), 0.0, self.thrust_max)
        y_des = np.cross(z_des, np.array([1.0, 0.0, 0.0]))
        y_des /= np.linalg.norm(y_des, axis=1, keepdims=True)
        x_des = np.cross(y_des, z_des)
        r_des = np.stack([x_des, y_des, z_des], axis=2)
        e = np.einsum("nji,njk->nik", r_des, rotation) - np.einsum("nji,njk->nik", rotation, r_des)
        e_r = 0.5 * np.column_stack([e[:, 2, 1], e[:, 0, 2], e[:, 1, 0]])
        torque = np.clip(-self.attitude_gain * e_r - self.rate_gain * rate, -self.torque_max, self.torque_max)
        return np.column_stack([thrust, torque])
