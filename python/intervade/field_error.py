"""An error of the pure-Python layers (`intervade.node`, `intervade.physics`) that names the
field at fault and the reason, as the core's errors do: its text is "field: reason"."""

from __future__ import annotations

from intervade._native import IntervadeError


class FieldError(IntervadeError):
    """`field` (`node.clock_offset`, `scenario.robots`, ...) and `reason`."""

    def __init__(self, field: str, reason: object) -> None:
        super().__init__(f"{field}: {reason}")
        self.field = field
        self.reason = str(reason)
