//! The continuous-time distances against brute-force sampling.

use intervade::Vec3;
use intervade_sim::geometry::{moving_points_distance, point_box_distance, segment_box_distance};

/// A small portable generator (tests need no shared RNG).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    fn vec(&mut self, r: f64) -> Vec3 {
        Vec3::new(self.range(-r, r), self.range(-r, r), self.range(-r, r))
    }
}

const SAMPLES: usize = 20_000;

#[test]
fn moving_points_match_sampling() {
    let mut rng = Lcg(1);
    for _ in 0..300 {
        let (p, v, q, w) = (rng.vec(3.0), rng.vec(4.0), rng.vec(3.0), rng.vec(4.0));
        let dt = rng.range(0.05, 1.0);
        let exact = moving_points_distance(p, v, q, w, dt);
        let sampled = (0..=SAMPLES)
            .map(|k| {
                let t = dt * k as f64 / SAMPLES as f64;
                ((q + w * t) - (p + v * t)).norm()
            })
            .fold(f64::INFINITY, f64::min);
        // Exact is a lower bound of every sample and within one sample's motion of the best.
        let resolution = (w - v).norm() * dt / SAMPLES as f64;
        assert!(exact <= sampled + 1e-12, "exact {exact} > sampled {sampled}");
        assert!(sampled - exact <= resolution + 1e-12, "exact {exact} too low vs {sampled}");
    }
}

#[test]
fn segment_box_matches_sampling() {
    let mut rng = Lcg(2);
    let mut touching = 0;
    for _ in 0..300 {
        let c = rng.vec(1.0);
        let h = Vec3::new(rng.range(0.0, 1.0), rng.range(0.0, 1.0), rng.range(0.0, 1.0));
        let (min, max) = (c - h, c + h);
        let (a, b) = (rng.vec(3.0), rng.vec(3.0));
        let exact = segment_box_distance(a, b, min, max);
        let sampled = (0..=SAMPLES)
            .map(|k| point_box_distance(a + (b - a) * (k as f64 / SAMPLES as f64), min, max))
            .fold(f64::INFINITY, f64::min);
        let resolution = (b - a).norm() / SAMPLES as f64;
        assert!(exact <= sampled + 1e-12, "exact {exact} > sampled {sampled}");
        assert!(sampled - exact <= resolution + 1e-12, "exact {exact} too low vs {sampled}");
        touching += usize::from(exact == 0.0);
    }
    // The draw covers both crossing and missing segments.
    assert!(touching > 10 && touching < 290, "{touching} of 300 touch");
}

#[test]
fn segment_box_simple_cases() {
    let (min, max) = (Vec3::new(-1.0, -1.0, -1.0), Vec3::new(1.0, 1.0, 1.0));
    // Passing above the top face at height 2: distance 1.
    let d = segment_box_distance(Vec3::new(-5.0, 0.0, 2.0), Vec3::new(5.0, 0.0, 2.0), min, max);
    assert!((d - 1.0).abs() < 1e-12);
    // Passing the vertical edge (1, 1, z) along the line x + y = 3: distance 1/sqrt(2).
    let d = segment_box_distance(Vec3::new(3.0, 0.0, 0.0), Vec3::new(0.0, 3.0, 0.0), min, max);
    assert!((d - 0.5f64.sqrt()).abs() < 1e-12, "{d}");
    // Through the box.
    assert_eq!(segment_box_distance(Vec3::new(-5.0, 0.0, 0.0), Vec3::new(5.0, 0.0, 0.0), min, max), 0.0);
}
