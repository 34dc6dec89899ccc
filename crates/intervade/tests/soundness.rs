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
use common::truth::min_distance;
use common::{command_in, free_of_boxes, free_of_hulls, in_free_boxes, wide};
use intervade::{decide, decide_with, Command, Config, Method, Workspace};
use proptest::prelude::*;
use proptest::test_runner::{Config as RunnerConfig, RngAlgorithm, TestRng, TestRunner};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

const COMMANDS_PER_PROBLEM: usize = 40;
const MOTIONS_PER_COMMAND: usize = 3;
/// Decisions toward other random preferences per problem: they exercise the refinement
/// (bisect), whose choices lie inside collision boxes and are proved one by one.
const REFINED_DECISIONS: usize = 4;

/// Proved-free (command, motion) samples checked, of which from a refined choice, of which
/// inside a collision box but in none of its pieces (bisect's split boxes), and the least
/// clearance among them.
type Checked = (usize, usize, usize, f64);

/// Checks one random problem of `mix` with `method`, `far` (m) from the origin at most;
/// returns the samples checked (see [`Checked`]).
fn check(seed: u64, mix: Mix, method: Method, far: f64) -> Result<Checked, TestCaseError> {
    let mut rng = Rng::new(seed);
    let problem = Problem::random_at(&mut rng, mix, far);
    let secondaries = problem.secondaries();
    let (dt, horizon, continuation) = (problem.dt, problem.horizon, problem.continuation);
    let config = Config { dt, horizon, continuation, method, ..Config::default() };
    let u = problem.admissible();
    let preferred = command_in(&mut rng, &u);
    // The goal-directed decision (often the fast path) must be proved free if it says so.
    let mut ws = Workspace::<8, 256>::new();
    let fast = decide(&problem.agent, &preferred, &secondaries, &config, ws.buffers()).unwrap();
    // A user cost skips the fast path, so the whole free set is computed and sampled.
    let toward = |target: Command| {
        move |c: &Command| {
            let d = c.velocity() - target.velocity();
            d.dot(d)
        }
    };
    let mut other = Workspace::<8, 256>::new();
    let mut refined_decisions = Vec::with_capacity(REFINED_DECISIONS);
    for _ in 0..REFINED_DECISIONS {
        let cost = toward(command_in(&mut rng, &u));
        let d = decide_with(&problem.agent, &preferred, &secondaries, &config, other.buffers(), Some(&cost)).unwrap();
        refined_decisions.push(d);
    }
    let cost = toward(preferred);
    let d = decide_with(&problem.agent, &preferred, &secondaries, &config, ws.buffers(), Some(&cost)).unwrap();
    let results = &ws.results()[..secondaries.len()];
    let free_boxes = &ws.free_boxes()[..d.free_boxes];
    let decisions = [fast, d].into_iter().chain(refined_decisions);
    let chosen = decisions.map(|d| (d.command, d.proved_free));
    let drawn = (0..COMMANDS_PER_PROBLEM).map(|_| command_in(&mut rng, &u)).collect::<Vec<_>>();
    let drawn = drawn.into_iter().map(|c| {
        let proved = match method {
            Method::Paving { .. } => in_free_boxes(free_boxes, &c),
            _ => free_of_boxes(results, &c),
        };
        (c, proved)
    });
    let (mut samples, mut refined, mut split, mut least) = (0, 0, 0, f64::INFINITY);
    for (c, proved) in chosen.chain(drawn) {
        if !proved {
            continue;
        }
        let by_refinement = matches!(method, Method::Bisect { .. }) && !free_of_boxes(results, &c);
        let by_pieces = matches!(method, Method::Bisect { .. }) && !by_refinement && !free_of_hulls(results, &c);
        let (path, horizon) = (problem.primary_path(&c), wide(problem.horizon));
        for (truth, radius) in &problem.truths {
            for _ in 0..MOTIONS_PER_COMMAND {
                let motion = truth.sample(&mut rng, horizon);
                let dist = min_distance(&path, &motion);
                let reach = wide(problem.agent.radius) + wide(*radius);
                prop_assert!(
                    dist >= reach - 1e-9,
                    "seed {seed}: command {c:?} proved free by {method:?} comes within {dist} < {reach}"
                );
                samples += 1;
                refined += usize::from(by_refinement);
                split += usize::from(by_pieces);
                least = least.min(dist - reach);
            }
        }
    }
    Ok((samples, refined, split, least))
}

/// Least proved-free samples of a run: in all, from refined choices, from split boxes.
type Minima = (usize, usize, usize);

/// Runs `cases` random problems of `mix` (times `INTERVADE_SOUNDNESS_SCALE`, default 1, for
/// a deeper run with the same seed) and requires at least `min` proved-free samples (see
/// [`Minima`], scaled alike).
fn run(mix: Mix, method: Method, far: f64, cases: u32, min: Minima) {
    let (min_samples, min_refined, min_split) = min;
    let scale: u32 = std::env::var("INTERVADE_SOUNDNESS_SCALE").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
    let (cases, min_samples, min_refined, min_split) =
        (cases * scale, min_samples * scale as usize, min_refined * scale as usize, min_split * scale as usize);
    let config = RunnerConfig { cases, failure_persistence: None, ..RunnerConfig::default() };
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let (total, refined, split) = (AtomicUsize::new(0), AtomicUsize::new(0), AtomicUsize::new(0));
    let least = Mutex::new(f64::INFINITY);
    runner
        .run(&any::<u64>(), |seed| {
            let (samples, by_refinement, by_pieces, clearance) = check(seed, mix, method, far)?;
            total.fetch_add(samples, Ordering::Relaxed);
            refined.fetch_add(by_refinement, Ordering::Relaxed);
            split.fetch_add(by_pieces, Ordering::Relaxed);
            let mut least = least.lock().unwrap();
            *least = least.min(clearance);
            Ok(())
        })
        .unwrap();
    let (total, refined, split) = (total.into_inner(), refined.into_inner(), split.into_inner());
    let real = std::any::type_name::<intervade::Real>();
    let least = least.into_inner().unwrap();
    println!(
        "{method:?}, Real = {real}, within {far} m of the origin: {cases} problems, {total} proved-free samples \
         ({refined} from refined choices, {split} from split boxes), least clearance {least:.3e} m"
    );
    assert!(total >= min_samples, "only {total} proved-free samples checked (want {min_samples})");
    assert!(refined >= min_refined, "only {refined} samples from refined choices (want {min_refined})");
    assert!(split >= min_split, "only {split} samples from split boxes (want {min_split})");
}

#[test]
fn bisect_never_proves_a_colliding_command_free() {
    run(Mix::All, Method::Bisect { steps: [10, 10, 10] }, 0.0, 1500, (50_000, 1_000, 100));
}

/// The harsher mix (`common::harsh`): close secondaries, yaw ranges that wrap, narrow gaps,
/// movers crossing the path, where bisect splits its boxes most (`collision::pieces`).
#[test]
fn bisect_split_boxes_never_prove_a_colliding_command_free() {
    run(Mix::Harsh, Method::bisect(), 0.0, 1500, (30_000, 500, 2_000));
    run(Mix::Harsh, Method::Paving { eps: 0.05, max_boxes: 200 }, 0.0, 500, (10_000, 0, 0));
}

#[test]
fn paving_never_proves_a_colliding_command_free() {
    run(Mix::All, Method::Paving { eps: 0.05, max_boxes: 200 }, 0.0, 1500, (50_000, 0, 0));
}

/// Far from the origin the rounding of coordinates is coarse (in `f32`, 1 ulp is 4.9e-4 m at
/// 5 km, against bodies of 0.05 to 0.6 m): outward rounding must still cover it.
#[test]
fn far_from_the_origin_proofs_stay_sound() {
    run(Mix::All, Method::Bisect { steps: [10, 10, 10] }, 5_000.0, 500, (5_000, 100, 0));
    run(Mix::Harsh, Method::bisect(), 5_000.0, 500, (5_000, 100, 100));
    run(Mix::All, Method::Paving { eps: 0.05, max_boxes: 200 }, 5_000.0, 500, (5_000, 0, 0));
}
