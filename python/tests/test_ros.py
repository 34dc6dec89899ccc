"""intervade on ROS 1 (ros/intervade_ros, docs/ros.md): the frames (intervade's command as a
REP 103 body-frame twist, the world node's exact rigid motion), then a real fleet: the test
starts a roscore on a free loopback port, launches fleet.launch (the world node and 6 robot
nodes, rosbag recording every topic), lets the world stop it when everyone is home, stops
the roscore, and checks the run in continuous time from the world's true paths and the
robots' decisions (0 violations, 0 collisions, 6/6 home), the premise of the robots'
position slack (every twist reached the world within the actuation bound after its
decision) and, from the bag, every message flowing (neighbours' messages from every robot,
twists, odometry, free-set markers with points)."""

from __future__ import annotations

import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import Dict

import pytest

import intervade as iv
from intervade.node import NodeLog, Segment, Swap, account

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "ros" / "intervade_ros"
sys.path.insert(0, str(PACKAGE / "src"))
from intervade_ros.frames import body_velocity, facing, matrix, rotate, screw  # noqa: E402

# --- frames (no ROS needed) ----------------------------------------------------------------


def ros_rpy(q) -> tuple:
    """ROS's (roll, pitch, yaw) of a quaternion (x, y, z, w) (tf's euler_from_quaternion, sxyz)."""
    x, y, z, w = q
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


@pytest.mark.parametrize("yaw, pitch", [(0.0, 0.3), (2.0, -0.7), (-2.5, 1.2), (0.4, 0.0)])
def test_a_body_facing_a_command_has_the_opposite_ros_pitch(yaw: float, pitch: float) -> None:
    q = facing(yaw, pitch)
    # Its x axis is the command's direction: pitch > 0 climbs in intervade ...
    x_axis = rotate(matrix(q), (1.0, 0.0, 0.0))
    assert x_axis == pytest.approx(iv.Command(1.0, yaw, pitch).velocity(), abs=1e-12)
    # ... and is a negative pitch in ROS (about y, positive nose down).
    assert ros_rpy(q) == pytest.approx((0.0, -pitch, yaw), abs=1e-12)


def test_the_twist_of_a_command_is_its_velocity_in_the_body_frame() -> None:
    # A body facing +x, the command straight up: body-frame z (up); facing +y, the command
    # along +x: body-frame −y (to its right).
    assert body_velocity(iv.Command(2.0, 0.0, math.pi / 2).velocity(), facing(0.0, 0.0)) == pytest.approx((0, 0, 2), abs=1e-12)
    assert body_velocity((1.0, 0.0, 0.0), facing(math.pi / 2, 0.0)) == pytest.approx((0, -1, 0), abs=1e-12)
    q = facing(0.7, -0.4)
    v = iv.Command(1.3, -2.0, 0.5).velocity()
    assert rotate(matrix(q), body_velocity(v, q)) == pytest.approx(v, abs=1e-12)


def test_the_world_moves_a_body_exactly_along_its_twist() -> None:
    r = matrix(facing(0.3, 0.2))
    v, w, tau = (1.0, 0.2, -0.1), (0.3, -0.5, 0.8), 1.7
    # Against many small steps of the same body-frame twist (error O(step²)).
    p, q, n = (0.0, 0.0, 0.0), r, 20000
    for _ in range(n):
        _, q2 = screw(q, v, w, tau / n / 2)  # orientation at mid-step
        step, _ = screw(q2, v, (0.0, 0.0, 0.0), tau / n)
        p = tuple(a + b for a, b in zip(p, step))
        _, q = screw(q, v, w, tau / n)
    exact, r_end = screw(r, v, w, tau)
    assert exact == pytest.approx(p, abs=1e-7)
    assert sum(r_end, []) == pytest.approx(sum(q, []), abs=1e-9)
    # Without rotation: the straight line, exactly.
    assert screw(r, v, (0.0, 0.0, 0.0), 2.0)[0] == tuple(2.0 * x for x in rotate(r, v))


# --- a fleet on a real roscore ---------------------------------------------------------------

ROS_PYTHON = Path("/usr/lib/python3/dist-packages")


def ros_missing() -> str:
    if shutil.which("roscore") is None or shutil.which("roslaunch") is None:
        return "roscore/roslaunch not found"
    if not (ROS_PYTHON / "rospy").is_dir() or not (ROS_PYTHON / "nav_msgs").is_dir():
        return f"rospy or the message packages are not in {ROS_PYTHON}"
    return ""


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


BAG_SUMMARY = """
import collections, json, sys, rosbag
counts, senders, free_sets = collections.Counter(), collections.Counter(), 0
with rosbag.Bag(sys.argv[1]) as bag:
    for topic, msg, _ in bag.read_messages():
        counts[topic] += 1
        if topic == "/intervade/messages":
            senders[json.loads(msg.data)["id"]] += 1
        elif topic.endswith("/free_set"):
            free_sets += any(m.type == m.POINTS and m.points for m in msg.markers)
print(json.dumps({"counts": counts, "senders": senders, "free_sets_with_points": free_sets}))
"""


@pytest.mark.skipif(bool(ros_missing()), reason=f"ROS 1 is not installed ({ros_missing()}): bash scripts/install-ros.sh")
def test_a_ros_fleet_swaps_without_a_violation(tmp_path: Path) -> None:
    robots, actuation_delay = 6, 0.05
    swap = Swap(robots=robots, sphere_radius=2.0)
    run = {"clock_offset": 0.02}
    out, bag = tmp_path / "out", tmp_path / "fleet.bag"
    out.mkdir()
    port = free_port()
    env = dict(
        os.environ,
        ROS_MASTER_URI=f"http://127.0.0.1:{port}",
        ROS_IP="127.0.0.1",
        ROS_HOME=str(tmp_path / "ros"),
        ROS_PACKAGE_PATH=f"{ROOT / 'ros'}:/usr/share",
        # The nodes run on this interpreter (intervade installed) with Debian's rospy.
        PYTHONPATH=os.pathsep.join(p for p in [os.environ.get("PYTHONPATH", ""), str(ROS_PYTHON)] if p),
    )
    roscore = subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                               start_new_session=True)
    # As scripts/ros-fleet.py: as root, the fleet at real-time priority (the world above the
    # robots), so that other work on a shared machine does not break the actuation bound.
    realtime, world_prefix = (["chrt", "--rr", "1"], ["world_prefix:=chrt --rr 2"]) if os.geteuid() == 0 else ([], [])
    started = time.time()
    try:
        launch = subprocess.run(
            [*realtime, "roslaunch", "--wait", "--sigint-timeout=60", str(PACKAGE / "launch" / "fleet.launch"), f"robots:={robots}",
             f"swap:={json.dumps({'robots': robots, 'sphere_radius': swap.sphere_radius})}", f"run:={json.dumps(run)}",
             f"out:={out}", f"bag:={bag}", f"python:={sys.executable}", "time_limit:=60",
             f"actuation_delay:={actuation_delay}", *world_prefix],
            env=env, capture_output=True, text=True, timeout=180,
        )
    finally:
        os.killpg(roscore.pid, signal.SIGINT)
        roscore.wait(timeout=30)
    print(f"roscore and the fleet: {time.time() - started:.1f} s")
    assert launch.returncode == 0, launch.stdout[-3000:] + launch.stderr[-3000:]
    assert "Traceback" not in launch.stdout + launch.stderr, launch.stdout[-3000:] + launch.stderr[-3000:]
    world = json.loads((out / "world.json").read_text())
    assert world["all_home"], world["end"]
    logs, delays = [], []
    for i in range(robots):
        log = NodeLog.from_dict(json.loads((out / f"robot-{i}.json").read_text()))
        truth = [Segment.from_dict(s) for s in world["robots"][i]["path"]]
        assert world["robots"][i]["turning"] == 0
        # Every twist reached the world within the actuation bound of its decision: the
        # premise of the position slack the robots measured with.
        taken = [s.time for s in truth[1:]]
        decided = [d.time for d in log.decisions if d.time < world["end"] - actuation_delay]
        assert len(decided) <= len(taken) and decided, (len(decided), len(taken))
        delays += [b - a for a, b in zip(decided, taken)]
        assert 0.0 <= min(delays) and max(delays) <= actuation_delay, (i, min(delays), max(delays))
        log.path = truth
        logs.append(log)
    outcome = account(logs, 0.0, world["end"], swap.horizon)
    print(f"ROS fleet of {robots}: {outcome}; twists taken {min(delays) * 1e3:.2f} to {max(delays) * 1e3:.2f} ms after their decisions")
    assert (outcome.violations, outcome.collisions, outcome.reached) == (0, 0, robots), outcome
    summary = json.loads(subprocess.run([sys.executable, "-c", BAG_SUMMARY, str(bag)], env=env, capture_output=True,
                                        text=True, check=True).stdout)
    counts: Dict[str, int] = summary["counts"]
    print(f"bag: {counts}; senders {summary['senders']}; free sets with points {summary['free_sets_with_points']}")
    assert sorted(summary["senders"]) == [str(i) for i in range(robots)]
    for i in range(robots):
        assert counts[f"/robot_{i}/cmd_vel"] >= len(logs[i].decisions) * 0.9
        assert counts[f"/robot_{i}/odom"] > 100 and counts[f"/robot_{i}/free_set"] > 10
    # Every decision's free set was drawn (the paving always computes one).
    assert summary["free_sets_with_points"] == sum(counts[f"/robot_{i}/free_set"] for i in range(robots))
