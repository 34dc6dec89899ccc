"""The sweep of `scripts/physics.sh`: for each model, every scenario with every method at
the measured bound; then, with bisect on the swap, the declared bound at 0 (nothing
declared: the negative control), 0.5, 1 and 2 times the measured one, at 0 and 1 without
the swarm's 0.1 m buffer (at 0 also with 100 ms extra actuation delay, or a gust 3 times as
strong as the one below), and at 1 times it
the unmodelled effects (a 20% weaker motor, a wind gust, 50 ms extra actuation delay).
Writes sweep.json, tables.md and the pictures (img/) in the folder given."""

from __future__ import annotations

import json
import platform
import time
from dataclasses import replace
from pathlib import Path
from typing import Any, Dict, List, Tuple

from .plots import top_view
from .run import measured_bound, run
from .scenario import METHODS, SCENARIOS, Spec
from .world import Effects

COLUMNS = ("collisions", "violations", "min_separation", "reached", "makespan", "fallbacks", "wall_s")


def gust(model: str, radius: float, times: float = 1.0) -> Effects:
    """A sideways gust (+y, on the half x >= 0; about 1.2 m/s² on either body, beyond the
    planner's accel_max of 1.0 / 1.5), `times` as strong, for 3 s from when the swap's
    robots near the middle."""
    meet = radius / (0.5 if model == "diffdrive" else 1.0)
    force = (3.0 if model == "diffdrive" else 1.2) * times
    return Effects(wind=(0.0, force, 0.0), wind_start=0.5 * meet, wind_duration=3.0)


def effects(model: str, radius: float) -> Dict[str, Effects]:
    """The unmodelled effects at 1× the measured bound."""
    g = gust(model, radius)
    return {
        "motor 20% weaker": Effects(strength=0.8),
        f"wind gust {g.wind[1]:g} N for 3 s": g,
        "actuation delay +50 ms": Effects(delay=0.05),
    }


def cases(models: Tuple[str, ...], robots: Dict[str, int], duration: Dict[str, float]) -> List[Tuple[str, Spec]]:
    out = []
    for model in models:
        base = Spec(model=model, robots=robots[model], duration=duration[model])
        for scenario in SCENARIOS:
            for method in METHODS:
                out.append(("methods", replace(base, scenario=scenario, method=method)))
        for scale in (0.0, 0.5, 1.0, 2.0):
            out.append(("bound", replace(base, bound_scale=scale)))
        # The negative control without the swarm's own clearance: nothing but the proof.
        out.append(("0× measured, buffer 0", replace(base, bound_scale=0.0, buffer=0.0)))
        out.append(("1× measured, buffer 0", replace(base, bound_scale=1.0, buffer=0.0)))
        out.append(("0× measured, buffer 0, delay +100 ms", replace(base, bound_scale=0.0, buffer=0.0, effects=Effects(delay=0.1))))
        out.append(("0× measured, buffer 0, gust 3× as strong", replace(base, bound_scale=0.0, buffer=0.0, effects=gust(model, base.radius, 3.0))))
        for name, e in effects(model, base.radius).items():
            out.append((name, replace(base, effects=e)))
    return out


def fmt(x: Any) -> str:
    if x is None:
        return "—"
    if isinstance(x, float):
        return f"{x:.3f}" if abs(x) < 100 else f"{x:.1f}"
    return str(x)


def table(rows: List[Dict[str, Any]], first: Tuple[str, ...]) -> str:
    head = list(first) + list(COLUMNS)
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for m in rows:
        lines.append("| " + " | ".join(fmt(m[k]) if k in m else fmt(m["label"]) for k in head) + " |")
    return "\n".join(lines)


def sweep(out: Path, models=("diffdrive", "quadrotor"), robots=None, duration=None, pictures: bool = True) -> Dict[str, Any]:
    robots = robots or {"diffdrive": 8, "quadrotor": 10}
    duration = duration or {"diffdrive": 60.0, "quadrotor": 40.0}
    out.mkdir(parents=True, exist_ok=True)
    started = time.time()
    bounds = {m: measured_bound(Spec(model=m).body()) for m in models}
    results: List[Dict[str, Any]] = []
    for group, spec in cases(tuple(models), robots, duration):
        r = run(spec)
        m = dict(r.metrics)
        m["group"] = group
        m["label"] = group if group != "bound" else f"{spec.bound_scale:g}× measured"
        results.append(m)
        print(f"{spec.model} {spec.scenario} {spec.method} {m['label']}: " + ", ".join(f"{k} {fmt(m[k])}" for k in COLUMNS), flush=True)
        if pictures and group == "methods":
            top_view(r, out / "img" / f"{spec.model}-{spec.scenario}-{spec.method}.png", f"{spec.model}, {spec.scenario}, {spec.method}")
    text = []
    for model in models:
        mine = [m for m in results if m["model"] == model]
        text.append(f"### {model}: scenarios × methods (bound 1× measured)\n")
        text.append(table([m for m in mine if m["group"] == "methods"], ("scenario", "method")))
        text.append(f"\n### {model}: mismatch (swap, bisect)\n")
        text.append(table([m for m in mine if m["group"] != "methods"], ("label",)))
        text.append("")
    summary = {
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime(started)),
        "machine": f"{platform.node()} {platform.machine()} {platform.processor() or ''}".strip(),
        "wall_s": time.time() - started,
        "bounds": bounds,
        "runs": results,
    }
    (out / "sweep.json").write_text(json.dumps(summary, indent=1, default=str))
    (out / "tables.md").write_text("\n".join(text) + "\n")
    return summary
