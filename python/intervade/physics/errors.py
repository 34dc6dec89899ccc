"""Errors of the physics world: the field at fault and the reason (as `intervade.node`'s)."""

from __future__ import annotations

from intervade import IntervadeError


class PhysicsError(IntervadeError):
    """Bad input to the physics world: `field` (`scenario.robots`, `wind.force`, ...) and
    `reason`; its text is "field: reason"."""

    def __init__(self, field: str, reason: object) -> None:
        super().__init__(f"{field}: {reason}")
        self.field = field
        self.reason = str(reason)
