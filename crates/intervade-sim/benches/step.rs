//! The simulator's whole step (sensing, the façade's decision, integration and the
//! continuous-time accounting) on the layout of crates/intervade-swarm/benches/swarm.rs:
//! 1,000 to 10,000 agents on a cubic lattice 4 m apart, radius 0.5, holonomic at 2 m/s,
//! each heading through the centre to its mirror point.
//! `cargo bench -p intervade-sim --bench step`; numbers in docs/swarm.md.

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion};
use intervade::{Command, Vec3};
use intervade_sim::{holonomic, AgentSpec, SimConfig, Simulation};

const DT: f64 = 0.125;

fn lattice(n: usize) -> Vec<(Vec3, Vec3)> {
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

fn simulation(n: usize) -> Simulation {
    let config = SimConfig { dt: DT, horizon: DT, seed: 1, record_trajectories: false, ..SimConfig::default() };
    let mut sim = Simulation::new(config).unwrap();
    for (p, g) in lattice(n) {
        let mut spec = AgentSpec::cooperative(p, g, 0.5, holonomic(2.0, DT));
        let heading = Command::toward(p, g, 2.0, 1.0);
        (spec.speed, spec.yaw, spec.pitch) = (2.0, heading.yaw, heading.pitch);
        sim.add_agent(spec).unwrap();
    }
    sim
}

fn whole_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("simulation_step");
    group.sample_size(10);
    for n in [1_000, 2_000, 5_000, 10_000] {
        // The first step from the lattice each time, as the façade's benchmark decides it.
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter_batched(|| simulation(n), |mut sim| sim.step().unwrap().rounds, BatchSize::LargeInput)
        });
    }
    group.finish();
}

criterion_group!(benches, whole_step);
criterion_main!(benches);
