//! Passive safety (`Continuation::Stop`, `docs/guarantee.md`, "Passive safety"): a command
//! proved free, followed by braking to rest, never meets a secondary while the primary still
//! moves, whatever the secondary does within its model: random movers over stops of up to
//! about 40 steps (past the reach's kept steps), driven at random or steered at the primary
//! as fast as their limits allow; braking neighbours, known movers and obstacles over the
//! whole horizon, rest included.
//! Checked in continuous time; one contact fails the test.

#[cfg(feature = "f32")]
extern crate intervade_f32 as intervade;

mod common;

use common::problem::{Problem, Truth};
use common::rng::Rng;
use common::truth::{min_distance, Sampled, Segment, P3};
use common::{command_in, free_of_boxes, in_free_boxes, wide};
use intervade::{decide, decide_with, Command, Config, Fallback, Method, Workspace};
use proptest::prelude::*;
use proptest::test_runner::{Config as RunnerConfig, RngAlgorithm, TestRng, TestRunner};
use std::sync::atomic::{AtomicUsize, Ordering};

const COMMANDS_PER_PROBLEM: usize = 40;
const MOTIONS_PER_COMMAND: usize = 3;

/// A random mover steered at the primary: each of its steps it turns as far as its rate
/// limits allow toward where the primary's nominal path is at the end of that step, and
/// speeds up as far as they allow. `None` for any other secondary.
fn pursuer(truth: &Truth, rng: &mut Rng, primary: &[Segment], horizon: f64) -> Option<Sampled> {
    let Truth::Random { mover, shared: None, .. } = truth else { return None };
    let l = &mover.limits;
    let dt = wide(mover.dt);
    let (speed_min, speed_max, accel) = (wide(l.speed_min), wide(l.speed_max), wide(l.accel_max));
    let (yaw_rate, pitch_rate, pitch_max) = (wide(l.yaw_rate_max), wide(l.pitch_rate_max), wide(l.pitch_max));
    let s = &mover.state;
    let pick = |rng: &mut Rng, i: intervade::Interval| rng.range(wide(i.lo), wide(i.hi));
    let mut p = P3::new(pick(rng, s.position.x), pick(rng, s.position.y), pick(rng, s.position.z));
    let mut speed = pick(rng, s.speed).clamp(speed_min, speed_max);
    let (mut yaw, mut pitch) = (pick(rng, s.yaw), pick(rng, s.pitch).clamp(-pitch_max, pitch_max));
    let at = |t: f64| {
        let seg = primary.iter().find(|g| t <= g.t1).unwrap_or(primary.last().unwrap());
        seg.p0 + seg.v * (t.min(seg.t1) - seg.t0)
    };
    let mut segs = Vec::new();
    let mut k = 0;
    while (k as f64) * dt < horizon {
        let (t0, t1) = (k as f64 * dt, ((k + 1) as f64 * dt).min(horizon));
        let to = at(t1) - p;
        let (want_yaw, want_pitch) = (to.y.atan2(to.x), (to.z / to.norm().max(1e-12)).asin());
        let turn =
            (want_yaw - yaw + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
        yaw += turn.clamp(-yaw_rate * dt, yaw_rate * dt);
        pitch = (pitch + (want_pitch - pitch).clamp(-pitch_rate * dt, pitch_rate * dt)).clamp(-pitch_max, pitch_max);
        speed = (speed + accel * dt).clamp(speed_min, speed_max);
        let v = P3::direction(yaw, pitch) * speed;
        segs.push(Segment { t0, t1, p0: p, v });
        p = p + v * (t1 - t0);
        k += 1;
    }
    Some(Sampled::Path(segs))
}

/// The pieces of the primary's path during which it moves.
fn moving(path: &[Segment]) -> Vec<Segment> {
    path.iter().filter(|s| s.v.norm() > 0.0).map(|s| Segment { t0: s.t0, t1: s.t1, p0: s.p0, v: s.v }).collect()
}

/// Checks one random problem with `method`; returns the (command, motion) samples checked
/// and how many of them stopped in more than 16 steps.
fn check(seed: u64, method: Method) -> Result<(usize, usize), TestCaseError> {
    let mut rng = Rng::new(seed);
    let problem = Problem::random_stop(&mut rng);
    let secondaries = problem.secondaries();
    let (dt, horizon) = (problem.dt, problem.horizon);
    let config = Config {
        dt,
        horizon,
        continuation: problem.continuation,
        method,
        fallback: Fallback::Brake,
        ..Config::default()
    };
    let u = problem.admissible();
    let preferred = command_in(&mut rng, &u);
    let mut ws = Workspace::<8, 256>::new();
    let fast = decide(&problem.agent, &preferred, &secondaries, &config, ws.buffers()).unwrap();
    let toward = |c: &Command| {
        let d = c.velocity() - preferred.velocity();
        d.dot(d)
    };
    let d = decide_with(&problem.agent, &preferred, &secondaries, &config, ws.buffers(), Some(&toward)).unwrap();
    let results = &ws.results()[..secondaries.len()];
    let free_boxes = &ws.free_boxes()[..d.free_boxes];
    let chosen = [fast, d].into_iter().map(|d| (d.command, d.proved_free));
    let drawn: Vec<_> = (0..COMMANDS_PER_PROBLEM).map(|_| command_in(&mut rng, &u)).collect();
    let drawn = drawn.into_iter().map(|c| {
        let proved = match method {
            Method::Paving { .. } => in_free_boxes(free_boxes, &c),
            _ => free_of_boxes(results, &c),
        };
        (c, proved)
    });
    let (mut samples, mut long) = (0, 0);
    let (accel, dt_wide) = (wide(problem.agent.limits.accel_max), wide(dt));
    for (c, _) in chosen.chain(drawn).filter(|&(_, proved)| proved) {
        let path = problem.primary_path(&c);
        let stop_steps = 1 + (wide(c.speed) / (accel * dt_wide)).ceil() as usize;
        let moves = moving(&path);
        for (truth, radius) in &problem.truths {
            // A mover that may do anything is kept clear of while the primary moves; a braking
            // neighbour, a known mover or an obstacle over the whole horizon.
            let free_to_roam = match truth {
                Truth::Random { shared: Some(_), brakes_after, .. } => !brakes_after,
                Truth::Random { .. } => true,
                _ => false,
            };
            let checked = if free_to_roam { &moves } else { &path };
            let mut motions: Vec<Sampled> =
                (0..MOTIONS_PER_COMMAND).map(|_| truth.sample(&mut rng, wide(horizon))).collect();
            motions.extend(pursuer(truth, &mut rng, &path, wide(horizon)));
            for motion in motions {
                let dist = min_distance(checked, &motion);
                let reach = wide(problem.agent.radius) + wide(*radius);
                prop_assert!(
                    dist >= reach - 1e-9,
                    "seed {seed}: command {c:?} proved free by {method:?} under stop comes within {dist} < {reach} \
                     while moving"
                );
                samples += 1;
                long += usize::from(stop_steps > 16);
            }
        }
    }
    Ok((samples, long))
}

fn run(method: Method, cases: u32, min_samples: usize, min_long: usize) {
    let scale: u32 = std::env::var("INTERVADE_SOUNDNESS_SCALE").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
    let config = RunnerConfig { cases: cases * scale, failure_persistence: None, ..RunnerConfig::default() };
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[11; 32]);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let (total, long) = (AtomicUsize::new(0), AtomicUsize::new(0));
    runner
        .run(&any::<u64>(), |seed| {
            let (samples, stops) = check(seed, method)?;
            total.fetch_add(samples, Ordering::Relaxed);
            long.fetch_add(stops, Ordering::Relaxed);
            Ok(())
        })
        .unwrap();
    let (total, long) = (total.into_inner(), long.into_inner());
    println!(
        "{method:?} under stop: {} problems, {total} proved-free samples, {long} of stops past 16 steps",
        cases * scale
    );
    assert!(total >= min_samples * scale as usize, "only {total} proved-free samples checked (want {min_samples})");
    assert!(long >= min_long * scale as usize, "only {long} samples of stops past 16 steps (want {min_long})");
}

#[test]
fn bisect_stops_are_never_touched_while_moving() {
    run(Method::bisect(), 1500, 20_000, 2_000);
}

#[test]
fn paving_stops_are_never_touched_while_moving() {
    run(Method::Paving { eps: 0.05, max_boxes: 200 }, 800, 10_000, 1_000);
}
