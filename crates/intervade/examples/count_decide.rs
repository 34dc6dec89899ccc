//! Runs the benchmark scene's decisions in a loop, for instruction counts that a shared,
//! noisy machine cannot blur: `valgrind --tool=callgrind target/release/examples/count_decide`
//! (instructions per decision = total / iterations; `docs/performance.md`).

#[path = "../benches/scene.rs"]
mod scene;

use intervade::inclusion::TimeBisection;
use intervade::{decide, Command, Config, Method, Workspace};
use scene::*;

fn main() {
    let which = std::env::args().nth(1).unwrap_or_else(|| "full".into());
    let iterations: usize = std::env::args().nth(2).and_then(|n| n.parse().ok()).unwrap_or(1000);
    let agent = agent();
    let secs = secondaries();
    // The benchmark's settings (benches/decide.rs), pinned as docs/performance.md measured them.
    let config = Config {
        horizon: 2.0 * DT,
        method: Method::Bisect { steps: [10; 3] },
        time: TimeBisection { max_slices: 4 },
        ..Config::default()
    };
    let preferred = match which.as_str() {
        "fast" => Command::new(1.5, -0.25, 0.0),
        _ => Command::new(2.0, 0.35, 0.0),
    };
    let mut ws = Workspace::<16, 0>::new();
    let mut tests = 0;
    for _ in 0..iterations {
        tests += decide(&agent, std::hint::black_box(&preferred), &secs, &config, ws.buffers()).unwrap().tests;
    }
    println!("{which}: {iterations} decisions, {} inclusion tests each", tests / iterations);
}
