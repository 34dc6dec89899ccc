//! Soundness at the scale of the rounding: point commands against a static sphere at the
//! reach up to a few ulps of `Real`, where only outward rounding keeps a collision from being
//! proved free. The random problems of `soundness.rs` never come closer than about 1 mm (the
//! enclosures' own looseness); here every case lies within 48 ε (relative) of touching and
//! many proofs within 32 ε, so a missing rounding step shows up.
//!
//! Geometry: the primary moves away from the sphere's centre along every axis (each velocity
//! component has the sign of the offset), so the distance is least at `t = 0` and exactly
//! `D = |p − q|`. The radii are drawn so that `R = rho + rho'` is `D·(1 + k ε)`, `k` in
//! `[-48, 16]`. The checker encloses `D²` and `R²` with inari (tight `f64` intervals of the
//! exact values from the same inputs): a proof of a command with `R²_lo > D²_hi` is a
//! collision proved free, and the check raises no false alarm in either build.
//!
//! Also built by `intervade-f32` (its `[[test]]` entries). x86-64 only, as inari
//! (`tests/interval_oracle.rs`).

#[cfg(feature = "f32")]
extern crate intervade_f32 as intervade;

mod common;

use common::rng::Rng;
use common::{real, wide};
use inari::Interval as Ix;
use intervade::inclusion::TimeBisection;
use intervade::{
    decide, Agent, AgentState, Command, Config, Fallback, Limits, Method, Real, Secondary, Vec3, Workspace,
};

const CASES: usize = 200_000;

fn ix(x: Real) -> Ix {
    Ix::try_from((wide(x), wide(x))).expect("finite")
}

#[test]
fn near_touching_point_commands_are_proved_free_only_when_clear() {
    let mut rng = Rng::new(0x07E0_C4ED);
    let eps = wide(Real::EPSILON);
    let (mut proofs, mut colliding, mut near) = (0, 0, 0);
    for case in 0..CASES {
        // Where: up to 1, 100 or 10 000 m from the origin.
        let far = [1.0, 100.0, 10_000.0][case % 3];
        let p = Vec3::new(real(rng.uniform(-far, far)), real(rng.uniform(-far, far)), real(rng.uniform(-far, far)));
        // The sphere's centre q, 0.2 to 3 m away in a random direction; then the exact offset.
        let (yaw, pitch) = (rng.uniform(-3.2, 3.2), rng.uniform(-1.4, 1.4));
        let dist = rng.uniform(0.2, 3.0);
        let dir = [pitch.cos() * yaw.cos(), pitch.cos() * yaw.sin(), pitch.sin()];
        let q = Vec3::new(
            real(wide(p.x) - dist * dir[0]),
            real(wide(p.y) - dist * dir[1]),
            real(wide(p.z) - dist * dir[2]),
        );
        let offset = [ix(p.x) - ix(q.x), ix(p.y) - ix(q.y), ix(p.z) - ix(q.z)];
        let sign = |i: usize| {
            if offset[i].inf() > 0.0 {
                1.0
            } else if offset[i].sup() < 0.0 {
                -1.0
            } else {
                0.0
            }
        };
        if (0..3).any(|i| sign(i) == 0.0) {
            continue; // an axis without a sure sign: no sure direction away
        }
        // A command whose velocity has the offset's sign on every axis: yaw strictly inside
        // the (x, y) quadrant, pitch of the z sign.
        let quadrant_yaw = rng.uniform(0.05, std::f64::consts::FRAC_PI_2 - 0.05);
        let yaw = match (sign(0) > 0.0, sign(1) > 0.0) {
            (true, true) => quadrant_yaw,
            (false, true) => std::f64::consts::PI - quadrant_yaw,
            (false, false) => -std::f64::consts::PI + quadrant_yaw,
            (true, false) => -quadrant_yaw,
        };
        let pitch = sign(2) * rng.uniform(0.05, 1.3);
        let c = Command::new(real(rng.uniform(0.0, 2.0)), real(yaw), real(pitch));
        // D² exactly enclosed; radii summing to D·(1 + k ε).
        let d2 = offset[0].sqr() + offset[1].sqr() + offset[2].sqr();
        let k = rng.uniform(-48.0, 16.0);
        let target = d2.mid().sqrt() * (1.0 + k * eps);
        let rho = real(target * rng.uniform(0.2, 0.8));
        let rho2 = real(target - wide(rho));
        if rho2 < 0.0 {
            continue;
        }
        let r2 = (ix(rho) + ix(rho2)).sqr();

        let limits = Limits::new(0.0, 3.0, 1.0, 1.0, 1.0, 1.4).unwrap();
        let agent = Agent::new(AgentState::new(p, c.speed, c.yaw, c.pitch).unwrap(), limits, rho).unwrap();
        let sphere = [Secondary::sphere(q, rho2).unwrap()];
        let h = real(rng.uniform(0.05, 0.5));
        // Only the fast path's test of the preferred command matters: the rest is kept cheap.
        let config = Config {
            dt: h,
            horizon: h,
            time: TimeBisection { max_slices: 32 },
            method: Method::Paving { eps: 1.0, max_boxes: 1 },
            fallback: Fallback::Brake,
            ..Config::default()
        };
        let mut ws = Workspace::<1, 0>::new();
        let d = decide(&agent, &c, &sphere, &config, ws.buffers()).unwrap();
        let collides = r2.inf() > d2.sup();
        colliding += usize::from(collides);
        if d.preferred_free {
            proofs += 1;
            assert!(
                !collides,
                "case {case}: {c:?} from {p:?} proved free of the sphere at {q:?}, radius {rho2:e} + {rho:e}: \
                 R² in {r2:?} > D² in {d2:?}"
            );
            // R > D·(1 − 32 ε): proved within 32 ε (relative) of touching.
            near += usize::from(r2.sup() >= d2.inf() * (1.0 - 64.0 * eps));
        }
    }
    let real = std::any::type_name::<Real>();
    println!(
        "Real = {real}: {CASES} cases, {colliding} colliding by at most 16 ε, {proofs} proved free, \
         {near} of them within 32 ε of touching"
    );
    // The test is only as strong as its near-touch proofs: there must be many.
    assert!(near >= CASES / 10, "only {near} proofs near touching");
}
