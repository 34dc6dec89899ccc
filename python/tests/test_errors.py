"""Bad input raises Python exceptions that name the field and the reason: IntervadeError (a
ValueError with `field` and `reason`) for bad values, TypeError for wrong types; never a
crash or a PanicException (which would escape `pytest.raises(Exception)`)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import intervade as iv

NAN, INF = float("nan"), float("inf")
LIM = iv.Limits(0.0, 2.0, 4.0, 1.5)
STATE = iv.AgentState((0, 0, 0), 1.0)
AGENT = iv.Agent(STATE, LIM, 0.5)
CMD = iv.Command(1.0, 0.0)

# (what, call, field named in the error)
BAD_VALUES = [
    ("negative speed_max", lambda: iv.Limits(0, -1, 1, 1), "limits.speed_max"),
    ("NaN accel", lambda: iv.Limits(0, 1, NAN, 1), "limits.accel_max"),
    ("inf yaw rate", lambda: iv.Limits(0, 1, 1, INF), "limits.yaw_rate_max"),
    ("speed_min above speed_max", lambda: iv.Limits(2, 1, 1, 1), "limits.speed_min"),
    ("pitch_max above pi/2", lambda: iv.Limits(0, 1, 1, 1, 0, 2.0), "limits.pitch_max"),
    ("holonomic dt 0", lambda: iv.Limits.holonomic(2.0, 0.0), "dt"),
    ("NaN position", lambda: iv.AgentState((0, NAN, 0)), "state.position"),
    ("inf position", lambda: iv.AgentState((INF, 0, 0)), "state.position"),
    ("negative speed", lambda: iv.AgentState((0, 0, 0), -1.0), "state.speed"),
    ("pitch beyond pi/2", lambda: iv.AgentState((0, 0, 0), 1.0, 0.0, 2.0), "state.pitch"),
    ("position of 2", lambda: iv.AgentState((0, 0)), "state.position"),
    ("position of 4", lambda: iv.AgentState((0, 0, 0, 0)), "state.position"),
    ("negative radius", lambda: iv.Agent(STATE, LIM, -0.1), "agent.radius"),
    ("NaN radius", lambda: iv.Agent(STATE, LIM, NAN), "agent.radius"),
    ("admissible dt 0", lambda: AGENT.admissible(0.0), "dt"),
    ("NaN command", lambda: iv.Command(NAN, 0.0), "command.speed"),
    ("negative command speed", lambda: iv.Command(-1.0, 0.0), "command.speed"),
    ("toward with dt 0", lambda: iv.Command.toward((0, 0, 0), (1, 0, 0), 1.0, 0.0), "dt"),
    ("toward a NaN goal", lambda: iv.Command.toward((0, 0, 0), (NAN, 0, 0), 1.0, 0.1), "goal"),
    ("empty interval", lambda: iv.Interval(2.0, 1.0), "interval"),
    ("NaN interval", lambda: iv.Interval(NAN), "interval"),
    ("inf interval", lambda: iv.Interval(0.0, INF), "interval"),
    ("empty speed interval", lambda: iv.CommandBox((1.0, 0.5), 0.0), "command_box.speed"),
    ("interval of 3", lambda: iv.CommandBox((0.0, 0.5, 1.0), 0.0), "command_box.speed"),
    ("negative speeds", lambda: iv.CommandBox((-1.0, 0.5), 0.0), "command_box.speed"),
    ("yaw span above 2 pi", lambda: iv.CommandBox(1.0, (0.0, 7.0)), "command_box.yaw"),
    ("sector with empty range", lambda: iv.Sector((0, 0, 0), (1.0, 0.5), 0.0), "sector.range"),
    ("sector with NaN origin", lambda: iv.Sector((NAN, 0, 0), (0.5, 1.0), 0.0), "sector.origin"),
    ("sphere radius negative", lambda: iv.Secondary.sphere((1, 0, 0), -0.5), "secondary.radius"),
    ("sphere NaN centre", lambda: iv.Secondary.sphere((NAN, 0, 0), 0.5), "obstacle.position"),
    ("empty aabb", lambda: iv.Secondary.aabb((1, 1, 1), (0, 2, 2)), "obstacle.aabb"),
    ("empty velocity interval", lambda: iv.Secondary.constant_velocity((0, 0, 0), [(1, 0), 0, 0], 0.5),
     "constant_velocity.velocity.x"),
    ("no waypoints", lambda: iv.Secondary.waypoints([], 0.5), "waypoints"),
    ("waypoints back in time", lambda: iv.Secondary.waypoints([(1.0, (0, 0, 0)), (0.5, (1, 0, 0))], 0.5), "waypoints.t"),
    ("waypoint of 2", lambda: iv.Secondary.waypoints([(1.0, (0, 0))], 0.5), "waypoints[0].position"),
    ("random dt 0", lambda: iv.Secondary.random(STATE, LIM, 0.0, 0.5), "random.dt"),
    ("sensed negative speed", lambda: iv.SensedState((0, 0, 0), (-1.0, 1.0), 0.0), "sensed.speed"),
    ("sensed empty yaw", lambda: iv.SensedState((0, 0, 0), 1.0, (1.0, 0.0)), "sensed.yaw"),
    ("unknown strategy", lambda: iv.Config(strategy="closest"), "config.strategy"),
    ("unknown method", lambda: iv.Config(method="rrt"), "config.method"),
    ("unknown fallback", lambda: iv.Config(fallback="panic"), "config.fallback"),
    ("unknown continuation", lambda: iv.Config(continuation="coast"), "config.continuation"),
    ("continuation spelled as the Rust variant", lambda: iv.Config(continuation="Brake"), "config.continuation"),
    ("negative dt", lambda: iv.Config(dt=-0.1), "config.dt"),
    ("horizon below dt", lambda: iv.Config(dt=0.2, horizon=0.1), "config.horizon"),
    ("negative margin", lambda: iv.Config(margin=-1.0), "config.margin"),
    ("negative steps", lambda: iv.Config(steps=(1, -1, 1)), "config.steps"),
    ("too many steps", lambda: iv.Config(steps=(65, 1, 1)), "config.method.steps"),
    ("paving eps 0", lambda: iv.Config(method="paving", eps=0.0), "config.method.eps"),
    ("no paving boxes", lambda: iv.Config(method="paving", max_boxes=0), "config.method.max_boxes"),
    ("grid 0", lambda: iv.Config(grid=0), "config.grid"),
    ("time slices 0", lambda: iv.Config(time_slices=0), "config.time.max_slices"),
    ("horizon beyond 2^20 steps of a random mover",
     lambda: iv.decide(AGENT, CMD, [iv.Secondary.random(iv.AgentState((1, 0, 0)), LIM, 1e-6, 0.5)],
                       iv.Config(horizon=2.0)), "horizon"),
    ("sim config negative dt", lambda: iv.SimConfig(dt=-1.0), "config.dt"),
    ("sim config unknown method", lambda: iv.SimConfig(method="rrt"), "config.method"),
    ("sim config unknown field", lambda: iv.SimConfig(colour="red"), "config"),
    ("sim config unknown nested field", lambda: iv.SimConfig(noise={"colour": 1}), "config.noise"),
    ("sim config NaN", lambda: iv.SimConfig(margin=NAN), "config.margin"),
    ("unknown scenario", lambda: iv.Scenario.load("no/such/scenario.toml"), ""),
    ("bad TOML", lambda: iv.Scenario.parse("name = ", "bad.toml"), None),
    ("scenario negative radius", lambda: iv.Scenario.parse('name = "x"\n[agents]\nradius = -1.0\n[layout]\nkind = "circle"\n'
                                                           'count = 2\nradius = 5.0\n', "x.toml"), "agents.radius"),
]


@pytest.mark.parametrize("what,call,field", BAD_VALUES, ids=[b[0] for b in BAD_VALUES])
def test_bad_values_raise_value_errors_naming_the_field(what, call, field) -> None:
    with pytest.raises(ValueError) as e:
        call()
    assert isinstance(e.value, iv.IntervadeError), f"{what}: {type(e.value)} {e.value}"
    assert e.value.reason and e.value.reason in str(e.value)
    if field is not None:
        assert e.value.field == field or (field and e.value.field.startswith(field)), f"{what}: {e.value.field!r}"


BAD_TYPES = [
    ("position a string", lambda: iv.AgentState("abc"), "state.position"),
    ("position a number", lambda: iv.AgentState(1.0), "state.position"),
    ("coordinate a string", lambda: iv.AgentState((0, "a", 0)), "state.position"),
    ("speed a string", lambda: iv.AgentState((0, 0, 0), "fast"), "speed"),
    ("limits a dict", lambda: iv.Agent(STATE, {"speed_max": 1.0}, 0.5), "limits"),
    ("interval a string", lambda: iv.CommandBox("fast", 0.0), "command_box.speed"),
    ("interval a dict", lambda: iv.CommandBox({}, 0.0), "command_box.speed"),
    ("random state a tuple", lambda: iv.Secondary.random((0, 0, 0), LIM, 0.1, 0.5), "state"),
    ("secondaries not a list", lambda: iv.decide(AGENT, CMD, 3), "secondaries"),
    ("secondary not a Secondary", lambda: iv.decide(AGENT, CMD, [iv.Secondary.sphere((5, 0, 0), 1), "x"]),
     "secondaries[1]"),
    ("config not a Config", lambda: iv.decide(AGENT, CMD, [], "bisect"), "config"),
    ("cost not callable", lambda: iv.decide(AGENT, CMD, [], cost=3), "cost"),
    ("dt a string", lambda: iv.Config(dt="0.1"), "dt"),
    ("refine a string", lambda: iv.Config(refine="yes"), "refine"),
    ("continuation not a string", lambda: iv.Config(continuation=1), "continuation"),
    ("brakes_after a string", lambda: iv.Secondary.cooperative(STATE, LIM, 0.1, 0.5, brakes_after="yes"), "brakes_after"),
    ("sim config wrong type", lambda: iv.SimConfig(dt="fast"), "config.dt"),
    ("states a string", lambda: iv.decide_batch("abc", LIM), "states"),
]


@pytest.mark.parametrize("what,call,field", BAD_TYPES, ids=[b[0] for b in BAD_TYPES])
def test_wrong_types_raise_type_errors_naming_the_field(what, call, field) -> None:
    with pytest.raises(TypeError) as e:
        call()
    # The field is in the message, or for pyo3's own argument conversion in the note it adds
    # ("while processing 'speed'", shown in tracebacks).
    text = " ".join([str(e.value), *getattr(e.value, "__notes__", [])])
    assert field in text, f"{what}: {text}"


def test_unknown_continuation_lists_the_accepted_values() -> None:
    with pytest.raises(iv.IntervadeError) as e:
        iv.Config(continuation="coast")
    assert e.value.field == "config.continuation"
    assert "coast" in e.value.reason and "hold, brake" in e.value.reason


def test_cost_errors_propagate() -> None:
    near = [iv.Secondary.sphere((1.0, 0.5, 0), 0.2)]

    def boom(c):
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError, match="boom"):
        iv.decide(AGENT, CMD, near, cost=boom)
    with pytest.raises(iv.IntervadeError, match="NaN") as e:
        iv.decide(AGENT, CMD, near, cost=lambda c: NAN)
    assert e.value.field == "cost"
    with pytest.raises(TypeError, match="cost"):
        iv.decide(AGENT, CMD, near, cost=lambda c: "cheap")


def test_batch_bad_input() -> None:
    ok = np.zeros((2, 6))
    ok[1, 0] = 10.0
    with pytest.raises(iv.IntervadeError, match="columns"):
        iv.decide_batch(np.zeros((2, 5)), LIM)
    bad = ok.copy()
    bad[1, 1] = NAN
    with pytest.raises(iv.IntervadeError) as e:
        iv.decide_batch(bad, LIM)
    assert e.value.field == "states[1].state.position"
    bad = ok.copy()
    bad[0, 3] = -1.0
    with pytest.raises(iv.IntervadeError) as e:
        iv.decide_batch(bad, LIM)
    assert e.value.field == "states[0].state.speed"
    with pytest.raises(iv.IntervadeError) as e:
        iv.decide_batch(np.hstack([ok, -np.ones((2, 1))]), LIM)
    assert e.value.field == "states[0].agent.radius"
    with pytest.raises(iv.IntervadeError, match="shape"):
        iv.decide_batch(ok, LIM, preferred=np.zeros((3, 3)))
    with pytest.raises(TypeError):
        iv.decide_batch(np.zeros(6), LIM)


def test_simulation_errors() -> None:
    sim = iv.Simulation()
    with pytest.raises(iv.IntervadeError) as e:
        sim.add_agent(iv.AgentSpec.sphere((0, 0, 0), -1.0))
    assert "radius" in e.value.field
    a = sim.add_agent(iv.AgentSpec.cooperative((0, 0, 0), (1, 0, 0), 0.5, iv.Limits.holonomic(2.0, 0.125)))
    with pytest.raises(iv.IntervadeError, match="no such agent"):
        sim.set_goal(7, (0, 0, 0))
    with pytest.raises(iv.IntervadeError):
        sim.set_goal(a, (NAN, 0, 0))
    sim.step()
    with pytest.raises(iv.IntervadeError, match="before the first step"):
        sim.add_agent(iv.AgentSpec.sphere((5, 0, 0), 1.0))


def test_scenario_errors_name_the_file() -> None:
    with pytest.raises(iv.IntervadeError) as e:
        iv.Scenario.parse("name = ", "bad.toml")
    assert e.value.file == "bad.toml" and str(e.value).startswith("bad.toml: ")
    with pytest.raises(iv.IntervadeError) as e:
        iv.Scenario.load("no/such/scenario.toml")
    assert "standard scenarios" in e.value.reason
    assert iv.IntervadeError.__mro__[1] is ValueError


@pytest.mark.parametrize("big", [0.0, -0.0, 1e-310, 1.0, 1e10, 1e300, 1.7e308])
def test_extreme_finite_values_never_crash(big: float) -> None:
    """Huge, tiny and subnormal (finite) values give a decision or an IntervadeError: never a
    panic (a PanicException is a BaseException and would fail this test)."""
    for radius in (0.0, 1e-300, 1e300):
        try:
            lim = iv.Limits(0.0, abs(big), abs(big), abs(big), abs(big), min(abs(big), 1.5))
            agent = iv.Agent(iv.AgentState((big, -big, 0), abs(big), big), lim, radius)
            around = [
                iv.Secondary.sphere((big, big, big), radius),
                iv.Secondary.random(iv.AgentState((0, big, 0), abs(big)), lim, 0.125, radius),
                iv.Secondary.constant_velocity((0, 0, 0), (big, big, big), radius),
                iv.Secondary.waypoints([(0.0, (big, 0, 0)), (max(abs(big), 1.0), (0, big, 0))], radius, abs(big)),
                iv.Secondary.aabb((-abs(big),) * 3, (abs(big),) * 3),
            ]
        except iv.IntervadeError:
            continue
        for method in ("seed", "bisect", "paving"):
            for horizon in (0.125, 1.0):
                config = iv.Config(method=method, horizon=horizon, max_boxes=32)
                for cost in (None, lambda c: c.speed):
                    try:
                        d = iv.decide(agent, iv.Command(abs(big), big), around, config, cost=cost)
                        assert isinstance(d.proved_free, bool)
                    except iv.IntervadeError:
                        pass
        try:
            iv.decide_batch([[big, 0, 0, abs(big), big, 0], [0, big, 0, abs(big), 0, 0]], lim, iv.Config(horizon=0.5))
        except iv.IntervadeError:
            pass
    # The width 2e308 overflows: its upper bound is +inf, never a wrong finite value.
    assert iv.Interval(-1e308, 1e308).width == math.inf
