"""intervade: guaranteed collision avoidance for groups of 3D robots by interval analysis.

For one robot (the *primary*) and the agents and obstacles around it (the *secondaries*),
`decide` computes the set of next commands proved not to collide with anyone over the
look-ahead horizon, and picks one by a strategy. `decide_batch` decides for many robots at
once, in parallel. `Simulation`, `Scenario`, `simulate` and `compare` run the simulator.
`Swarm` is the cooperative protocol as a façade (add agents, set their measured states,
decide for everyone); `Robot` is the same decision on board one robot, from `Message`s.
`intervade.replay.load` reads a run's replay file (`simulate(..., replay=PATH)`,
`intervade simulate`), with the standard library alone.

Frames and units: x, y horizontal, z up; SI units; angles in radians. A command is
(speed, yaw, pitch). The three-valued inclusion result is `Inclusion.FREE` ("1", a proof),
`Inclusion.UNDECIDED` ("[0,1]") or `Inclusion.COLLIDING` ("0").

Everything here is implemented in Rust (`intervade._native`); `simulate`, `compare`,
`metrics_table` and `SimResult` are thin Python helpers over `Scenario`, `Simulation` and
the simulator's comparison and table (those of `intervade compare`), and `intervade.plot`
draws with matplotlib (`pip install "intervade[plot]"`).
"""

from __future__ import annotations

from ._native import (
    Agent,
    AgentSpec,
    AgentState,
    Command,
    CommandBox,
    Config,
    Decision,
    Inclusion,
    Interval,
    IntervadeError,
    IntervadeWarning,
    Limits,
    Metrics,
    PavingCounts,
    Scenario,
    Secondary,
    SecondaryResult,
    Sector,
    SensedState,
    SimAgent,
    SimConfig,
    Simulation,
    StepReport,
    __version__,
    decide,
    decide_batch,
)
# The swarm façade and the per-robot decision (intervade_swarm).
from ._native import (
    AgentDecision,
    Against,
    Localiser,
    Measured,
    Message,
    Mover,
    Obstacle,
    Outcome,
    Robot,
    Swarm,
    SwarmConfig,
    sender_state,
)
from . import _native
# The replay file's reader: standard library only (a copy of it reads replays without intervade).
from . import replay
from ._simulate import METHODS, SimResult, compare, metrics_table, simulate

__all__ = [
    "METHODS",
    "Agent",
    "AgentSpec",
    "AgentState",
    "Command",
    "CommandBox",
    "Config",
    "Decision",
    "Inclusion",
    "Interval",
    "IntervadeError",
    "IntervadeWarning",
    "Limits",
    "Metrics",
    "PavingCounts",
    "Scenario",
    "Secondary",
    "SecondaryResult",
    "Sector",
    "SensedState",
    "SimAgent",
    "SimConfig",
    "SimResult",
    "Simulation",
    "StepReport",
    "__version__",
    "compare",
    "decide",
    "decide_batch",
    "metrics_table",
    "replay",
    "simulate",
    "test_sector_sector",
    # The swarm façade and the per-robot decision.
    "AgentDecision",
    "Against",
    "Localiser",
    "Measured",
    "Message",
    "Mover",
    "Obstacle",
    "Outcome",
    "Robot",
    "Swarm",
    "SwarmConfig",
    "sender_state",
]



def test_sector_sector(primary: Sector, secondary: Sector) -> Inclusion:
    return _native.test_sector_sector(primary, secondary)


# The native function's docstring; `__test__ = False` keeps pytest from collecting it as a
# test in modules that import it by name.
test_sector_sector.__doc__ = _native.test_sector_sector.__doc__
test_sector_sector.__test__ = False  # type: ignore[attr-defined]
