"""The MuJoCo world: one robot model's bodies, static obstacles and a floor, built as MJCF
in code; it reads the bodies' true states, runs each body's controller at every physics
step on the command it was last given, applies drag and disturbances, and records every
body's true position at every physics step (what the accounting checks)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Sequence, Tuple, Union

import mujoco
import numpy as np

from .diffdrive import DiffDrive
from .quadrotor import Quadrotor

Model = Union[DiffDrive, Quadrotor]

#: MuJoCo's step (s): the resolution of the recorded paths and of the accounting. 1/512 s
#: (about 2 ms) is exact in binary, so 64 steps make the control step of 0.125 s exactly and
#: the engine's clock stays the swarm's.
TIMESTEP = 1.0 / 512.0


@dataclass(frozen=True)
class Sphere:
    center: Tuple[float, float, float]
    radius: float


@dataclass(frozen=True)
class Box:
    min: Tuple[float, float, float]
    max: Tuple[float, float, float]


Obstacle = Union[Sphere, Box]


@dataclass(frozen=True)
class Effects:
    """What the model the bound was measured on does not have: motors `strength` times as
    strong, an extra actuation `delay` (s) before a command reaches the controller, and a
    wind gust: `wind` (N, world frame) from `wind_start` for `wind_duration` on every body
    in the half-space x >= 0 (a gust front: the same force on everyone would not move the
    bodies relative to each other; across x = 0 it pushes neighbours apart or together)."""

    strength: float = 1.0
    delay: float = 0.0
    wind: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    wind_start: float = 0.0
    wind_duration: float = 0.0


def mjcf(model: Model, starts: np.ndarray, yaws: np.ndarray, obstacles: Sequence[Obstacle], strength: float) -> str:
    """The world's MJCF: floor, obstacles, one body per start, its actuators."""
    shapes = []
    for o in obstacles:
        if isinstance(o, Sphere):
            shapes.append(f'<geom type="sphere" pos="{o.center[0]} {o.center[1]} {o.center[2]}" size="{o.radius}" rgba="0.5 0.5 0.5 1"/>')
        else:
            c = 0.5 * (np.array(o.min) + np.array(o.max))
            h = 0.5 * (np.array(o.max) - np.array(o.min))
            shapes.append(f'<geom type="box" pos="{c[0]} {c[1]} {c[2]}" size="{h[0]} {h[1]} {h[2]}" rgba="0.5 0.5 0.5 1"/>')
    bodies = "".join(model.mjcf_body(f"r{k}", starts[k], float(yaws[k])) for k in range(len(starts)))
    actuators = "".join(model.mjcf_actuators(f"r{k}", strength) for k in range(len(starts)))
    return (
        f'<mujoco model="intervade-physics"><option timestep="{TIMESTEP}" gravity="0 0 -9.81" integrator="implicitfast"/>'
        '<worldbody><geom name="floor" type="plane" size="0 0 0.1" friction="1 0.005 0.0001"/>'
        f'{"".join(shapes)}{bodies}</worldbody><actuator>{actuators}</actuator></mujoco>'
    )


class World:
    """`model`'s bodies at `starts` (N, 3) facing `yaws` (N,), among `obstacles`."""

    def __init__(self, model: Model, starts: np.ndarray, yaws: np.ndarray, obstacles: Sequence[Obstacle] = (), effects: Effects = Effects()) -> None:
        self.model_spec, self.effects = model, effects
        starts = np.asarray(starts, dtype=float).copy()
        if model.planar:
            starts[:, 2] = model.height()
        self.m = mujoco.MjModel.from_xml_string(mjcf(model, starts, yaws, obstacles, effects.strength))
        self.d = mujoco.MjData(self.m)
        n = len(starts)
        self.n = n
        self.bodies = np.array([mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_BODY, f"r{k}") for k in range(n)])
        joints = [mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_JOINT, f"r{k}") for k in range(n)]
        self.qvel = np.array([self.m.jnt_dofadr[j] for j in joints])
        self.commands = np.column_stack([np.zeros(n), yaws, np.zeros(n)])
        # Commands given but not yet reaching the controllers (the extra delay): (time, commands).
        self.pending: List[Tuple[float, np.ndarray]] = []
        # External forces beyond drag and wind (a planted push): (body, force, until).
        self.pushes: List[Tuple[int, np.ndarray, float]] = []
        if not model.planar:
            # Hover: the thrust that holds the weight from the first step.
            self.d.ctrl[0::4] = model.mass * 9.81
        mujoco.mj_forward(self.m, self.d)
        self.times: List[float] = [0.0]
        self.path: List[np.ndarray] = [self.positions()]

    @property
    def time(self) -> float:
        return float(self.d.time)

    def positions(self) -> np.ndarray:
        """True positions (N, 3): the bodies' frames (the chassis' or the rotor's centre)."""
        return self.d.xpos[self.bodies].copy()

    def velocities(self) -> np.ndarray:
        """True world-frame linear velocities (N, 3)."""
        return self.d.qvel[self.qvel[:, None] + np.arange(3)].copy()

    def rotations(self) -> np.ndarray:
        """Body-to-world rotations (N, 3, 3)."""
        return self.d.xmat[self.bodies].reshape(-1, 3, 3).copy()

    def headings(self) -> np.ndarray:
        """Yaw of each body's x axis (N,)."""
        r = self.rotations()
        return np.arctan2(r[:, 1, 0], r[:, 0, 0])

    def command(self, commands: np.ndarray) -> None:
        """Gives each body its command (N, 3: speed, yaw, pitch) now; it reaches the
        controllers after `effects.delay`."""
        self.pending.append((self.time + self.effects.delay, np.array(commands, dtype=float)))

    def push(self, body: int, force: Sequence[float], duration: float) -> None:
        """Pushes `body` with `force` (N, world frame) for `duration` (s) from now."""
        self.pushes.append((body, np.array(force, dtype=float), self.time + duration))

    def advance(self, duration: float) -> None:
        """Runs the physics for `duration` (s), recording every step."""
        for _ in range(int(round(duration / TIMESTEP))):
            self.step()

    def step(self) -> None:
        t = self.time
        while self.pending and self.pending[0][0] <= t + 1e-12:
            self.commands = self.pending.pop(0)[1]
        spec, d = self.model_spec, self.d
        velocity = self.velocities()
        force = np.zeros((self.n, 3))
        e = self.effects
        if e.wind_duration > 0.0 and e.wind_start <= t < e.wind_start + e.wind_duration:
            force[self.d.xpos[self.bodies, 0] >= 0.0] += np.array(e.wind)
        for body, f, until in self.pushes:
            if t < until:
                force[body] += f
        if isinstance(spec, Quadrotor):
            force -= spec.drag * velocity
            rate = d.qvel[self.qvel[:, None] + np.arange(3, 6)]
            d.ctrl[:] = spec.control(self.commands, velocity, self.rotations(), rate).ravel()
        else:
            d.ctrl[:] = spec.control(self.commands, self.headings()).ravel()
        d.xfrc_applied[self.bodies, :3] = force
        mujoco.mj_step(self.m, d)
        self.times.append(self.time)
        self.path.append(self.positions())

    def trajectory(self) -> Tuple[np.ndarray, np.ndarray]:
        """(times (T,), positions (T, N, 3)) of every physics step so far."""
        return np.array(self.times), np.stack(self.path)
