//! Tightness and soundness of each collision-set method on random problems (Monte Carlo).
//!
//! `cargo run --release -p intervade --example measure [problems [method]]` prints the tables of
//! `docs/methods.md`: the fraction of the truly free commands each method proves free
//! (pooled over all problems, and the median over the problems whose truly free set is a
//! strict, non-empty part of `U`: where a method's approximation decides anything), and the
//! fraction of its "free" commands that in fact collide (its miss rate).

#[path = "../tests/common/mod.rs"]
mod common;

use common::problem::{Mix, Problem};
use common::rng::Rng;
use common::truth::min_distance;
use common::{command_in, free_of_boxes, in_free_boxes, wide};
use intervade::{decide_with, Command, Config, Method, Workspace};

const COMMANDS: usize = 200;
const MOTIONS: usize = 5;

#[derive(Default)]
struct Tally {
    truly_free: usize,
    proved_and_truly_free: usize,
    proved: usize,
    proved_but_colliding: usize,
    micros: f64,
    tests: usize,
    /// Per problem with truly free and truly colliding samples: its share proved free.
    shares: Vec<f64>,
}

impl Tally {
    fn median(&mut self) -> f64 {
        self.shares.sort_by(f64::total_cmp);
        match self.shares.len() {
            0 => f64::NAN,
            n if n % 2 == 1 => self.shares[n / 2],
            n => 0.5 * (self.shares[n / 2 - 1] + self.shares[n / 2]),
        }
    }
}

fn measure(method: Method, mix: Mix, problems: usize) -> Tally {
    let mut t = Tally::default();
    for seed in 0..problems as u64 {
        let mut rng = Rng::new(seed);
        let problem = Problem::random(&mut rng, mix);
        let secondaries = problem.secondaries();
        let (dt, horizon, continuation) = (problem.dt, problem.horizon, problem.continuation);
        let config = Config { dt, horizon, continuation, method, ..Config::default() };
        let u = problem.admissible();
        let mut ws = Workspace::<8, 4096>::new();
        let cost = |_: &Command| 0.0;
        let start = std::time::Instant::now();
        let d = decide_with(&problem.agent, &u.center(), &secondaries, &config, ws.buffers(), Some(&cost)).unwrap();
        t.micros += start.elapsed().as_secs_f64() * 1e6;
        t.tests += d.tests;
        let results = &ws.results()[..secondaries.len()];
        let free = &ws.free_boxes()[..d.free_boxes];
        let (mut free_here, mut proved_here) = (0, 0);
        for _ in 0..COMMANDS {
            let c = command_in(&mut rng, &u);
            let proved = match method {
                Method::Paving { .. } => in_free_boxes(free, &c),
                _ => free_of_boxes(results, &c),
            };
            let (path, horizon) = (problem.primary_path(&c), wide(problem.horizon));
            let truly_free = problem.truths.iter().all(|(truth, r)| {
                (0..MOTIONS).all(|_| {
                    let m = truth.sample(&mut rng, horizon);
                    min_distance(&path, &m) >= wide(problem.agent.radius) + wide(*r)
                })
            });
            t.truly_free += truly_free as usize;
            t.proved += proved as usize;
            t.proved_and_truly_free += (proved && truly_free) as usize;
            t.proved_but_colliding += (proved && !truly_free) as usize;
            free_here += truly_free as usize;
            proved_here += (proved && truly_free) as usize;
        }
        if free_here > 0 && free_here < COMMANDS {
            t.shares.push(proved_here as f64 / free_here as f64);
        }
    }
    t.micros /= problems as f64;
    t
}

fn main() {
    let problems = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(2000);
    // Only the methods whose name contains this (all by default).
    let only = std::env::args().nth(2).unwrap_or_default();
    let methods = [
        ("seed N=10", Method::Seed { steps: [10, 10, 10] }),
        ("bisect N=8 (default)", Method::bisect()),
        ("bisect N=10", Method::Bisect { steps: [10, 10, 10] }),
        ("paving eps=0.05, 256 boxes (default)", Method::paving()),
        ("paving eps=0.02, 256 boxes", Method::Paving { eps: 0.02, max_boxes: 256 }),
        ("paving eps=0.1", Method::Paving { eps: 0.1, max_boxes: 4096 }),
        ("paving eps=0.05", Method::Paving { eps: 0.05, max_boxes: 4096 }),
        ("paving eps=0.02", Method::Paving { eps: 0.02, max_boxes: 4096 }),
    ];
    for (title, mix) in [
        ("static and predictable, known exactly", Mix::Exact),
        ("harsher: known exactly, close, split collision sets, narrow gaps", Mix::Harsh),
        ("every type, with sensing bounds", Mix::All),
    ] {
        println!("\n{title}: {problems} problems x {COMMANDS} commands (x {MOTIONS} secondary motions)\n");
        println!(
            "| method | truly free proved free, pooled | median per problem | proved free but colliding (miss rate) \
             | inclusion tests per decision | µs per decision |"
        );
        println!("|---|---|---|---|---|---|");
        for (name, method) in methods.into_iter().filter(|(name, _)| name.contains(only.as_str())) {
            let mut t = measure(method, mix, problems);
            let median = t.median();
            println!(
                "| {name} | {:.1}% ({}/{}) | {:.1}% (of {}) | {:.2}% ({}/{}) | {:.0} | {:.1} |",
                100.0 * t.proved_and_truly_free as f64 / t.truly_free.max(1) as f64,
                t.proved_and_truly_free,
                t.truly_free,
                100.0 * median,
                t.shares.len(),
                100.0 * t.proved_but_colliding as f64 / t.proved.max(1) as f64,
                t.proved_but_colliding,
                t.proved,
                t.tests as f64 / problems as f64,
                t.micros
            );
        }
    }
}
