//! The RVO2-3D Sphere swap (200 robots) through the façade, from an integrator written
//! here, with each robot's position measured with noise inside the declared bounds: no
//! contact, no guarantee violation, everyone home. Twin: python/tests/test_swarm.py.

mod common;

use common::{fibonacci_sphere, new_tally, Bodies, Noise};
use intervade_swarm::{holonomic, MethodKind, Swarm, SwarmConfig, Target};

const DT: f64 = 0.125;

/// scenarios/sphere.toml's settings.
pub fn sphere_config() -> SwarmConfig {
    let mut c = SwarmConfig { dt: DT, horizon: DT, method: MethodKind::Bisect, seed: 1, ..SwarmConfig::default() };
    c.interval.time_slices = 8;
    c.interval.grid = 4;
    c
}

#[test]
fn sphere_swap_through_the_facade_with_noise() {
    let start = fibonacci_sphere(200, 100.0);
    let goal: Vec<_> = start.iter().map(|p| *p * -1.0).collect();
    let mut bodies = Bodies::new(start, goal.clone(), 1.5);
    let mut swarm = Swarm::new(sphere_config()).unwrap();
    let limits = holonomic(2.0, DT);
    let (bound, mut noise) = (0.02, Noise::new(7));
    for (i, g) in goal.iter().enumerate() {
        let state = bodies.measured(i, 0.0, bound, &mut noise);
        assert_eq!(swarm.add_agent(1.5, limits, state, Target::Goal(*g)).unwrap(), i as u64);
    }
    let mut tally = new_tally();
    for k in 0..1400 {
        let now = k as f64 * DT;
        for i in 0..200 {
            swarm.set_state(i as u64, bodies.measured(i, now, bound, &mut noise)).unwrap();
        }
        let decisions = swarm.decide(now).unwrap().decisions.clone();
        bodies.step(&decisions, now, DT, 1.5, &mut tally);
        if bodies.all_home() {
            break;
        }
    }
    println!("{tally:?}");
    assert_eq!(tally.contacts, 0, "{tally:?}");
    assert_eq!(tally.violations, 0, "{tally:?}");
    assert_eq!(tally.reached, 200, "{tally:?}");
    assert!(tally.min_ratio >= 1.0);
}
