"""Errors of a node, a transport or a fleet: the field (or part) at fault and the reason
(`crates/intervade-node/src/error.rs`)."""

from __future__ import annotations

from intervade.field_error import FieldError


class NodeError(FieldError):
    """What went wrong, and where: `field` (`node.clock_offset`, `zenoh.open`, ...) and
    `reason`; its text is "field: reason"."""
