"""A swap of intervade_ros robots on a real roscore (docs/ros.md, docs/decentralised.md): starts
a roscore on a free loopback port, launches ros/intervade_ros/launch/fleet.launch with the
given robots and faults, stops the roscore, and prints the run's outcome (the accounting of
intervade.node, from the world's true paths and the robots' decisions) as JSON.

    python scripts/ros-fleet.py --robots 30 --latency 0.05 --loss 0.1 --clock-offset 0.02

Run it with a Python that imports intervade (Python 3.11, as Debian 12's rospy); ROS 1 from
`bash scripts/install-ros.sh`."""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from intervade.node import NodeLog, Segment, Swap, account

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "ros" / "intervade_ros"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--robots", type=int, default=30)
    p.add_argument("--sphere-radius", type=float, default=Swap().sphere_radius)
    p.add_argument("--latency", type=float, default=0.0)
    p.add_argument("--loss", type=float, default=0.0)
    p.add_argument("--clock-offset", type=float, default=0.02)
    p.add_argument("--actuation-delay", type=float, default=0.05)
    p.add_argument("--liar", type=int, default=None, help="this robot lies about its command (the negative control)")
    p.add_argument("--time-limit", type=float, default=150.0)
    p.add_argument("--no-realtime", dest="realtime", action="store_false",
                   help="do not run the fleet at real-time priority (root only; on by default for root)")
    p.add_argument("--out", type=Path, default=None)
    a = p.parse_args()
    # Absolute: the nodes run in their own working directory.
    out = (a.out or Path(tempfile.mkdtemp(prefix="intervade-ros-fleet-"))).resolve()
    out.mkdir(parents=True, exist_ok=True)
    swap = Swap(robots=a.robots, sphere_radius=a.sphere_radius)
    faults = {"latency": a.latency, "jitter": a.latency / 4, "loss": a.loss}
    run = {"clock_offset": a.clock_offset, "faults": faults, "time_limit": a.time_limit, "liar": a.liar}
    # Each real robot has its own processor; 30 on 2 shared cores do not. Round-robin real-time
    # priority (the world above the robots) keeps other work on the machine from starving
    # them, so that the actuation bound holds (the world reports when each twist arrived).
    rt = a.realtime and os.geteuid() == 0
    # --sigint-timeout: 30 robots closing 30 connections each take longer to stop than the
    # default 15 s, after which roslaunch kills a node before it has written its log.
    realtime, world_prefix = (["chrt", "--rr", "1"], ["world_prefix:=chrt --rr 2"]) if rt else ([], [])
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_IP="127.0.0.1", ROS_HOME=str(out / "ros"),
               ROS_PACKAGE_PATH=f"{ROOT / 'ros'}:/usr/share",
               PYTHONPATH=os.pathsep.join(x for x in [os.environ.get("PYTHONPATH", ""), "/usr/lib/python3/dist-packages"] if x))
    roscore = subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                               stderr=subprocess.STDOUT, start_new_session=True)
    try:
        launch = subprocess.run(
            [*realtime, "roslaunch", "--wait", "--sigint-timeout=60", str(PACKAGE / "launch" / "fleet.launch"), f"robots:={a.robots}",
             f"swap:={json.dumps({'robots': a.robots, 'sphere_radius': a.sphere_radius})}", f"run:={json.dumps(run)}", f"out:={out}",
             f"python:={sys.executable}", f"time_limit:={a.time_limit}", f"actuation_delay:={a.actuation_delay}",
             "markers:=false", *world_prefix],
            env=env, capture_output=True, text=True, timeout=a.time_limit + 120)
    finally:
        os.killpg(roscore.pid, signal.SIGINT)
        roscore.wait(timeout=30)
    if launch.returncode != 0:
        sys.exit(f"ros-fleet: roslaunch failed:\n{launch.stdout[-2000:]}{launch.stderr[-2000:]}")
    world = json.loads((out / "world.json").read_text())
    logs, late, lost = [], 0.0, 0
    for i in range(a.robots):
        log = NodeLog.from_dict(json.loads((out / f"robot-{i}.json").read_text()))
        truth = [Segment.from_dict(s) for s in world["robots"][i]["path"]]
        decided = [d.time for d in log.decisions if d.time < world["end"] - a.actuation_delay]
        taken = [s.time for s in truth[1:]]
        # A twist that never reached the world breaks the premise (and the pairing below).
        lost += max(0, len(decided) - len(taken))
        late = max([late] + [b - d for d, b in zip(decided, taken)])
        log.path = truth
        logs.append(log)
    outcome = account(logs, 0.0, world["end"], swap.horizon)
    report = {"transport": "ros1", "robots": a.robots, "run": run, "realtime": rt, "outcome": dataclasses.asdict(outcome),
              "latest_twist_s": late, "twists_lost": lost, "actuation_bound_s": a.actuation_delay, "all_home": world["all_home"]}
    (out / "outcome.json").write_text(json.dumps(report, indent=2))
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
