"""`python -m intervade.physics`: run one scenario (metrics JSON and a picture), measure a
model's tracking error, or run the sweep. Bad input exits with status 2 and names the field."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, Dict, List, Optional

from .errors import PhysicsError
from .scenario import METHODS, MODELS, SCENARIOS, parse

FLAGS = ("scenario", "model", "method", "robots", "duration", "bound_scale", "seed")


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m intervade.physics", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="one scenario: OUT/metrics.json and OUT/<name>.png")
    r.add_argument("--spec", help="scenario fields as JSON, e.g. '{\"robots\": 12, \"effects\": {\"delay\": 0.05}}'")
    r.add_argument("--scenario", choices=SCENARIOS)
    r.add_argument("--model", choices=tuple(MODELS))
    r.add_argument("--method", choices=METHODS)
    r.add_argument("--robots", type=int)
    r.add_argument("--duration", type=float, help="simulated seconds at most")
    r.add_argument("--bound-scale", dest="bound_scale", type=float, help="declared bound / measured bound")
    r.add_argument("--seed", type=int)
    r.add_argument("--out", type=Path, default=Path("out/physics"))
    t = sub.add_parser("tracking", help="measure a model's tracking error (JSON on stdout)")
    t.add_argument("--model", choices=tuple(MODELS), required=True)
    s = sub.add_parser("sweep", help="every scenario × method, the bound and mismatch sweep")
    s.add_argument("--out", type=Path, default=Path("out/physics-sweep"))
    s.add_argument("--robots-ground", type=int, default=8)
    s.add_argument("--robots-air", type=int, default=10)
    return p


def spec_fields(args: argparse.Namespace) -> Dict[str, Any]:
    fields: Dict[str, Any] = {}
    if args.spec is not None:
        try:
            fields = json.loads(args.spec)
        except json.JSONDecodeError as e:
            raise PhysicsError("--spec", f"not JSON: {e}") from None
        if not isinstance(fields, dict):
            raise PhysicsError("--spec", f"expected a JSON object of scenario fields, got {type(fields).__name__}")
    for name in FLAGS:
        value = getattr(args, name)
        if value is not None:
            fields[name] = value
    return fields


def main(argv: Optional[List[str]] = None) -> int:
    args = parser().parse_args(argv)
    try:
        if args.command == "run":
            spec = parse(spec_fields(args))
            from .plots import top_view
            from .run import run

            result = run(spec)
            args.out.mkdir(parents=True, exist_ok=True)
            (args.out / "metrics.json").write_text(json.dumps(result.metrics, indent=1))
            name = f"{spec.model}-{spec.scenario}-{spec.method}"
            top_view(result, args.out / f"{name}.png", f"{spec.model}, {spec.scenario}, {spec.method}")
            m = result.metrics
            print(f"{name}: collisions {m['collisions']}, violations {m['violations']}, reached {m['reached']:.0%}, "
                  f"makespan {m['makespan']}, fallbacks {m['fallbacks']} -> {args.out}")
        elif args.command == "tracking":
            from .run import measured_bound

            print(json.dumps(measured_bound(MODELS[args.model]()), indent=1))
        else:
            from .sweep import sweep

            for name, n in (("--robots-ground", args.robots_ground), ("--robots-air", args.robots_air)):
                if n < 1:
                    raise PhysicsError(name, f"must be >= 1, got {n}")
            sweep(args.out, robots={"diffdrive": args.robots_ground, "quadrotor": args.robots_air})
    except PhysicsError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0
