//! TEMPORARY (not to be committed): fingerprints of f64 decisions, before/after comparison.
#[path = "/tmp/golden/common/mod.rs"]
mod common;

use common::problem::{Mix, Problem};
use common::rng::Rng;
use common::command_in;
use intervade::{decide, Config, Method, Strategy, Workspace};
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};

#[test]
fn golden() {
    let methods = [
        Method::Bisect { steps: [10, 10, 10] },
        Method::Paving { eps: 0.05, max_boxes: 200 },
        Method::Seed { steps: [6, 6, 6] },
    ];
    let strategies = [Strategy::GoalDirected, Strategy::MostClearance, Strategy::Fastest];
    let mut per = vec![Vec::new(); 3];
    let mut encl = DefaultHasher::new();
    let mut lines = Vec::new();
    let mut full: Vec<String> = Vec::new();
    for seed in 0..2000u64 {
        let mut rng = Rng::new(seed);
        let problem = Problem::random(&mut rng, Mix::All);
        let secondaries = problem.secondaries();
        let u = problem.admissible();
        let preferred = command_in(&mut rng, &u);
        for s in &secondaries {
            if let Ok(p) = s.prepare(problem.horizon) {
                let h = problem.horizon;
                for (a, b) in [(0.0, h), (0.0, 0.5 * h), (0.5 * h, h), (0.25 * h, 0.375 * h), (0.3 * h, 0.9 * h)] {
                    format!("{:?}", p.enclose(a, b)).hash(&mut encl);
                }
            }
        }
        let mut line = String::new();
        for (mi, m) in methods.iter().enumerate() {
            for st in strategies {
                let config = Config { dt: problem.dt, horizon: problem.horizon, method: *m, strategy: st, ..Config::default() };
                let mut ws = Workspace::<8, 256>::new();
                let d = decide(&problem.agent, &preferred, &secondaries, &config, ws.buffers());
                let s = format!("{d:?}{:?}", &ws.results()[..secondaries.len()]); full.push(format!("{seed} {mi} {st:?} {s}"));
                let mut h = DefaultHasher::new();
                s.hash(&mut h);
                per[mi].push(h.finish());
                line.push_str(&format!("{:016x} ", h.finish()));
            }
        }
        lines.push(line);
    }
    std::fs::write(std::env::var("GOLDEN_OUT").unwrap(), lines.join("\n")).unwrap();
    std::fs::write(format!("{}.full", std::env::var("GOLDEN_OUT").unwrap()), full.join("\n")).unwrap();
    println!("enclosures {:016x}", encl.finish());
}

#[test]
fn kinds() {
    for seed in [62u64, 98, 239, 244, 352] {
        let mut rng = Rng::new(seed);
        let problem = Problem::random(&mut rng, Mix::All);
        let k: Vec<&str> = problem.truths.iter().map(|(t, _)| match t {
            common::problem::Truth::Sphere(_) => "sphere",
            common::problem::Truth::Aabb(..) => "aabb",
            common::problem::Truth::Linear { .. } => "linear",
            common::problem::Truth::Path { .. } => "path",
            common::problem::Truth::Random { shared: None, .. } => "random",
            common::problem::Truth::Random { .. } => "coop",
        }).collect();
        println!("{seed}: dt {} h {} {k:?}", problem.dt, problem.horizon);
    }
}
