"""The Zenoh transport (`crates/intervade-node/src/zenoh_link.rs`, the same key expressions,
so that Python and Rust nodes share a fleet): every node publishes its messages on
`intervade/<fleet>/robots/<id>` and subscribes to `intervade/<fleet>/robots/*`. Peers
connect to the endpoints given (a router's, or another peer's) and find the rest by gossip;
multicast scouting is off, so that nothing leaves the endpoints named. Needs the
`eclipse-zenoh` package (`pip install "intervade[node]"`)."""

from __future__ import annotations

import json
from typing import Any, List, Sequence

from .errors import NodeError


def robots_key(fleet: str, id: str) -> str:
    """The key expression of robot `id`'s messages in `fleet` (`*` for every robot)."""
    return f"intervade/{fleet}/robots/{id}"


def open_session(mode: str, connect: Sequence[str], listen: Sequence[str]) -> Any:
    """A `zenoh.Session` in `mode` (`peer`, `client` or `router`) that connects to `connect`
    and listens on `listen` (Zenoh endpoints such as `tcp/127.0.0.1:7447`), multicast
    scouting off."""
    import zenoh

    config = zenoh.Config()
    for key, value in [
        ("mode", json.dumps(mode)),
        ("connect/endpoints", json.dumps(list(connect))),
        ("listen/endpoints", json.dumps(list(listen))),
        ("scouting/multicast/enabled", "false"),
    ]:
        try:
            config.insert_json5(key, value)
        except Exception as e:  # zenoh.ZError
            raise NodeError(f"zenoh.{key}", e) from e
    try:
        return zenoh.open(config)
    except Exception as e:
        raise NodeError("zenoh.open", e) from e


class ZenohLink:
    """Robot `id`'s link in `fleet` over `session` (a publisher and a subscriber)."""

    def __init__(self, session: Any, fleet: str, id: int) -> None:
        self.session = session
        try:
            self._publisher = session.declare_publisher(robots_key(fleet, str(id)))
            self._subscriber = session.declare_subscriber(robots_key(fleet, "*"))
        except Exception as e:
            raise NodeError("zenoh.declare", e) from e

    def send(self, payload: bytes) -> None:
        try:
            self._publisher.put(payload)
        except Exception as e:
            raise NodeError("zenoh.put", e) from e

    def receive(self, now: float) -> List[bytes]:
        out: List[bytes] = []
        while True:
            sample = self._subscriber.try_recv()
            if sample is None:
                return out
            out.append(sample.payload.to_bytes())
