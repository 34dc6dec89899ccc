//! A random mover's reachable sets hold every motion its limits allow, in continuous time,
//! including horizons past the `MAX_STEPS` steps kept one by one (the rest folded into the
//! last). Motions are drawn at the extremes (full turn, full acceleration or braking, a
//! step at a time), where a set too small would show first.

use intervade::secondary::{RandomMover, SensedState, MAX_STEPS};
use intervade::{AgentState, IBox3, Limits, Motion, Secondary, Vec3};

/// xorshift64*: a deterministic stream without a dependency.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    fn sign(&mut self) -> f64 {
        if self.unit() < 0.5 {
            -1.0
        } else {
            1.0
        }
    }
}

fn inside(b: &IBox3, p: Vec3) -> bool {
    b.x.contains(p.x) && b.y.contains(p.y) && b.z.contains(p.z)
}

#[test]
fn reachable_sets_hold_extreme_motions_past_the_kept_steps() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut checked, mut folded) = (0, 0);
    for _ in 0..400 {
        let speed_max = rng.range(0.5, 3.0);
        let limits =
            Limits::new(0.0, speed_max, rng.range(0.2, 4.0), rng.range(0.1, 3.0), rng.range(0.0, 1.0), 1.2).unwrap();
        let dt = rng.range(0.05, 0.3);
        let state = AgentState::new(Vec3::ZERO, rng.range(0.0, speed_max), rng.range(-3.0, 3.0), 0.0).unwrap();
        let mover = RandomMover { state: SensedState::exact(&state), limits, dt };
        let steps = 1 + (rng.unit() * 3.0 * MAX_STEPS as f64) as usize;
        let horizon = dt * steps as f64;
        let prepared = Secondary::new(Motion::Random(mover), 0.0).unwrap().prepare(horizon).unwrap();
        folded += usize::from(steps > MAX_STEPS);
        // Extreme motions: each step changes speed, yaw and pitch by their whole limit.
        for _ in 0..8 {
            let (mut p, mut s, mut yaw, mut pitch) = (Vec3::ZERO, state.speed, state.yaw, 0.0);
            let (ds, dyaw, dpitch) = (rng.sign(), rng.sign(), rng.sign());
            for k in 0..steps {
                s = (s + ds * limits.accel_max * dt).clamp(0.0, speed_max);
                yaw += dyaw * limits.yaw_rate_max * dt;
                pitch = (pitch + dpitch * limits.pitch_rate_max * dt).clamp(-limits.pitch_max, limits.pitch_max);
                let v = Vec3::direction(yaw, pitch) * s;
                for f in [0.0, 0.5, 1.0] {
                    let t = (k as f64 + f) * dt;
                    let q = p + v * (f * dt);
                    let a = prepared.enclose(t, t);
                    assert!(inside(&a.base, q), "t = {t} (step {k} of {steps}): {q:?} outside {:?}", a.base);
                    checked += 1;
                }
                p = p + v * dt;
            }
        }
    }
    assert!(folded > 100 && checked > 50_000, "{folded} folded horizons, {checked} points");
}
