//! The accounting's own geometry (`intervade_sim::geometry`) against the core's closest
//! approach (`intervade::model::min_distance_linear`), which it must not share (issue 10,
//! item 8: the twin-test rule). The two are written differently: the core clamps the
//! minimiser `t* = −dp·dv/|dv|²` and evaluates there; the simulator takes the segment of
//! relative positions at the two ends of the step and the height `|e0 × d|/|d|` of the
//! triangle it makes with the origin, or the nearer end.
//!
//! **Tolerance.** Both are exact up to rounding: each differs from the true distance by a
//! few ε times the size of the numbers involved, `S = |p| + |q| + (|v| + |w|)·dt` (ε = 2⁻⁵²;
//! the simulator's end point `(q + w·dt) − (p + v·dt)` is rounded at the scale of the positions,
//! and the distance to a segment moves by at most as much as its ends). The test asks
//! `|ours − core| ≤ 4·ε·S` on every case; the worst seen is printed (`--nocapture`).
//! On constructed cases whose answer is a representable number (touching, tangent, parallel,
//! still, through the origin, minimum at either end), both must give it exactly.

use intervade::model::min_distance_linear;
use intervade::Vec3;
use intervade_sim::geometry::{
    moving_points_distance, segment_origin_distance, segment_point_distance, segment_sphere_distance,
};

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
    fn unit(&mut self) -> Vec3 {
        loop {
            let v = self.vec(1.0);
            let n = v.norm();
            if n > 1e-3 && n <= 1.0 {
                return v * (1.0 / n);
            }
        }
    }
    fn below(&mut self, n: usize) -> usize {
        ((self.next() * n as f64) as usize).min(n - 1)
    }
}

const EPS: f64 = f64::EPSILON;
/// The tolerance, in units of `ε·S`.
const TOLERANCE_ULPS: f64 = 4.0;
/// Random cases per class.
const PER_CLASS: usize = 40_000;

/// One case: `p + t·v` and `q + t·w` over `[0, dt]`, and a contact distance to classify.
struct Case {
    p: Vec3,
    v: Vec3,
    q: Vec3,
    w: Vec3,
    dt: f64,
    contact: f64,
}

/// Relative motion of a closest approach `h` (perpendicular) at time `tc`, speed `s`.
fn passing(rng: &mut Lcg, h: f64, tc: f64, s: f64) -> (Vec3, Vec3) {
    let u = rng.unit();
    // A unit vector perpendicular to u.
    let a = rng.unit();
    let n0 = a - u * a.dot(u);
    let n = n0 * (1.0 / n0.norm());
    let dv = u * s;
    (n * h - dv * tc, dv)
}

/// A random case of class `class`.
fn case(rng: &mut Lcg, class: usize) -> Case {
    let contact = rng.range(0.2, 3.0);
    match class {
        // Generic: positions and velocities at scales from 1 mm to 1 km.
        0 => {
            let scale = 10f64.powi(rng.below(7) as i32 - 3);
            let dt = rng.range(0.01, 2.0);
            let (p, q) = (rng.vec(3.0 * scale), rng.vec(3.0 * scale));
            let (v, w) = (rng.vec(4.0 * scale), rng.vec(4.0 * scale));
            Case { p, v, q, w, dt, contact: contact * scale }
        }
        // Like the simulator: far from the origin, neighbours a few metres apart, 2 m/s, one step.
        1 => {
            let p = rng.vec(100.0);
            let (q, v, w) = (p + rng.vec(3.0), rng.vec(1.2), rng.vec(1.2));
            Case { p, v, q, w, dt: 0.125, contact }
        }
        // Closest approach inside the step, near contact (the accounting's decisive case).
        2 => {
            let dt = rng.range(0.05, 1.0);
            let (h, tc, speed) = (contact * rng.range(0.9, 1.1), rng.range(0.0, dt), rng.range(0.1, 8.0));
            let (dp, dv) = passing(rng, h, tc, speed);
            let (p, v) = (rng.vec(50.0), rng.vec(2.0));
            Case { p, v, q: p + dp, w: v + dv, dt, contact }
        }
        // Closest approach before or after the step: the minimum is at an end.
        3 => {
            let dt = rng.range(0.05, 1.0);
            let tc = if rng.next() < 0.5 { -rng.range(0.0, 2.0) } else { dt + rng.range(0.0, 2.0) };
            let (h, speed) = (contact * rng.range(0.5, 1.5), rng.range(0.1, 8.0));
            let (dp, dv) = passing(rng, h, tc, speed);
            let (p, v) = (rng.vec(50.0), rng.vec(2.0));
            Case { p, v, q: p + dp, w: v + dv, dt, contact }
        }
        // No relative motion (one velocity), or almost none.
        _ => {
            let (p, v) = (rng.vec(50.0), rng.vec(2.0));
            let q = p + rng.vec(3.0);
            let w = if rng.next() < 0.5 { v } else { v + rng.vec(1e-9) };
            Case { p, v, q, w, dt: rng.range(0.05, 1.0), contact }
        }
    }
}

#[test]
fn moving_points_agree_with_the_core_on_random_cases() {
    let mut rng = Lcg(2024);
    let (mut worst, mut cases, mut disagreements) = (0.0f64, 0, 0);
    let (mut inside, mut at_ends) = (0, 0);
    for class in 0..5 {
        for _ in 0..PER_CLASS {
            let c = case(&mut rng, class);
            let ours = moving_points_distance(c.p, c.v, c.q, c.w, c.dt);
            let core = min_distance_linear(c.q - c.p, c.w - c.v, c.dt);
            let s = c.p.norm() + c.q.norm() + (c.v.norm() + c.w.norm()) * c.dt;
            let tol = TOLERANCE_ULPS * EPS * s;
            assert!(ours.is_finite() && ours >= 0.0, "{ours}");
            assert!((ours - core).abs() <= tol, "class {class}: ours {ours} vs core {core} (tol {tol})");
            worst = worst.max((ours - core).abs() / (EPS * s));
            // Contact: the same verdict unless the core's distance is within the tolerance of it.
            if (ours < c.contact) != (core < c.contact) {
                disagreements += 1;
                assert!(
                    (core - c.contact).abs() <= tol,
                    "class {class}: contact verdicts differ away from the boundary"
                );
            }
            let e0 = c.q - c.p;
            let d = (c.q + c.w * c.dt) - (c.p + c.v * c.dt) - e0;
            if e0.dot(d) < 0.0 && (e0 + d).dot(d) > 0.0 {
                inside += 1;
            } else {
                at_ends += 1;
            }
            cases += 1;
        }
    }
    println!(
        "{cases} cases ({inside} with the minimum inside the step, {at_ends} at an end): worst |ours − core| = \
         {worst:.2} ε·S (tolerance {TOLERANCE_ULPS} ε·S); contact verdicts differing at the boundary: {disagreements}"
    );
    assert!(cases >= 100_000);
    assert!(inside > 40_000 && at_ends > 40_000, "{inside} inside, {at_ends} at ends");
}

#[test]
fn segment_point_and_sphere_agree_with_the_core_on_random_cases() {
    let mut rng = Lcg(77);
    let mut worst = 0.0f64;
    for k in 0..100_000i32 {
        let scale = 10f64.powi(k % 5 - 2);
        let (a, b, c) = (rng.vec(3.0 * scale), rng.vec(3.0 * scale), rng.vec(3.0 * scale));
        let r = rng.range(0.0, 2.0 * scale);
        // The core's form: the point moves from a to b in unit time, the centre stays at c.
        let core = min_distance_linear(c - a, a - b, 1.0);
        let ours = segment_point_distance(a, b, c);
        let s = a.norm() + b.norm() + c.norm();
        let tol = TOLERANCE_ULPS * EPS * s;
        assert!((ours - core).abs() <= tol, "ours {ours} vs core {core}");
        worst = worst.max((ours - core).abs() / (EPS * s));
        let sphere = segment_sphere_distance(a, b, c, r);
        assert!((sphere - (core - r).max(0.0)).abs() <= tol, "sphere {sphere} vs core {core} − {r}");
    }
    println!("segment–point: worst |ours − core| = {worst:.2} ε·S");
}

/// Both must give `want` exactly.
fn exact(p: [f64; 3], v: [f64; 3], q: [f64; 3], w: [f64; 3], dt: f64, want: f64) {
    let v3 = |a: [f64; 3]| Vec3::new(a[0], a[1], a[2]);
    let (p, v, q, w) = (v3(p), v3(v), v3(q), v3(w));
    let ours = moving_points_distance(p, v, q, w, dt);
    let core = min_distance_linear(q - p, w - v, dt);
    assert_eq!(ours, want, "ours, for p {p:?} v {v:?} q {q:?} w {w:?} dt {dt}");
    assert_eq!(core, want, "core, for p {p:?} v {v:?} q {q:?} w {w:?} dt {dt}");
    // Seen from the other agent, the same.
    assert_eq!(moving_points_distance(q, w, p, v, dt), want, "ours, swapped");
}

#[test]
fn constructed_cases_are_exact() {
    // Touching at rest: two unit spheres 2 apart.
    exact([0.0; 3], [0.0; 3], [2.0, 0.0, 0.0], [0.0; 3], 0.125, 2.0);
    // Head-on, touching exactly at the end of the step (minimum at the end): 6 apart, closing
    // at 2 m/s for 2 s.
    exact([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], [3.0, 0.0, 0.0], [-1.0, 0.0, 0.0], 2.0, 2.0);
    // The same for 4 s: through each other (the line of motion passes through the origin).
    exact([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], [3.0, 0.0, 0.0], [-1.0, 0.0, 0.0], 4.0, 0.0);
    // Tangent: a pass at perpendicular distance 1, closest at t = 2 inside [0, 4].
    exact([-4.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0; 3], 4.0, 1.0);
    // The same pass in 3D, tangent at distance 5 (a 3-4-5 offset), both moving.
    exact([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [4.0, 3.0, 4.0], [-1.0, 0.0, 0.0], 4.0, 5.0);
    // Parallel motion, one velocity: the distance stays 5 (a 3-4-5 offset).
    exact([0.0; 3], [1.0, 2.0, 3.0], [0.0, 3.0, 4.0], [1.0, 2.0, 3.0], 0.5, 5.0);
    // Zero relative velocity, both still.
    exact([1.0, 1.0, 1.0], [0.0; 3], [1.0, 1.0, 3.5], [0.0; 3], 1.0, 2.5);
    // Receding: the minimum is at the start.
    exact([0.0; 3], [0.0; 3], [3.0, 0.0, 0.0], [1.0, 0.0, 0.0], 1.0, 3.0);
    // Approaching but not reaching the closest point: the minimum is at the end (3-4-5).
    exact([0.0; 3], [0.0; 3], [-4.0, 5.0, 0.0], [0.0, -2.0, 0.0], 1.0, 5.0);
    // Starting at the closest point (perpendicular motion): the start, exactly.
    exact([0.0; 3], [0.0; 3], [0.0, 2.0, 0.0], [3.0, 0.0, 0.0], 1.0, 2.0);
    // Coincident, at rest or moving together.
    exact([5.0, -2.0, 1.0], [0.0; 3], [5.0, -2.0, 1.0], [0.0; 3], 0.125, 0.0);
    exact([5.0, -2.0, 1.0], [1.5, 0.5, -1.0], [5.0, -2.0, 1.0], [1.5, 0.5, -1.0], 0.125, 0.0);
    // A zero-length step.
    exact([0.0; 3], [9.0, 9.0, 9.0], [0.0, 3.0, 4.0], [0.0; 3], 0.0, 5.0);
}

#[test]
fn segment_point_and_sphere_constructed_cases() {
    let (o, x) = (Vec3::ZERO, Vec3::new(4.0, 0.0, 0.0));
    // Tangent to a sphere of radius 1 centred 1 above the middle of the segment.
    let c = Vec3::new(2.0, 0.0, 1.0);
    assert_eq!(segment_point_distance(o, x, c), 1.0);
    assert_eq!(segment_sphere_distance(o, x, c, 1.0), 0.0);
    assert_eq!(segment_sphere_distance(o, x, c, 0.25), 0.75);
    // Beyond an end: the end is nearest (3-4-5).
    assert_eq!(segment_point_distance(o, x, Vec3::new(7.0, 4.0, 0.0)), 5.0);
    assert_eq!(segment_point_distance(o, x, Vec3::new(-3.0, 0.0, 4.0)), 5.0);
    // A point segment; a centre on the segment.
    assert_eq!(segment_point_distance(c, c, Vec3::new(2.0, 3.0, 5.0)), 5.0);
    assert_eq!(segment_point_distance(o, x, Vec3::new(1.0, 0.0, 0.0)), 0.0);
    // Inside the ball: 0, not negative.
    assert_eq!(segment_sphere_distance(o, x, Vec3::new(1.0, 0.5, 0.0), 1.0), 0.0);
    // Argument order of the segment does not matter.
    assert_eq!(segment_origin_distance(Vec3::new(-4.0, 1.0, 0.0), Vec3::new(4.0, 1.0, 0.0)), 1.0);
    assert_eq!(segment_origin_distance(Vec3::new(4.0, 1.0, 0.0), Vec3::new(-4.0, 1.0, 0.0)), 1.0);
}

#[test]
fn extreme_magnitudes_are_never_nan() {
    // Coordinates whose squares overflow or underflow: the answer never exceeds the nearer end
    // (as computed) and is never NaN for finite input.
    for s in [1e-170, 1e-160, 1e160, 1e170] {
        let e0 = Vec3::new(-4.0 * s, 1.0 * s, 0.0);
        let e1 = Vec3::new(4.0 * s, 1.0 * s, 0.0);
        let d = segment_origin_distance(e0, e1);
        assert!(!d.is_nan() && d <= e0.norm().min(e1.norm()), "{s}: {d}");
    }
}
