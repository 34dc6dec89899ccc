//! The façade: agents, goals, caps, read-back and the metrics' JSON keys.

use intervade::Vec3;
use intervade_sim::{holonomic, AgentSpec, IntervalParams, MethodKind, Preference, SimConfig, Simulation};

fn cluster(max_neighbours: usize) -> Simulation {
    cluster_with(SimConfig { max_neighbours, horizon: 0.25, ..SimConfig::default() })
}

fn cluster_with(config: SimConfig) -> Simulation {
    let mut sim = Simulation::new(config).unwrap();
    let l = holonomic(2.0, 0.125);
    for k in 0..10 {
        let p = Vec3::new(1.5 * k as f64, 0.0, 0.0);
        sim.add_agent(AgentSpec::cooperative(p, p + Vec3::new(0.0, 10.0, 0.0), 0.5, l)).unwrap();
    }
    sim
}

#[test]
fn neighbour_cap_hits_are_counted_not_hidden() {
    // Neighbours 1.5 m apart within a 2 m reach: the inner agents have two, one is kept.
    let mut capped = cluster(1);
    let r = capped.step().unwrap();
    assert!(r.neighbour_cap_hits > 0);
    assert_eq!(capped.metrics().neighbour_cap_hits, r.neighbour_cap_hits);
    let mut free = cluster(32);
    assert_eq!(free.step().unwrap().neighbour_cap_hits, 0);
}

#[test]
fn orca_keeps_only_its_own_nearest_and_says_when_that_cuts() {
    // ORCA reads its nearest `orca.max_neighbours`: with 1 of them, the inner agents' second
    // interacting neighbour is cut, although `max_neighbours` would keep 32.
    let orca = |k: usize| {
        let mut config = SimConfig { method: MethodKind::Orca, horizon: 0.25, ..SimConfig::default() };
        config.orca.max_neighbours = k;
        config
    };
    assert_eq!(orca(1).swarm().movers_read(), 1);
    let goal = IntervalParams { preference: Preference::Goal, ..IntervalParams::default() };
    assert_eq!(
        SimConfig { interval: goal, ..SimConfig::default() }.swarm().movers_read(),
        32,
        "the look-ahead reads all"
    );
    assert!(cluster_with(orca(1)).step().unwrap().neighbour_cap_hits > 0);
    assert_eq!(cluster_with(orca(10)).step().unwrap().neighbour_cap_hits, 0);
}

#[test]
fn agents_reach_goals_and_metrics_say_so() {
    let mut sim = cluster(32);
    let m = sim.run(400).unwrap();
    assert_eq!(m.reached, 10, "{m:#?}");
    assert_eq!(m.reached_fraction, 1.0);
    let tolerance = sim.config().goal_tolerance;
    assert!(m.makespan_s >= (10.0 - tolerance) / 2.0, "10 m less the goal tolerance at 2 m/s: {}", m.makespan_s);
    // A straight run that stops at the goal tolerance covers 10 m less the tolerance.
    assert!(m.path_ratio.unwrap() >= (10.0 - tolerance) / 10.0, "{:?}", m.path_ratio);
    assert_eq!(m.steps, sim.steps_done());
    assert!(sim.all_reached());
    for a in sim.agents() {
        assert!((a.state.position - a.goal.unwrap()).norm() <= sim.config().goal_tolerance);
    }
    // One trajectory per agent, one point per step plus the start.
    assert!(sim.trajectories().iter().all(|t| t.len() == m.steps + 1));
    assert_eq!(sim.series().min_separation_ratio.len(), m.steps);
}

#[test]
fn goals_and_agents_are_checked() {
    let mut sim = cluster(32);
    let obstacle = sim.add_agent(AgentSpec::sphere(Vec3::new(0.0, 5.0, 0.0), 1.0)).unwrap();
    assert!(sim.set_goal(obstacle, Vec3::ZERO).is_err(), "an obstacle has no goal");
    let e = sim.set_goal(0, Vec3::new(f64::NAN, 0.0, 0.0)).unwrap_err();
    assert_eq!(e.field, "agents[0].goal");
    sim.set_goal(0, Vec3::new(0.0, -10.0, 0.0)).unwrap();
    let e = sim.add_agent(AgentSpec::sphere(Vec3::ZERO, -1.0)).unwrap_err();
    assert_eq!(e.to_string(), "agents[11].radius: must be non-negative");
    sim.step().unwrap();
    assert!(sim.add_agent(AgentSpec::sphere(Vec3::ZERO, 1.0)).is_err(), "no agent after the first step");
}

#[test]
fn metrics_json_keys_are_the_documented_ones() {
    let mut sim = cluster(32);
    sim.run(3).unwrap();
    let json = serde_json::to_value(sim.metrics()).unwrap();
    for key in [
        "method",
        "scenario",
        "agents",
        "steps",
        "collisions",
        "guarantee_violations",
        "at_fault_contacts",
        "not_at_fault_contacts",
        "min_separation_ratio",
        "reached_fraction",
        "reached",
        "makespan_s",
        "path_ratio",
        "empty_free_set_steps",
        "us_per_agent_step_median",
        "us_per_agent_step_p99",
        "wall_time_s",
        "cpu_us_per_agent_step",
        "cpu_us_broad_phase",
        "cpu_us_protocol",
        "cpu_us_decisions",
        "cpu_us_simulator",
        "cpu_us_accounting",
        "neighbour_cap_hits",
    ] {
        assert!(json.get(key).is_some(), "missing {key}");
    }
    assert_eq!(json["method"], "bisect");
}

#[test]
fn method_names_round_trip() {
    for m in MethodKind::ALL {
        assert_eq!(m.name().parse::<MethodKind>().unwrap(), m);
    }
    assert_eq!("potential-field".parse::<MethodKind>().unwrap(), MethodKind::PotentialField);
    assert!("telepathy".parse::<MethodKind>().is_err());
}

#[test]
fn head_on_pair_passes_each_other_with_proofs() {
    // Two robots swapping places through each other's path, a pillar to one side: without a
    // look-ahead in the choice they only slow down and meet at contact distance for good.
    let mut sim = Simulation::new(SimConfig { method: MethodKind::Bisect, ..SimConfig::default() }).unwrap();
    let l = holonomic(2.0, 0.125);
    sim.add_agent(AgentSpec::cooperative(Vec3::new(-5.0, 0.0, 0.0), Vec3::new(5.0, 0.0, 0.0), 0.5, l)).unwrap();
    sim.add_agent(AgentSpec::cooperative(Vec3::new(5.0, 0.0, 0.0), Vec3::new(-5.0, 0.0, 0.0), 0.5, l)).unwrap();
    sim.add_agent(AgentSpec::sphere(Vec3::new(0.0, 3.0, 0.0), 1.0)).unwrap();
    let m = sim.run(200).unwrap();
    assert_eq!(m.reached, 2, "{m:#?}");
    assert_eq!((m.collisions, m.guarantee_violations, m.empty_free_set_steps), (0, 0, 0), "{m:#?}");
}

/// What a step costs is reported by phase: every part is a non-negative CPU time per
/// decision, the total is the sum of all but the accounting, and a run that decided spent
/// some of it deciding.
#[test]
fn cpu_per_agent_step_is_the_sum_of_its_phases() {
    let mut sim = cluster(32);
    let m = sim.run(40).unwrap();
    let parts = [m.cpu_us_broad_phase, m.cpu_us_protocol, m.cpu_us_decisions, m.cpu_us_simulator];
    assert!(parts.iter().chain([&m.cpu_us_accounting]).all(|&x| x >= 0.0 && x.is_finite()), "{m:#?}");
    let sum: f64 = parts.iter().sum();
    assert!((m.cpu_us_per_agent_step - sum).abs() <= 1e-9 * sum.max(1.0), "{} vs {sum}", m.cpu_us_per_agent_step);
    assert!(m.cpu_us_decisions > 0.0, "{m:#?}");
    let zeroed = m.without_timings();
    assert_eq!((zeroed.cpu_us_per_agent_step, zeroed.cpu_us_accounting), (0.0, 0.0));
}
