//! One decision step of the façade (every agent decides, with the broad phase and the
//! priority rounds) at 1,000 to 10,000 agents on a cubic lattice of constant density (4 m
//! apart, radius 0.5, holonomic at 2 m/s, each heading through the centre to its mirror
//! point). The simulator's whole step on the same layout: crates/intervade-sim/benches/step.rs.
//! `cargo bench -p intervade-swarm --bench swarm`; numbers in docs/swarm.md.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use intervade::{AgentState, Command, Vec3};
use intervade_swarm::{holonomic, Measured, Swarm, SwarmConfig, Target};

const DT: f64 = 0.125;

/// The lattice of `n` agents (the first `n` points of the smallest cube that holds them).
pub fn lattice(n: usize) -> Vec<(Vec3, Vec3)> {
    let side = (n as f64).cbrt().ceil() as usize;
    let c = (side as f64 - 1.0) * 2.0;
    (0..n)
        .map(|i| {
            let (x, y, z) = (i % side, (i / side) % side, i / (side * side));
            let p = Vec3::new(4.0 * x as f64 - c, 4.0 * y as f64 - c, 4.0 * z as f64 - c);
            (p, p * -1.0)
        })
        .collect()
}

fn swarm(n: usize) -> Swarm {
    let mut s = Swarm::new(SwarmConfig { dt: DT, horizon: DT, seed: 1, ..SwarmConfig::default() }).unwrap();
    let limits = holonomic(2.0, DT);
    for (p, g) in lattice(n) {
        let heading = Command::toward(p, g, 2.0, 1.0);
        let state = AgentState { position: p, speed: 2.0, yaw: heading.yaw, pitch: heading.pitch };
        s.add_agent(0.5, limits, Measured::exact(0.0, &state), Target::Goal(g)).unwrap();
    }
    s
}

fn decide_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("facade_decide_step");
    group.sample_size(10);
    for n in [1_000, 2_000, 5_000, 10_000] {
        let mut s = swarm(n);
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| b.iter(|| s.decide(0.0).unwrap().rounds));
    }
    group.finish();
}

criterion_group!(benches, decide_step);
criterion_main!(benches);
