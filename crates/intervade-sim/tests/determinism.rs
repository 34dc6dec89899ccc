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

/// Six cooperative agents that start at one point, at rest (coincident positions and
/// velocities), each bound elsewhere, and a seventh at rest inside a box (whose closest point
/// is then the agent's centre): ORCA's collision branch has no direction to push along
/// (`dodgy_3d` drew one with an unseeded `rand::random()`, issue 10 item 6).
const COINCIDENT: &str = r#"
name = "coincident"
steps = 160
[config]
dt = 0.125
horizon = 0.25
seed = 7
[agents]
radius = 0.5
speed_max = 2.0
holonomic = true
[[agent]]
kind = "cooperative"
position = [0.0, 0.0, 0.0]
goal = [8.0, 0.0, 0.0]
[[agent]]
kind = "cooperative"
position = [0.0, 0.0, 0.0]
goal = [-8.0, 0.0, 0.0]
[[agent]]
kind = "cooperative"
position = [0.0, 0.0, 0.0]
goal = [0.0, 8.0, 0.0]
[[agent]]
kind = "cooperative"
position = [0.0, 0.0, 0.0]
goal = [0.0, -8.0, 0.0]
[[agent]]
kind = "cooperative"
position = [0.0, 0.0, 0.0]
goal = [0.0, 0.0, 8.0]
[[agent]]
kind = "cooperative"
position = [0.0, 0.0, 0.0]
goal = [0.0, 0.0, -8.0]
[[agent]]
kind = "cooperative"
position = [20.0, 0.0, 0.0]
goal = [28.0, 0.0, 0.0]
[[obstacle]]
kind = "aabb"
min = [19.5, -0.5, -0.5]
max = [20.5, 0.5, 0.5]
"#;

fn run_coincident(method: MethodKind) -> (Metrics, Vec<Vec<intervade::Vec3>>) {
    let mut s = Scenario::parse("coincident.toml", COINCIDENT).unwrap();
    s.config.method = method;
    let mut sim = s.simulation().unwrap();
    let m = sim.run(s.max_steps).unwrap();
    (m.without_timings(), sim.trajectories().to_vec())
}

/// A digest of a run, bit for bit (FNV-1a over the metrics' text and every coordinate's bits).
fn digest(m: &Metrics, t: &[Vec<intervade::Vec3>]) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    let mut eat = |bytes: &[u8]| {
        for &b in bytes {
            h = (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    eat(format!("{m:?}").as_bytes());
    for p in t.iter().flatten() {
        for x in [p.x, p.y, p.z] {
            eat(&x.to_bits().to_le_bytes());
        }
    }
    h
}

const COINCIDENT_METHODS: [MethodKind; 2] = [MethodKind::Orca, MethodKind::Bisect];
const CHILD: &str = "INTERVADE_COINCIDENT_CHILD";

/// In a child process (spawned by the test below): prints each method's digest.
#[test]
fn coincident_child() {
    if std::env::var_os(CHILD).is_none() {
        return;
    }
    for method in COINCIDENT_METHODS {
        let (m, t) = run_coincident(method);
        println!("digest {method} {:016x}", digest(&m, &t));
    }
}

#[test]
fn coincident_starts_are_deterministic_within_and_across_processes() {
    let mut here = String::new();
    for method in COINCIDENT_METHODS {
        let (m1, t1) = run_coincident(method);
        let (m2, t2) = run_coincident(method);
        assert_eq!(m1, m2, "{method}: two runs in one process differ");
        assert!(t1 == t2, "{method}: two runs in one process give different trajectories");
        // The agents did leave the start point.
        assert!(t1.iter().any(|path| path.first() != path.last()), "{method}: nobody moved");
        here += &format!("digest {method} {:016x}\n", digest(&m1, &t1));
    }
    for _ in 0..2 {
        let out = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["--exact", "coincident_child", "--nocapture", "--test-threads=1"])
            .env(CHILD, "1")
            .output()
            .unwrap();
        assert!(out.status.success(), "child failed: {}", String::from_utf8_lossy(&out.stderr));
        let text = String::from_utf8_lossy(&out.stdout);
        // libtest may print "test coincident_child ... " on the same line as the first digest.
        let there: String = text.lines().filter_map(|l| l.find("digest ").map(|k| format!("{}\n", &l[k..]))).collect();
        assert_eq!(here, there, "a run in another process differs");
    }
}
