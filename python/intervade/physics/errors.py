"""Errors of the physics world: the field at fault and the reason (as `intervade.node`'s)."""

from __future__ import annotations

from intervade.field_error import FieldError


class PhysicsError(FieldError):
    """Bad input to the physics world: `field` (`scenario.robots`, `wind.force`, ...) and
    `reason`; its text is "field: reason"."""
