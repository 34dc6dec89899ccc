//! Fault verdicts: each new contact episode gives each controlled agent in it a verdict, at
//! fault if it was moving during the step the episode began, not at fault if it was at rest.

mod common;

use intervade::Vec3;
use intervade_sim::geometry::moving_points_distance;
use intervade_sim::{holonomic, AgentSpec, MethodKind, Metrics, SimConfig, Simulation};

const RADIUS: f64 = 0.5;

/// A straight-to-goal simulation with these agents, stepped `steps` times (not stopping at
/// arrival: a robot parked on its goal has arrived from the start).
fn run(agents: Vec<AgentSpec>, steps: usize) -> Metrics {
    let config = SimConfig { method: MethodKind::Straight, ..SimConfig::default() };
    let mut sim = Simulation::new(config).unwrap();
    for a in agents {
        sim.add_agent(a).unwrap();
    }
    for _ in 0..steps {
        sim.step().unwrap();
    }
    sim.metrics()
}

/// A controlled robot parked on its goal at `at`.
fn parked(at: Vec3) -> AgentSpec {
    AgentSpec::cooperative(at, at, RADIUS, holonomic(2.0, 0.125))
}

/// A controlled robot driving straight from `from` to `to`.
fn driving(from: Vec3, to: Vec3) -> AgentSpec {
    AgentSpec::cooperative(from, to, RADIUS, holonomic(2.0, 0.125))
}

#[test]
fn a_robot_at_rest_hit_by_a_mover_is_not_at_fault() {
    let mover = AgentSpec::constant_velocity(Vec3::new(-5.0, 0.0, 0.0), Vec3::new(2.0, 0.0, 0.0), RADIUS);
    let m = run(vec![parked(Vec3::ZERO), mover], 60);
    assert!(m.collisions >= 1, "{m:#?}");
    // The mover is not controlled: it gets no verdict.
    assert!(m.not_at_fault_contacts >= 1, "{m:#?}");
    assert_eq!(m.at_fault_contacts, 0, "{m:#?}");
    assert_eq!(m.not_at_fault_contacts, m.collisions, "{m:#?}");
}

#[test]
fn a_straight_robot_driving_into_an_obstacle_is_at_fault() {
    let robot = driving(Vec3::new(-5.0, 0.0, 0.0), Vec3::new(5.0, 0.0, 0.0));
    let m = run(vec![robot, AgentSpec::sphere(Vec3::ZERO, 1.0)], 60);
    assert_eq!(m.collisions, 1, "it drives through the sphere once: {m:#?}");
    assert_eq!((m.at_fault_contacts, m.not_at_fault_contacts), (1, 0), "{m:#?}");
}

#[test]
fn a_straight_robot_driving_into_a_parked_one_is_at_fault_and_the_parked_one_not() {
    let robot = driving(Vec3::new(-5.0, 0.0, 0.0), Vec3::new(5.0, 0.0, 0.0));
    let m = run(vec![robot, parked(Vec3::ZERO)], 60);
    assert_eq!(m.collisions, 1, "{m:#?}");
    // One robot–robot episode, two verdicts.
    assert_eq!((m.at_fault_contacts, m.not_at_fault_contacts), (1, 1), "{m:#?}");
}

#[test]
fn two_straight_robots_meeting_head_on_are_both_at_fault() {
    let a = driving(Vec3::new(-5.0, 0.0, 0.0), Vec3::new(5.0, 0.0, 0.0));
    let b = driving(Vec3::new(5.0, 0.0, 0.0), Vec3::new(-5.0, 0.0, 0.0));
    let m = run(vec![a, b], 60);
    assert_eq!(m.collisions, 1, "{m:#?}");
    assert_eq!((m.at_fault_contacts, m.not_at_fault_contacts), (2, 0), "{m:#?}");
}

/// Antipodal circle of 20 planar agents under `continuation = "stop"` (`fallback = "brake"`);
/// `actual`: the TOML table `[config.actual_execution]`.
fn stop_circle(actual: &str) -> Simulation {
    let text = format!(
        r#"
name = "circle-stop"
[config]
horizon = 1.5
seed = 11
[config.interval]
continuation = "stop"
fallback = "brake"
[config.actual_execution]
{actual}
{circle}
"#,
        circle = common::planar_circle(20, 6.0)
    );
    let s = intervade_sim::Scenario::parse("circle-stop", &text).unwrap_or_else(|e| panic!("{e}"));
    s.simulation().unwrap()
}

#[test]
fn under_stop_the_proof_of_a_robot_braking_on_fallbacks_stays_in_force() {
    // The negative control: every robot executes beyond its declared (zero) error, so proofs
    // break, during proved steps and during the braking fallbacks after them alike.
    let mut sim = stop_circle("speed = 0.6\nheading = 0.8");
    let dt = sim.config().dt;
    // Pair-steps in contact with a robot whose own decision that step was proved free: the
    // most that the step's proofs alone could cover.
    let mut covered_by_the_step = 0;
    for _ in 0..120 {
        let before: Vec<Vec3> = sim.agents().iter().map(|a| a.state.position).collect();
        sim.step().unwrap();
        let agents = sim.agents();
        let velocity: Vec<Vec3> = agents.iter().map(|a| (a.state.position - before[a.id]) * (1.0 / dt)).collect();
        for a in agents {
            for b in &agents[a.id + 1..] {
                let d = moving_points_distance(before[a.id], velocity[a.id], before[b.id], velocity[b.id], dt);
                covered_by_the_step +=
                    usize::from(d < a.radius + b.radius && (a.last_proved_free || b.last_proved_free));
            }
        }
    }
    let m = sim.metrics();
    println!("{covered_by_the_step} pair-steps in contact with a proved step; {m:#?}");
    assert!(m.empty_free_set_steps > 0, "{m:#?}");
    assert!(m.guarantee_violations > covered_by_the_step, "no contact during a braking tail counted: {m:#?}");
}
