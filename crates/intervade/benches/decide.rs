//! Speed of the core (`cargo bench -p intervade --bench decide`), with ORCA (`dodgy_3d`, a
//! port of RVO2-3D) on the same neighbourhood in the same run. Numbers: `docs/performance.md`.

use criterion::{criterion_group, criterion_main, Criterion};
use intervade::inclusion::{test_motion_secondary, PrimaryMotion, TimeBisection};
use intervade::{decide, Command, Config, Method, Vec3, Workspace};
use std::borrow::Cow;
use std::hint::black_box;

#[path = "scene.rs"]
mod scene;
use scene::*;

fn bench(c: &mut Criterion) {
    let agent = agent();
    let secs = secondaries();
    // The settings docs/performance.md measured (10 bisection steps, 4 time slices), pinned
    // so that the library's defaults may change without moving the numbers under them.
    let config = Config {
        horizon: 2.0 * DT,
        method: Method::Bisect { steps: [10; 3] },
        time: TimeBisection { max_slices: 4 },
        ..Config::default()
    };

    let u = agent.admissible(DT).unwrap();
    let prepared = secs[0].prepare(config.horizon).unwrap();
    let motion = PrimaryMotion { position: Vec3::ZERO, velocity: u.velocity_enclosure(), then: None, rest_after: None };
    c.bench_function("inclusion test (interval, U vs one random mover)", |b| {
        b.iter(|| test_motion_secondary(black_box(&motion), &prepared, 1.0, DT, config.time))
    });

    // Toward the densest neighbours: the preferred command is not free, the full method runs.
    let blocked = Command::new(2.0, 0.35, 0.0);
    let mut ws = Workspace::<16, 0>::new();
    let d = decide(&agent, &blocked, &secs, &config, ws.buffers()).unwrap();
    println!("full decision: {d:?}");
    for r in &ws.results()[..secs.len()] {
        println!("  {} {:?}", r.test, r.collision_box.map(|b| (b.speed, b.yaw, b.pitch)));
    }
    assert!(!d.preferred_free, "the full-decision benchmark must not take the fast path");
    assert!(d.fallback.is_none(), "the full-decision benchmark must find a free command");
    c.bench_function("decision, 10 secondaries, bisect 10 steps", |b| {
        b.iter(|| decide(&agent, black_box(&blocked), &secs, &config, ws.buffers()).unwrap())
    });

    let open = Command::new(1.5, -0.25, 0.0);
    let d = decide(&agent, &open, &secs, &config, ws.buffers()).unwrap();
    println!("fast path: {d:?}");
    assert!(d.preferred_free, "the fast-path benchmark must take the fast path");
    c.bench_function("decision, 10 secondaries, preferred proved free", |b| {
        b.iter(|| decide(&agent, black_box(&open), &secs, &config, ws.buffers()).unwrap())
    });

    let to_glam = |v: Vec3| dodgy_3d::Vec3::new(v.x as f32, v.y as f32, v.z as f32);
    let orca_agent = |p: Vec3, v: Vec3| dodgy_3d::Agent {
        position: to_glam(p),
        velocity: to_glam(v),
        radius: 0.5,
        avoidance_responsibility: 1.0,
    };
    let me = orca_agent(Vec3::ZERO, Vec3::new(1.5, 0.0, 0.0));
    let others: Vec<Cow<dodgy_3d::Agent>> =
        neighbours().into_iter().map(|(p, v)| Cow::Owned(orca_agent(p, v))).collect();
    let options = dodgy_3d::AvoidanceOptions { time_horizon: 10.0 * DT as f32 };
    let preferred = to_glam(blocked.velocity());
    c.bench_function("orca (dodgy_3d), 10 neighbours", |b| {
        b.iter(|| me.compute_avoiding_velocity(black_box(&others), preferred, 2.0, DT as f32, &options))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
