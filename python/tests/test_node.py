"""The robot node from Python (`intervade.node`, twin of crates/intervade-node): the
asynchronous protocol in virtual time (twin of tests/virtual_fleet.rs: 30 robots swap on a
sphere, each deciding on its own clock at its own phase, over links with latency, jitter,
loss and clock offsets; a late or lost message never breaks a proof, a lying robot does),
the node's parts, and a real Zenoh fleet of Rust and Python node processes.

The virtual fleet runs the Rust test's three cases with 30 robots (~10 s each here, most of
it JSON and `Message.from_dict`); its draws are the Rust crate's bit for bit, so its numbers
are the Rust test's (e.g. seed 2: makespan 36.382 s, 8645 decisions, 127 fallbacks)."""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import List, Tuple

import pytest

import intervade as iv
from intervade.node import (
    Faults,
    Faulty,
    FleetRun,
    Inbox,
    MemoryBus,
    MemoryLink,
    NodeError,
    NodeLog,
    NodeSettings,
    RobotNode,
    Swap,
    account,
    check_settings,
    decode,
    encode,
    robots_key,
    run_synchronous,
    run_virtual,
)

ROOT = Path(__file__).resolve().parents[2]


# --- the virtual fleet (twin: crates/intervade-node/tests/virtual_fleet.rs) ---------------


@pytest.mark.parametrize("latency, loss, offset, seed", [(0.0, 0.0, 0.0, 1), (0.05, 0.1, 0.02, 2), (0.2, 0.3, 0.02, 3)])
def test_late_lost_and_offset_messages_never_break_a_proof(latency: float, loss: float, offset: float, seed: int) -> None:
    run = FleetRun(faults=Faults(latency=latency, jitter=latency / 4.0, loss=loss), clock_offset=offset, seed=seed)
    out, logs = run_virtual(Swap(), run)
    print(f"latency {latency} loss {loss} offset {offset} seed {seed}: {out}")
    assert (out.violations, out.collisions, out.reached) == (0, 0, 30), out
    assert (out.at_fault_contacts, out.not_at_fault_contacts) == (0, 0), out
    # The faults were injected: as many messages lost as asked for, to within a few percent.
    assert abs(out.loss_seen - loss) < 0.02, out
    # The decisions took the neighbours' messages as the asynchronous protocol says.
    models = {m for l in logs for d in l.decisions for _, m in d.against}
    assert models and models <= {"committed", "stale"}, models


def test_a_robot_that_lies_about_its_command_is_caught_by_the_accounting() -> None:
    # Robot 0 says it stays parked at its start but flies straight to its antipode: through
    # the crowd, where the others' proofs took it at its word.
    out, _ = run_virtual(Swap(), FleetRun(liar=0, time_limit=40.0))
    print(f"liar: {out}")
    assert out.collisions > 0, out
    assert out.violations > 0, out
    # Two verdicts an episode: the liar at fault; those it drove into were at rest or moved
    # under proofs it broke.
    assert (out.at_fault_contacts, out.not_at_fault_contacts) == (out.collisions, out.collisions), out


def test_the_synchronous_simulator_runs_the_same_swap() -> None:
    m = run_synchronous(Swap(), 0.01, 2000)
    print(f"synchronous: reached {m.reached} makespan {m.makespan_s} collisions {m.collisions}")
    assert (m.collisions, m.guarantee_violations, m.reached) == (0, 0, 30)


# --- the node's parts -------------------------------------------------------------------


def announce(id: int, stamp: float) -> iv.Message:
    return Swap(robots=4).robot(id).announce(iv.Measured.exact(stamp, (float(id), 0.0, 0.0)))


def node_zero_and_a_link(robots: int) -> Tuple[RobotNode, MemoryLink]:
    """Robot 0 of a swap of `robots` on a memory bus without faults, and another link on it
    (standing for the others)."""
    bus = MemoryBus()
    swap = Swap(robots=robots)
    settings, _ = FleetRun().node(swap, 0)
    return RobotNode(swap.robot(0), robots, swap.start(0), 0.0, Faulty(bus.join(), Faults(), 1), settings), bus.join()


def test_the_execution_error_goes_through_the_wire_and_its_absence_reads_as_zero() -> None:
    """The twin of crates/intervade-node/tests/codec.rs."""
    bound = {"delay": 0.05, "speed": 0.2, "heading": 0.1, "position": 0.03, "position_rate": 0.1}
    robot = iv.Robot(3, 0.5, iv.Limits.holonomic(2.0, 0.125), goal=(5.0, 0.0, 0.0),
                     config=iv.SwarmConfig(interval={"execution": bound}))
    m = robot.announce(iv.Measured.exact(2.0, (0.0, 0.0, 0.0)))
    assert decode(encode(m)) == m and decode(encode(m)).execution == bound
    exact = announce(3, 2.0)
    assert b"execution" not in encode(exact)
    assert decode(encode(exact)).execution == dict.fromkeys(bound, 0.0)
    with pytest.raises(NodeError, match="execution.delay"):
        decode(json.dumps({**m.to_dict(), "execution": {**bound, "delay": -1.0}}).encode())


def test_the_inbox_keeps_the_newest_stamp_whatever_the_order_of_arrival() -> None:
    inbox = Inbox()
    for m in [announce(2, 1.0), announce(1, 0.5), announce(2, 0.75), announce(1, 0.25)]:
        inbox.hear(m)
    assert [(m.id, m.state.time) for m in inbox.messages()] == [(1, 0.5), (2, 1.0)]


def test_a_message_goes_through_the_wire_unchanged_and_garbage_is_counted() -> None:
    m = announce(3, 2.0)
    assert decode(encode(m)) == m
    # The payload is the serde form, compact (what the Rust codec sends).
    assert json.loads(encode(m)) == m.to_dict() and b" " not in encode(m)
    with pytest.raises(NodeError, match="^payload: message: .*priority"):
        decode(json.dumps({k: v for k, v in m.to_dict().items() if k != "priority"}).encode())
    with pytest.raises(NodeError, match="^payload: message: "):
        decode(encode(m) + b" {}")
    with pytest.raises(NodeError, match="radius"):
        decode(encode(m).replace(b'"radius":0.4', b'"radius":-0.4'))
    # A node counts what does not decode and goes on.
    node, other = node_zero_and_a_link(2)
    other.send(b"not json")
    other.send(encode(announce(1, 0.0)))
    node.hear(0.0)
    assert (node.link.traffic.undecodable, len(node.inbox), node.is_ready()) == (1, 1, True)


def test_a_node_stays_at_rest_until_it_has_heard_from_everyone() -> None:
    node, other = node_zero_and_a_link(3)
    other.send(encode(announce(1, 0.0)))
    assert node.decide(0.125) is None and node.body.path[-1].velocity == (0.0, 0.0, 0.0)
    other.send(encode(announce(2, 0.1)))
    record = node.decide(0.25)
    assert record is not None and record.proved_free and node.body.path[-1].velocity != (0.0, 0.0, 0.0)


def test_a_decision_that_expired_while_it_was_made_is_neither_applied_nor_sent() -> None:
    # The ROS robot's deadline (ros/intervade_ros/scripts/robot_node): a command that could not
    # reach the body within its actuation bound is dropped, and the next try goes through.
    node, other = node_zero_and_a_link(2)
    other.send(encode(announce(1, 0.0)))
    asked = []
    assert node.decide(0.125, expired=lambda: not asked.append(True)) is None and asked == [True]
    assert len(node.body.path) == 1 and other.receive(0.125) == [] and node.log().decisions == []
    record = node.decide(0.13, expired=lambda: False)
    assert record is not None and record.time == 0.13 and len(node.body.path) == 2
    assert [decode(p).command for p in other.receive(0.13)] == [iv.Command(*record.command)]


def test_faults_delay_reorder_and_lose_messages() -> None:
    bus = MemoryBus()
    link = Faulty(bus.join(), Faults(latency=0.1, jitter=0.05, loss=0.5), 7)
    sender = bus.join()
    for k in range(200):
        sender.send(str(k).encode())
    assert link.receive(0.0) == [] and 0.1 <= link.next_delivery() <= 0.15
    got = link.receive(0.1) + link.receive(0.151)
    assert 60 < len(got) < 140 and len(got) == link.traffic.received == 200 - link.traffic.dropped
    assert sorted(got, key=int) != got, "jitter reorders"


def test_bad_settings_name_the_field() -> None:
    with pytest.raises(NodeError, match=r"^faults\.loss: must be at most 1"):
        Faults(loss=1.5).validate()
    with pytest.raises(NodeError, match=r"^faults\.latency: must be finite"):
        Faults(latency=-1.0).validate()
    ok = NodeSettings(clock_offset=0.02, own_offset=0.0, position_noise=0.01, tolerance=0.4, lie=False, seed=1)
    with pytest.raises(NodeError, match=r"^node\.own_offset: must be within ±clock_offset/2"):
        check_settings(dataclasses.replace(ok, own_offset=0.011), 0.125)
    with pytest.raises(NodeError, match=r"^node\.clock_offset: must be below the step dt"):
        check_settings(dataclasses.replace(ok, clock_offset=0.2), 0.125)
    with pytest.raises(NodeError, match=r"^robot: id 4 is not below robots = 4"):
        Swap(robots=4).robot(4)


@pytest.mark.parametrize(
    "flags, error",
    [
        (["--swap", '{"robots": 3, "radius_m": 1}'], "--swap.radius_m: unknown field"),
        (["--swap", '{"robots": 2.5}'], "--swap.robots: expected an integer >= 0"),
        (["--run", '{"faults": {"loss": "high"}}'], "--run.faults.loss: expected a finite number"),
        (["--run", "{"], "--run: Expecting property name"),
    ],
)
def test_the_program_names_the_bad_flag(flags: List[str], error: str, tmp_path: Path) -> None:
    args = dict(zip(["--swap", "--run"], ["{}", "{}"]))
    args.update(dict(zip(flags[::2], flags[1::2])))
    base = ["--fleet", "f", "--id", "0", "--connect", "tcp/127.0.0.1:9", "--epoch", "0", "--out", str(tmp_path)]
    p = subprocess.run(
        [sys.executable, "-m", "intervade.node", *base, *[x for kv in args.items() for x in kv]],
        capture_output=True, text=True, cwd=tmp_path, timeout=60,
    )
    assert p.returncode == 1 and f"intervade-node: {error}" in p.stderr, p.stderr


# --- a real Zenoh fleet of Rust and Python node processes ---------------------------------


@pytest.fixture(scope="module")
def rust_node() -> Path:
    """The Rust `intervade-node` binary: the one `cargo test --workspace --release` built
    (scripts/test.sh runs it first), else built here. A build of this package alone
    unifies the workspace's features differently and would compile Zenoh again."""
    binary = ROOT / "target" / "release" / "intervade-node"
    if not binary.exists():
        cargo = shutil.which("cargo")
        assert cargo, "cargo is needed to build the Rust intervade-node (the fleet's other half)"
        subprocess.run([cargo, "build", "--release", "-q", "-p", "intervade-node", "--bin", "intervade-node"], cwd=ROOT,
                       check=True)
    return binary


def shape(x: object, at: str = "") -> set:
    """Every (path, JSON type) in a JSON value: `decisions[].against[].id int`, ..."""
    if isinstance(x, dict):
        return set().union(*(shape(v, f"{at}.{k}") for k, v in x.items()))
    if isinstance(x, list):
        return set().union(*(shape(v, f"{at}[]") for v in x))
    return {(at, type(x).__name__)}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_rust_and_python_nodes_share_a_zenoh_fleet(rust_node: Path, tmp_path: Path) -> None:
    zenoh = pytest.importorskip("zenoh", reason="eclipse-zenoh is not installed (pip install 'intervade[node]')")
    from intervade.node import open_session

    swap = Swap(robots=6, sphere_radius=3.0)
    run = FleetRun(faults=Faults(latency=0.02, jitter=0.005, loss=0.05), clock_offset=0.02, time_limit=40.0, seed=7)
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    router = open_session("router", [], [endpoint])
    fleet = f"mixed{os.getpid()}"
    watch = router.declare_subscriber(robots_key(fleet, "*"))
    epoch = time.time() + 3.0
    common = ["--fleet", fleet, "--connect", endpoint, "--epoch", repr(epoch), "--out", str(tmp_path)]
    common += ["--swap", json.dumps(dataclasses.asdict(swap)), "--run", json.dumps(dataclasses.asdict(run))]
    python = [sys.executable, "-m", "intervade.node"]
    commands = [[str(rust_node), "--id", str(i), *common] for i in range(4)]
    commands += [[*python, "--id", str(i), *common] for i in (4, 5)]
    children = [
        subprocess.Popen(c, cwd=tmp_path, stdout=open(tmp_path / f"robot-{k}.log", "w"), stderr=subprocess.STDOUT)
        for k, c in enumerate(commands)
    ]
    try:
        goals = [tuple(-x for x in swap.start(i)) for i in range(swap.robots)]
        home = [False] * swap.robots
        heard = [0] * swap.robots
        while True:
            t = time.time() - epoch
            while (sample := watch.try_recv()) is not None:
                m = decode(sample.payload.to_bytes())
                heard[m.id] += 1
                if m.command is not None:
                    # Home once the whole measured box is within the node's tolerance of
                    # the goal: then its true position is too, and it logged its arrival.
                    far = [max(abs(x.lo - g), abs(x.hi - g)) for x, g in zip(m.state.position, goals[m.id])]
                    home[m.id] = sum(d * d for d in far) ** 0.5 <= swap.radius
            if all(home) or t > run.time_limit or any(c.poll() is not None for c in children):
                stop_at = t
                break
            time.sleep(0.02)
        for _ in range(3):
            router.put(f"intervade/{fleet}/stop", "stop")
            time.sleep(0.05)
        codes = [c.wait(timeout=20) for c in children]
    finally:
        for c in children:
            if c.poll() is None:
                c.kill()
                c.wait()
        router.close()
    logs_text = {k: (tmp_path / f"robot-{k}.log").read_text() for k in range(swap.robots)}
    assert codes == [0] * swap.robots, logs_text
    texts = [json.loads((tmp_path / f"robot-{i}.json").read_text()) for i in range(swap.robots)]
    # A Python node's log has the Rust NodeLog's keys and JSON types at every level.
    assert shape(texts[4]) == shape(texts[0]), shape(texts[4]) ^ shape(texts[0])
    logs = [NodeLog.from_dict(t) for t in texts]
    out = account(logs, 0.0, stop_at, swap.horizon)
    print(f"mixed fleet (4 Rust + 2 Python nodes over Zenoh), {stop_at:.1f} s: {out}; router heard {heard}")
    assert out.violations == 0, out
    assert out.reached == swap.robots, out
    assert all(h > 0 for h in heard), heard
    rust, python = set(range(4)), {4, 5}
    tested = {log.id: {k for d in log.decisions for k, _ in d.against} for log in logs}
    for log in logs:
        # Both languages draw the same settings from the run's seed.
        assert log.settings == run.node(swap, log.id)[0]
        assert log.decisions, log.id
        assert log.traffic.undecodable == 0 and log.traffic.received > 0, log.traffic
    # Robots of each language were in the other's proofs (which pairs meet depends on timing).
    assert set().union(*(tested[i] for i in rust)) & python, tested
    assert set().union(*(tested[i] for i in python)) & rust, tested
