//! True motions consistent with a secondary's model, and exact continuous-time distances.

use super::problem::Truth;
use super::rng::Rng;
use intervade::model::min_distance_linear;
use intervade::{Command, Interval, Vec3};

/// A straight piece of a true trajectory: position `p0` at `t0`, velocity `v` until `t1`.
pub struct Segment {
    pub t0: f64,
    pub t1: f64,
    pub p0: Vec3,
    pub v: Vec3,
}

/// One concrete way the secondary moves over the horizon.
pub enum Sampled {
    Path(Vec<Segment>),
    Aabb(Vec3, Vec3),
}

fn in_interval(rng: &mut Rng, i: Interval) -> f64 {
    rng.range(i.lo, i.hi)
}

fn in_box(rng: &mut Rng, b: &intervade::IBox3) -> Vec3 {
    Vec3::new(in_interval(rng, b.x), in_interval(rng, b.y), in_interval(rng, b.z))
}

impl Truth {
    /// A true motion the model admits (extremes drawn often).
    pub fn sample(&self, rng: &mut Rng, horizon: f64) -> Sampled {
        match self {
            Truth::Sphere(c) => Sampled::Path(vec![Segment { t0: 0.0, t1: horizon, p0: *c, v: Vec3::ZERO }]),
            Truth::Aabb(min, max) => Sampled::Aabb(*min, *max),
            Truth::Linear { position, velocity } => Sampled::Path(vec![Segment {
                t0: 0.0,
                t1: horizon,
                p0: in_box(rng, position),
                v: in_box(rng, velocity),
            }]),
            Truth::Path { points, tolerance } => {
                let off = Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)) * *tolerance;
                let w = intervade::secondary::Waypoints::new(points, *tolerance).unwrap();
                let mut cuts = vec![0.0];
                cuts.extend(points.iter().map(|p| p.t).filter(|&t| t > 0.0 && t < horizon));
                cuts.push(horizon);
                let segs = cuts
                    .windows(2)
                    .map(|c| {
                        let (a, b) = (w.position_at(c[0]), w.position_at(c[1]));
                        Segment { t0: c[0], t1: c[1], p0: a + off, v: (b - a) * (1.0 / (c[1] - c[0])) }
                    })
                    .collect();
                Sampled::Path(segs)
            }
            Truth::Random { mover, shared } => {
                let l = &mover.limits;
                let s = &mover.state;
                let clip = |i: Interval, lo: f64, hi: f64| i.intersect(Interval::new_unchecked(lo, hi)).unwrap();
                let mut p = in_box(rng, &s.position);
                let mut speed = in_interval(rng, clip(s.speed, l.speed_min, l.speed_max));
                let mut yaw = in_interval(rng, s.yaw);
                let mut pitch = in_interval(rng, clip(s.pitch, -l.pitch_max, l.pitch_max));
                let dt = mover.dt;
                let mut segs = Vec::new();
                let mut k = 0;
                while (k as f64) * dt < horizon {
                    let c = match (k, shared) {
                        (0, Some(c)) => *c,
                        _ => {
                            speed = (speed + rng.range(-1.0, 1.0) * l.accel_max * dt).clamp(l.speed_min, l.speed_max);
                            yaw += rng.range(-1.0, 1.0) * l.yaw_rate_max * dt;
                            pitch =
                                (pitch + rng.range(-1.0, 1.0) * l.pitch_rate_max * dt).clamp(-l.pitch_max, l.pitch_max);
                            Command::new(speed, yaw, pitch)
                        }
                    };
                    (speed, yaw, pitch) = (c.speed, c.yaw, c.pitch);
                    let (t0, t1) = (k as f64 * dt, ((k + 1) as f64 * dt).min(horizon));
                    let v = c.velocity();
                    segs.push(Segment { t0, t1, p0: p, v });
                    p = p + v * (t1 - t0);
                    k += 1;
                }
                Sampled::Path(segs)
            }
        }
    }
}

/// Smallest distance over `[0, horizon]` between the primary (from `p`, velocity `v`) and
/// the sampled secondary (its surface for a box, its centre otherwise).
pub fn min_distance(p: Vec3, v: Vec3, s: &Sampled, horizon: f64) -> f64 {
    match s {
        Sampled::Path(segs) => segs
            .iter()
            .map(|g| min_distance_linear(p + v * g.t0 - g.p0, v - g.v, g.t1 - g.t0))
            .fold(f64::INFINITY, f64::min),
        Sampled::Aabb(min, max) => {
            // Distance to a box is convex along a line: ternary search is exact to float precision.
            let d = |t: f64| distance_point_aabb(p + v * t, *min, *max);
            let (mut a, mut b) = (0.0, horizon);
            for _ in 0..100 {
                let (m1, m2) = (a + (b - a) / 3.0, b - (b - a) / 3.0);
                if d(m1) <= d(m2) {
                    b = m2;
                } else {
                    a = m1;
                }
            }
            d(a).min(d(0.0)).min(d(horizon))
        }
    }
}

fn distance_point_aabb(q: Vec3, min: Vec3, max: Vec3) -> f64 {
    let c = Vec3::new(q.x.clamp(min.x, max.x), q.y.clamp(min.y, max.y), q.z.clamp(min.z, max.z));
    (q - c).norm()
}
