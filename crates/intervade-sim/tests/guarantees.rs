//! Bisect's proofs hold in simulation: no collision during a step whose command was proved
//! free, on small versions of the standard scenarios (every secondary type, noise, delay).

use intervade_sim::{MethodKind, Metrics, Scenario};

fn run(name: &str, text: &str, method: MethodKind) -> Metrics {
    let mut s = Scenario::parse(name, text).unwrap_or_else(|e| panic!("{e}"));
    s.config.method = method;
    let mut sim = s.simulation().unwrap();
    sim.run(100).unwrap()
}

/// Asserts no violation, and that agents did come close (the test is not vacuous).
fn check(m: &Metrics) {
    assert_eq!(m.guarantee_violations, 0, "{m:#?}");
    let ratio = m.min_separation_ratio.expect("agents came within range");
    assert!(ratio < 3.0, "agents never interacted: {m:#?}");
}

/// Unicycles that barely pitch (a small pitch range keeps every command dimension
/// non-degenerate; the planar case is `planar_agents_small`).
const LIMITS: &str = r#"
[agents]
radius = 0.5
speed_max = 2.0
accel_max = 2.0
yaw_rate_max = 2.0
pitch_rate_max = 0.01
pitch_max = 0.01
"#;

const PLANAR: &str = r#"
[agents]
radius = 0.5
speed_max = 2.0
accel_max = 2.0
yaw_rate_max = 2.0
planar = true
"#;

#[test]
fn intruders_small() {
    let text = format!(
        "name = \"intruders-small\"\n[config]\nhorizon = 0.5\n[config.noise]\nposition = 0.05\nvelocity = 0.05\n{LIMITS}\n[layout]\nkind = \"circle\"\ncount = 30\nradius = 8.0\n[mix]\nrandom_fraction = 0.1\n"
    );
    check(&run("intruders-small", &text, MethodKind::Bisect));
}

#[test]
fn obstacles_small() {
    let text = format!(
        "name = \"obstacles-small\"\n[config]\nhorizon = 0.5\n{LIMITS}\n[layout]\nkind = \"obstacle_field\"\ncount = 20\nwidth = 20.0\nlength = 24.0\nobstacles = 25\nobstacle_radius = 1.0\nbox_fraction = 0.4\nseed = 3\n"
    );
    check(&run("obstacles-small", &text, MethodKind::Bisect));
}

#[test]
fn predictable_small() {
    let text = format!(
        "name = \"predictable-small\"\n[config]\nhorizon = 0.5\n{LIMITS}\n[layout]\nkind = \"crossing\"\ncount = 16\nflows = 2\nspacing = 2.0\nradius = 8.0\n[mix]\npredictable_fraction = 0.25\npredictable_speed = 1.0\n"
    );
    check(&run("predictable-small", &text, MethodKind::Bisect));
}

#[test]
fn mixed_small_3d_with_delay() {
    let text = r#"
name = "mixed-small"
[config]
horizon = 0.5
[config.noise]
position = 0.05
velocity = 0.05
delay_steps = 1
[agents]
radius = 0.5
speed_max = 2.0
accel_max = 2.0
yaw_rate_max = 2.0
pitch_rate_max = 1.0
pitch_max = 0.7
[layout]
kind = "swarm"
count = 40
density = 0.02
seed = 5
[mix]
random_fraction = 0.1
predictable_fraction = 0.1
predictable_path = "constant_velocity"
[[obstacle]]
kind = "aabb"
min = [-1.0, -1.0, -1.0]
max = [1.0, 1.0, 1.0]
"#;
    check(&run("mixed-small", text, MethodKind::Bisect));
}

#[test]
fn straight_does_collide_on_the_same_crossing() {
    // The checker is not blind: without avoidance the crossing flows collide.
    let text = format!(
        "name = \"crossing-small\"\n[config]\nhorizon = 0.5\n{LIMITS}\n[layout]\nkind = \"crossing\"\ncount = 16\nflows = 2\nspacing = 2.0\nradius = 8.0\n"
    );
    let m = run("crossing-small", &text, MethodKind::Straight);
    assert!(m.collisions > 0, "{m:#?}");
    assert_eq!(m.guarantee_violations, 0, "straight proves nothing, so it violates nothing");
}

/// Planar agents: the pitch dimension of `U` is a single point (a regression test for the
/// core's degenerate-width bug, where bisect then claimed all of `U` free).
#[test]
fn planar_agents_small() {
    let text = format!(
        "name = \"crossing-planar\"\n[config]\nhorizon = 0.5\n{PLANAR}\n[layout]\nkind = \"crossing\"\ncount = 16\nflows = 2\nspacing = 2.0\nradius = 8.0\n"
    );
    check(&run("crossing-planar", &text, MethodKind::Bisect));
}
