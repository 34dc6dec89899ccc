"""Errors of a node, a transport or a fleet: the field (or part) at fault and the reason
(`crates/intervade-node/src/error.rs`)."""

from __future__ import annotations

from intervade import IntervadeError


class NodeError(IntervadeError):
    """What went wrong, and where: `field` (`node.clock_offset`, `zenoh.open`, ...) and
    `reason`; its text is "field: reason"."""

    def __init__(self, field: str, reason: object) -> None:
        super().__init__(f"{field}: {reason}")
        self.field = field
        self.reason = str(reason)
