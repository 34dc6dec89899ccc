//! The sphere scenario: 812 agents on a sphere of radius 100, nobody in contact at the start.

use intervade_sim::scenario::{fibonacci_sphere, min_spacing};
use intervade_sim::{AgentKind, Scenario};

#[test]
fn fibonacci_lattice_spacing_exceeds_two_radii() {
    let points = fibonacci_sphere(812, 100.0);
    assert_eq!(points.len(), 812);
    let spacing = min_spacing(&points);
    assert!(spacing > 2.0 * 1.5, "least spacing {spacing}");
    for p in &points {
        assert!((p.norm() - 100.0).abs() < 1e-9);
    }
}

#[test]
fn sphere_scenario_matches_rvo2_example() {
    let s = Scenario::load("sphere").unwrap();
    assert_eq!(s.agents.len(), 812);
    assert_eq!(s.config.dt, 0.125);
    let starts: Vec<_> = s.agents.iter().map(|a| a.position).collect();
    assert!(min_spacing(&starts) > 3.0);
    for a in &s.agents {
        assert!(matches!(a.kind, AgentKind::Cooperative));
        assert_eq!(a.radius, 1.5);
        assert_eq!(a.limits.speed_max, 2.0);
        let goal = a.goal.unwrap();
        assert!((goal + a.position).norm() < 1e-9, "goal must be the antipode");
        // Holonomic: one step covers every heading.
        assert!(a.limits.yaw_rate_max * 0.125 >= core::f64::consts::PI);
        assert!(a.limits.pitch_rate_max * 0.125 >= core::f64::consts::PI);
    }
}
