//! Runs the benchmark scene's decisions in a loop, for instruction counts that a shared,
//! noisy machine cannot blur: `valgrind --tool=callgrind target/release/examples/count_decide`
//! (instructions per decision = total / iterations; `docs/performance.md`). `full` and `fast`
//! are the criterion benchmark's decisions; `brake` and `brake-fast` the same two in a braking
//! scene like `sphere-limited`'s (`scenes/braking.rs`).

#[path = "scenes/braking.rs"]
mod braking;
#[path = "../benches/scene.rs"]
mod scene;

use intervade::inclusion::TimeBisection;
use intervade::{decide, Agent, Command, Config, Method, Secondary, Workspace};

fn main() {
    let which = std::env::args().nth(1).unwrap_or_else(|| "full".into());
    let iterations: usize = std::env::args().nth(2).and_then(|n| n.parse().ok()).unwrap_or(1000);
    let (agent, secs, config, preferred): (Agent, Vec<Secondary>, Config, Command) = match which.as_str() {
        "brake" | "brake-fast" => {
            let preferred = if which == "brake" { Command::new(2.0, 0.3, 0.0) } else { Command::new(1.5, -0.3, 0.0) };
            (braking::agent(), braking::secondaries(), braking::config(), preferred)
        }
        _ => {
            // The benchmark's settings (benches/decide.rs), pinned as docs/performance.md measured them.
            let config = Config {
                horizon: 2.0 * scene::DT,
                method: Method::Bisect { steps: [10; 3] },
                time: TimeBisection { max_slices: 4 },
                ..Config::default()
            };
            let preferred = if which == "fast" { Command::new(1.5, -0.25, 0.0) } else { Command::new(2.0, 0.35, 0.0) };
            (scene::agent(), scene::secondaries(), config, preferred)
        }
    };
    let mut ws = Workspace::<16, 0>::new();
    let mut tests = 0;
    let mut last = None;
    for _ in 0..iterations {
        let d = decide(&agent, std::hint::black_box(&preferred), &secs, &config, ws.buffers()).unwrap();
        tests += d.tests;
        last = Some(d);
    }
    println!("{which}: {iterations} decisions, {} inclusion tests each; last: {last:?}", tests / iterations);
}
