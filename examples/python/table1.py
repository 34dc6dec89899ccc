"""The seed report's Table 1 with the geometric inclusion test (Python twin of
`crates/intervade/tests/table1.rs` and `intervade table1`).

    python examples/python/table1.py [--plot table1.png]

Reads the vectors from crates/intervade/tests/data/table1.json: sectors [range] x [yaw in
degrees], elevation 0, primary at the origin. Prints each case's expected and computed
result ("1" no overlap, "[0,1]" partial, "0" complete); exits 1 on a mismatch.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import intervade as iv

ROOT = Path(__file__).resolve().parents[2]
TABLE1 = ROOT / "crates" / "intervade" / "tests" / "data" / "table1.json"


def sector(origin, spec) -> iv.Sector:
    """The sector at `origin` of a {"range": [lo, hi], "yaw_deg": [lo, hi]} object."""
    yaw = [math.radians(d) for d in spec["yaw_deg"]]
    return iv.Sector(origin, spec["range"], yaw, 0.0)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", metavar="PNG", help="draw the three cases (needs matplotlib)")
    args = parser.parse_args()
    table = json.loads(TABLE1.read_text())
    cases = []
    print(f"{'case':<5}{'secondary at':<16}{'report':<8}{'computed':<8}")
    ok = True
    for i, case in enumerate(table["cases"], start=1):
        primary = sector((0.0, 0.0, 0.0), case["primary"])
        secondary = sector(case["secondary_origin"], case["secondary"])
        got = iv.test_sector_sector(primary, secondary)
        ok &= str(got) == case["result"]
        print(f"{i:<5}{str(tuple(case['secondary_origin'])):<16}{case['result']:<8}{str(got):<8}")
        cases.append((primary, secondary, got))
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from intervade import plot

        fig, axes = plt.subplots(1, len(cases), figsize=(4 * len(cases), 4))
        for ax, (i, (p, s, got)) in zip(axes, enumerate(cases, start=1)):
            plot.sectors([p, s], ax, labels=["primary", "secondary"], title=f"case {i}: {got}")
        fig.tight_layout()
        fig.savefig(args.plot, dpi=100)
        print(f"wrote {args.plot}")
    print("all cases match the report" if ok else "MISMATCH with the report")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
