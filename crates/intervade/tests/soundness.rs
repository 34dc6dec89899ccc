//! Soundness: no command that a sound method proves free can collide with any admissible
//! motion of any secondary, checked in continuous time. Every sample counts; one collision
//! fails the test.

mod common;

use common::problem::{Mix, Problem};
use common::rng::Rng;
use common::truth::min_distance;
use common::{command_in, free_of_boxes, in_free_boxes};
use intervade::{decide, decide_with, Command, Config, Method, Workspace};
use proptest::prelude::*;
use proptest::test_runner::{Config as RunnerConfig, RngAlgorithm, TestRng, TestRunner};
use std::sync::atomic::{AtomicUsize, Ordering};

const COMMANDS_PER_PROBLEM: usize = 40;
const MOTIONS_PER_COMMAND: usize = 3;

/// Checks one random problem with `method`; returns the number of (command, motion) samples.
fn check(seed: u64, method: Method) -> Result<usize, TestCaseError> {
    let mut rng = Rng::new(seed);
    let problem = Problem::random(&mut rng, Mix::All);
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
    let mut samples = 0;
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
        let v = c.velocity();
        for (truth, radius) in &problem.truths {
            for _ in 0..MOTIONS_PER_COMMAND {
                let motion = truth.sample(&mut rng, problem.horizon);
                let dist = min_distance(problem.agent.state.position, v, &motion, problem.horizon);
                let reach = problem.agent.radius + radius;
                prop_assert!(
                    dist >= reach - 1e-9,
                    "seed {seed}: command {c:?} proved free by {method:?} comes within {dist} < {reach}"
                );
                samples += 1;
            }
        }
    }
    Ok(samples)
}

fn run(method: Method, cases: u32, min_samples: usize) {
    let config = RunnerConfig { cases, failure_persistence: None, ..RunnerConfig::default() };
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let total = AtomicUsize::new(0);
    runner
        .run(&any::<u64>(), |seed| {
            total.fetch_add(check(seed, method)?, Ordering::Relaxed);
            Ok(())
        })
        .unwrap();
    let total = total.into_inner();
    assert!(total >= min_samples, "only {total} proved-free samples checked (want {min_samples})");
}

#[test]
fn bisect_never_proves_a_colliding_command_free() {
    run(Method::Bisect { steps: [10, 10, 10] }, 1500, 50_000);
}

#[test]
fn paving_never_proves_a_colliding_command_free() {
    run(Method::Paving { eps: 0.05, max_boxes: 200 }, 1500, 50_000);
}
