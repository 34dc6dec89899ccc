//! The declared execution error (`docs/guarantee.md`, "Execution error"): no command proved
//! free under a declared bound collides, whatever execution within the bound the body makes,
//! checked in continuous time; a bound never proves more than exact execution; bad bounds are
//! named errors.
//!
//! Also built by `intervade-f32` (its `[[test]]` entries), on the `f32` core.

// The crate under test: the `f32` build's, under the name of the `f64` one.
#[cfg(feature = "f32")]
extern crate intervade_f32 as intervade;

mod common;

use common::problem::{Mix, Problem, Truth};
use common::rng::Rng;
use common::truth::{executed_path, min_distance, p3, Segment, P3};
use common::{command_in, free_of_boxes, in_free_boxes, real, wide};
use intervade::{decide, decide_with, Command, Config, Continuation, ExecutionError, Method, Real, Workspace};

const PROBLEMS: u64 = 10_000;
const COMMANDS_PER_PROBLEM: usize = 12;
const EXECUTIONS_PER_COMMAND: usize = 4;

/// A random bound: each field 0 a third of the time (so every subset of errors occurs).
fn random_bound(rng: &mut Rng, dt: f64) -> ExecutionError {
    let mut field = |hi: f64| if rng.below(3) == 0 { 0.0 } else { real(rng.uniform(0.0, hi)) };
    ExecutionError {
        delay: field(dt),
        speed: field(0.4),
        heading: field(0.4),
        position: field(0.1),
        position_rate: field(0.3),
    }
}

/// One execution of command `c` within bound `e` scaled by `scale` (1: the bound itself),
/// by the checker's sampler (`common::truth::executed_path`): the commanded steps (held, or
/// braking after the first), the state's velocity over the delay.
fn execution(rng: &mut Rng, problem: &Problem, c: &Command, e: &ExecutionError, scale: f64) -> Vec<Segment> {
    let (dt, horizon) = (wide(problem.dt), wide(problem.horizon));
    let s = &problem.agent.state;
    let scaled = |x: Real| real(wide(x) * scale);
    let e = ExecutionError {
        delay: scaled(e.delay),
        speed: scaled(e.speed),
        heading: scaled(e.heading),
        position: scaled(e.position),
        position_rate: scaled(e.position_rate),
    };
    let l = &problem.agent.limits;
    let steps = (horizon / dt).ceil() as usize + 1;
    let commands = (0..steps)
        .map(|k| {
            let speed = match problem.continuation {
                Continuation::Brake if k > 0 => {
                    (wide(c.speed) - k as f64 * wide(l.accel_max) * dt).max(wide(l.speed_min))
                }
                _ => wide(c.speed),
            };
            (speed, wide(c.yaw), wide(c.pitch))
        })
        .collect::<Vec<_>>();
    let before = P3::direction(wide(s.yaw), wide(s.pitch)) * wide(s.speed);
    let delay = rng.range(0.0, wide(e.delay));
    executed_path(rng, p3(s.position), before, &commands, (dt, delay, horizon), &e)
}

/// A random problem of every secondary type, its cooperative neighbours (those that shared
/// a command) executing within random bounds of their own, and the primary's random bound.
fn random_problem(rng: &mut Rng) -> (Problem, ExecutionError) {
    let mut problem = Problem::random(rng, Mix::All);
    let dt = wide(problem.dt);
    for (truth, _) in &mut problem.truths {
        if let Truth::Random { shared: Some(_), execution, .. } = truth {
            *execution = random_bound(rng, dt);
        }
    }
    let e = random_bound(rng, dt);
    (problem, e)
}

/// Proved-free commands of one problem under a random bound (the chosen ones and drawn ones,
/// of a goal-directed decision and of a whole free set by a user cost), with the config.
fn proved(rng: &mut Rng, problem: &Problem, e: ExecutionError) -> (Config, Vec<Command>) {
    let method = if rng.below(2) == 0 { Method::bisect() } else { Method::Paving { eps: 0.05, max_boxes: 200 } };
    let (dt, horizon, continuation) = (problem.dt, problem.horizon, problem.continuation);
    let config = Config { dt, horizon, continuation, method, execution: e, ..Config::default() };
    let secondaries = problem.secondaries();
    let u = problem.admissible();
    let preferred = command_in(rng, &u);
    let mut ws = Workspace::<8, 256>::new();
    let fast = decide(&problem.agent, &preferred, &secondaries, &config, ws.buffers()).unwrap();
    let target = preferred.velocity();
    let cost = move |c: &Command| {
        let d = c.velocity() - target;
        d.dot(d)
    };
    let whole = decide_with(&problem.agent, &preferred, &secondaries, &config, ws.buffers(), Some(&cost)).unwrap();
    let results = &ws.results()[..secondaries.len()];
    let free_boxes = &ws.free_boxes()[..whole.free_boxes];
    let mut commands: Vec<Command> = [fast, whole].into_iter().filter(|d| d.proved_free).map(|d| d.command).collect();
    for _ in 0..COMMANDS_PER_PROBLEM {
        let c = command_in(rng, &u);
        let free = match method {
            Method::Paving { .. } => in_free_boxes(free_boxes, &c),
            _ => free_of_boxes(results, &c),
        };
        if free {
            commands.push(c);
        }
    }
    (config, commands)
}

/// The least clearance (m) of sampled executions within `scale` times the bound of proved
/// commands of random problems, and how many (execution, motion) pairs were checked.
fn least_clearance(problems: u64, scale: f64, first_seed: u64) -> (f64, usize) {
    let (mut least, mut pairs) = (f64::INFINITY, 0);
    for seed in first_seed..first_seed + problems {
        let mut rng = Rng::new(seed);
        let (problem, e) = random_problem(&mut rng);
        let (_, commands) = proved(&mut rng, &problem, e);
        let horizon = wide(problem.horizon);
        for c in &commands {
            for _ in 0..EXECUTIONS_PER_COMMAND {
                let path = execution(&mut rng, &problem, c, &e, scale);
                for (truth, radius) in &problem.truths {
                    let motion = truth.sample(&mut rng, horizon);
                    let reach = wide(problem.agent.radius) + wide(*radius);
                    let clearance = min_distance(&path, &motion) - reach;
                    assert!(
                        scale > 1.0 || clearance >= -1e-9,
                        "seed {seed}: {c:?} proved free under {e:?} comes {clearance} m into contact"
                    );
                    least = least.min(clearance);
                    pairs += 1;
                }
            }
        }
    }
    (least, pairs)
}

#[test]
fn no_execution_within_the_bound_collides() {
    let start = std::time::Instant::now();
    let (least, pairs) = least_clearance(PROBLEMS, 1.0, 0);
    println!(
        "{PROBLEMS} problems, {pairs} (execution, motion) pairs, least clearance {least:.3e} m, {:?}",
        start.elapsed()
    );
    assert!(pairs >= 100_000, "only {pairs} pairs checked");
}

/// The negative control: the same sampler, executions at four times the bound, does find
/// contacts (so the test above can fail).
#[test]
fn executions_beyond_the_bound_do_collide() {
    let (least, _) = least_clearance(2_000, 4.0, 1 << 40);
    assert!(least < 0.0, "no contact found beyond the bound (least clearance {least})");
}

/// A bound never proves a command that exact execution does not: over random problems, the
/// proved commands drawn under a bound are proved without one too.
#[test]
fn a_bound_never_proves_more_than_exact_execution() {
    let mut checked = 0;
    for seed in 0..2_000 {
        let mut rng = Rng::new(seed);
        let (problem, e) = random_problem(&mut rng);
        let (config, commands) = proved(&mut rng, &problem, e);
        let exact = Config { execution: ExecutionError::ZERO, ..config };
        let secondaries = problem.secondaries();
        let mut ws = Workspace::<8, 256>::new();
        for c in commands {
            // The command as the only preference: proved (fast path or refinement) without
            // the bound if it was with it.
            let d = decide(&problem.agent, &c, &secondaries, &exact, ws.buffers()).unwrap();
            assert!(d.proved_free, "seed {seed}: {c:?} proved under {e:?} but not without it");
            checked += 1;
        }
    }
    assert!(checked > 1_000, "only {checked} commands compared");
}

#[test]
fn bad_bounds_are_named_errors() {
    let fields = ["delay", "speed", "heading", "position", "position_rate"];
    for (i, name) in fields.iter().enumerate() {
        for bad in [intervade::Real::NAN, intervade::Real::INFINITY, -1.0] {
            let mut values = [0.0; 5];
            values[i] = bad;
            let [delay, speed, heading, position, position_rate] = values;
            let execution = ExecutionError { delay, speed, heading, position, position_rate };
            let err = Config { execution, ..Config::default() }.validate().unwrap_err();
            assert_eq!(err.field, format!("config.execution.{name}"), "{bad}");
        }
    }
}
