"""Benchmark of `decide_batch` for N agents (default 1000) against the same batch run in Rust
alone, to measure what the Python layer costs (conversion of the states in, the commands
out, argument checks, GIL release); and, with `--scaling`, how a batch grows with N.

    python python/bench/bench_batch.py [--agents 1000] [--repeats 21] [--quick]
    RAYON_NUM_THREADS=1 python python/bench/bench_batch.py   # one thread: steadier on a busy machine
    python python/bench/bench_batch.py --scaling [--repeats 7]  # 1k, 2k, 5k, 10k holonomic agents

Rust-only time: `intervade._native._batch_rust_seconds` converts the batch once and times
the same Rust code `decide_batch` runs (rows into a `Swarm`, its decision) inside Rust.
Python time: wall time of one `decide_batch(...)` call from Python. Runs alternate; medians
are reported. `--scaling`: holonomic agents (top speed 2 m/s, dt 0.125 s) on the jittered
lattice (spacing 3 m, radius 0.5 m, a goal each), horizon 0.5 s, mutual; the median time of
one call at each N and the growth exponent log(t(10k) / t(1k)) / log(10) (1 is linear, 2
quadratic).
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import time
from typing import Callable, Dict, List

import numpy as np

import intervade as iv
from intervade import _native


def swarm(n: int, spacing: float = 3.0, seed: int = 1) -> np.ndarray:
    """n agents on a jittered cubic lattice, moving at 1 m/s toward a permuted start:
    columns x, y, z, speed, yaw, pitch, radius, goal_x, goal_y, goal_z."""
    g = np.random.default_rng(seed)
    side = int(np.ceil(n ** (1 / 3)))
    grid = np.array([(i, j, k) for i in range(side) for j in range(side) for k in range(side)][:n], dtype=float)
    p = grid * spacing + g.uniform(-0.3, 0.3, (n, 3))
    goals = p[g.permutation(n)]
    s = np.zeros((n, 10))
    s[:, :3] = p
    s[:, 3] = 1.0
    s[:, 4] = g.uniform(-np.pi, np.pi, n)
    s[:, 5] = g.uniform(-0.3, 0.3, n)
    s[:, 6] = 0.5
    s[:, 7:] = goals
    return s


def median_ms(xs: List[float]) -> float:
    return 1e3 * statistics.median(xs)


def measure(states: np.ndarray, kwargs: Dict, repeats: int) -> Dict[str, float]:
    """Median Rust-only and Python wall times (ms) of the same batch, runs alternating."""
    rust: List[float] = []
    python: List[float] = []
    call: Callable[[], object] = lambda: iv.decide_batch(states, **kwargs)  # noqa: E731
    call()  # warm up (thread pool, caches)
    _native._batch_rust_seconds(states, **kwargs, repeats=1)
    for _ in range(repeats):
        rust.extend(_native._batch_rust_seconds(states, **kwargs, repeats=1))
        t = time.perf_counter()
        call()
        python.append(time.perf_counter() - t)
    r, p = median_ms(rust), median_ms(python)
    r_min, p_min = 1e3 * min(rust), 1e3 * min(python)
    return {"rust_ms": r, "python_ms": p, "overhead": p / r - 1.0, "rust_min": r_min, "python_min": p_min,
            "overhead_min": p_min / r_min - 1.0}


def scaling(sizes: List[int], repeats: int) -> None:
    """Median time of one `decide_batch` call (from Python and in Rust only) at each size, and
    the growth exponent between the smallest and the largest."""
    limits = iv.Limits.holonomic(2.0, 0.125)
    config = iv.Config(horizon=0.5)
    print(f"decide_batch scaling: holonomic agents (2 m/s), lattice spacing 3 m, radius 0.5 m, goals, bisect, "
          f"horizon 0.5 s, mutual, {repeats} runs each (median); {os.cpu_count()} CPUs, "
          f"RAYON_NUM_THREADS={os.environ.get('RAYON_NUM_THREADS', 'unset')}, Python {platform.python_version()}, "
          f"intervade {iv.__version__}")
    print()
    print("| agents | from Python, median (min) ms | Rust only, median (min) ms | proved free |")
    print("|---|---|---|---|")
    times: Dict[int, float] = {}
    for n in sizes:
        states = swarm(n)
        m = measure(states, dict(limits=limits, config=config), repeats)
        _, proved, _ = iv.decide_batch(states, limits, config, return_flags=True)
        times[n] = m["python_ms"]
        print(f"| {n} | {m['python_ms']:.1f} ({m['python_min']:.1f}) | {m['rust_ms']:.1f} ({m['rust_min']:.1f}) "
              f"| {proved.mean():.1%} |")
    lo, hi = min(sizes), max(sizes)
    if hi > lo:
        exponent = math.log(times[hi] / times[lo]) / math.log(hi / lo)
        print()
        print(f"growth exponent {lo} -> {hi}: {exponent:.2f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agents", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=21)
    parser.add_argument("--quick", action="store_true", help="100 agents, 3 repeats (a smoke test)")
    parser.add_argument("--scaling", action="store_true", help="1k, 2k, 5k and 10k holonomic agents")
    args = parser.parse_args()
    if args.scaling:
        scaling([100, 200] if args.quick else [1000, 2000, 5000, 10000], 3 if args.quick else args.repeats)
        return
    n, repeats = (100, 3) if args.quick else (args.agents, args.repeats)
    limits = iv.Limits(0.0, 2.0, 2.0, 2.0, 1.0, 0.7)
    config = iv.Config(horizon=0.5)
    states = swarm(n)
    obstacles = [iv.Secondary.sphere(states[i, :3] + 1.5, 0.5) for i in range(0, n, max(1, n // 8))][:8]
    cases = [
        ("mutual: each agent vs the N-1 others (random movers)", states, dict(limits=limits, config=config)),
        ("mutual, states given as float32", states.astype(np.float32), dict(limits=limits, config=config)),
        ("independent: each agent vs 8 shared obstacles", states,
         dict(limits=limits, config=config, secondaries=obstacles, mutual=False)),
    ]
    print(f"decide_batch, {n} agents, bisect, horizon 0.5 s, {repeats} runs each (median); "
          f"{os.cpu_count()} CPUs, RAYON_NUM_THREADS={os.environ.get('RAYON_NUM_THREADS', 'unset')}, "
          f"Python {platform.python_version()}, intervade {iv.__version__}")
    print()
    print("| case | Rust only, median (min) ms | from Python, median (min) ms | Python overhead, median (min) |")
    print("|---|---|---|---|")
    for label, s, kw in cases:
        m = measure(s, kw, repeats)
        print(f"| {label} | {m['rust_ms']:.2f} ({m['rust_min']:.2f}) | {m['python_ms']:.2f} ({m['python_min']:.2f}) "
              f"| {100 * m['overhead']:+.1f}% ({100 * m['overhead_min']:+.1f}%) |")


if __name__ == "__main__":
    main()
