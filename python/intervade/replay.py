"""Reads the replay file of an intervade run (`replay.jsonl.gz`, format in docs/replay.md)
with the standard library alone: this module imports nothing from intervade, so a copy of it
reads replays where intervade is not installed.

    from intervade import replay     # or `import replay`, a copy of this file
    r = replay.load("out/replay.jsonl.gz")
    first = r.at(step=1, column=r.column(0))   # agent 0 after the first step

The per-step values are flat `array.array`s, one row per step line: `r.position` holds step
1's movers (x, y, z each, in the header's order), then step 2's, and so on; with numpy,
`numpy.asarray(r.position).reshape(r.steps, len(r.agents), 3)`. A file this reader cannot
read faithfully (not gzip, truncated, not a replay, another version, a malformed line) raises
`ReplayError`, naming the file, the line and why.
"""

from __future__ import annotations

import gzip
import json
import math
import os
import zlib
from array import array
from dataclasses import dataclass
from typing import Any, Dict, List, NoReturn, Optional, Tuple, Union

#: What a replay file's header names as its format.
FORMAT = "intervade-replay"
#: The version of the format this reader reads.
VERSION = 1

_Vec3 = Tuple[float, float, float]


class ReplayError(ValueError):
    """A file that is not a replay this reader reads: the message names the file, the line
    (1 is the header) and why."""


@dataclass(frozen=True)
class Mover:
    """A mover as it starts: `kind` is "cooperative", "random", "walker",
    "constant_velocity" or "waypoints"; `goal` is None but for cooperative robots."""

    id: int
    kind: str
    radius: float
    goal: Optional[_Vec3]
    start: _Vec3
    yaw: float
    pitch: float


@dataclass(frozen=True)
class Obstacle:
    """A static obstacle: a "sphere" (`center`, `radius`) or an "aabb" (`min`, `max`)."""

    id: int
    shape: str
    center: Optional[_Vec3] = None
    radius: float = 0.0
    min: Optional[_Vec3] = None
    max: Optional[_Vec3] = None


@dataclass(frozen=True)
class Event:
    """What happened during `step`: "contact" (a pair, `new` on an episode's first step,
    with the controlled agents `at_fault` (moving) and `not_at_fault` (at rest) of a new
    one), "violation" (a pair in contact that a proof covered) or "fallback" (the agents
    whose free set was empty). `agents` are ids, obstacles' included."""

    step: int
    kind: str
    agents: Tuple[int, ...]
    new: Optional[bool] = None
    at_fault: Tuple[int, ...] = ()
    not_at_fault: Tuple[int, ...] = ()


@dataclass(frozen=True)
class MoverStep:
    """One mover on one step line: its state after the step and what decided it."""

    position: _Vec3
    velocity: _Vec3
    #: Speed, yaw, pitch held during the step: also the heading after it.
    command: _Vec3
    #: 1 proved free, 0 not, -1 not decided by an interval method.
    proved: int
    #: 1 the fallback chose, 0 not, -1 not decided by the method.
    fallback: int
    #: Id of the closest neighbour (mover or obstacle), -1 if none.
    closest: int
    #: Least distance to it during the step over the sum of radii (NaN if none).
    closest_ratio: float


@dataclass(frozen=True)
class Replay:
    """A replay file read whole: the header's fields, then one row per step line."""

    path: str
    version: int
    scenario: str
    method: str
    interval_method: bool
    dt: float
    seed: int
    rounding: Dict[str, float]
    agents: Tuple[Mover, ...]
    obstacles: Tuple[Obstacle, ...]
    steps: int
    #: (steps,): the time at the end of each step (s).
    time: array
    #: (steps, movers, 3), flat: m, m/s, and (m/s, rad, rad).
    position: array
    velocity: array
    command: array
    #: (steps, movers), flat.
    proved: array
    fallback: array
    closest: array
    closest_ratio: array
    events: Tuple[Event, ...]

    def column(self, id: int) -> int:
        """The column of mover `id` in every per-step array."""
        for k, a in enumerate(self.agents):
            if a.id == id:
                return k
        raise KeyError(f"no mover with id {id} (obstacles have no column)")

    def at(self, step: int, column: int) -> MoverStep:
        """Mover `column`'s values on the line of `step` (1-based, as the file's "step")."""
        n = len(self.agents)
        if not 1 <= step <= self.steps or not 0 <= column < n:
            raise IndexError(f"step {step}, column {column}: the replay has steps 1..{self.steps}, columns 0..{n - 1}")
        i = (step - 1) * n + column

        def triple(a: array) -> _Vec3:
            return (a[3 * i], a[3 * i + 1], a[3 * i + 2])

        return MoverStep(
            position=triple(self.position),
            velocity=triple(self.velocity),
            command=triple(self.command),
            proved=self.proved[i],
            fallback=self.fallback[i],
            closest=self.closest[i],
            closest_ratio=self.closest_ratio[i],
        )


class _Line:
    """Checks on one parsed line; each failure names the file, the line and the field."""

    def __init__(self, path: str, number: int, value: Any) -> None:
        self.path, self.lineno = path, number
        if not isinstance(value, dict):
            self.fail("", f"expected a JSON object, got {type(value).__name__}")
        self.value: Dict[str, Any] = value

    def fail(self, field: str, reason: str) -> NoReturn:
        where = f"{field}: " if field else ""
        raise ReplayError(f"{self.path}: line {self.lineno}: {where}{reason}")

    def get(self, field: str, kinds: Tuple[type, ...], obj: Optional[Dict[str, Any]] = None, name: str = "") -> Any:
        obj = self.value if obj is None else obj
        label = name or field
        if field not in obj:
            self.fail(label, "missing")
        v = obj[field]
        # bool is an int to Python: refused where a number is meant.
        if not isinstance(v, kinds) or (isinstance(v, bool) and bool not in kinds):
            wanted = " or ".join(k.__name__ for k in kinds)
            self.fail(label, f"expected {wanted}, got {json.dumps(v)[:40]}")
        return v

    def number(self, field: str, obj: Optional[Dict[str, Any]] = None, name: str = "") -> float:
        return float(self.get(field, (int, float), obj, name))

    def vec3(self, field: str, obj: Dict[str, Any], name: str, optional: bool = False) -> Optional[_Vec3]:
        v = obj.get(field)
        if v is None and optional and field in obj:
            return None
        v = self.get(field, (list,), obj, name)
        if len(v) != 3 or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v):
            self.fail(name, f"expected 3 numbers, got {json.dumps(v)[:60]}")
        return (float(v[0]), float(v[1]), float(v[2]))

    def column(
        self,
        field: str,
        into: array,
        length: int,
        lowest: Optional[int] = None,
        highest: Optional[int] = None,
        nulls: bool = False,
    ) -> None:
        """Appends the per-mover array `field` to `into` (its typecode checks the items);
        `nulls` become NaN."""
        v = self.get(field, (list,))
        if len(v) != length:
            self.fail(field, f"expected {length} values (the header's movers), got {len(v)}")
        if nulls:
            v = [math.nan if x is None else x for x in v]
        try:
            into.fromlist(v)  # the array is unchanged if an item is refused
        except (TypeError, OverflowError):
            self.fail(field, "expected numbers only" if into.typecode == "d" else "expected integers only")
        if v and ((lowest is not None and min(v) < lowest) or (highest is not None and max(v) > highest)):
            self.fail(field, f"values must lie in {lowest}..{'' if highest is None else highest}")


def _header(line: _Line) -> Dict[str, Any]:
    fmt = line.value.get("format")
    if fmt != FORMAT:
        line.fail("format", f"expected {FORMAT!r}, got {json.dumps(fmt)}: not an intervade replay")
    version = line.get("version", (int,))
    if version != VERSION:
        line.fail("version", f"this reader reads version {VERSION}, the file is version {version}")
    dt = line.number("dt")
    if not dt > 0:
        line.fail("dt", f"must be positive, got {dt}")
    agents: List[Mover] = []
    for k, a in enumerate(line.get("agents", (list,))):
        name = f"agents[{k}]"
        if not isinstance(a, dict):
            line.fail(name, "expected an object")
        agents.append(
            Mover(
                id=line.get("id", (int,), a, f"{name}.id"),
                kind=line.get("kind", (str,), a, f"{name}.kind"),
                radius=line.number("radius", a, f"{name}.radius"),
                goal=line.vec3("goal", a, f"{name}.goal", optional=True),
                start=line.vec3("start", a, f"{name}.start"),  # type: ignore[arg-type]
                yaw=line.number("yaw", a, f"{name}.yaw"),
                pitch=line.number("pitch", a, f"{name}.pitch"),
            )
        )
    obstacles: List[Obstacle] = []
    for k, o in enumerate(line.get("obstacles", (list,))):
        name = f"obstacles[{k}]"
        if not isinstance(o, dict):
            line.fail(name, "expected an object")
        shape, oid = line.get("shape", (str,), o, f"{name}.shape"), line.get("id", (int,), o, f"{name}.id")
        if shape == "sphere":
            center, radius = line.vec3("center", o, f"{name}.center"), line.number("radius", o, f"{name}.radius")
            obstacles.append(Obstacle(id=oid, shape=shape, center=center, radius=radius))
        elif shape == "aabb":
            lo, hi = line.vec3("min", o, f"{name}.min"), line.vec3("max", o, f"{name}.max")
            obstacles.append(Obstacle(id=oid, shape=shape, min=lo, max=hi))
        else:
            line.fail(f"{name}.shape", f'expected "sphere" or "aabb", got {json.dumps(shape)}')
    rounding = line.get("rounding", (dict,))
    return {
        "version": version,
        "scenario": line.get("scenario", (str,)),
        "method": line.get("method", (str,)),
        "interval_method": line.get("interval_method", (bool,)),
        "dt": dt,
        "seed": line.get("seed", (int,)),
        "rounding": {str(k): float(v) for k, v in rounding.items()},
        "agents": tuple(agents),
        "obstacles": tuple(obstacles),
    }


_EVENT_KINDS = ("contact", "violation", "fallback")


def _events(line: _Line, step: int, out: List[Event]) -> None:
    for k, e in enumerate(line.get("events", (list,))):
        name = f"events[{k}]"
        if not isinstance(e, dict):
            line.fail(name, "expected an object")
        kind = line.get("kind", (str,), e, f"{name}.kind")
        if kind not in _EVENT_KINDS:
            line.fail(f"{name}.kind", f"expected one of {', '.join(_EVENT_KINDS)}, got {json.dumps(kind)}")

        def ids(field: str) -> Tuple[int, ...]:
            v = line.get(field, (list,), e, f"{name}.{field}")
            if not all(isinstance(i, int) and not isinstance(i, bool) for i in v):
                line.fail(f"{name}.{field}", "expected integer ids")
            return tuple(v)

        if kind == "contact":
            new = line.get("new", (bool,), e, f"{name}.new")
            out.append(Event(step, kind, ids("agents"), new, ids("at_fault"), ids("not_at_fault")))
        else:
            out.append(Event(step, kind, ids("agents")))


def load(path: Union[str, "os.PathLike[str]"]) -> Replay:
    """Reads a replay file whole. Raises `ReplayError` (the file, the line, why) for a file
    that is not a complete replay of this version, `OSError` if it cannot be opened."""
    where = os.fspath(path)
    header: Optional[Dict[str, Any]] = None
    n, steps, number = 0, 0, 0
    time = array("d")
    position, velocity, command = array("d"), array("d"), array("d")
    proved, fallback, closest, closest_ratio = array("b"), array("b"), array("q"), array("d")
    events: List[Event] = []
    with gzip.open(where, "rt", encoding="utf-8") as f:
        lines = iter(f)
        while True:
            try:
                text = next(lines)
            except StopIteration:
                break
            except EOFError:
                raise ReplayError(f"{where}: line {number + 1}: the file ends inside its gzip stream (truncated)") from None
            except (gzip.BadGzipFile, zlib.error) as e:
                raise ReplayError(f"{where}: line {number + 1}: not a valid gzip stream ({e})") from None
            except UnicodeDecodeError as e:
                raise ReplayError(f"{where}: line {number + 1}: not UTF-8 text ({e.reason})") from None
            number += 1
            try:
                value = json.loads(text)
            except json.JSONDecodeError as e:
                raise ReplayError(f"{where}: line {number}: not JSON ({e.msg} at column {e.colno})") from None
            line = _Line(where, number, value)
            if header is None:
                header = _header(line)
                n = len(header["agents"])
                continue
            step = line.get("step", (int,))
            if step != steps + 1:
                line.fail("step", f"expected {steps + 1} (steps follow one another from 1), got {step}")
            time.append(line.number("t"))
            for field, into in (("position", position), ("velocity", velocity), ("command", command)):
                line.column(field, into, 3 * n)
            line.column("proved", proved, n, -1, 1)
            line.column("fallback", fallback, n, -1, 1)
            line.column("closest", closest, n, -1)
            line.column("closest_ratio", closest_ratio, n, nulls=True)
            _events(line, step, events)
            steps = step
    if header is None:
        raise ReplayError(f"{where}: line 1: the file is empty: no header")
    return Replay(
        path=where,
        steps=steps,
        time=time,
        position=position,
        velocity=velocity,
        command=command,
        proved=proved,
        fallback=fallback,
        closest=closest,
        closest_ratio=closest_ratio,
        events=tuple(events),
        **header,
    )
