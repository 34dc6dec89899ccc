//! Same seed → identical metrics and trajectories, whatever the number of threads.

use intervade_sim::{MethodKind, Metrics, Scenario};

/// Noise, delay, random and predictable movers, obstacles: every random stream is used.
const SMALL_MIXED: &str = r#"
name = "small-mixed"
steps = 40
[config]
dt = 0.125
horizon = 0.25
seed = 42
[config.noise]
position = 0.05
velocity = 0.05
delay_steps = 1
[agents]
radius = 0.5
speed_max = 2.0
holonomic = true
[layout]
kind = "swarm"
count = 20
density = 0.02
seed = 9
[mix]
random_fraction = 0.2
predictable_fraction = 0.1
[[obstacle]]
kind = "sphere"
center = [0.0, 0.0, 0.0]
radius = 1.0
"#;

fn run(method: MethodKind, threads: usize) -> (Metrics, Vec<Vec<intervade::Vec3>>) {
    let mut s = Scenario::parse("small-mixed.toml", SMALL_MIXED).unwrap();
    s.config.method = method;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    pool.install(|| {
        let mut sim = s.simulation().unwrap();
        let m = sim.run(s.max_steps).unwrap();
        (m.without_timings(), sim.trajectories().to_vec())
    })
}

#[test]
fn bisect_is_deterministic_across_thread_counts() {
    let (m1, t1) = run(MethodKind::Bisect, 1);
    let (m2, t2) = run(MethodKind::Bisect, 2);
    assert_eq!(m1, m2);
    assert_eq!(t1, t2);
    // The run did something: agents moved and the protocol used more than one round.
    assert!(m1.steps > 10);
    assert!(m1.rounds_max > 1, "{m1:?}");
    assert!(t1.iter().any(|path| path.first() != path.last()));
}

#[test]
fn other_methods_are_deterministic_too() {
    for method in [MethodKind::Paving, MethodKind::Orca, MethodKind::PotentialField] {
        let (m1, t1) = run(method, 1);
        let (m2, t2) = run(method, 2);
        assert_eq!(m1, m2, "{method}");
        assert_eq!(t1, t2, "{method}");
    }
}

#[test]
fn a_different_seed_changes_the_run() {
    let (m1, t1) = run(MethodKind::Bisect, 2);
    let mut s = Scenario::parse("small-mixed.toml", SMALL_MIXED).unwrap();
    s.config.seed = 43;
    let mut sim = s.simulation().unwrap();
    let m2 = sim.run(s.max_steps).unwrap().without_timings();
    assert!(t1 != sim.trajectories() || m1 != m2, "the seed must drive noise and random movers");
}
