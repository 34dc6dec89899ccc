"""The simulator from Python (twin of crates/intervade-sim's doc example and tests): the
façade, scenarios, `simulate` and `compare` on tiny runs."""

from __future__ import annotations

import math

import numpy as np
import pytest

import intervade as iv

TINY = """
name = "tiny"
description = "two planar robots crossing, one pillar"
steps = 120

[config]
dt = 0.125
horizon = 0.25
method = "bisect"
seed = 3

[agents]
radius = 0.4
speed_max = 2.0
holonomic = true
planar = true

[[agent]]
kind = "cooperative"
position = [-4.0, 0.0, 0.0]
goal = [4.0, 0.0, 0.0]

[[agent]]
kind = "cooperative"
position = [0.0, -4.0, 0.0]
goal = [0.0, 4.0, 0.0]

[[obstacle]]
kind = "sphere"
center = [1.5, 1.5, 0.0]
radius = 0.5
"""


def _cluster(config: iv.SimConfig) -> iv.Simulation:
    sim = iv.Simulation(config)
    limits = iv.Limits.holonomic(2.0, 0.125)
    for k in range(10):
        p = (1.5 * k, 0.0, 0.0)
        sim.add_agent(iv.AgentSpec.cooperative(p, (p[0], 10.0, 0.0), 0.5, limits))
    return sim


def test_orca_keeps_only_its_own_nearest_and_says_when_that_cuts() -> None:
    # Twin of crates/intervade-sim/tests/api.rs: ORCA reads its nearest orca.max_neighbours.
    def orca(k: int) -> iv.SimConfig:
        return iv.SimConfig(method="orca", horizon=0.25, orca={"max_neighbours": k})

    assert _cluster(orca(1)).step().neighbour_cap_hits > 0
    assert _cluster(orca(10)).step().neighbour_cap_hits == 0
    assert _cluster(iv.SimConfig(horizon=0.25, max_neighbours=1)).step().neighbour_cap_hits > 0


def test_facade_like_the_rust_doc_example() -> None:
    sim = iv.Simulation(iv.SimConfig(method="bisect"))
    limits = iv.Limits.holonomic(2.0, 0.125)
    a = sim.add_agent(iv.AgentSpec.cooperative((-5.0, 0.0, 0.0), (5.0, 0.0, 0.0), 0.5, limits))
    b = sim.add_agent(iv.AgentSpec.cooperative((5.0, 0.0, 0.0), (-5.0, 0.0, 0.0), 0.5, limits))
    c = sim.add_agent(iv.AgentSpec.sphere((0.0, 3.0, 0.0), 1.0))
    assert (a, b, c) == (0, 1, 2)
    r = sim.step()
    assert r.step == 0 and r.time == pytest.approx(0.125) and r.guarantee_violations == 0
    metrics = sim.run(100)
    assert metrics.guarantee_violations == 0 and metrics.collisions == 0
    # Head-on with a pillar aside: both pass each other and arrive, which ends the run early.
    assert metrics.reached == 2 and sim.all_reached()
    assert sim.steps_done == metrics.steps <= 101 and sim.time == pytest.approx(metrics.steps * 0.125)
    assert [g.kind for g in sim.agents] == ["cooperative", "cooperative", "sphere"]
    assert sim.states().shape == (3, 6) and sim.positions().shape == (3, 3)
    np.testing.assert_array_equal(sim.states()[:, :3], sim.positions())
    assert sim.radii().tolist() == [0.5, 0.5, 1.0]
    t = sim.trajectories()
    assert t.shape == (metrics.steps + 1, 3, 3)
    np.testing.assert_array_equal(t[-1], sim.positions())
    np.testing.assert_array_equal(t[0, 0], [-5.0, 0.0, 0.0])
    s = sim.series()
    assert set(s) == {"min_separation_ratio", "mean_decision_us", "wall_time_s", "rounds", "collisions", "fallbacks"}
    assert all(len(v) == metrics.steps for v in s.values())
    assert sim.agents[0].last_command is not None and sim.agents[2].last_command is None
    assert sim.config.method == "bisect"
    assert "Simulation(" in repr(sim)


def test_agent_specs() -> None:
    lim = iv.Limits(0.0, 2.0, 2.0, 2.0)
    specs = [
        iv.AgentSpec.cooperative((0, 0, 0), (5, 0, 0), 0.5, lim),
        iv.AgentSpec.random((0, 5, 0), 1.0, 0.5, lim),
        iv.AgentSpec.constant_velocity((0, -5, 0), (1, 0, 0), 0.5),
        iv.AgentSpec.waypoints([(0.0, (5, 5, 0)), (1.0, (5, 6, 0))], 0.5),
        iv.AgentSpec.sphere((9, 9, 0), 1.0),
        iv.AgentSpec.aabb((10, -1, -1), (12, 1, 1)),
    ]
    assert [s.kind for s in specs] == ["cooperative", "random", "constant_velocity", "waypoints", "sphere", "aabb"]
    assert specs[0].goal == (5.0, 0.0, 0.0) and specs[1].goal is None
    assert specs[5].aabb_corners == ((10.0, -1.0, -1.0), (12.0, 1.0, 1.0)) and specs[5].position == (11.0, 0.0, 0.0)
    assert isinstance(specs[3].to_dict(), dict)
    sim = iv.Simulation()
    ids = [sim.add_agent(s) for s in specs]
    assert ids == list(range(6))
    sim.run(8)
    assert sim.agents[5].aabb_corners is not None


def test_sim_config() -> None:
    c = iv.SimConfig()
    assert (c.method, c.dt, c.strategy, c.record_trajectories) == ("bisect", 0.125, "goal_directed", True)
    d = c.to_dict()
    assert iv.SimConfig(**d) == c
    p = c.replace(method="potential_field", noise={"position": 0.05}, interval={"eps": 0.1})
    assert p.method == "potential-field"
    assert p.noise["position"] == 0.05 and p.noise["velocity"] == 0.0
    assert p.interval["eps"] == 0.1 and p.interval["steps"] == [8, 8, 8]
    assert iv.SimConfig(seed=7, max_rounds=2).seed == 7


def test_scenarios_load() -> None:
    assert "table1" in iv.Scenario.BUILTIN and "sphere" in iv.Scenario.BUILTIN
    sc = iv.Scenario.load("table1")
    assert sc.name == "table1" and sc.file == "<builtin>/table1.toml" and sc.max_steps == 20
    assert len(sc.agents) == 6 and sc.config.dt == 1.0
    assert iv.Scenario.builtin_text("table1").startswith("#") and iv.Scenario.builtin_text("nope") is None
    small = sc.replace(max_steps=3, name="t1")
    assert small.max_steps == 3 and small.name == "t1" and sc.max_steps == 20
    assert small.simulation().run(small.max_steps).steps == 3


def test_pedestrians_and_fast_intruders() -> None:
    assert {"pedestrians", "intruders-fast"} <= set(iv.Scenario.BUILTIN)
    sc = iv.Scenario.load("pedestrians")
    kinds = [a.kind for a in sc.agents]
    assert kinds.count("walker") == 10 and kinds.count("cooperative") == 90
    walkers = [a for a in sc.agents if a.kind == "walker"]
    for w in walkers:
        # A pedestrian ([movers]) has no goal to reach: it is no robot.
        assert w.radius == 0.3 and w.goal is None and abs(w.position[1]) > 5.0
        assert (w.limits.speed_max, w.limits.accel_max, w.limits.yaw_rate_max) == (1.4, 1.5, 3.0)
    robot = sc.agents[0]
    assert robot.kind == "cooperative" and robot.radius == 0.4 and robot.limits.speed_max == 1.5
    # A few robots and pedestrians: the pedestrians walk, within their top speed.
    small = sc.replace(agents=sc.agents[:6] + walkers[:2], max_steps=40)
    sim = small.simulation()
    sim.run(small.max_steps)
    for a in sim.agents:
        if a.kind == "walker":
            assert a.path_length > 3.0 and a.state.speed <= 1.4
    fast = iv.Scenario.load("intruders-fast")
    slow = iv.Scenario.load("intruders")
    assert [a.position for a in fast.agents] == [a.position for a in slow.agents]
    intruders = [a for a in fast.agents if a.kind == "random"]
    assert len(intruders) == 10
    assert all((a.limits.speed_max, a.limits.accel_max) == (4.0, 4.0) for a in intruders)
    assert all(a.limits.speed_max == 2.0 for a in fast.agents if a.kind == "cooperative")


def test_scenario_from_text_and_file(tmp_path) -> None:
    sc = iv.Scenario.parse(TINY, "tiny.toml")
    assert sc.name == "tiny" and [a.kind for a in sc.agents] == ["cooperative", "cooperative", "sphere"]
    path = tmp_path / "tiny.toml"
    path.write_text(TINY)
    assert iv.Scenario.load(path).name == "tiny"
    assert iv.Scenario.load(str(path)).file == str(path)


def test_simulate_tiny() -> None:
    r = iv.simulate(iv.Scenario.parse(TINY, "tiny.toml"))
    m = r.metrics
    assert r.scenario == "tiny" and r.method == "bisect"
    assert m.agents == 2 and m.collisions == 0 and m.guarantee_violations == 0 and m.reached == 2
    assert r.trajectories.shape == (m.steps + 1, 3, 3)
    assert r.kinds == ["cooperative", "cooperative", "sphere"]
    np.testing.assert_array_equal(r.goals[0], [4.0, 0.0, 0.0])
    assert np.isnan(r.goals[2]).all()
    assert r.times.shape == (m.steps,) and r.series["wall_time_s"].shape == (m.steps,)
    d = m.to_dict()
    assert set(d) == {k for k in dir(m) if not k.startswith("_") and k not in ("to_dict", "without_timings")}
    assert all(getattr(m, k) == v for k, v in d.items())


def test_simulate_overrides_and_determinism() -> None:
    sc = iv.Scenario.parse(TINY, "tiny.toml")
    a = iv.simulate(sc, "paving", seed=5, steps=40, record_trajectories=False, horizon=0.5)
    b = iv.simulate(sc, "paving", seed=5, steps=40, record_trajectories=False, horizon=0.5)
    assert a.method == "paving" and a.metrics.steps == 40
    assert a.trajectories.shape == (1, 3, 3)
    assert a.metrics.without_timings() == b.metrics.without_timings()


def test_compare_tiny() -> None:
    sc = iv.Scenario.parse(TINY, "tiny.toml")
    results = iv.compare(sc, ["bisect", "orca", "straight", "bisect"], steps=60)
    assert list(results) == ["bisect", "orca", "straight"]
    assert all(r.metrics.method == m for m, r in results.items())
    assert results["bisect"].metrics.guarantee_violations == 0
    table = iv.metrics_table(results)
    assert table.count("\n") == 5 and "| orca |" in table
    assert iv.METHODS == ("seed", "bisect", "paving", "orca", "potential-field", "straight")


# Twins of crates/intervade-sim/src/compare.rs and metrics_table.rs, and of the CLI's
# compare tests: one comparison and one table for both.
def test_compare_defaults_to_the_simulators_methods() -> None:
    sc = iv.Scenario.parse(TINY, "tiny.toml")
    results = iv.compare(sc, steps=2, record_trajectories=False)
    assert list(results) == ["bisect", "orca", "potential-field", "straight"]
    assert list(iv.compare(sc, ["potential_field"], steps=1)) == ["potential-field"]
    with pytest.raises(iv.IntervadeError, match="methods"):
        iv.compare(sc, ["bisect", "rrt"], steps=1)


def test_compare_each_method_once_with_the_same_seed() -> None:
    sc = iv.Scenario.parse(TINY, "tiny.toml")
    runs = iv.compare(sc, ["bisect", "straight", "bisect", "orca"], steps=30, seed=9, record_trajectories=False)
    assert list(runs) == ["bisect", "straight", "orca"]
    for m, r in runs.items():
        assert r.method == m and r.metrics.steps <= 30 and r.trajectories.shape[0] == 1
        assert (r.metrics.scenario, r.metrics.agents) == ("tiny", 2)
    alone = iv.compare(sc, ["orca"], steps=30, seed=9)["orca"]
    assert alone.metrics.without_timings() == runs["orca"].metrics.without_timings()
    assert alone.trajectories.shape[0] == alone.steps + 1
    # A comparison's run is the run `simulate` makes.
    direct = iv.simulate(sc, "orca", steps=30, seed=9)
    assert direct.metrics.without_timings() == alone.metrics.without_timings()


def test_metrics_table_columns_and_cells() -> None:
    sc = iv.Scenario.parse(TINY, "tiny.toml")
    runs = iv.compare(sc, ["bisect", "straight"], steps=40, record_trajectories=False)
    md = iv.metrics_table(runs).splitlines()
    assert md[0] == ("| method | agents | steps | collisions | guarantee violations | at fault | not at fault "
                     "| min sep ratio | reached | makespan (s) | path ratio | empty free set | µs/agent-step median "
                     "| µs/agent-step p99 | CPU µs/agent-step | of it decisions | accounting CPU µs | wall (s) |")
    assert md[1] == "| " + " | ".join(["---"] * 18) + " |"
    assert len(md) == 4
    for line, m in zip(md[2:], (r.metrics for r in runs.values())):
        cells = line.strip("| ").split(" | ")
        assert cells[:5] == [m.method, str(m.agents), str(m.steps), str(m.collisions), str(m.guarantee_violations)]
        assert cells[5:7] == [str(m.at_fault_contacts), str(m.not_at_fault_contacts)]
        assert cells[8] == f"{100 * m.reached_fraction:.1f}%"
        assert cells[9] == (f"{m.makespan_s:.2f}" if m.reached > 0 else "-")
        assert cells[11] == str(m.empty_free_set_steps)
        assert cells[14] == f"{m.cpu_us_per_agent_step:.1f}" and cells[16] == f"{m.cpu_us_accounting:.1f}"
        assert m.cpu_us_per_agent_step >= m.cpu_us_decisions >= 0.0
    text = iv.metrics_table([r.metrics for r in runs.values()], markdown=False).splitlines()
    assert text[0].split()[:3] == ["method", "agents", "steps"]
    assert set(text[1]) == {"-", " "} and len(text) == 4
    assert text[2].startswith("bisect ") and text[3].startswith("straight ")
    with pytest.raises(TypeError, match="rows"):
        iv.metrics_table([1, 2])


def test_obstacles_scenario_without_contact_and_few_fallbacks() -> None:
    """Twin of crates/intervade-sim/tests/obstacles_fallback.rs: the standard obstacles run
    (bisect, seed 1, 800 steps) has no contact and at most 60 steps in the fallback."""
    m = iv.simulate("obstacles", "bisect", seed=1, steps=800, record_trajectories=False).metrics
    assert m.collisions == 0 and m.guarantee_violations == 0, m
    assert m.empty_free_set_steps <= 60, m


def test_simulate_by_name() -> None:
    r = iv.simulate("table1", steps=4)
    assert r.scenario == "table1" and r.metrics.steps == 4
    with pytest.raises(TypeError):
        iv.simulate(3)


# Twins of crates/intervade-sim/tests/antipodal_swap.rs: dense antipodal swaps, every robot
# through the centre at once; all arrive, with no collision and no empty free set.
SWAP = """
name = "swap"
[config]
horizon = {horizon}
seed = 3
goal_tolerance = 1.5
{interval}
[agents]
radius = 1.5
speed_max = 2.0
{limits}
[layout]
kind = "sphere"
count = 60
radius = 12.0
"""
LIMITED = ("accel_max = 1.0\nyaw_rate_max = 1.0\npitch_rate_max = 0.5\npitch_max = 1.0471975511965976")


def check_swap(text: str, steps: int) -> None:
    m = iv.simulate(iv.Scenario.parse(text, "swap.toml"), steps=steps, record_trajectories=False).metrics
    assert m.collisions == 0 and m.empty_free_set_steps == 0, m
    assert m.reached == m.agents == 60, m
    assert m.min_separation_ratio < 1.1, "the swap must be dense"


def test_holonomic_swap_arrives_with_one_step_proofs() -> None:
    check_swap(SWAP.format(horizon=0.125, interval="", limits="holonomic = true"), 600)


def test_limited_swap_arrives_with_braking_proofs() -> None:
    text = SWAP.format(horizon=2.25, interval='[config.interval]\ncontinuation = "brake"', limits=LIMITED)
    check_swap(text, 800)


def test_cpu_per_agent_step_is_the_sum_of_its_phases() -> None:
    # Twin of cpu_per_agent_step_is_the_sum_of_its_phases (crates/intervade-sim/tests/api.rs).
    m = iv.simulate(iv.Scenario.parse(TINY, "tiny.toml"), steps=40).metrics
    parts = [m.cpu_us_broad_phase, m.cpu_us_protocol, m.cpu_us_decisions, m.cpu_us_simulator]
    assert all(x >= 0.0 and math.isfinite(x) for x in [*parts, m.cpu_us_accounting])
    assert m.cpu_us_per_agent_step == pytest.approx(sum(parts), rel=1e-9, abs=1e-9)
    assert m.cpu_us_decisions > 0.0
    z = m.without_timings()
    assert (z.cpu_us_per_agent_step, z.cpu_us_accounting) == (0.0, 0.0)
