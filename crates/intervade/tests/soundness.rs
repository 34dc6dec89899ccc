//! Soundness: no command that a sound method proves free can collide with any admissible
//! motion of any secondary, checked in continuous time. Every sample counts; one collision
//! fails the test.
//!
//! Also built by `intervade-f32` (its `[[test]]` entries), where the core under test is the
//! `f32` one: problems are then drawn in `f32` values and checked in `f64` (`common`).

// The crate under test: the `f32` build's, under the name of the `f64` one.
#[cfg(feature = "f32")]
extern crate intervade_f32 as intervade;

mod common;

use common::problem::{Mix, Problem};
use common::rng::Rng;
use common::truth::{min_distance, p3, velocity};
use common::{command_in, free_of_boxes, in_free_boxes, wide};
use intervade::{decide, decide_with, Command, Config, Method, Workspace};
use proptest::prelude::*;
use proptest::test_runner::{Config as RunnerConfig, RngAlgorithm, TestRng, TestRunner};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

const COMMANDS_PER_PROBLEM: usize = 40;
const MOTIONS_PER_COMMAND: usize = 3;

/// Checks one random problem with `method`, `far` (m) from the origin at most; returns the
/// number of (command, motion) samples and the least clearance `dist − reach` among them.
fn check(seed: u64, method: Method, far: f64) -> Result<(usize, f64), TestCaseError> {
    let mut rng = Rng::new(seed);
    let problem = Problem::random_at(&mut rng, Mix::All, far);
    let secondaries = problem.secondaries();
    let config = Config { dt: problem.dt, horizon: problem.horizon, method, ..Config::default() };
    let u = problem.admissible();
    let preferred = command_in(&mut rng, &u);
    // The goal-directed decision (often the fast path) must be proved free if it says so.
    let mut ws = Workspace::<8, 256>::new();
    let fast = decide(&problem.agent, &preferred, &secondaries, &config, ws.buffers()).unwrap();
    // A user cost skips the fast path, so the whole free set is computed and sampled.
    let target = preferred.velocity();
    let cost = |c: &Command| {
        let d = c.velocity() - target;
        d.dot(d)
    };
    let d = decide_with(&problem.agent, &preferred, &secondaries, &config, ws.buffers(), Some(&cost)).unwrap();
    let results = &ws.results()[..secondaries.len()];
    let free_boxes = &ws.free_boxes()[..d.free_boxes];
    let (mut samples, mut least) = (0, f64::INFINITY);
    for i in 0..COMMANDS_PER_PROBLEM {
        let c = match i {
            0 => fast.command,
            1 => d.command,
            _ => command_in(&mut rng, &u),
        };
        let proved = match (i, method) {
            (0, _) => fast.proved_free,
            (1, _) => d.proved_free,
            (_, Method::Paving { .. }) => in_free_boxes(free_boxes, &c),
            _ => free_of_boxes(results, &c),
        };
        if !proved {
            continue;
        }
        // The checker's f64 view of the same numbers (exact conversions).
        let v = velocity(&c);
        let (start, horizon) = (p3(problem.agent.state.position), wide(problem.horizon));
        for (truth, radius) in &problem.truths {
            for _ in 0..MOTIONS_PER_COMMAND {
                let motion = truth.sample(&mut rng, horizon);
                let dist = min_distance(start, v, &motion, horizon);
                let reach = wide(problem.agent.radius) + wide(*radius);
                prop_assert!(
                    dist >= reach - 1e-9,
                    "seed {seed}: command {c:?} proved free by {method:?} comes within {dist} < {reach}"
                );
                samples += 1;
                least = least.min(dist - reach);
            }
        }
    }
    Ok((samples, least))
}

/// Runs `cases` random problems (times `INTERVADE_SOUNDNESS_SCALE`, default 1, for a deeper
/// run with the same seed) and requires `min_samples` proved-free samples (scaled alike).
fn run(method: Method, far: f64, cases: u32, min_samples: usize) {
    let scale: u32 = std::env::var("INTERVADE_SOUNDNESS_SCALE").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
    let (cases, min_samples) = (cases * scale, min_samples * scale as usize);
    let config = RunnerConfig { cases, failure_persistence: None, ..RunnerConfig::default() };
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let total = AtomicUsize::new(0);
    let least = Mutex::new(f64::INFINITY);
    runner
        .run(&any::<u64>(), |seed| {
            let (samples, clearance) = check(seed, method, far)?;
            total.fetch_add(samples, Ordering::Relaxed);
            let mut least = least.lock().unwrap();
            *least = least.min(clearance);
            Ok(())
        })
        .unwrap();
    let total = total.into_inner();
    let real = std::any::type_name::<intervade::Real>();
    let least = least.into_inner().unwrap();
    println!(
        "{method:?}, Real = {real}, within {far} m of the origin: {cases} problems, {total} proved-free samples, \
         least clearance {least:.3e} m"
    );
    assert!(total >= min_samples, "only {total} proved-free samples checked (want {min_samples})");
}

#[test]
fn bisect_never_proves_a_colliding_command_free() {
    run(Method::Bisect { steps: [10, 10, 10] }, 0.0, 1500, 50_000);
}

#[test]
fn paving_never_proves_a_colliding_command_free() {
    run(Method::Paving { eps: 0.05, max_boxes: 200 }, 0.0, 1500, 50_000);
}

/// Far from the origin the rounding of coordinates is coarse (in `f32`, 1 ulp is 4.9e-4 m at
/// 5 km, against bodies of 0.05 to 0.6 m): outward rounding must still cover it.
#[test]
fn far_from_the_origin_proofs_stay_sound() {
    run(Method::Bisect { steps: [10, 10, 10] }, 5_000.0, 500, 5_000);
    run(Method::Paving { eps: 0.05, max_boxes: 200 }, 5_000.0, 500, 5_000);
}
