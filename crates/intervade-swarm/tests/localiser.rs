//! The localiser against bodies that use every freedom their model gives them: random 3D
//! commands, measurement noise anywhere in its bound, and an execution error that varies
//! within its declared bounds from instant to instant (delay, speed and heading errors, the
//! tracking tube at both ends of the step). Every estimate must hold the true position; a
//! body that breaks the declared error must be able to escape it (the test can fail).
//! Twin: python/tests/test_localiser.py.

use core::f64::consts::FRAC_PI_2;
use intervade::{AgentState, Command, ExecutionError, IBox3, Interval, Vec3};
use intervade_swarm::rng::stream;
use intervade_swarm::{Localiser, Measured};
use rand::rngs::Xoshiro256PlusPlus;
use rand::RngExt;

const SUBSTEPS: usize = 16;

struct Run {
    dt: f64,
    noise: f64,
    declared: ExecutionError,
    actual: ExecutionError,
}

fn in_ball(rng: &mut Xoshiro256PlusPlus, r: f64) -> Vec3 {
    loop {
        let v = Vec3::new(rng.random_range(-1.0..=1.0), rng.random_range(-1.0..=1.0), rng.random_range(-1.0..=1.0));
        if v.dot(v) <= 1.0 {
            return v * r;
        }
    }
}

/// A velocity `command` may take when executed within `e`.
fn executed(rng: &mut Xoshiro256PlusPlus, c: Command, e: &ExecutionError) -> Vec3 {
    let mut err = |b: f64| if b > 0.0 { rng.random_range(-b..=b) } else { 0.0 };
    let speed = (c.speed + err(e.speed)).max(0.0);
    let (yaw, pitch) = (c.yaw + err(e.heading), (c.pitch + err(e.heading)).clamp(-FRAC_PI_2, FRAC_PI_2));
    Command::new(speed, yaw, pitch).velocity()
}

/// Steps of one body; the number of estimates that missed the truth, and the mean width of
/// the estimate against the measurement's.
fn run(r: &Run, seed: u64, steps: usize) -> (usize, f64) {
    let mut rng = stream(seed, 101, 0, 0, 0);
    let mut localiser = Localiser::new(r.dt, r.declared).unwrap();
    let mut truth = Vec3::new(rng.random_range(-5.0..5.0), rng.random_range(-5.0..5.0), rng.random_range(-5.0..5.0));
    let mut held = Command::new(0.0, 0.0, 0.0);
    let (mut missed, mut ratio) = (0, 0.0);
    for k in 0..steps {
        let now = k as f64 * r.dt;
        let offset = Vec3::new(
            rng.random_range(-r.noise..=r.noise),
            rng.random_range(-r.noise..=r.noise),
            rng.random_range(-r.noise..=r.noise),
        );
        let mut m = Measured::exact(now, &AgentState::new(truth, held.speed, held.yaw, held.pitch).unwrap());
        m.state.position = IBox3::centered(truth + offset, r.noise * (1.0 + 1e-12));
        let estimate = localiser.localise(m).unwrap();
        missed += usize::from(!estimate.state.position.contains(truth));
        ratio += estimate.state.position.x.width() / m.state.position.x.width();
        // A random command, often rest (robots wait), sometimes a sharp turn.
        let command = if rng.random_bool(0.3) {
            Command::new(0.0, held.yaw, held.pitch)
        } else {
            Command::new(rng.random_range(0.0..3.0), rng.random_range(-3.1..3.1), rng.random_range(-1.2..1.2))
        };
        localiser.executes(command).unwrap();
        let delay = if r.actual.delay > 0.0 { rng.random_range(0.0..=r.actual.delay) } else { 0.0 };
        let h = r.dt / SUBSTEPS as f64;
        let mut moved = Vec3::ZERO;
        for i in 0..SUBSTEPS {
            let c = if (i as f64 + 0.5) * h < delay { held } else { command };
            moved = moved + executed(&mut rng, c, &r.actual) * h;
        }
        let (start, end) = (r.actual.position, r.actual.position + r.actual.position_rate * r.dt);
        truth = truth + moved + in_ball(&mut rng, end) - in_ball(&mut rng, start);
        held = command;
    }
    (missed, ratio / steps as f64)
}

fn random_run(rng: &mut Xoshiro256PlusPlus) -> Run {
    let mut pick = |hi: f64| if rng.random_bool(0.5) { rng.random_range(0.0..hi) } else { 0.0 };
    let declared = ExecutionError {
        delay: pick(0.1),
        speed: pick(0.3),
        heading: pick(0.3),
        position: pick(0.05),
        position_rate: pick(0.1),
    };
    let dt = [0.05, 0.125, 0.25][rng.random_range(0..3)];
    Run { dt, noise: rng.random_range(0.001..0.2), declared, actual: declared }
}

#[test]
fn every_estimate_holds_the_truth_under_any_execution_the_model_allows() {
    let mut rng = stream(7, 102, 0, 0, 0);
    let (mut estimates, mut ratios) = (0, 0.0);
    for body in 0..400 {
        let r = random_run(&mut rng);
        let (missed, ratio) = run(&r, body, 200);
        assert_eq!(missed, 0, "body {body}: noise {}, dt {}, error {:?}", r.noise, r.dt, r.declared);
        estimates += 200;
        ratios += ratio;
    }
    println!("{estimates} estimates, none missed; mean width {:.2} of the measurement's", ratios / 400.0);
}

#[test]
fn without_error_a_body_is_tightly_known() {
    let r = Run { dt: 0.125, noise: 0.05, declared: ExecutionError::ZERO, actual: ExecutionError::ZERO };
    let (missed, ratio) = run(&r, 1, 400);
    assert_eq!(missed, 0);
    // Intersections of uniform boxes shrink fast: far below the measurement's width.
    assert!(ratio < 0.3, "{ratio}");
}

#[test]
fn a_body_that_breaks_its_declared_error_escapes_the_estimate() {
    // Negative control: it declares exact execution and runs 0.3 m/s off.
    let actual = ExecutionError { speed: 0.3, ..ExecutionError::ZERO };
    let r = Run { dt: 0.125, noise: 0.05, declared: ExecutionError::ZERO, actual };
    let missed: usize = (0..20).map(|s| run(&r, s, 200).0).sum();
    assert!(missed > 0);
}

#[test]
fn a_delayed_body_may_keep_the_fastest_speed_it_was_measured_with() {
    // A speed measured as an interval (a mover-like state) still predicts soundly.
    let mut l = Localiser::new(0.125, ExecutionError { delay: 0.05, ..ExecutionError::ZERO }).unwrap();
    let mut m = Measured::exact(0.0, &AgentState::new(Vec3::ZERO, 1.0, 0.0, 0.0).unwrap());
    m.state.speed = Interval::new(0.5, 1.5).unwrap();
    m.state.position = IBox3::centered(Vec3::ZERO, 0.05);
    l.localise(m).unwrap();
    l.executes(Command::new(0.0, 0.0, 0.0)).unwrap();
    // Still at 1.5 m/s for the whole 0.05 s delay, then stopped: 0.075 m on.
    let mut next = m;
    next.time = 0.125;
    next.state.position = IBox3::centered(Vec3::new(0.075, 0.0, 0.0), 0.05);
    let e = l.localise(next).unwrap();
    assert!(e.state.position.contains(Vec3::new(0.075, 0.0, 0.0)), "{e:?}");
}
