#!/usr/bin/env bash
# Issue 12's measurement (docs/decentralised.md): the 30-robot swap as 30 processes over Zenoh
# for latency 0 / 50 / 200 ms x loss 0 / 10 / 30 % with clock offsets up to 20 ms, the same nine
# runs in virtual time, the synchronous simulator on the same swap, and the negative control
# (a robot that lies about its command). About 10 minutes; writes target/fleet/*/outcome.json
# and prints one markdown table. FLEET_TRANSPORTS="zenoh virtual" by default; "ros" adds the
# same runs over ROS 1 (scripts/ros-fleet.py, about 20 minutes more), with FLEET_PYTHON a
# Python that imports intervade (default .venv/bin/python, from scripts/test-python.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -p intervade-node --bins
fleet=target/release/intervade-fleet
out=target/fleet
transports=${FLEET_TRANSPORTS:-zenoh virtual}
mkdir -p "$out"
"$fleet" --synchronous --out "$out/synchronous" >/dev/null
for transport in $transports; do
    if [ "$transport" = ros ]; then
        python=${FLEET_PYTHON:-.venv/bin/python}
        for latency in 0 0.05 0.2; do
            for loss in 0 0.1 0.3; do
                "$python" scripts/ros-fleet.py --latency "$latency" --loss "$loss" --clock-offset 0.02 \
                    --out "$out/ros-$latency-$loss" >/dev/null
            done
        done
        "$python" scripts/ros-fleet.py --liar 0 --clock-offset 0 --time-limit 60 \
            --out "$out/ros-liar" >/dev/null
        continue
    fi
    flag=()
    [ "$transport" = virtual ] && flag=(--virtual)
    for latency in 0 0.05 0.2; do
        for loss in 0 0.1 0.3; do
            "$fleet" "${flag[@]}" --latency "$latency" --loss "$loss" --clock-offset 0.02 \
                --out "$out/$transport-$latency-$loss" >/dev/null
        done
    done
    "$fleet" "${flag[@]}" --liar 0 --time-limit 60 --out "$out/$transport-liar" >/dev/null
done
python3 - "$out" <<'PY'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
sync = json.loads((out / "synchronous" / "outcome.json").read_text())["metrics"]
print("| transport | latency (ms) | loss | clock offset (ms) | collisions | violations | at fault | not at fault | reached | makespan (s) | fallbacks | msgs/robot/s | bytes/msg | twists lost, latest (ms) |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
print(f"| synchronous simulator | 0 | 0 | 0 | {sync['collisions']} | {sync['guarantee_violations']} | {sync['at_fault_contacts']} | {sync['not_at_fault_contacts']} | {sync['reached']}/30 | {sync['makespan_s']:.2f} | {sync['empty_free_set_steps']} | - | - | - |")
for d in sorted(p for p in out.iterdir() if (p / "outcome.json").exists() and p.name != "synchronous"):
    r = json.loads((d / "outcome.json").read_text())
    o, run = r["outcome"], r["run"]
    f = run["faults"]
    liar = " (robot 0 lies)" if run["liar"] is not None else ""
    span = f"{o['makespan']:.2f}" if o["makespan"] is not None else "-"
    # Outcomes from before the verdicts have no at-fault counts ("-").
    # Over ROS the world applies the twists: the premise of the robots' actuation bound.
    twists = f"{r['twists_lost']}, {1000 * r['latest_twist_s']:.0f}" if "twists_lost" in r else "-"
    print(f"| {r['transport']}{liar} | {1000 * f['latency']:.0f} | {100 * f['loss']:.0f}% | {1000 * run['clock_offset']:.0f} | "
          f"{o['collisions']} | {o['violations']} | {o.get('at_fault_contacts', '-')} | {o.get('not_at_fault_contacts', '-')} | {o['reached']}/{o['robots']} | {span} | {o['fallbacks']} | "
          f"{o['messages_per_robot_second']:.2f} | {o['bytes_per_message']:.0f} | {twists} |")
PY
