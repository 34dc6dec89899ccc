"""Native part of intervade: guaranteed collision avoidance for groups of 3D robots by
interval analysis. Import from `intervade`, not from here.

Type stubs of the Rust module `intervade._native` (crates/intervade-py). Names, signatures
and types are written by hand; docstrings are copied from the module by
python/tools/sync_stub.py. python/tests/test_stubs.py fails on any difference.
"""

from os import PathLike
from typing import (
    Any,
    Callable,
    ClassVar,
    Dict,
    Iterable,
    Iterator,
    List,
    Literal,
    Optional,
    Sequence,
    Tuple,
    Union,
    overload,
)

import numpy as np
import numpy.typing as npt

__version__: str

_Vec3 = Union[Sequence[float], npt.NDArray[Any]]
_IntervalLike = Union["Interval", float, Tuple[float, float], Sequence[float], npt.NDArray[Any]]
_BoxLike = Sequence[_IntervalLike]
_Tuple3 = Tuple[float, float, float]
_ArrayLike2 = Union[npt.ArrayLike, Sequence[Sequence[float]]]

class IntervadeError(ValueError):
    """An invalid value: a ValueError whose `field` (dotted path, e.g. "limits.speed_max") and `reason` (e.g. "must be non-negative") attributes say what was rejected and why; `file` is set (else None) for scenario files."""

    field: str
    reason: str
    file: Optional[str]

class IntervadeWarning(UserWarning):
    """Something suspect but not invalid, e.g. agents of a scenario that start in contact: a UserWarning issued on load (`Scenario.warnings` lists them too)."""

class Interval:
    """A closed interval [lo, hi] of finite floats, lo <= hi. `Interval(x)` is the point [x, x].

    Wherever the API takes an interval it also accepts a number (a point) or a pair (lo, hi).
    Unpacks as `lo, hi = interval`.
    """

    def __init__(self, lo: float, hi: Optional[float] = None) -> None: ...
    @property
    def lo(self) -> float:
        """Lower bound."""
    @property
    def hi(self) -> float:
        """Upper bound."""
    @property
    def width(self) -> float:
        """Width hi - lo (rounded up; exactly 0 for a point)."""
    @property
    def mid(self) -> float:
        """Midpoint (always inside the interval)."""
    def contains(self, x: float) -> bool:
        """Whether `x` lies in [lo, hi]."""
    def __iter__(self) -> Iterator[float]: ...
    def __eq__(self, other: object) -> bool: ...

class Inclusion:
    """The three-valued result of an inclusion test (the report's notation as `str()`):
    `FREE` is "1" (no command of the box can collide: a proof), `COLLIDING` is "0" (complete
    overlap / every command collides), `UNDECIDED` is "[0,1]" (partial, or not decided).
    """

    FREE: ClassVar["Inclusion"]
    UNDECIDED: ClassVar["Inclusion"]
    COLLIDING: ClassVar["Inclusion"]
    @staticmethod
    def parse(text: str) -> "Inclusion":
        """The value written in the report's notation: "1", "[0,1]" or "0"."""
    @property
    def is_free(self) -> bool:
        """Whether this is the proof "1"."""
    def and_(self, other: "Inclusion") -> "Inclusion":
        """Conjunction over several secondaries: FREE only if both are, COLLIDING if either is."""
    def __str__(self) -> str: ...
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...
    def __int__(self) -> int: ...

class Limits:
    """Kinematic limits of a 3D unicycle: speed range (m/s), acceleration (m/s²), yaw and pitch
    rates (rad/s), greatest |pitch| (rad). pitch_rate_max = 0 keeps the elevation fixed (the
    report's case); a rate with rate·dt >= pi makes the yaw range a full turn (holonomic).
    """

    def __init__(
        self,
        speed_min: float,
        speed_max: float,
        accel_max: float,
        yaw_rate_max: float,
        pitch_rate_max: float = 0.0,
        pitch_max: float = 0.0,
    ) -> None: ...
    @staticmethod
    def holonomic(speed_max: float, dt: float) -> "Limits":
        """Limits of a holonomic robot (like ORCA's) in the unicycle model: any speed in
        [0, speed_max] and any heading one step `dt` away.
        """
    @property
    def speed_min(self) -> float:
        """Least speed (m/s)."""
    @property
    def speed_max(self) -> float:
        """Greatest speed (m/s)."""
    @property
    def accel_max(self) -> float:
        """Greatest speed change per second (m/s²)."""
    @property
    def yaw_rate_max(self) -> float:
        """Greatest yaw rate (rad/s)."""
    @property
    def pitch_rate_max(self) -> float:
        """Greatest pitch rate (rad/s)."""
    @property
    def pitch_max(self) -> float:
        """Greatest |pitch| (rad)."""
    def __eq__(self, other: object) -> bool: ...

class AgentState:
    """The state of an agent: position (m), speed (m/s, >= 0), yaw and pitch (rad)."""

    def __init__(self, position: _Vec3, speed: float = 0.0, yaw: float = 0.0, pitch: float = 0.0) -> None: ...
    @property
    def position(self) -> _Tuple3:
        """Position (x, y, z) in metres."""
    @property
    def speed(self) -> float:
        """Speed (m/s)."""
    @property
    def yaw(self) -> float:
        """Yaw (rad) from +x toward +y."""
    @property
    def pitch(self) -> float:
        """Pitch (rad) from the xy-plane toward +z."""
    def __eq__(self, other: object) -> bool: ...

class Agent:
    """The agent that decides (the primary): its state, limits and body radius (m)."""

    def __init__(self, state: AgentState, limits: Limits, radius: float) -> None: ...
    @property
    def state(self) -> AgentState:
        """Current state."""
    @property
    def limits(self) -> Limits:
        """Kinematic limits."""
    @property
    def radius(self) -> float:
        """Body radius (m)."""
    def admissible(self, dt: float) -> "CommandBox":
        """The admissible command box U over one step `dt` (s)."""
    def __eq__(self, other: object) -> bool: ...

class Command:
    """A command (speed m/s, yaw rad, pitch rad) held over a step. Unpacks as
    `speed, yaw, pitch = command`.
    """

    def __init__(self, speed: float, yaw: float, pitch: float = 0.0) -> None: ...
    @staticmethod
    def toward(start: _Vec3, goal: _Vec3, speed_max: float, dt: float) -> "Command":
        """The command that reaches `goal` from `start` in a straight line at up to `speed_max`,
        arriving (not overshooting) within a step `dt`.
        """
    @staticmethod
    def from_velocity(velocity: _Vec3) -> "Command":
        """The command whose velocity is `velocity` (yaw 0 for a vertical or null velocity)."""
    @property
    def speed(self) -> float:
        """Speed (m/s)."""
    @property
    def yaw(self) -> float:
        """Yaw (rad)."""
    @property
    def pitch(self) -> float:
        """Pitch (rad)."""
    def velocity(self) -> _Tuple3:
        """Velocity speed · d(yaw, pitch) as (vx, vy, vz)."""
    def __iter__(self) -> Iterator[float]: ...
    def __eq__(self, other: object) -> bool: ...

class CommandBox:
    """A box of commands [speed] x [yaw] x [pitch]: the admissible box U and its sub-boxes. Yaw
    is unwrapped (span at most 2 pi); pitch within [-pi/2, pi/2]; speed >= 0.
    """

    def __init__(self, speed: _IntervalLike, yaw: _IntervalLike, pitch: Optional[_IntervalLike] = None) -> None: ...
    @staticmethod
    def admissible(state: AgentState, limits: Limits, dt: float) -> "CommandBox":
        """The admissible box U of an agent in `state` with `limits` over one step `dt`."""
    @staticmethod
    def point(command: Command) -> "CommandBox":
        """The degenerate box of one command."""
    @property
    def speed(self) -> Interval:
        """Speeds (m/s)."""
    @property
    def yaw(self) -> Interval:
        """Yaws (rad)."""
    @property
    def pitch(self) -> Interval:
        """Pitches (rad)."""
    def contains(self, command: Command) -> bool:
        """Whether `command` lies in the box (yaw compared modulo 2 pi)."""
    def clamp(self, command: Command) -> Command:
        """The command of the box closest to `command`, dimension by dimension."""
    def center(self) -> Command:
        """The command at the box's centre."""
    def __eq__(self, other: object) -> bool: ...

class Sector:
    """A spherical sector { origin + r·d(yaw, pitch) : r in [range], yaw in [yaw], pitch in
    [pitch] }: the seed report's interval in space (end positions of a command box).
    """

    def __init__(
        self, origin: _Vec3, range: _IntervalLike, yaw: _IntervalLike, pitch: Optional[_IntervalLike] = None
    ) -> None: ...
    @staticmethod
    def of_commands(origin: _Vec3, box: CommandBox, dt: float) -> "Sector":
        """End positions after `dt` of the commands of `box` from `origin` (range = speed·dt)."""
    @property
    def origin(self) -> _Tuple3:
        """Apex (x, y, z)."""
    @property
    def range(self) -> Interval:
        """Ranges (m)."""
    @property
    def yaw(self) -> Interval:
        """Yaws (rad)."""
    @property
    def pitch(self) -> Interval:
        """Pitches (rad)."""
    def __eq__(self, other: object) -> bool: ...

class SensedState:
    """What is known of another agent's state: every quantity may be an interval (bounded
    sensing error). `position` is 3 intervals or numbers; speed, yaw and pitch are intervals
    or numbers.
    """

    def __init__(
        self, position: _BoxLike, speed: _IntervalLike, yaw: _IntervalLike, pitch: Optional[_IntervalLike] = None
    ) -> None: ...
    @staticmethod
    def exact(state: AgentState) -> "SensedState":
        """The state known exactly (degenerate intervals)."""
    @property
    def position(self) -> Tuple[Interval, Interval, Interval]:
        """Position box (x, y, z intervals)."""
    @property
    def speed(self) -> Interval:
        """Speed interval."""
    @property
    def yaw(self) -> Interval:
        """Yaw interval."""
    @property
    def pitch(self) -> Interval:
        """Pitch interval."""
    def __eq__(self, other: object) -> bool: ...

class Secondary:
    """Another agent or obstacle the primary must avoid. Build one with a static method:
    `sphere`, `aabb`, `constant_velocity`, `waypoints`, `random`, `cooperative`.
    """

    @staticmethod
    def sphere(center: _Vec3, radius: float) -> "Secondary":
        """A static sphere: centre (x, y, z) and radius (m)."""
    @staticmethod
    def aabb(min: _Vec3, max: _Vec3) -> "Secondary":
        """A static axis-aligned box between corners `min` and `max`."""
    @staticmethod
    def constant_velocity(
        position: Union[_Vec3, _BoxLike], velocity: Union[_Vec3, _BoxLike], radius: float
    ) -> "Secondary":
        """A mover with constant velocity. `position` and `velocity` are each 3 numbers or 3
        intervals (sensing bounds): q(t) in [q0] + t·[v].
        """
    @staticmethod
    def waypoints(points: Iterable[Tuple[float, _Vec3]], radius: float, tolerance: float = 0.0) -> "Secondary":
        """A mover along timed waypoints `[(t, (x, y, z)), ...]` (t in s from now, strictly
        increasing), each position known within `tolerance` (m, per axis). It stays put
        before the first and after the last.
        """
    @staticmethod
    def random(state: Union[AgentState, SensedState], limits: Limits, dt: float, radius: float) -> "Secondary":
        """A random mover: anything its `limits` allow from `state` (an AgentState, or a
        SensedState with intervals), changing command every `dt` (s).
        """
    @staticmethod
    def cooperative(
        state: Union[AgentState, SensedState],
        limits: Limits,
        dt: float,
        radius: float,
        shared: Optional[Command] = None,
        *,
        brakes_after: bool = False,
        execution: Optional[Dict[str, float]] = None,
    ) -> "Secondary":
        """A cooperative neighbour: a random mover that may have shared the command it chose
        for this step (`shared`); it is then predictable over the first step, and random
        after it, or with `brakes_after=True` braking after it (heading held, speed down by
        accel_max·dt a step to speed_min: the protocol's contingency when every agent decides
        with `continuation="brake"`; no effect without `shared`). `execution`: its declared
        execution error, a dict like `Config`'s (None: exact).
        """
    @property
    def kind(self) -> str:
        """The type: "sphere", "aabb", "constant_velocity", "waypoints", "random" or
        "cooperative".
        """
    @property
    def radius(self) -> float:
        """Radius (m), added to the primary's."""
    @property
    def brakes_after(self) -> Optional[bool]:
        """A cooperative neighbour's `brakes_after`; None for every other type."""
    def bounds(self, horizon: float) -> Tuple[Interval, Interval, Interval]:
        """A box (3 intervals) holding every position over [0, horizon]: the secondary's
        space-time bound (radius not included).
        """

class Config:
    """Settings of a decision (keyword-only): method "seed" | "bisect" | "paving" with its
    parameters (`steps` per dimension for seed and bisect; `eps` and `max_boxes` for paving),
    `strategy` ("goal_directed", "fastest", "least_change", "most_clearance"), `fallback`
    ("max_clearance", "brake") when nothing is proved free, step `dt` (s), look-ahead
    `horizon` >= dt (s; None: dt), `continuation` over [dt, horizon] ("hold" the command,
    "brake": heading held, speed down by accel_max·dt a step to speed_min, or "stop": braking
    to rest, each test ending once at rest, passive safety: needs speed_min 0, fallback
    "brake" and `horizon >= stop_horizon(limits)`), `margin` (m)
    added to the radii, `time_slices` per inclusion test, candidate `grid` per dimension,
    `refine` (bisect: test a candidate inside collision boxes on its own against those
    secondaries; False: the free set is U minus the boxes, fewer tests), `execution` (the
    declared execution error, a dict of `delay`, `speed`, `heading`, `position`,
    `position_rate`, each absent key 0; None: exact execution).
    """

    def __init__(
        self,
        *,
        method: str = "bisect",
        steps: Tuple[int, int, int] = (8, 8, 8),
        eps: float = 0.05,
        max_boxes: int = 256,
        strategy: str = "goal_directed",
        fallback: str = "max_clearance",
        dt: float = 0.125,
        horizon: Optional[float] = None,
        continuation: str = "hold",
        margin: float = 0.0,
        time_slices: int = 16,
        grid: int = 5,
        refine: bool = True,
        execution: Optional[Dict[str, float]] = None,
    ) -> None: ...
    @property
    def method(self) -> str:
        """"seed", "bisect" or "paving"."""
    @property
    def steps(self) -> Tuple[int, int, int]:
        """Bisections per dimension (speed, yaw, pitch) for seed and bisect."""
    @property
    def eps(self) -> float:
        """Smallest paving box width relative to U's."""
    @property
    def max_boxes(self) -> int:
        """Most boxes a paving tests."""
    @property
    def strategy(self) -> str:
        """Choice among proved-free commands."""
    @property
    def fallback(self) -> str:
        """Choice when nothing is proved free."""
    @property
    def dt(self) -> float:
        """Step (s)."""
    @property
    def horizon(self) -> float:
        """Look-ahead (s)."""
    @property
    def continuation(self) -> str:
        """What the primary does over [dt, horizon]: "hold", "brake" or "stop"."""
    @property
    def margin(self) -> float:
        """Extra distance added to the sum of radii (m)."""
    @property
    def time_slices(self) -> int:
        """Time slices per inclusion test."""
    @property
    def grid(self) -> int:
        """Candidates per dimension of the grid over U (seed, bisect)."""
    @property
    def refine(self) -> bool:
        """Bisect: whether candidates inside collision boxes are tested on their own."""
    @property
    def execution(self) -> Dict[str, float]:
        """The declared execution error, as a dict."""
    def stop_horizon(self, limits: Limits) -> float:
        """The longest stop (s) of an agent with `limits` under this step and execution error:
        `execution.delay + dt + (speed_max + execution.speed)/accel_max`, rounded up (the
        least horizon of `continuation="stop"`).
        """
    def check_stop(self, limits: Limits) -> None:
        """Raises ValueError naming the field unless an agent with `limits` can decide under
        `continuation="stop"` with these settings (speed_min 0, accel_max > 0, the horizon
        holding its longest stop); does nothing under another continuation.
        """
    def to_dict(self) -> Dict[str, Any]:
        """The settings as keyword arguments of `Config`."""
    def replace(self, **changes: Any) -> "Config":
        """A copy with some settings changed (same keywords as `Config`)."""
    def __eq__(self, other: object) -> bool: ...

class SecondaryResult:
    """The outcome for one secondary: `test` of the whole admissible box U (of the preferred
    command on the fast path), the collision box J (seed, bisect): commands outside it are
    free of this secondary; None means all of U is; and `pieces`, up to 4 boxes inside J
    (bisect splits a large J): commands in none of them are free of this secondary.
    """

    @property
    def test(self) -> Inclusion:
        """Inclusion test of U (or of the preferred command on the fast path)."""
    @property
    def collision_box(self) -> Optional[CommandBox]:
        """Collision box J, or None."""
    @property
    def pieces(self) -> List[CommandBox]:
        """The collision set as boxes inside J (the one box J for seed and the fast path, none
        for paving): commands in none of them are free of this secondary.
        """

class PavingCounts:
    """Counts of a paving: proved-free boxes kept (`free`) and lost for lack of room
    (`free_dropped`), boxes where every command collides, boxes left undecided, boxes tested.
    """

    @property
    def free(self) -> int:
        """Proved-free boxes kept."""
    @property
    def free_dropped(self) -> int:
        """Proved-free boxes that did not fit (lost, never unsound)."""
    @property
    def colliding(self) -> int:
        """Boxes where every command collides."""
    @property
    def undecided(self) -> int:
        """Boxes left undecided."""
    @property
    def tested(self) -> int:
        """Boxes tested."""

class Decision:
    """The chosen command and how it was chosen.

    `command` is in the method's free set when `proved_free` (a proof for bisect and paving);
    `fallback` names the fallback ("max_clearance" or "brake") when nothing was proved free,
    else None; `preferred_free` says the preferred command itself was proved free (the fast
    path: no free set computed). `results` has one entry per secondary; `free_boxes` lists
    the paving's proved-free boxes (empty for other methods).
    """

    @property
    def command(self) -> Command:
        """The command to apply for the next step."""
    @property
    def proved_free(self) -> bool:
        """Whether `command` lies in the method's free set."""
    @property
    def fallback(self) -> Optional[str]:
        """The fallback used ("max_clearance" or "brake"), or None."""
    @property
    def admissible(self) -> CommandBox:
        """The admissible box U."""
    @property
    def tests(self) -> int:
        """Inclusion tests run."""
    @property
    def preferred_free(self) -> bool:
        """Whether the preferred command was proved free outright (fast path)."""
    @property
    def results(self) -> List[SecondaryResult]:
        """One result per secondary, in order."""
    @property
    def free_boxes(self) -> List[CommandBox]:
        """Proved-free boxes of the paving (empty for seed and bisect)."""
    @property
    def paving(self) -> Optional[PavingCounts]:
        """Paving counts (None for seed and bisect)."""

def sender_state(message: Message, now: float, dt: float, clock_offset: float) -> Tuple[SensedState, str]:
    """What `message` proves of its sender's state at `now` (the receiver's clock), when every
    robot holds its command for `dt` and clocks differ by at most `clock_offset` (s): the
    state and how it was taken, "committed" or "stale" (`docs/decentralised.md`).
    """

def decide(
    agent: Agent,
    preferred: Command,
    secondaries: Iterable[Secondary],
    config: Optional[Config] = None,
    *,
    cost: Optional[Callable[[Command], float]] = None,
) -> Decision:
    """Chooses the next command of `agent` (the core's `decide`, or `decide_with` when `cost`
    is given).

    `preferred` is the command it would take with nobody around (e.g. `Command.toward` its
    goal); `secondaries` are the agents and obstacles around it; `config` defaults to
    `Config()`. `cost`, if given, is a callable `cost(command: Command) -> float` scoring
    candidate commands of the free set (lower is better) in place of `config.strategy`; it is
    called with the GIL held and exceptions it raises propagate.
    """

def test_sector_sector(primary: Sector, secondary: Sector) -> Inclusion:
    """The seed report's geometric inclusion test between two sectors (Table 1): FREE (no
    overlap), UNDECIDED (partial) or COLLIDING (one inside the other). Only for sectors in a
    common horizontal plane (pitch 0, same origin height), else ValueError on sector.pitch;
    end positions only, no radii: not claimed sound (use `decide` for guarantees).
    """

@overload
def decide_batch(
    states: _ArrayLike2,
    limits: Limits,
    config: Optional[Config] = None,
    *,
    radius: float = 0.5,
    secondaries: Optional[Iterable[Secondary]] = None,
    preferred: Optional[_ArrayLike2] = None,
    mutual: bool = True,
    return_flags: Literal[False] = False,
) -> npt.NDArray[np.float64]:
    """Decides the next command of N agents at once, in parallel, with the GIL released, through
    the swarm façade (`Swarm`; its grid broad phase makes a batch O(N)).

    `states` is an (N, k) array (float64; float32, ints or nested lists are converted), one
    row per agent, columns:

    - k = 6: x, y, z (m), speed (m/s), yaw, pitch (rad); radius is `radius`, preferred
      command is `preferred` if given, else the current (speed, yaw, pitch);
    - k = 7: the same and the agent's radius (m);
    - k = 10: the same and its goal x, y, z: the preferred command heads to the goal at up to
      `limits.speed_max`, slowing near it so its turning circle fits (at most
      `limits.yaw_rate_max · distance / 2`), as `Swarm` agents with a goal do.

    Every agent has `limits`. Each row decides against `secondaries` (shared obstacles or
    movers: spheres and boxes become the swarm's obstacles; constant-velocity, waypoint and
    random movers its movers, a random mover's dt must be config.dt; a cooperative neighbour
    with a shared command is refused) and, if `mutual`, against every other row as a random
    mover (anything its limits allow: sound whatever the others do), all deciding at once.
    `config` defaults to `Config()`; a user-defined cost is not available here (it would need
    the GIL): use `decide(..., cost=...)`.

    Returns an (N, 3) float64 array of commands (speed, yaw, pitch); with `return_flags`,
    a tuple (commands, proved_free (N,) bool, fallback (N,) bool).
    """
@overload
def decide_batch(
    states: _ArrayLike2,
    limits: Limits,
    config: Optional[Config] = None,
    *,
    radius: float = 0.5,
    secondaries: Optional[Iterable[Secondary]] = None,
    preferred: Optional[_ArrayLike2] = None,
    mutual: bool = True,
    return_flags: Literal[True],
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.bool_], npt.NDArray[np.bool_]]:
    """Decides the next command of N agents at once, in parallel, with the GIL released, through
    the swarm façade (`Swarm`; its grid broad phase makes a batch O(N)).

    `states` is an (N, k) array (float64; float32, ints or nested lists are converted), one
    row per agent, columns:

    - k = 6: x, y, z (m), speed (m/s), yaw, pitch (rad); radius is `radius`, preferred
      command is `preferred` if given, else the current (speed, yaw, pitch);
    - k = 7: the same and the agent's radius (m);
    - k = 10: the same and its goal x, y, z: the preferred command heads to the goal at up to
      `limits.speed_max`, slowing near it so its turning circle fits (at most
      `limits.yaw_rate_max · distance / 2`), as `Swarm` agents with a goal do.

    Every agent has `limits`. Each row decides against `secondaries` (shared obstacles or
    movers: spheres and boxes become the swarm's obstacles; constant-velocity, waypoint and
    random movers its movers, a random mover's dt must be config.dt; a cooperative neighbour
    with a shared command is refused) and, if `mutual`, against every other row as a random
    mover (anything its limits allow: sound whatever the others do), all deciding at once.
    `config` defaults to `Config()`; a user-defined cost is not available here (it would need
    the GIL): use `decide(..., cost=...)`.

    Returns an (N, 3) float64 array of commands (speed, yaw, pitch); with `return_flags`,
    a tuple (commands, proved_free (N,) bool, fallback (N,) bool).
    """
def _batch_rust_seconds(
    states: _ArrayLike2,
    limits: Limits,
    config: Optional[Config] = None,
    *,
    radius: float = 0.5,
    secondaries: Optional[Iterable[Secondary]] = None,
    preferred: Optional[_ArrayLike2] = None,
    mutual: bool = True,
    repeats: int = 5,
) -> List[float]:
    """Benchmark entry point: reads and copies the arguments once (as `decide_batch` does), then
    runs the batch `repeats` times in Rust only (row conversion, the swarm and its decisions,
    the same code as `decide_batch`) and returns each run's wall time (s): no Python object
    is touched in the timed part. Same arguments as `decide_batch`.
    """

class SimConfig:
    """Settings of a simulation run, keyword arguments with the scenario files' names (see
    crates/intervade-sim/docs/scenarios.md): dt, horizon, margin, method ("seed", "bisect", "paving", "orca",
    "potential-field", "straight"), strategy, seed, max_rounds, max_neighbours,
    goal_tolerance, record_trajectories, and the tables interval={steps, eps, max_boxes,
    grid, fallback, time_slices}, potential={range, gain}, noise={position, velocity,
    delay_steps}, actual_execution={speed, heading} (the error the simulator applies to the
    controlled agents' commands) as dicts (missing keys keep their defaults). Unknown names
    are rejected.
    """

    def __init__(self, **fields: Any) -> None: ...
    @property
    def dt(self) -> float:
        """Step (s)."""
    @property
    def horizon(self) -> float:
        """Look-ahead of the interval methods, time horizon of ORCA (s)."""
    @property
    def margin(self) -> float:
        """Extra distance added to the sum of radii by the interval methods (m)."""
    @property
    def method(self) -> str:
        """Method of the controlled agents."""
    @property
    def strategy(self) -> str:
        """Choice among proved-free commands (interval methods)."""
    @property
    def seed(self) -> int:
        """Seed of every random stream."""
    @property
    def max_rounds(self) -> int:
        """Cap on priority rounds of the cooperative protocol per step."""
    @property
    def max_neighbours(self) -> int:
        """Most neighbours given to one decision."""
    @property
    def goal_tolerance(self) -> float:
        """Distance (m) within which a goal counts as reached."""
    @property
    def record_trajectories(self) -> bool:
        """Whether every position of every step is recorded."""
    @property
    def interval(self) -> Dict[str, Any]:
        """Interval-method parameters as a dict."""
    @property
    def potential(self) -> Dict[str, Any]:
        """Potential-field parameters as a dict."""
    @property
    def noise(self) -> Dict[str, Any]:
        """Sensing noise as a dict."""
    def to_dict(self) -> Dict[str, Any]:
        """Every setting as a dict (the keyword arguments of `SimConfig`)."""
    def replace(self, **changes: Any) -> "SimConfig":
        """A copy with some settings changed; nested dicts (interval, potential, noise) are
        merged key by key.
        """
    def __eq__(self, other: object) -> bool: ...

class AgentSpec:
    """What is added to a simulation. Build one with a static method: `cooperative` (runs the
    run's method toward its goal), `random`, `constant_velocity`, `waypoints`, `sphere`,
    `aabb`. Its kind is one word: "cooperative", "random", "walker" (a scenario's
    pedestrian: walks to an end and back, sensed as a random mover), "constant_velocity",
    "waypoints", "sphere" or "aabb".
    """

    @staticmethod
    def cooperative(position: _Vec3, goal: _Vec3, radius: float, limits: Limits) -> "AgentSpec":
        """A cooperative agent at rest at `position` heading toward `goal`."""
    @staticmethod
    def random(position: _Vec3, yaw: float, radius: float, limits: Limits) -> "AgentSpec":
        """A random mover starting at `position` with speed `limits.speed_min`, yaw `yaw`."""
    @staticmethod
    def constant_velocity(position: _Vec3, velocity: _Vec3, radius: float) -> "AgentSpec":
        """A mover at constant `velocity` from `position`."""
    @staticmethod
    def waypoints(points: Iterable[Tuple[float, _Vec3]], radius: float) -> "AgentSpec":
        """A mover along timed waypoints `[(t, (x, y, z)), ...]` (absolute simulation times,
        multiples of dt); it starts at the first.
        """
    @staticmethod
    def sphere(center: _Vec3, radius: float) -> "AgentSpec":
        """A static sphere obstacle."""
    @staticmethod
    def aabb(min: _Vec3, max: _Vec3) -> "AgentSpec":
        """A static axis-aligned box obstacle between corners `min` and `max`."""
    @property
    def kind(self) -> str:
        """"cooperative", "random", "walker", "constant_velocity", "waypoints", "sphere" or "aabb"."""
    @property
    def position(self) -> _Tuple3:
        """Start position (x, y, z); a box obstacle's centre."""
    @property
    def speed(self) -> float:
        """Start speed (m/s)."""
    @property
    def yaw(self) -> float:
        """Start yaw (rad)."""
    @property
    def pitch(self) -> float:
        """Start pitch (rad)."""
    @property
    def radius(self) -> float:
        """Body radius (m)."""
    @property
    def limits(self) -> Limits:
        """Kinematic limits."""
    @property
    def goal(self) -> Optional[_Tuple3]:
        """Goal (x, y, z) of a cooperative agent, else None."""
    @property
    def aabb_corners(self) -> Optional[Tuple[_Tuple3, _Tuple3]]:
        """Corners (min, max) of a box obstacle, else None."""
    def to_dict(self) -> Dict[str, Any]:
        """Every field as a dict (the simulator's serde form)."""
    def __eq__(self, other: object) -> bool: ...

class SimAgent:
    """An agent as the simulation holds it (a snapshot; read with `Simulation.agents`)."""

    @property
    def id(self) -> int:
        """Its id (index, in order of `add_agent`)."""
    @property
    def kind(self) -> str:
        """"cooperative", "random", "walker", "constant_velocity", "waypoints", "sphere" or
        "aabb".
        """
    @property
    def state(self) -> AgentState:
        """State now: position, and the speed, yaw and pitch of the last command."""
    @property
    def radius(self) -> float:
        """Body radius (m)."""
    @property
    def limits(self) -> Limits:
        """Kinematic limits."""
    @property
    def goal(self) -> Optional[_Tuple3]:
        """Goal (cooperative agents), else None."""
    @property
    def start(self) -> _Tuple3:
        """Start position."""
    @property
    def reached_at(self) -> Optional[float]:
        """Time (s) at which it first reached its goal, else None."""
    @property
    def path_length(self) -> float:
        """Path length travelled so far (m)."""
    @property
    def path_length_at_reach(self) -> Optional[float]:
        """Path length when it reached its goal (m), else None."""
    @property
    def last_command(self) -> Optional[Command]:
        """Command applied during the last step, else None."""
    @property
    def last_proved_free(self) -> bool:
        """Whether that command was proved free (interval methods)."""
    @property
    def aabb_corners(self) -> Optional[Tuple[_Tuple3, _Tuple3]]:
        """Corners (min, max) of a box obstacle, else None."""

class StepReport:
    """What one step did: its index, the time at its end (s), priority rounds used, new
    collision episodes, guarantee violations (0 expected for bisect and paving), the
    verdicts at fault and not at fault on the new episodes, least separation ratio (None if
    no pair was within range), fallbacks, neighbour-cap hits and wall time (s).
    """

    @property
    def step(self) -> int:
        """Index of the step just done (0-based)."""
    @property
    def time(self) -> float:
        """Simulation time at its end (s)."""
    @property
    def rounds(self) -> int:
        """Priority rounds of the cooperative protocol used."""
    @property
    def collisions(self) -> int:
        """New collision episodes."""
    @property
    def guarantee_violations(self) -> int:
        """Pair-steps in collision that a cooperative agent's proof in force covered."""
    @property
    def at_fault_contacts(self) -> int:
        """Verdicts on the cooperative agents of the new episodes: moving, at fault."""
    @property
    def not_at_fault_contacts(self) -> int:
        """At rest, not at fault."""
    @property
    def min_separation_ratio(self) -> Optional[float]:
        """Least separation ratio during the step, else None."""
    @property
    def fallbacks(self) -> int:
        """Decisions that used the fallback."""
    @property
    def neighbour_cap_hits(self) -> int:
        """Decisions whose neighbour list was capped."""
    @property
    def wall_time_s(self) -> float:
        """Wall time of the step (s)."""

class Metrics:
    """Summary of a run (docs/design.md §7); `to_dict()` gives the simulator's JSON form."""

    @property
    def method(self) -> str:
        """Method of the controlled agents."""
    @property
    def scenario(self) -> str:
        """Scenario name (empty for a simulation built by hand)."""
    @property
    def agents(self) -> int:
        """Moving agents (obstacles excluded)."""
    @property
    def steps(self) -> int:
        """Steps run."""
    @property
    def collisions(self) -> int:
        """Collision episodes (a pair with a cooperative agent closer than the sum of radii)."""
    @property
    def guarantee_violations(self) -> int:
        """Pair-steps in collision that a proof in force covered: a proved-free command, or under
        continuation "stop" the last one while braking on fallbacks to rest (0 expected for
        bisect and paving).
        """
    @property
    def at_fault_contacts(self) -> int:
        """Verdicts on the cooperative agents of each collision episode (two for a robot–robot
        one): at fault, it was moving during the step the episode began.
        """
    @property
    def not_at_fault_contacts(self) -> int:
        """Not at fault: it was at rest during that step (hit while stopped)."""
    @property
    def min_separation_ratio(self) -> Optional[float]:
        """Least distance / (rho_i + rho_j) over pairs and time, else None."""
    @property
    def reached_fraction(self) -> float:
        """Fraction of cooperative agents that reached their goal."""
    @property
    def reached(self) -> int:
        """Cooperative agents that reached their goal."""
    @property
    def makespan_s(self) -> float:
        """Time (s) at which the last agent that reached its goal reached it."""
    @property
    def path_ratio(self) -> Optional[float]:
        """Mean path length / straight-line length over agents that reached, else None."""
    @property
    def empty_free_set_steps(self) -> int:
        """Agent-steps whose decision used the fallback (empty free set)."""
    @property
    def us_per_agent_step_median(self) -> float:
        """Median time of one agent's decision (µs)."""
    @property
    def us_per_agent_step_p99(self) -> float:
        """99th percentile of one agent's decision time (µs)."""
    @property
    def wall_time_s(self) -> float:
        """Wall time of the run's steps (s)."""
    @property
    def cpu_us_per_agent_step(self) -> float:
        """What a user pays: the process's CPU time (all threads) per decision made (µs), the whole step but the accounting."""
    @property
    def cpu_us_broad_phase(self) -> float:
        """CPU µs per decision in the façade's broad phase."""
    @property
    def cpu_us_protocol(self) -> float:
        """CPU µs per decision in the priority rounds' bookkeeping."""
    @property
    def cpu_us_decisions(self) -> float:
        """CPU µs per decision in the decisions themselves."""
    @property
    def cpu_us_simulator(self) -> float:
        """CPU µs per decision in the simulator's own work (sensing, moving, recording)."""
    @property
    def cpu_us_accounting(self) -> float:
        """CPU µs per decision in the collision accounting (apart: a deployment does not pay it)."""
    @property
    def neighbour_cap_hits(self) -> int:
        """Agent-steps whose neighbour list was capped."""
    @property
    def rounds_max(self) -> int:
        """Most priority rounds used in one step."""
    @property
    def rounds_mean(self) -> float:
        """Mean priority rounds per step."""
    def to_dict(self) -> Dict[str, Any]:
        """Every field as a dict (the simulator's JSON keys)."""
    def without_timings(self) -> "Metrics":
        """The metrics with the timing fields (median, p99, wall time, CPU) zeroed: what determinism
        checks compare.
        """
    def __eq__(self, other: object) -> bool: ...

class Simulation:
    """A simulation in the RVO2 style: add agents, then step (or run), and read back states,
    trajectories, per-step series and metrics. Steps release the GIL and decide in parallel.
    """

    def __init__(self, config: Optional[SimConfig] = None) -> None: ...
    def add_agent(self, spec: AgentSpec) -> int:
        """Adds an agent (validated) before the first step; returns its id."""
    def set_goal(self, id: int, goal: _Vec3) -> None:
        """Sets the goal of a cooperative agent."""
    def set_scenario_name(self, name: str) -> None:
        """Name reported as `Metrics.scenario`."""
    def record_replay(self, path: Union[str, "PathLike[str]"]) -> None:
        """Records the run into a replay file at `path` (gzip-compressed JSON lines, created
        now; read it with `intervade.replay.load`, format in docs/replay.md), one line per step
        from the first. Call it before the first step, then `finish_replay` after the last.
        """
    def finish_replay(self) -> Optional[str]:
        """Completes the replay file (its header alone if no step was taken) and returns its
        path; None if none was being recorded.
        """
    def step(self) -> StepReport:
        """One step: sense, decide (in parallel rounds), move, account."""
    def run(self, max_steps: int) -> Metrics:
        """Steps until every cooperative agent has reached its goal, or `max_steps` steps;
        returns the metrics.
        """
    def all_reached(self) -> bool:
        """Whether every cooperative agent has reached its goal (False if there is none)."""
    @property
    def agents(self) -> List[SimAgent]:
        """Every agent (snapshots), by id."""
    @property
    def config(self) -> SimConfig:
        """The configuration."""
    @property
    def time(self) -> float:
        """Simulation time (s)."""
    @property
    def steps_done(self) -> int:
        """Steps done."""
    def states(self) -> npt.NDArray[np.float64]:
        """States as an (agents, 6) array: x, y, z, speed, yaw, pitch (the first columns of
        `decide_batch`'s states).
        """
    def positions(self) -> npt.NDArray[np.float64]:
        """Positions as an (agents, 3) array."""
    def radii(self) -> npt.NDArray[np.float64]:
        """Radii as an (agents,) array."""
    def trajectories(self) -> npt.NDArray[np.float64]:
        """Positions at the start and after each step, as a (steps + 1, agents, 3) array (only
        the start if trajectories are not recorded).
        """
    def series(self) -> Dict[str, npt.NDArray[Any]]:
        """Per-step series as a dict of (steps,) arrays: min_separation_ratio (NaN where no pair
        was within range), mean_decision_us, wall_time_s, rounds, collisions, fallbacks.
        """
    def metrics(self) -> Metrics:
        """The summary so far."""

class Scenario:
    """A scenario: settings, agents and a step budget, from a standard name (`Scenario.BUILTIN`)
    or a TOML file (fields in crates/intervade-sim/docs/scenarios.md), validated on load.
    """

    BUILTIN: ClassVar[Tuple[str, ...]]
    MAX_AGENTS: ClassVar[int]
    MAX_STEPS: ClassVar[int]
    @staticmethod
    def load(name_or_path: Union[str, "PathLike[str]"]) -> "Scenario":
        """A standard scenario by name, else a TOML file at that path. Its `warnings` are
        issued as `IntervadeWarning`s.
        """
    @staticmethod
    def parse(text: str, file: str = "<string>") -> "Scenario":
        """Parses and validates TOML text; `file` names it in errors. Its `warnings` are issued
        as `IntervadeWarning`s.
        """
    @staticmethod
    def builtin_text(name: str) -> Optional[str]:
        """The embedded TOML text of a standard scenario, else None."""
    @property
    def name(self) -> str:
        """Short name, reported in the metrics."""
    @property
    def description(self) -> str:
        """One line on what it shows."""
    @property
    def file(self) -> str:
        """Where it was read from."""
    @property
    def config(self) -> SimConfig:
        """Run settings."""
    @property
    def agents(self) -> List[AgentSpec]:
        """Agents, obstacles included, in id order."""
    @property
    def max_steps(self) -> int:
        """Step budget of a run."""
    @property
    def warnings(self) -> Tuple[str, ...]:
        """What the load found suspect but not invalid ("file: field: reason" each): agents
        that start in contact with each other or with an obstacle.
        """
    def replace(
        self,
        *,
        config: Optional[SimConfig] = None,
        agents: Optional[Sequence[AgentSpec]] = None,
        max_steps: Optional[int] = None,
        name: Optional[str] = None,
    ) -> "Scenario":
        """A copy with its settings, agents, step budget or name replaced."""
    def simulation(self) -> Simulation:
        """A simulation with this scenario's settings and agents, not yet stepped."""

def _compare(
    scenario: Scenario,
    methods: Optional[Sequence[str]] = None,
    *,
    steps: Optional[int] = None,
    record_trajectories: bool = True,
) -> List[Tuple[str, Simulation, Metrics]]:
    """Runs `scenario` with each method (names; None: the simulator's default comparison,
    bisect, orca, potential-field and straight), each once in the order given, on the
    scenario's seed and settings, for at most `steps` steps each (None: the scenario's
    budget). Returns [(method, Simulation, Metrics)] in that order.
    """
def _metrics_table(rows: Sequence[Metrics], *, markdown: bool = True) -> str:
    """The table of several runs' `Metrics`, one row each in order, with the columns of
    `intervade compare`: Markdown, or aligned plain text if `markdown` is False.
    """

# --- the swarm façade and the per-robot decision (crates/intervade-swarm) ----------------

_Points = Iterable[Tuple[float, _Vec3]]
_Ids = Union[Sequence[int], npt.NDArray[np.int64], npt.NDArray[np.uint64]]

class SwarmConfig:
    """Settings of a swarm (and of a `Robot`), keyword arguments with the serde names of
    `intervade_swarm::SwarmConfig`: dt, horizon, margin, method ("seed", "bisect", "paving",
    "orca", "potential-field", "straight"), strategy, seed, max_rounds, undecided ("yield",
    "random"), max_neighbours, sensing_range, and the tables interval={steps, eps,
    max_boxes, grid, fallback, time_slices, buffer, refine, anticipation, preference,
    continuation, execution={delay, speed, heading, position, position_rate}}, potential={range, gain}, orca={time_horizon, max_neighbours,
    perturbation} as dicts (missing keys keep their defaults). Unknown names are rejected.
    """

    def __init__(self, **fields: Any) -> None: ...
    @property
    def dt(self) -> float:
        """Step (s): each command is held this long."""
    @property
    def horizon(self) -> float:
        """Look-ahead of the interval methods (s), >= dt."""
    @property
    def margin(self) -> float:
        """Extra distance added to the sum of radii by the interval methods (m)."""
    @property
    def method(self) -> str:
        """Method of the agents."""
    @property
    def strategy(self) -> str:
        """Choice among proved-free commands (interval methods)."""
    @property
    def seed(self) -> int:
        """Seed of the priorities and of ORCA's perturbation."""
    @property
    def max_rounds(self) -> int:
        """Cap on priority rounds of the cooperative protocol per decision."""
    @property
    def undecided(self) -> str:
        """How a decider models cooperative neighbours that decide after it: "yield" or "random"."""
    @property
    def max_neighbours(self) -> int:
        """Most neighbours (movers) given to one decision."""
    @property
    def sensing_range(self) -> float:
        """Movers this close (m) are seen even beyond the interaction range."""
    @property
    def interval(self) -> Dict[str, Any]:
        """Interval-method parameters as a dict."""
    @property
    def potential(self) -> Dict[str, Any]:
        """Potential-field parameters as a dict."""
    @property
    def orca(self) -> Dict[str, Any]:
        """ORCA parameters as a dict."""
    def to_dict(self) -> Dict[str, Any]:
        """Every setting as a dict (the keyword arguments of `SwarmConfig`)."""
    def replace(self, **changes: Any) -> "SwarmConfig":
        """A copy with some settings changed; nested dicts (interval, potential, orca) are
        merged key by key.
        """
    def __eq__(self, other: object) -> bool: ...

class Measured:
    """A state measured at `time` (s, the swarm's clock): every quantity may be an interval
    (sensing bounds). `position` is 3 numbers (a point) or 3 intervals (a box, e.g.
    ((lo, hi), (lo, hi), (lo, hi))); speed, yaw and pitch are numbers or intervals (lo, hi).
    """

    def __init__(
        self,
        time: float,
        position: Union[_Vec3, _BoxLike],
        speed: _IntervalLike = 0.0,
        yaw: _IntervalLike = 0.0,
        pitch: _IntervalLike = 0.0,
    ) -> None: ...
    @staticmethod
    def exact(time: float, position: _Vec3, speed: float = 0.0, yaw: float = 0.0, pitch: float = 0.0) -> "Measured":
        """A state known exactly at `time`: position (x, y, z), speed, yaw and pitch."""
    @property
    def time(self) -> float:
        """When it was measured (s)."""
    @property
    def position(self) -> Tuple[Interval, Interval, Interval]:
        """Position box (x, y, z intervals)."""
    @property
    def speed(self) -> Interval:
        """Speed interval (m/s)."""
    @property
    def yaw(self) -> Interval:
        """Yaw interval (rad)."""
    @property
    def pitch(self) -> Interval:
        """Pitch interval (rad)."""
    @property
    def state(self) -> SensedState:
        """The state's intervals as a `SensedState`."""
    def __eq__(self, other: object) -> bool: ...

class Message:
    """One robot's message to its neighbours (`intervade_swarm::Message`): sender id, its
    priority for the decision at `state.time`, radius, limits, measured state, the command
    it took (None before it decided), its continuation and its declared execution error.
    `to_dict()` and `Message.from_dict()` carry it over any middleware (JSON-compatible values
    only); `to_json()` and `Message.from_json()` are the wire format of the robot nodes.
    """

    @staticmethod
    def from_dict(d: Dict[str, Any]) -> "Message":
        """The message of a dict from `to_dict()` (validated)."""
    def to_dict(self) -> Dict[str, Any]:
        """Every field as a dict of JSON-compatible values (the serde form)."""
    @staticmethod
    def from_json(payload: Union[bytes, str]) -> "Message":
        """The message of its JSON (bytes or str: the wire format of `crates/intervade-node`'s
        codec), validated; errors name the field. A twentieth of `from_dict(json.loads(..))`'s
        time, which a node pays for every message it hears.
        """
    def to_json(self) -> bytes:
        """Its JSON as bytes (compact; byte for byte what `crates/intervade-node`'s codec sends)."""
    @property
    def id(self) -> int:
        """The sender's id."""
    @property
    def priority(self) -> int:
        """Its priority for the decision at `state.time` (greater decides first; ties: lower id)."""
    @property
    def radius(self) -> float:
        """Its body radius (m)."""
    @property
    def limits(self) -> Limits:
        """Its declared limits."""
    @property
    def state(self) -> Measured:
        """Its state, measured at `state.time` (the message's time stamp)."""
    @property
    def command(self) -> Optional[Command]:
        """The command it took at `state.time`, held for one step; None before it decided."""
    @property
    def continuation(self) -> str:
        """What it does after that step: "hold", "brake" or "stop"."""
    @property
    def execution(self) -> Dict[str, float]:
        """Its declared execution error, a dict (`delay`, `speed`, `heading`, `position`,
        `position_rate`; all 0 when absent from the dict it was read from).
        """
    def __eq__(self, other: object) -> bool: ...

class Against:
    """One secondary a decision was given, and how the proof modelled it: `model` is
    "shared", "yielding", "undecided", "stale", "committed", "random", "constant_velocity", "waypoints"
    or "obstacle".
    """

    @property
    def id(self) -> int:
        """The neighbour, mover or obstacle."""
    @property
    def model(self) -> str:
        """How the proof took it."""
    def __eq__(self, other: object) -> bool: ...

class AgentDecision:
    """One agent's decision (`intervade_swarm::AgentDecision`)."""

    @property
    def id(self) -> int:
        """The agent."""
    @property
    def command(self) -> Command:
        """The command to apply for the next step."""
    @property
    def proved_free(self) -> bool:
        """Whether `command` is proved free against every secondary of `against` but those
        modelled as "yielding" (whose own decisions cover the pair); never for ORCA, the
        potential field or straight.
        """
    @property
    def fallback(self) -> bool:
        """Nothing was proved free: the fallback chose."""
    @property
    def round(self) -> int:
        """Priority round of the façade in which it decided (1 for a robot deciding alone)."""
    @property
    def against(self) -> List[Against]:
        """The secondaries given to the decision, nearest first, then the obstacles."""
    @property
    def capped(self) -> bool:
        """The neighbour list was cut to max_neighbours, dropping a mover within the interaction
        range: the proof does not cover that mover.
        """
    @property
    def tests(self) -> int:
        """Inclusion tests run."""
    @property
    def micros(self) -> float:
        """Wall time of the decision (µs)."""
    def covers(self, other: int) -> bool:
        """Whether the proof covers the pair with `other`: it was proved free and `other` was not
        taken as yielding (then `other`'s own decision covers the pair).
        """

class Mover:
    """A non-cooperative mover as a robot knows it: id, body radius and how it may move. Build
    one with a static method: `random`, `constant_velocity`, `waypoints`.
    """

    @staticmethod
    def random(id: int, radius: float, state: Measured, limits: Limits) -> "Mover":
        """Anything its declared `limits` allow, from its measured `state` (a `Measured`)."""
    @staticmethod
    def constant_velocity(
        id: int, radius: float, time: float, position: Union[_Vec3, _BoxLike], velocity: Union[_Vec3, _BoxLike]
    ) -> "Mover":
        """A constant velocity within the box `velocity` (m/s), from the box `position` measured
        at `time` (s); each 3 numbers or 3 intervals.
        """
    @staticmethod
    def waypoints(id: int, radius: float, points: _Points, tolerance: float = 0.0) -> "Mover":
        """Straight segments between timed waypoints `[(t, (x, y, z)), ...]` (absolute times, s,
        increasing), followed within `tolerance` (m); still before the first and after the
        last.
        """
    @property
    def id(self) -> int:
        """Its id (unique among the robots, movers and obstacles that meet)."""
    @property
    def radius(self) -> float:
        """Body radius (m)."""
    @property
    def kind(self) -> str:
        """"random", "constant_velocity" or "waypoints"."""
    def __eq__(self, other: object) -> bool: ...

class Obstacle:
    """A static obstacle as a robot knows it: `Obstacle.sphere(id, center, radius)` or
    `Obstacle.box(id, min, max)`.
    """

    @staticmethod
    def sphere(id: int, center: _Vec3, radius: float) -> "Obstacle":
        """A sphere: centre (x, y, z) and radius (m)."""
    @staticmethod
    def box(id: int, min: _Vec3, max: _Vec3) -> "Obstacle":
        """An axis-aligned box between corners `min` and `max`."""
    @property
    def id(self) -> int:
        """Its id (unique among the robots, movers and obstacles that meet)."""
    @property
    def radius(self) -> float:
        """Added to the shape (m): a sphere's radius; 0 for a box."""
    @property
    def kind(self) -> str:
        """"sphere" or "box"."""
    def __eq__(self, other: object) -> bool: ...

class Localiser:
    """Set-membership localisation (docs/guarantee.md, "Localisation") for a robot that holds each
    command `dt` seconds and executes it within `execution` (a dict of `delay`, `speed`,
    `heading`, `position`, `position_rate`, each absent key 0; None: exact). `localise(m)`
    returns the estimate at `m.time`; `executes(c)` records the command it then runs.
    """

    def __init__(self, dt: float, execution: Optional[Dict[str, float]] = None) -> None: ...
    @staticmethod
    def of(config: SwarmConfig) -> "Localiser":
        """A localiser for a robot with these settings (their `dt` and declared execution error)."""
    def localise(self, measured: Measured) -> Measured:
        """The estimate at the time of `measured`: its position box intersected with the
        prediction of the last estimate under the executed command (when that covers the
        time since, at most `dt`, and the two meet); `measured` itself otherwise.
        """
    def executes(self, command: Command) -> None:
        """Records that from the last estimate on the robot executes `command` for one step."""

class Robot:
    """A cooperative robot deciding on board (`intervade_swarm::Robot`): its id (unique among
    the robots that talk to each other), body radius, declared limits, target (at most one
    of `goal`, `preferred_velocity`, `preferred_command`; none: a zero preferred velocity)
    and the swarm's settings. `decide(own, messages, movers, obstacles, now=...)` returns its
    decision and the message to send; the `Swarm` façade's rounds are the special case where
    every message arrives at once.
    """

    def __init__(
        self,
        id: int,
        radius: float,
        limits: Limits,
        *,
        goal: Optional[_Vec3] = None,
        preferred_velocity: Optional[_Vec3] = None,
        preferred_command: Optional[Union[Command, Sequence[float]]] = None,
        config: Optional[SwarmConfig] = None,
    ) -> None: ...
    @property
    def id(self) -> int:
        """Its id (unique among the robots, movers and obstacles that meet)."""
    @property
    def radius(self) -> float:
        """Body radius (m)."""
    @property
    def limits(self) -> Limits:
        """Declared limits."""
    @property
    def config(self) -> SwarmConfig:
        """The settings."""
    @property
    def goal(self) -> Optional[_Tuple3]:
        """Its goal (x, y, z), if its target is a goal."""
    @property
    def preferred_velocity(self) -> Optional[_Tuple3]:
        """Its preferred velocity (m/s), if its target is one."""
    @property
    def preferred_command(self) -> Optional[Command]:
        """Its preferred command, if its target is one."""
    def set_goal(self, goal: _Vec3) -> None:
        """Sets its target to a goal (x, y, z)."""
    def set_preferred_velocity(self, velocity: _Vec3) -> None:
        """Sets its target to a preferred velocity (m/s); zero brakes on the current heading."""
    def set_preferred_command(self, command: Union[Command, Sequence[float]]) -> None:
        """Sets its target to a preferred command (a `Command` or 3 numbers)."""
    def priority(self, now: float) -> int:
        """Its priority for the decision at `now`: a hash of (seed, id, step), so nobody always
        yields.
        """
    def announce(self, own: Measured) -> Message:
        """The message before deciding: its state `own` at `own.time`, no command."""
    def waiting_for(
        self,
        own: Measured,
        messages: Optional[Iterable[Message]] = None,
        movers: Optional[Iterable[Mover]] = None,
        obstacles: Optional[Iterable[Obstacle]] = None,
        *,
        now: float,
    ) -> List[int]:
        """The ids of the cooperative neighbours of higher priority it waits for before deciding
        at `now`: within the interaction range, with a message of now and no command.
        """
    def decide(
        self,
        own: Measured,
        messages: Optional[Iterable[Message]] = None,
        movers: Optional[Iterable[Mover]] = None,
        obstacles: Optional[Iterable[Obstacle]] = None,
        *,
        now: float,
    ) -> Tuple[AgentDecision, Message]:
        """Decides at `now` from its own measured state and what it has received: its decision
        and the message to send. Anything may be listed, near or far, its own message
        included. Lower-priority neighbours that have not decided are taken as yielding when
        `config.undecided` is "yield".
        """
    def decide_in_round(
        self,
        own: Measured,
        messages: Optional[Iterable[Message]] = None,
        movers: Optional[Iterable[Mover]] = None,
        obstacles: Optional[Iterable[Obstacle]] = None,
        *,
        now: float,
        assume_yield: bool,
    ) -> Tuple[AgentDecision, Message]:
        """As `decide`, saying whether undecided lower-priority neighbours yield (the façade's
        last round, where everyone left decides at once, says no).
        """
    def decide_asynchronous(
        self,
        own: Measured,
        messages: Optional[Iterable[Message]] = None,
        movers: Optional[Iterable[Mover]] = None,
        obstacles: Optional[Iterable[Obstacle]] = None,
        *,
        now: float,
        clock_offset: float,
    ) -> Tuple[AgentDecision, Message]:
        """Decides at `now` (its own clock) by the asynchronous protocol (`docs/decentralised.md`):
        from the last message heard of each neighbour, however late, on clocks that differ
        from its own by at most `clock_offset` (s). Each message is taken as "committed" or
        "stale"; nobody is waited for or taken as yielding.
        """

class Outcome:
    """One decision step of the swarm: the priority rounds used and one `AgentDecision` per
    agent, by increasing id. `ids()`, `commands()`, `proved_free()` and `fallback()` give the
    same as NumPy arrays (row k is `decisions[k]`).
    """

    @property
    def rounds(self) -> int:
        """Priority rounds used."""
    @property
    def cpu(self) -> Dict[str, float]:
        """CPU seconds of each phase (the process's, all threads): a dict with `broad_phase_s`,
        `protocol_s` and `decisions_s`.
        """
    @property
    def decisions(self) -> List[AgentDecision]:
        """One decision per agent, by increasing id."""
    def ids(self) -> npt.NDArray[np.uint64]:
        """The agents' ids as an (N,) uint64 array."""
    def commands(self) -> npt.NDArray[np.float64]:
        """The commands as an (N, 3) float64 array: speed, yaw, pitch."""
    def proved_free(self) -> npt.NDArray[np.bool_]:
        """Whether each command is proved free, an (N,) bool array."""
    def fallback(self) -> npt.NDArray[np.bool_]:
        """Whether each decision used the fallback, an (N,) bool array."""
    def __len__(self) -> int: ...

class Swarm:
    """A swarm of cooperative agents, with non-cooperative movers and obstacles (the façade of
    `intervade_swarm`, in RVO2's shape). Add agents, movers and obstacles (each returns its
    id, unique across the three and never reused), set the agents' measured states and
    targets, then `decide(now)` for everyone (the GIL released, in parallel). It does not move
    anything: the caller moves the robots and sets their new states.
    """

    def __init__(self, config: Optional[SwarmConfig] = None) -> None: ...
    @property
    def config(self) -> SwarmConfig:
        """The settings."""
    def add_agent(
        self,
        radius: float,
        limits: Limits,
        state: Measured,
        *,
        goal: Optional[_Vec3] = None,
        preferred_velocity: Optional[_Vec3] = None,
        preferred_command: Optional[Union[Command, Sequence[float]]] = None,
    ) -> int:
        """Adds a cooperative agent: body radius (m), declared limits, measured state (a
        `Measured`) and target (at most one of `goal`, `preferred_velocity`,
        `preferred_command`; none: a zero preferred velocity). Returns its id.
        """
    def add_random_mover(self, radius: float, state: Measured, limits: Limits) -> int:
        """Adds a non-cooperative mover that may do anything its declared `limits` allow from its
        measured `state`. Returns its id.
        """
    def add_constant_velocity_mover(
        self, radius: float, time: float, position: Union[_Vec3, _BoxLike], velocity: Union[_Vec3, _BoxLike]
    ) -> int:
        """Adds a mover at a constant velocity within the box `velocity` (m/s), from the box
        `position` measured at `time` (s); each 3 numbers or 3 intervals. Returns its id.
        """
    def add_waypoint_mover(self, radius: float, points: _Points, tolerance: float = 0.0) -> int:
        """Adds a mover along timed waypoints `[(t, (x, y, z)), ...]` (absolute times, s),
        followed within `tolerance` (m). Returns its id.
        """
    def add_sphere(self, center: _Vec3, radius: float) -> int:
        """Adds a static sphere: centre (x, y, z) and radius (m). Returns its id."""
    def add_box(self, min: _Vec3, max: _Vec3) -> int:
        """Adds a static axis-aligned box between corners `min` and `max`. Returns its id."""
    def remove(self, id: int) -> None:
        """Removes an agent, mover or obstacle (its id is not reused)."""
    def set_state(self, id: int, state: Measured) -> None:
        """Sets an agent's measured state (a `Measured`)."""
    def set_states(self, ids: _Ids, states: _ArrayLike2, time: float, position_bound: float = 0.0) -> None:
        """Sets many agents' states at once: `ids` (N,) and `states` (N, 6) x, y, z, speed, yaw,
        pitch (float64, or anything NumPy converts), measured at `time`; each true position is
        within `position_bound` (m, per axis) of its row (the box is rounded outward), speed,
        yaw and pitch exact. Every row is checked before any is set.
        """
    def set_goal(self, id: int, goal: _Vec3) -> None:
        """Sets an agent's target to a goal (x, y, z)."""
    def set_preferred_velocity(self, id: int, velocity: _Vec3) -> None:
        """Sets an agent's target to a preferred velocity (m/s); zero brakes on its heading."""
    def set_preferred_command(self, id: int, command: Union[Command, Sequence[float]]) -> None:
        """Sets an agent's target to a preferred command (a `Command` or 3 numbers)."""
    def set_random_mover(self, id: int, state: Measured, limits: Limits) -> None:
        """Replaces a mover's motion by a random one (its new measured state and limits)."""
    def set_constant_velocity_mover(
        self, id: int, time: float, position: Union[_Vec3, _BoxLike], velocity: Union[_Vec3, _BoxLike]
    ) -> None:
        """Replaces a mover's motion by a constant velocity (a new measurement at `time`)."""
    def set_waypoint_mover(self, id: int, points: _Points, tolerance: float = 0.0) -> None:
        """Replaces a mover's motion by timed waypoints (a new path)."""
    def decide(self, now: float) -> Outcome:
        """Decides every agent's command for the step starting at `now` (s), in priority
        rounds, in parallel, with the GIL released.
        """
    def agent_ids(self) -> List[int]:
        """The ids of the cooperative agents, increasing."""
    def robot(self, id: int) -> Robot:
        """A copy of an agent's robot (id, radius, limits, target, settings): what decides for it."""
    def state(self, id: int) -> Measured:
        """An agent's measured state, as last set."""
