"""Issue 10, bad input through Python: the twins of crates/intervade-sim/tests/hardening_inputs.rs.
Every class gets an IntervadeError (a ValueError naming the field) or a TypeError, never a
PanicException (which `pytest.raises(ValueError)` would not catch), an allocation of the
asked-for size, or a silent acceptance."""

from __future__ import annotations

import warnings

import pytest

import intervade as iv

BASE = """
name = "tiny"
steps = 20
[config]
dt = 0.125
[agents]
radius = 0.5
speed_max = 2.0
holonomic = true
[layout]
kind = "circle"
count = 4
radius = 5.0
"""

LIM = iv.Limits(0.0, 2.0, 1.0, 1.0)


def parse_error(text: str) -> iv.IntervadeError:
    with pytest.raises(iv.IntervadeError) as e:
        iv.Scenario.parse(text, "foo.toml")
    return e.value


def with_config(lines: str) -> str:
    return BASE.replace("dt = 0.125", "dt = 0.125\n" + lines)


# ---- item 3: values beyond f32 that reach ORCA ----


@pytest.mark.parametrize("value", ["1e39", "3.5e38", "1e20"])
def test_a_scenario_buffer_beyond_f32_is_refused(value: str) -> None:
    e = parse_error(with_config(f"[config.interval]\nbuffer = {value}"))
    assert e.field == "config.interval.buffer"
    assert "at most" in e.reason


@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"interval": {"buffer": 1e39}}, "config.interval.buffer"),
        ({"orca": {"time_horizon": 1e39}}, "config.orca.time_horizon"),
        ({"orca": {"perturbation": 1e39}}, "config.orca.perturbation"),
        ({"sensing_range": 1e39}, "config.sensing_range"),
        ({"margin": 1e39}, "config.margin"),
        ({"dt": 1e-50, "horizon": 1e-50}, "config.dt"),
    ],
)
def test_swarm_and_sim_settings_beyond_f32_are_refused(kwargs: dict, field: str) -> None:
    for make in (iv.SwarmConfig, iv.SimConfig):
        with pytest.raises(iv.IntervadeError) as e:
            make(**kwargs)
        assert e.value.field == field, make


def test_swarm_agents_beyond_f32_are_refused() -> None:
    swarm = iv.Swarm()
    at = iv.Measured.exact(0.0, (0, 0, 0))
    with pytest.raises(iv.IntervadeError) as e:
        swarm.add_agent(1e39, iv.Limits.holonomic(2.0, 0.125), at, goal=(5, 0, 0))
    assert e.value.field == "agents[0].radius"
    with pytest.raises(iv.IntervadeError) as e:
        swarm.add_agent(0.5, iv.Limits.holonomic(1e39, 0.125), at, goal=(5, 0, 0))
    assert e.value.field == "agents[0].limits.speed_max"
    with pytest.raises(iv.IntervadeError) as e:
        swarm.add_sphere((0, 0, 0), 1e39)
    assert e.value.field == "agents[0].radius"


def test_paving_max_boxes_beyond_the_bound_is_a_value_error() -> None:
    for n in (2**62, 2**64 - 1, 2**64, 2**200):
        with pytest.raises(ValueError) as e:
            iv.Config(method="paving", max_boxes=n)
        assert "max_boxes" in str(e.value), n
    with pytest.raises(ValueError) as e:
        iv.SwarmConfig(method="paving", interval={"max_boxes": 2**62})
    assert "max_boxes" in str(e.value)


# ---- item 5: counts ----


def test_a_billion_agents_is_refused_without_allocating() -> None:
    assert (iv.Scenario.MAX_AGENTS, iv.Scenario.MAX_STEPS) == (10**6, 10**7)
    e = parse_error(BASE.replace("count = 4", "count = 1000000000"))
    assert e.field == "layout.count"
    assert "1000000" in e.reason and "1000000000" in e.reason
    e = parse_error(BASE.replace("steps = 20", "steps = 1000000000"))
    assert e.field == "steps"
    e = parse_error(with_config("[config.noise]\ndelay_steps = 18446744073709551615"))
    assert e.field == "config.noise.delay_steps"


# ---- item 7: silently accepted ----


def test_fields_of_another_kind_are_refused() -> None:
    e = parse_error(BASE + '\n[[agent]]\nkind = "random"\nposition = [0.0, 30.0, 0.0]\ngoal = [1.0, 30.0, 0.0]\n')
    assert e.field == "agent[0].goal"
    e = parse_error(BASE + '\n[[obstacle]]\nkind = "aabb"\nmin = [0.0, 30.0, 0.0]\nmax = [1.0, 31.0, 1.0]\nradius = 1.0\n')
    assert e.field == "obstacle[0].radius"


def test_an_array_where_a_table_is_expected_is_refused() -> None:
    e = parse_error(with_config("noise = [0.01, 0.0, 0]"))
    assert e.field == "config.noise"
    with pytest.raises(TypeError, match="config.interval"):
        iv.SimConfig(interval=[[8, 8, 8], 0.05])
    with pytest.raises(TypeError, match="config.orca"):
        iv.SwarmConfig(orca=[10.0, 10, 0.001])
    with pytest.raises(TypeError, match="config.noise"):
        iv.SimConfig().replace(noise=[0.01, 0.0, 0])
    d = iv.Robot(1, 0.5, LIM).announce(iv.Measured.exact(0.0, (0, 0, 0))).to_dict()
    bad = {**d, "limits": [0.0, 2.0, 1.0, 1.0, 0.5, 0.5]}
    with pytest.raises(TypeError, match="message.limits"):
        iv.Message.from_dict(bad)
    speed = d["state"]["state"]["speed"]
    bad = {**d, "state": {**d["state"], "state": {**d["state"]["state"], "speed": [speed["lo"], speed["hi"]]}}}
    with pytest.raises(TypeError, match="message.state.state.speed"):
        iv.Message.from_dict(bad)


def test_agents_that_start_in_contact_are_reported_as_a_warning() -> None:
    text = (
        BASE
        + '\n[[agent]]\nkind = "cooperative"\nposition = [0.0, 30.0, 0.0]\ngoal = [0.0, 40.0, 0.0]\n'
        + '[[agent]]\nkind = "cooperative"\nposition = [0.8, 30.0, 0.0]\ngoal = [0.8, 20.0, 0.0]\n'
    )
    with pytest.warns(iv.IntervadeWarning, match=r"agents\[4\]\.position.*agents\[5\]"):
        s = iv.Scenario.parse(text, "foo.toml")
    assert len(s.warnings) == 1 and "contact" in s.warnings[0]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for name in iv.Scenario.BUILTIN:
            assert iv.Scenario.load(name).warnings == ()


def test_an_agent_inside_an_obstacle_is_reported_and_a_goal_inside_one_refused() -> None:
    inside = (
        BASE
        + '\n[[agent]]\nkind = "cooperative"\nposition = [0.0, 30.0, 0.0]\ngoal = [0.0, 40.0, 0.0]\n'
        + '[[obstacle]]\nkind = "aabb"\nmin = [-1.0, 29.0, -1.0]\nmax = [1.0, 31.0, 1.0]\n'
    )
    with pytest.warns(iv.IntervadeWarning, match="obstacle"):
        iv.Scenario.parse(inside, "foo.toml")
    e = parse_error(BASE + '\n[[obstacle]]\nkind = "sphere"\ncenter = [5.5, 0.0, 0.0]\nradius = 2.0\n')
    assert e.field == "agents[2].goal" and "obstacle" in e.reason


def test_a_horizon_beyond_the_cores_steps_is_refused_on_load() -> None:
    text = BASE.replace("dt = 0.125", "dt = 0.125\nhorizon = 262144.0")
    text += '\n[[agent]]\nkind = "random"\nposition = [0.0, 30.0, 0.0]\n'
    e = parse_error(text)
    assert e.field == "config.horizon" and "1048576" in e.reason
    with pytest.raises(iv.IntervadeError) as err:
        iv.SwarmConfig(horizon=262144.0)
    assert err.value.field == "config.horizon"


def test_a_random_mover_sensed_far_above_its_speed_max_is_refused() -> None:
    swarm = iv.Swarm()
    with pytest.raises(iv.IntervadeError) as e:
        swarm.add_random_mover(0.5, iv.Measured.exact(0.0, (0, 0, 0), speed=50.0), LIM)
    assert e.value.field == "agents[0].state.speed"
    ok = swarm.add_random_mover(0.5, iv.Measured.exact(0.0, (0, 0, 0), speed=2.1), LIM)
    with pytest.raises(iv.IntervadeError) as e:
        swarm.set_random_mover(ok, iv.Measured.exact(0.0, (0, 0, 0), speed=50.0), LIM)
    assert e.value.field == f"agents[{ok}].state.speed"
