#!/usr/bin/env python3
"""One markdown table per scenario from the JSON rows of scripts/passive.sh.

Usage: passive-table.py OUT_DIR SCENARIO...  (reads OUT_DIR/SCENARIO/{stop,default}*-seed*.json,
each a list of `intervade compare --json` rows). A row of a table is a method under a mode
(`stop`: `--continuation stop`; `hold`, from the `default` files: the scenarios' former
settings, hold over 0.5 s with fallback max_clearance), over the seeds found:
counts summed, the reached fraction and the makespan averaged. A field missing from any of
its runs (`at_fault_contacts` and `not_at_fault_contacts` come with newer metrics) is "—".
"""

import json
import re
import sys
from pathlib import Path

# (heading, field, how the seeds combine: "sum", "percent" (a mean fraction) or "mean")
COLUMNS = [
    ("collisions", "collisions", "sum"),
    ("guarantee violations", "guarantee_violations", "sum"),
    ("at-fault contacts", "at_fault_contacts", "sum"),
    ("not-at-fault contacts", "not_at_fault_contacts", "sum"),
    ("reached (mean)", "reached_fraction", "percent"),
    ("makespan s (mean)", "makespan_s", "mean"),
    ("empty free set steps", "empty_free_set_steps", "sum"),
    # Decisions that dropped an interacting mover at the neighbour cap: no proof against it.
    ("capped decisions", "neighbour_cap_hits", "sum"),
]
MODES = ["stop", "default"]
# How a mode's files are shown.
SHOWN = {"stop": "stop", "default": "hold"}
# The methods whose decisions the continuation changes.
INTERVAL_METHODS = {"bisect", "paving", "seed"}


def runs(directory):
    """{(method, mode): [row of each seed]}, in the order methods first appear, and the seeds."""
    rows, seeds = {}, set()
    for mode in MODES:
        for path in sorted(directory.glob(f"{mode}*-seed*.json")):
            seeds.add(re.sub(r"^.*-seed", "", path.stem))
            try:
                parsed = json.loads(path.read_text())
            except json.JSONDecodeError as e:
                sys.exit(f"passive-table.py: {path}: not JSON ({e}): is a run still writing it?")
            for row in parsed:
                rows.setdefault((row["method"], mode), []).append(row)
    return rows, sorted(seeds, key=lambda s: (len(s), s))


def cell(values, how):
    if any(v is None for v in values):
        return "—"
    if how == "sum":
        return str(sum(values))
    mean = sum(values) / len(values)
    return f"{100 * mean:.1f}%" if how == "percent" else f"{mean:.1f}"


def table(name, directory):
    rows, seeds = runs(directory)
    if not rows:
        return f"## {name}\n\nno runs in {directory}\n"
    first = next(iter(rows.values()))[0]
    lines = [
        f"## {name}",
        "",
        f"{first.get('agents', '?')} agents, seeds {', '.join(seeds)} (counts summed over the seeds, the"
        " reached fraction and makespan averaged; ORCA and the potential field prove nothing, so the"
        " continuation does not change them: their mode is \"—\").",
        "",
        "| method | mode | " + " | ".join(h for h, _, _ in COLUMNS) + " |",
        "| --- | --- | " + " | ".join("---:" for _ in COLUMNS) + " |",
    ]
    for (method, mode), per_seed in rows.items():
        cells = [cell([r.get(field) for r in per_seed], how) for _, field, how in COLUMNS]
        shown = SHOWN[mode] if method in INTERVAL_METHODS else "—"
        lines.append(f"| {method} | {shown} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    out = Path(argv[1])
    print("# Passive safety against hold\n")
    print("\n".join(table(name, out / name) for name in argv[2:]), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
