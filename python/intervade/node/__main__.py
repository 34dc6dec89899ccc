"""`python -m intervade.node`: one robot of a fleet as a process over Zenoh, as the Rust
`intervade-node` binary (same flags, same keys, same log). It connects, waits for the
fleet's start, then hears, decides on its own clock once per step, sends, moves its body,
until the fleet says stop (on `intervade/<fleet>/stop`) or its time limit; then writes its
log as JSON to OUT/robot-<id>.json."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any, List, Optional

from .errors import NodeError
from .faults import Faulty
from .node import RobotNode
from .settings import from_mapping
from .swap import Swap
from .virtual_fleet import FleetRun
from .zenoh_link import ZenohLink, open_session


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m intervade.node", description="One intervade robot as a process over Zenoh")
    p.add_argument("--fleet", required=True, help="the fleet's name (its Zenoh keys: intervade/<fleet>/...)")
    p.add_argument("--id", required=True, type=int, help="this robot's id (0-based)")
    p.add_argument("--connect", required=True, action="append", help="Zenoh endpoint to connect to, e.g. tcp/127.0.0.1:7447 (repeatable)")
    p.add_argument("--mode", default="peer", choices=["peer", "client"], help="Zenoh mode")
    p.add_argument("--swap", required=True, help="the swap (JSON of intervade_node::Swap)")
    p.add_argument("--run", required=True, help="faults, clock offsets and seed (JSON of intervade_node::FleetRun)")
    p.add_argument("--epoch", required=True, type=float, help="the fleet's start: true time 0 (Unix seconds)")
    p.add_argument("--out", required=True, type=Path, help="where to write robot-<id>.json")
    return p


def parse(cls: Any, flag: str, text: str) -> Any:
    try:
        d = json.loads(text)
    except ValueError as e:
        raise NodeError(flag, e) from e
    return from_mapping(cls, d, flag, defaults=True)


def sleep_until(epoch: float, t: float, cap: float) -> None:
    """Sleeps until true time `t` (seconds since `epoch`), or for at most `cap` seconds."""
    wait = min(max(t - (time.time() - epoch), 0.0), cap)
    if wait > 0.0:
        time.sleep(wait)


def run(args: argparse.Namespace) -> None:
    swap: Swap = parse(Swap, "--swap", args.swap)
    fleet_run: FleetRun = parse(FleetRun, "--run", args.run)
    robot = swap.robot(args.id)
    settings, phase = fleet_run.node(swap, args.id)
    # A peer listens on a port of its own on the loopback, where the others it learns of by
    # gossip connect to it directly.
    listen = ["tcp/127.0.0.1:0"] if args.mode == "peer" else []
    session = open_session(args.mode, args.connect, listen)
    try:
        stop = session.declare_subscriber(f"intervade/{args.fleet}/stop")
        link = Faulty(ZenohLink(session, args.fleet, args.id), fleet_run.faults, fleet_run.link_seed(args.id))
        node = RobotNode(robot, swap.robots, swap.start(args.id), 0.0, link, settings)
        epoch = args.epoch
        sleep_until(epoch, 0.0, float("inf"))
        node.announce(0.0)
        # Its clock's ticks: phase + k·dt; true time = clock − own offset.
        tick = swap.dt + phase
        late = 0
        while True:
            t = time.time() - epoch
            if stop.try_recv() is not None or t > fleet_run.time_limit:
                break
            node.hear(t)
            if node.clock(t) >= tick:
                node.decide(t)
                tick += swap.dt
                while tick <= node.clock(t):
                    tick += swap.dt
                    late += 1
            delivery = node.next_delivery()
            upcoming = tick - settings.own_offset
            sleep_until(epoch, upcoming if delivery is None else min(upcoming, delivery), 0.002)
        log = node.log()
        log.late_ticks = late
        path = args.out / f"robot-{args.id}.json"
        try:
            path.write_text(json.dumps(log.to_dict()))
        except OSError as e:
            raise NodeError(str(path), e) from e
    finally:
        session.close()


def main(argv: Optional[List[str]] = None) -> int:
    try:
        run(parser().parse_args(argv))
    except NodeError as e:
        print(f"intervade-node: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
