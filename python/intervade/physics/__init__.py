"""A MuJoCo physics world that drives intervade's `Swarm` on real dynamics (project issue
13, "a physics world with model mismatch"; `docs/physics.md`).

- `diffdrive.py`, `quadrotor.py`: the two models (MJCF generated in code) and their
  controllers, which track intervade's (speed, yaw, pitch) command;
- `world.py`: the MuJoCo world (bodies, obstacles, disturbances, recorded true paths);
- `tracking.py`: `measure_tracking(model)`, the controllers' tracking error from step
  responses; `declare.py`: the one place the bound is handed to intervade;
- `sensing.py`, `scenario.py`, `run.py`: noisy measurements, scenarios, the control loop;
- `accounting.py`: contacts and guarantee violations in continuous time;
- `plots.py`, `sweep.py`, `cli.py`: pictures, the sweep of `scripts/physics.sh`, the entry
  point `python -m intervade.physics`.

Needs `mujoco==3.3.7` (`pip install mujoco==3.3.7`)."""

from .declare import declared_config
from .diffdrive import DiffDrive
from .errors import PhysicsError
from .quadrotor import Quadrotor
from .run import Result, run
from .scenario import Spec, parse
from .tracking import measure_tracking
from .world import Effects, World

__all__ = ["DiffDrive", "Effects", "PhysicsError", "Quadrotor", "Result", "Spec", "World", "declared_config", "measure_tracking", "parse", "run"]
