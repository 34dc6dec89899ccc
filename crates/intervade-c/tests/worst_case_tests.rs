//! The worst-case number of inclusion tests per decision (`docs/embedded.md`), checked on
//! adversarial problems: the count (`Decision::tests`) never exceeds the formula, and
//! reaches it.
//!
//! With `n` secondaries, `N = Σ steps[d]` over the dimensions `d` where the admissible box
//! `U` is not a point, `B = max_boxes`, and `F = n` for the goal-directed strategy without a
//! user cost (the fast path tests the preferred command against each secondary until one
//! is not proved free), else `F = 0`:
//! - bisect: `F + n·((1 + 2S)(1 + 2N) + S) + n·C` with `S = MAX_SPLITS` (test of `U`, then
//!   `N_d` bisections from each side; per split of a large box the test of its centre and
//!   the bisections of its two halves; then with `refine` each of the `C = 3 + 6Pn + g^k`
//!   candidates, `P = MAX_PIECES`, against each secondary whose pieces hold it; `C = 0`
//!   without `refine`). A secondary undecided everywhere has an undecided centre and its
//!   box is not split: it costs `2 + 2N` (the splits' worst case is reached in
//!   `crates/intervade/tests/pieces.rs`);
//! - seed:   `F + n·(1 + 4N)`  (test of `U`, then up to 4 tests per iteration: `[R]`,
//!   `[L]`, `[LL]`, `[RR]`);
//! - paving: `F + B·n + 4n` (test of `U` per secondary, the paving's first box, then each of
//!   at most `B − 1` more boxes against the secondaries its parent's test did not prove
//!   free, then with `refine` the preferred, current and braking commands and braking
//!   toward the preferred heading on their own; `4n` only with `refine`).
//!
//! Candidate scoring (not inclusion tests) is bounded too: at most `C = 3 + 6Pn + g^k`
//! candidates for seed and bisect (`g = grid`, `k` = dimensions of `U` that are not points;
//! bisect with `refine` streams them twice) and `2·B` for paving (`2·B + 4` with `refine`); each is scored once per
//! pass (a user cost call, or `n` clearance evaluations of 8 time slices each for the
//! most-clearance strategy).

use intervade_core::collision::{MAX_PIECES, MAX_SPLITS};
use intervade_core::secondary::ConstantVelocity;
use intervade_core::{
    decide, decide_with, Agent, AgentState, Command, Config, Continuation, Fallback, IBox3, Limits, Method, Motion,
    Secondary, Strategy, Vec3, Workspace,
};
use std::cell::Cell;

const DT: f64 = 0.125;

fn agent(pitch_rate: f64) -> Agent {
    let limits = Limits::new(0.0, 2.0, 4.0, 1.5, pitch_rate, 0.5).unwrap();
    Agent::new(AgentState::new(Vec3::ZERO, 1.0, 0.0, 0.0).unwrap(), limits, 0.5).unwrap()
}

/// A neighbour sensed so poorly (a 100 m box around the primary) that every test of every
/// box is undecided: never proved free (the box contains the primary), never proved
/// colliding (it is far larger than the sum of radii).
fn everywhere() -> Secondary<'static> {
    let cv = ConstantVelocity { position: IBox3::centered(Vec3::ZERO, 50.0), velocity: IBox3::ZERO };
    Secondary::new(Motion::ConstantVelocity(cv), 0.5).unwrap()
}

/// A neighbour close enough to be prepared (the broad phase keeps it) but free of all of `U`.
fn near_but_free() -> Secondary<'static> {
    Secondary::sphere(Vec3::new(0.0, -0.9, 0.0), 0.2).unwrap()
}

fn non_point_dims(a: &Agent) -> Vec<usize> {
    let u = a.admissible(DT).unwrap();
    (0..3).filter(|&d| !u.get(d).is_point()).collect()
}

/// The formula of the module comment.
fn bound(a: &Agent, config: &Config, n: usize, fast_path: bool) -> usize {
    let f = if fast_path && config.strategy == Strategy::GoalDirected { n } else { 0 };
    let dims = non_point_dims(a);
    match config.method {
        Method::Bisect { steps } => {
            let refined = if config.refine { candidates(a, config, n) } else { 0 };
            let bisection = 1 + 2 * dims.iter().map(|&d| steps[d]).sum::<usize>();
            f + n * ((1 + 2 * MAX_SPLITS) * bisection + MAX_SPLITS) + n * refined
        }
        Method::Seed { steps } => f + n * (1 + 4 * dims.iter().map(|&d| steps[d]).sum::<usize>()),
        Method::Paving { max_boxes, .. } => f + max_boxes * n + if config.refine { 4 * n } else { 0 },
    }
}

/// Candidates of one pass of seed or bisect: `3 + 6Pn + g^k`.
fn candidates(a: &Agent, config: &Config, n: usize) -> usize {
    3 + 6 * MAX_PIECES * n + config.grid.pow(non_point_dims(a).len() as u32)
}

/// Candidates of one pass when the target lies in one piece of each of `n` secondaries:
/// `3 + 6n + g^k`.
fn candidates_in_one_piece(a: &Agent, config: &Config, n: usize) -> usize {
    3 + 6 * n + config.grid.pow(non_point_dims(a).len() as u32)
}

/// Tests of the everywhere-undecided case: bisect's boxes are not split (their centres are
/// undecided), so each secondary costs one bisection and the test of its box's centre.
fn undecided_everywhere(a: &Agent, config: &Config, n: usize, fast_path: bool) -> usize {
    match config.method {
        Method::Bisect { steps } => {
            let f = if fast_path && config.strategy == Strategy::GoalDirected { n } else { 0 };
            f + n * (2 + 2 * non_point_dims(a).iter().map(|&d| steps[d]).sum::<usize>())
        }
        _ => bound(a, config, n, fast_path),
    }
}

fn tests_of(a: &Agent, secondaries: &[Secondary], config: &Config) -> usize {
    let preferred = Command::new(2.0, 0.3, 0.1);
    let mut ws = Workspace::<8, 512>::new();
    decide(a, &preferred, secondaries, config, ws.buffers()).unwrap().tests
}

#[test]
#[cfg_attr(miri, ignore = "thousands of worst-case decisions of the core (no unsafe code, no C ABI): hours under Miri")]
fn the_bound_is_reached_by_secondaries_undecided_everywhere() {
    for pitch_rate in [0.0, 0.5] {
        let a = agent(pitch_rate);
        for n in [1, 3, 8] {
            let around = vec![everywhere(); n];
            for method in [
                Method::Bisect { steps: [10, 10, 10] },
                Method::Bisect { steps: [3, 7, 2] },
                Method::Seed { steps: [10, 10, 10] },
                Method::Seed { steps: [5, 1, 4] },
                Method::Paving { eps: 1e-9, max_boxes: 200 },
            ] {
                // Without the fast path (any strategy but goal-directed) the bound is exact.
                let config = Config { method, strategy: Strategy::Fastest, refine: false, ..Config::default() };
                let got = tests_of(&a, &around, &config);
                assert_eq!(got, undecided_everywhere(&a, &config, n, true), "{method:?}, n = {n}");
                assert!(got <= bound(&a, &config, n, true));
                // Goal-directed: the fast path stops at the first secondary, which is not free.
                let config = Config { method, refine: false, ..Config::default() };
                let got = tests_of(&a, &around, &config);
                assert_eq!(got, 1 + undecided_everywhere(&a, &config, n, false), "{method:?}, n = {n}");
                assert!(got <= bound(&a, &config, n, true));
                if n == 1 {
                    assert_eq!(got, undecided_everywhere(&a, &config, n, true), "n = 1 reaches the full count");
                }
                // Refinement: every bisect candidate lies in every box, no paving box holds the
                // four commands paving refines; each stops at its first test.
                let refined = Config { refine: true, ..config };
                let extra = match method {
                    Method::Bisect { .. } => candidates_in_one_piece(&a, &config, n),
                    Method::Paving { .. } => 4,
                    Method::Seed { .. } => 0,
                };
                let got_refined = tests_of(&a, &around, &refined);
                assert_eq!(got_refined, got + extra, "{method:?}, n = {n}, refined");
                assert!(got_refined <= bound(&a, &refined, n, true));
            }
        }
    }
}

#[test]
#[cfg_attr(miri, ignore = "thousands of worst-case decisions of the core (no unsafe code, no C ABI): hours under Miri")]
fn the_fast_path_term_reaches_n() {
    // n - 1 neighbours free of all of U, then one undecided everywhere: the fast path tests
    // all n, each free one costs one more test (of U), the last one the full bisection.
    let a = agent(0.5);
    let config = Config::default();
    let Method::Bisect { steps } = config.method else { panic!("the default method is bisect") };
    let steps: usize = non_point_dims(&a).iter().map(|&d| steps[d]).sum();
    for n in [2, 5, 8] {
        let mut around = vec![near_but_free(); n - 1];
        around.push(everywhere());
        // Refinement: every candidate lies in the last box only (the others are free of U),
        // so it has the faces of that one box: 3 + 6 + g^k candidates, one test each.
        let refined = candidates_in_one_piece(&a, &config, 1);
        // The blocking one: its bisection and the test of its box's centre (not split).
        assert_eq!(tests_of(&a, &around, &config), n + (n - 1) + (2 + 2 * steps) + refined);
    }
}

/// xorshift64*: deterministic adversarial sampling without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() * n as f64) as usize % n
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

fn random_secondary(rng: &mut Rng) -> Secondary<'static> {
    let p = Vec3::new(rng.range(-2.5, 2.5), rng.range(-2.5, 2.5), rng.range(-0.5, 0.5));
    match rng.below(5) {
        0 => everywhere(),
        1 => Secondary::sphere(p, rng.range(0.0, 1.0)).unwrap(),
        2 => {
            let limits = Limits::new(0.0, 2.0, 4.0, 1.5, 0.5, 0.5).unwrap();
            let state = AgentState::new(p, rng.range(0.0, 2.0), rng.range(-3.0, 3.0), 0.0).unwrap();
            Secondary::random(state, limits, DT, rng.range(0.1, 0.6)).unwrap()
        }
        3 => {
            let cv = ConstantVelocity {
                position: IBox3::centered(p, rng.range(0.0, 3.0)),
                velocity: IBox3::centered(
                    Vec3::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0), 0.0),
                    rng.range(0.0, 1.0),
                ),
            };
            Secondary::new(Motion::ConstantVelocity(cv), rng.range(0.0, 0.5)).unwrap()
        }
        _ => Secondary::aabb(p, Vec3::new(p.x + rng.range(0.0, 2.0), p.y + rng.range(0.0, 2.0), p.z + 1.0)).unwrap(),
    }
}

#[test]
#[cfg_attr(miri, ignore = "thousands of worst-case decisions of the core (no unsafe code, no C ABI): hours under Miri")]
fn the_count_never_exceeds_the_bound_and_candidates_are_bounded() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let strategies = [Strategy::GoalDirected, Strategy::Fastest, Strategy::LeastChange, Strategy::MostClearance];
    let mut reached = 0;
    for case in 0..3000 {
        let a = agent(if rng.below(2) == 0 { 0.0 } else { 0.5 });
        let n = 1 + rng.below(8);
        let around: Vec<_> = (0..n).map(|_| random_secondary(&mut rng)).collect();
        let steps = [rng.below(12), rng.below(12), rng.below(12)];
        let method = match rng.below(3) {
            0 => Method::Seed { steps },
            1 => Method::Bisect { steps },
            _ => Method::Paving { eps: rng.range(1e-4, 0.3), max_boxes: 1 + rng.below(255) },
        };
        let grid = 1 + rng.below(16);
        let config = Config {
            method,
            grid,
            strategy: strategies[rng.below(4)],
            horizon: DT * (1 + rng.below(4)) as f64,
            refine: rng.below(2) == 0,
            continuation: if rng.below(2) == 0 { Continuation::Hold } else { Continuation::Brake },
            ..Config::default()
        };
        let preferred = Command::new(rng.range(0.0, 2.0), rng.range(-1.0, 1.0), rng.range(-0.3, 0.3));
        let mut ws = Workspace::<8, 512>::new();
        let d = decide(&a, &preferred, &around, &config, ws.buffers()).unwrap();
        let b = bound(&a, &config, n, true);
        assert!(d.tests <= b, "case {case}: {} tests > bound {b} ({config:?})", d.tests);
        reached += usize::from(d.tests == b);

        // Candidates scored: count the calls of a user cost (no fast path with a cost).
        let calls = Cell::new(0usize);
        let cost = |c: &Command| {
            calls.set(calls.get() + 1);
            c.speed
        };
        let mut ws = Workspace::<8, 512>::new();
        let d = decide_with(&a, &preferred, &around, &config, ws.buffers(), Some(&cost)).unwrap();
        assert!(d.tests <= bound(&a, &config, n, false), "case {case}: with a cost");
        let candidates = match config.method {
            Method::Paving { max_boxes, .. } => 2 * max_boxes + if config.refine { 4 } else { 0 },
            Method::Bisect { .. } if config.refine => 2 * candidates(&a, &config, n),
            Method::Bisect { .. } => candidates(&a, &config, n),
            // One box per secondary.
            _ => candidates_in_one_piece(&a, &config, n),
        };
        // The max-clearance fallback scores its own candidates by the same cost, for ties:
        // `4 + min(g, 3)^k` (docs/embedded.md).
        let fallback = match d.fallback {
            Some(Fallback::MaxClearance) => 4 + grid.min(3).pow(non_point_dims(&a).len() as u32),
            _ => 0,
        };
        let candidates = candidates + fallback;
        assert!(calls.get() <= candidates, "case {case}: {} candidates > {candidates}", calls.get());
    }
    assert!(reached > 0, "some sampled problem reaches the bound");
}
