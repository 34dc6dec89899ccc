"""Fault verdicts (twin of crates/intervade-sim/tests/faults.rs and of the unit tests of
crates/intervade-node/src/accounting.rs): each new contact episode gives each controlled
agent in it a verdict, at fault if it was moving when the episode began, not at fault if it
was at rest (or, in a fleet, if it moved under a proof that the other, the liar, broke)."""

from __future__ import annotations

from typing import List, Tuple

import intervade as iv
from intervade.node import DecisionRecord, NodeLog, NodeSettings, Segment, account, moving_points_distance
from scenario_text import planar_circle

RADIUS = 0.5


def run(agents: List[iv.AgentSpec], steps: int) -> iv.Metrics:
    """A straight-to-goal simulation with these agents, stepped `steps` times (not stopping at
    arrival: a robot parked on its goal has arrived from the start)."""
    sim = iv.Simulation(iv.SimConfig(method="straight"))
    for a in agents:
        sim.add_agent(a)
    for _ in range(steps):
        sim.step()
    return sim.metrics()


def parked(at: Tuple[float, float, float]) -> iv.AgentSpec:
    return iv.AgentSpec.cooperative(at, at, RADIUS, iv.Limits.holonomic(2.0, 0.125))


def driving(start: Tuple[float, float, float], goal: Tuple[float, float, float]) -> iv.AgentSpec:
    return iv.AgentSpec.cooperative(start, goal, RADIUS, iv.Limits.holonomic(2.0, 0.125))


def test_a_robot_at_rest_hit_by_a_mover_is_not_at_fault() -> None:
    mover = iv.AgentSpec.constant_velocity((-5.0, 0.0, 0.0), (2.0, 0.0, 0.0), RADIUS)
    m = run([parked((0.0, 0.0, 0.0)), mover], 60)
    assert m.collisions >= 1, m
    # The mover is not controlled: it gets no verdict.
    assert m.not_at_fault_contacts >= 1 and m.at_fault_contacts == 0, m
    assert m.not_at_fault_contacts == m.collisions, m


def test_a_straight_robot_driving_into_an_obstacle_is_at_fault() -> None:
    m = run([driving((-5.0, 0.0, 0.0), (5.0, 0.0, 0.0)), iv.AgentSpec.sphere((0.0, 0.0, 0.0), 1.0)], 60)
    assert m.collisions == 1, m
    assert (m.at_fault_contacts, m.not_at_fault_contacts) == (1, 0), m


def test_a_straight_robot_driving_into_a_parked_one_is_at_fault_and_the_parked_one_not() -> None:
    m = run([driving((-5.0, 0.0, 0.0), (5.0, 0.0, 0.0)), parked((0.0, 0.0, 0.0))], 60)
    assert m.collisions == 1, m
    # One robot-robot episode, two verdicts.
    assert (m.at_fault_contacts, m.not_at_fault_contacts) == (1, 1), m
    assert m.to_dict()["at_fault_contacts"] == 1


def test_two_straight_robots_meeting_head_on_are_both_at_fault() -> None:
    m = run([driving((-5.0, 0.0, 0.0), (5.0, 0.0, 0.0)), driving((5.0, 0.0, 0.0), (-5.0, 0.0, 0.0))], 60)
    assert m.collisions == 1, m
    assert (m.at_fault_contacts, m.not_at_fault_contacts) == (2, 0), m


STOP_CIRCLE = f"""
name = "circle-stop"
[config]
horizon = 1.5
seed = 11
[config.interval]
continuation = "stop"
fallback = "brake"
[config.actual_execution]
speed = 0.6
heading = 0.8
{planar_circle(20, 6.0)}"""


def test_under_stop_the_proof_of_a_robot_braking_on_fallbacks_stays_in_force() -> None:
    # The negative control: every robot executes beyond its declared (zero) error, so proofs
    # break, during proved steps and during the braking fallbacks after them alike.
    sim = iv.Scenario.parse(STOP_CIRCLE, "circle-stop.toml").simulation()
    dt = sim.config.dt
    # Pair-steps in contact with a robot whose own decision that step was proved free: the
    # most that the step's proofs alone could cover.
    covered_by_the_step = 0
    for _ in range(120):
        before = [a.state.position for a in sim.agents]
        sim.step()
        agents = sim.agents
        velocity = [tuple((q - p) / dt for p, q in zip(before[a.id], a.state.position)) for a in agents]
        for a in agents:
            for b in agents[a.id + 1 :]:
                d = moving_points_distance(before[a.id], velocity[a.id], before[b.id], velocity[b.id], dt)
                covered_by_the_step += d < a.radius + b.radius and (a.last_proved_free or b.last_proved_free)
    m = sim.metrics()
    assert m.empty_free_set_steps > 0, m
    assert m.guarantee_violations > covered_by_the_step, (covered_by_the_step, m)


# --- the fleet's verdicts (twin of the unit tests of crates/intervade-node/src/accounting.rs)


def robot(id: int, position: Tuple[float, float, float], velocity: Tuple[float, float, float], proved_free: bool,
          lie: bool) -> NodeLog:
    """Robot `id` of radius 0.5 from `position` at `velocity` from time 0, its decision then
    proved free (or not) and applied as decided; a liar if `lie`."""
    settings = NodeSettings(clock_offset=0.0, own_offset=0.0, position_noise=0.0, tolerance=0.5, lie=lie, seed=1)
    log = NodeLog(id, 0.5, position, settings)
    log.path.append(Segment(0.0, position, velocity))
    command = (1.0, 0.0, 0.0)
    log.decisions.append(DecisionRecord(0.0, 0.0, command, command, proved_free, not proved_free, [], 0, 0.0))
    return log


def verdicts(velocity_0: Tuple[float, float, float], proved_0: bool, liar_1: bool) -> Tuple[int, int]:
    """(at fault, not at fault) of robot 1 driving at 2 m/s into robot 0, which holds
    `velocity_0` from the origin."""
    logs = [robot(0, (0.0, 0.0, 0.0), velocity_0, proved_0, False),
            robot(1, (-5.0, 0.0, 0.0), (2.0, 0.0, 0.0), False, liar_1)]
    out = account(logs, 0.0, 10.0, 20.0)
    assert out.collisions == 1, out
    return out.at_fault_contacts, out.not_at_fault_contacts


def test_a_fleet_robot_at_rest_is_not_at_fault() -> None:
    assert verdicts((0.0, 0.0, 0.0), True, False) == (1, 1)


def test_a_fleet_robot_moving_under_a_proof_the_liar_broke_is_not_at_fault() -> None:
    slow = (0.0, 0.1, 0.0)
    assert verdicts(slow, True, True) == (1, 1), "the liar alone is at fault"
    assert verdicts(slow, True, False) == (2, 0), "no liar: both moved"
    assert verdicts(slow, False, True) == (2, 0), "no proof in force: both moved"
