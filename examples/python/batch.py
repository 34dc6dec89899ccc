"""Batch decisions: 64 robots on a circle, each heading to the antipode, decided at once in
parallel by `decide_batch` (no Rust twin yet: see examples/README.md).

    python examples/python/batch.py
"""

from __future__ import annotations

import numpy as np

import intervade as iv


def main() -> None:
    n, radius = 64, 30.0
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    # Columns: x, y, z, speed, yaw, pitch, radius, goal_x, goal_y, goal_z.
    states = np.zeros((n, 10))
    states[:, 0], states[:, 1] = radius * np.cos(a), radius * np.sin(a)
    states[:, 3] = 1.0
    states[:, 4] = a + np.pi  # facing the centre
    states[:, 6] = 0.5
    states[:, 7], states[:, 8] = -states[:, 0], -states[:, 1]
    limits = iv.Limits(0.0, 2.0, 2.0, 2.0)
    config = iv.Config(horizon=0.5)
    commands, proved, fallback = iv.decide_batch(states, limits, config, return_flags=True)
    print(f"{n} decisions: {int(proved.sum())} proved free, {int(fallback.sum())} fallbacks")
    print("first commands (speed, yaw, pitch):")
    print(np.round(commands[:3], 4))


if __name__ == "__main__":
    main()
