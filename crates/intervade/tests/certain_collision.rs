//! Every box that `inclusion::certain_collision` proves colliding collides: random problems
//! of the three mixes, random boxes of commands, and for each proof, commands sampled in the
//! box (bounds drawn often) against true motions of the secondary, each checked in
//! continuous time with the exact distance of `common::truth`. One sample that stays clear
//! fails the test.
//!
//! Also built by `intervade-f32` (its `[[test]]` entries), on the `f32` core.

#[cfg(feature = "f32")]
extern crate intervade_f32 as intervade;

mod common;

use common::problem::{Mix, Problem};
use common::rng::Rng;
use common::truth::min_distance;
use common::{command_in, real, wide};
use intervade::decide::primary_motion;
use intervade::inclusion::certain_collision;
use intervade::model::contact_distance_lower;
use intervade::{CommandBox, Config, Interval};

const BOXES_PER_PROBLEM: usize = 40;
const COMMANDS_PER_BOX: usize = 12;
const MOTIONS_PER_COMMAND: usize = 3;
/// The checker's tolerance (`tests/soundness.rs`): its `f64` error is far below it.
const TOLERANCE: f64 = 1e-9;

/// A box of commands inside `u` around a command drawn in it, its widths `u`'s over `2^k`,
/// `k` up to 7 (a point when `k` is 8).
fn box_in(rng: &mut Rng, u: &CommandBox) -> CommandBox {
    let c = command_in(rng, u);
    let scale = 0.5f64.powi(rng.below(9) as i32);
    let around = |rng: &mut Rng, i: Interval, x| {
        let half = if scale < 0.005 { 0.0 } else { 0.5 * wide(i.width()) * scale * rng.uniform(0.2, 1.0) };
        let (lo, hi) = ((wide(x) - half).max(wide(i.lo)), (wide(x) + half).min(wide(i.hi)));
        Interval::new_unchecked(real(lo).max(i.lo), real(hi).min(i.hi))
    };
    CommandBox {
        speed: around(rng, u.speed, c.speed),
        yaw: around(rng, u.yaw, c.yaw),
        pitch: around(rng, u.pitch, c.pitch),
    }
}

/// Proofs of boxes that are not a point, and samples checked: against still secondaries,
/// against moving ones.
fn check(seed: u64, mix: Mix) -> [(usize, usize); 2] {
    let mut rng = Rng::new(seed);
    let problem = Problem::random(&mut rng, mix);
    let margin = real(if rng.below(2) == 0 { 0.0 } else { rng.uniform(0.0, 0.1) });
    let config = Config {
        dt: problem.dt,
        horizon: problem.horizon,
        continuation: problem.continuation,
        margin,
        ..Config::default()
    };
    let (agent, horizon) = (problem.agent, wide(problem.horizon));
    let secondaries = problem.secondaries();
    let u = problem.admissible();
    let mut counts = [(0, 0); 2];
    for _ in 0..BOXES_PER_PROBLEM {
        let b = box_in(&mut rng, &u);
        let motion = primary_motion(&agent, &b, &config);
        for (s, (truth, radius)) in secondaries.iter().zip(&problem.truths) {
            let mut prepared = s.prepare(config.horizon).unwrap();
            if rng.below(2) == 0 {
                prepared.cache_slices(config.horizon);
            }
            let reach = contact_distance_lower(agent.radius, *radius, margin);
            if !certain_collision(&motion, &b, &prepared, reach, config.horizon) {
                continue;
            }
            let moving = prepared.enclose(0.0, config.horizon).rate != intervade::IBox3::ZERO;
            let count = &mut counts[moving as usize];
            count.0 += (b.speed.width() > 0.0 || b.yaw.width() > 0.0 || b.pitch.width() > 0.0) as usize;
            let contact = wide(agent.radius) + wide(*radius) + wide(margin);
            for _ in 0..COMMANDS_PER_BOX {
                let c = command_in(&mut rng, &b);
                let path = problem.primary_path(&c);
                for _ in 0..MOTIONS_PER_COMMAND {
                    let d = min_distance(&path, &truth.sample(&mut rng, horizon));
                    assert!(
                        d < contact + TOLERANCE,
                        "seed {seed}: {c:?} of {b:?} proved colliding, but clear by {} m",
                        d - contact
                    );
                    count.1 += 1;
                }
            }
        }
    }
    counts
}

#[test]
fn every_command_of_a_box_proved_colliding_collides() {
    for (mix, problems, least) in [(Mix::Exact, 1500, 200), (Mix::Harsh, 1500, 1000), (Mix::All, 1500, 100)] {
        let mut total = [(0, 0); 2];
        for seed in 0..problems {
            let c = check(seed, mix);
            for k in 0..2 {
                total[k].0 += c[k].0;
                total[k].1 += c[k].1;
            }
        }
        let real = std::any::type_name::<intervade::Real>();
        println!("Real = {real}: {problems} problems, proofs of boxes (still, moving) and samples {total:?}");
        assert!(total[0].0 >= least, "only {} boxes proved against still secondaries", total[0].0);
        assert!(total[1].0 >= least, "only {} boxes proved against moving secondaries", total[1].0);
    }
}
