"""intervade's commands in ROS's frames (REP 103: x forward, y left, z up; angles about x,
y, z by the right-hand rule), without rospy.

intervade's command (speed, yaw, pitch) is a world-frame velocity, speed·(cos pitch cos yaw,
cos pitch sin yaw, sin pitch): pitch > 0 climbs. ROS's pitch is the rotation about y, and a
positive one turns x toward −z (nose down): a body facing intervade's (yaw, pitch) has ROS
roll 0, pitch −pitch, yaw yaw. A `cmd_vel` Twist is in the body frame, so the node sends the
command's world velocity rotated into the body frame of its odometry's orientation,
R(q)ᵀ·v, and no angular velocity (a holonomic body need not turn to move); the world node
rotates it back, R(q)·v_body, and moves the body along it."""

from __future__ import annotations

import math
from typing import List, Tuple

Vec3 = Tuple[float, float, float]
Quaternion = Tuple[float, float, float, float]  # (x, y, z, w), as geometry_msgs
Matrix = List[List[float]]


def facing(yaw: float, pitch: float) -> Quaternion:
    """The orientation of a body whose x axis points along intervade's (yaw, pitch): ROS
    roll 0, pitch −pitch, yaw yaw (q = q_z(yaw)·q_y(−pitch))."""
    cy, sy = math.cos(yaw / 2.0), math.sin(yaw / 2.0)
    cp, sp = math.cos(-pitch / 2.0), math.sin(-pitch / 2.0)
    return (-sy * sp, cy * sp, sy * cp, cy * cp)


def matrix(q: Quaternion) -> Matrix:
    """The rotation matrix of a unit quaternion (x, y, z, w): body to world."""
    x, y, z, w = q
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]


def quaternion(r: Matrix) -> Quaternion:
    """The unit quaternion (x, y, z, w) of a rotation matrix (Shepperd's method)."""
    t = r[0][0] + r[1][1] + r[2][2]
    if t > 0.0:
        s = 2.0 * math.sqrt(1.0 + t)
        return ((r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s, s / 4.0)
    i = max(range(3), key=lambda k: r[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2.0 * math.sqrt(1.0 + r[i][i] - r[j][j] - r[k][k])
    q = [0.0, 0.0, 0.0, (r[k][j] - r[j][k]) / s]
    q[i], q[j], q[k] = s / 4.0, (r[j][i] + r[i][j]) / s, (r[k][i] + r[i][k]) / s
    return (q[0], q[1], q[2], q[3])


def rotate(r: Matrix, v: Vec3) -> Vec3:
    """r·v."""
    return tuple(r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2] for i in range(3))  # type: ignore[return-value]


def unrotate(r: Matrix, v: Vec3) -> Vec3:
    """rᵀ·v (world to body for a body-to-world r)."""
    return tuple(r[0][i] * v[0] + r[1][i] * v[1] + r[2][i] * v[2] for i in range(3))  # type: ignore[return-value]


def body_velocity(world: Vec3, q: Quaternion) -> Vec3:
    """A world-frame velocity in the body frame of orientation `q` (a Twist's linear part)."""
    return unrotate(matrix(q), world)


def hat(w: Vec3) -> Matrix:
    return [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]]


def mul(a: Matrix, b: Matrix) -> Matrix:
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def screw(r: Matrix, v: Vec3, w: Vec3, tau: float) -> Tuple[Vec3, Matrix]:
    """The rigid motion over `tau` of a body of orientation `r` holding the body-frame twist
    (linear `v`, angular `w`), exactly: the displacement r·J·v (world frame) and the new
    orientation r·exp(ŵτ), with exp by Rodrigues and J = τI + (1−cos θ)/|w|²·ŵ +
    (θ − sin θ)/|w|³·ŵ², θ = |w|τ (J = τI when w = 0: a straight line)."""
    n = math.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2)
    if n == 0.0:
        return rotate(r, (v[0] * tau, v[1] * tau, v[2] * tau)), r
    theta = n * tau
    k, k2 = hat(w), mul(hat(w), hat(w))
    a, b = (1.0 - math.cos(theta)) / n**2, (theta - math.sin(theta)) / n**3
    j = [[tau * (i == c) + a * k[i][c] + b * k2[i][c] for c in range(3)] for i in range(3)]
    e = [[(i == c) + math.sin(theta) / n * k[i][c] + a * k2[i][c] for c in range(3)] for i in range(3)]
    return rotate(r, rotate(j, v)), mul(r, e)
