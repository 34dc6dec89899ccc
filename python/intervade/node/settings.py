"""Plain settings read from JSON with the serde rules of the Rust node crate: a missing key
takes its default (where the Rust type has `#[serde(default)]`), an unknown key or a value of
the wrong type is an error naming the field."""

from __future__ import annotations

import dataclasses
import math
import typing
from typing import Any, Dict, Mapping, Type, TypeVar

from .errors import NodeError

T = TypeVar("T")


def from_mapping(cls: Type[T], d: Any, where: str, *, defaults: bool) -> T:
    """`cls` (a dataclass) from the mapping `d` at `where`; `defaults`: missing keys take the
    field's default (otherwise every field is required)."""
    if not isinstance(d, Mapping):
        raise NodeError(where, f"expected an object, got {type(d).__name__}")
    hints = typing.get_type_hints(cls)
    names = [f.name for f in dataclasses.fields(cls)]  # type: ignore[arg-type]
    for key in d:
        if key not in names:
            raise NodeError(f"{where}.{key}", f"unknown field; expected one of {', '.join(names)}")
    values: Dict[str, Any] = {}
    for name in names:
        if name in d:
            values[name] = convert(hints[name], d[name], f"{where}.{name}")
        elif not defaults:
            raise NodeError(f"{where}.{name}", "missing field")
    return cls(**values)


def convert(kind: Any, x: Any, where: str) -> Any:
    """`x` checked as `kind`: float, int (>= 0, as the Rust fields are unsigned), bool,
    Optional of one of them, or a dataclass (a nested table with defaults)."""
    if typing.get_origin(kind) is typing.Union:
        inner = [k for k in typing.get_args(kind) if k is not type(None)][0]
        return None if x is None else convert(inner, x, where)
    if dataclasses.is_dataclass(kind):
        return from_mapping(kind, x, where, defaults=True)  # type: ignore[arg-type]
    if kind is bool:
        if not isinstance(x, bool):
            raise NodeError(where, f"expected true or false, got {x!r}")
        return x
    if kind is int:
        if isinstance(x, bool) or not isinstance(x, int) or x < 0:
            raise NodeError(where, f"expected an integer >= 0, got {x!r}")
        return x
    if kind is float:
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
            raise NodeError(where, f"expected a finite number, got {x!r}")
        return float(x)
    raise NodeError(where, f"unsupported type {kind!r}")  # pragma: no cover - a bug here

