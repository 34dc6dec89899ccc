//! The checker: true motions consistent with a secondary's model, and exact continuous-time
//! distances, in `f64` and independent of the core (its own vectors, `std`'s `f64` sine and
//! cosine). It reads the problem's stored values as `f64` (exact, see `wide`), so in the
//! `f32` build it computes on the same inputs as the core, with `f64` error (about 1e-15 m
//! near the origin, 1e-12 m at 5 km) far below the soundness test's 1e-9 m.

use super::problem::Truth;
use super::rng::Rng;
use super::wide;
use intervade::secondary::Waypoint;
use intervade::{Command, ExecutionError, IBox3, Interval, Vec3};
use std::f64::consts::FRAC_PI_2;
use std::ops::{Add, Mul, Sub};

/// A point or vector of the checker, in `f64`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct P3 {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl P3 {
    pub const ZERO: P3 = P3 { x: 0.0, y: 0.0, z: 0.0 };

    pub fn new(x: f64, y: f64, z: f64) -> Self {
        P3 { x, y, z }
    }

    /// `d(yaw, pitch) = (cos p cos y, cos p sin y, sin p)`.
    pub fn direction(yaw: f64, pitch: f64) -> Self {
        P3::new(pitch.cos() * yaw.cos(), pitch.cos() * yaw.sin(), pitch.sin())
    }

    pub fn dot(self, o: P3) -> f64 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    pub fn norm(self) -> f64 {
        self.dot(self).sqrt()
    }
}

impl Add for P3 {
    type Output = P3;
    fn add(self, o: P3) -> P3 {
        P3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl Sub for P3 {
    type Output = P3;
    fn sub(self, o: P3) -> P3 {
        P3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl Mul<f64> for P3 {
    type Output = P3;
    fn mul(self, k: f64) -> P3 {
        P3::new(self.x * k, self.y * k, self.z * k)
    }
}

/// A point of the core, exactly.
pub fn p3(v: Vec3) -> P3 {
    P3::new(wide(v.x), wide(v.y), wide(v.z))
}

/// The exact velocity of a command, `speed · d(yaw, pitch)`.
pub fn velocity(c: &Command) -> P3 {
    velocity_of(wide(c.speed), wide(c.yaw), wide(c.pitch))
}

fn velocity_of(speed: f64, yaw: f64, pitch: f64) -> P3 {
    P3::direction(yaw, pitch) * speed
}

/// A straight piece of a true trajectory: position `p0` at `t0`, velocity `v` until `t1`.
pub struct Segment {
    pub t0: f64,
    pub t1: f64,
    pub p0: P3,
    pub v: P3,
}

/// One concrete way the secondary moves over the horizon.
pub enum Sampled {
    Path(Vec<Segment>),
    Aabb(P3, P3),
}

fn in_interval(rng: &mut Rng, i: Interval) -> f64 {
    rng.range(wide(i.lo), wide(i.hi))
}

fn in_box(rng: &mut Rng, b: &IBox3) -> P3 {
    P3::new(in_interval(rng, b.x), in_interval(rng, b.y), in_interval(rng, b.z))
}

/// The point at time `t` of the piecewise-linear path through `points` (staying put before
/// the first and after the last).
fn path_at(points: &[Waypoint], t: f64) -> P3 {
    let i = points.partition_point(|w| wide(w.t) <= t);
    if i == 0 {
        return p3(points[0].position);
    }
    if i == points.len() {
        return p3(points[i - 1].position);
    }
    let (a, b) = (&points[i - 1], &points[i]);
    let (pa, pb) = (p3(a.position), p3(b.position));
    pa + (pb - pa) * ((t - wide(a.t)) / (wide(b.t) - wide(a.t)))
}

impl Truth {
    /// A true motion the model admits (extremes drawn often).
    pub fn sample(&self, rng: &mut Rng, horizon: f64) -> Sampled {
        match self {
            Truth::Sphere(c) => Sampled::Path(vec![Segment { t0: 0.0, t1: horizon, p0: p3(*c), v: P3::ZERO }]),
            Truth::Aabb(min, max) => Sampled::Aabb(p3(*min), p3(*max)),
            Truth::Linear { position, velocity } => Sampled::Path(vec![Segment {
                t0: 0.0,
                t1: horizon,
                p0: in_box(rng, position),
                v: in_box(rng, velocity),
            }]),
            Truth::Path { points, tolerance } => {
                let off = P3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)) * wide(*tolerance);
                let mut cuts = vec![0.0];
                cuts.extend(points.iter().map(|p| wide(p.t)).filter(|&t| t > 0.0 && t < horizon));
                cuts.push(horizon);
                let segs = cuts
                    .windows(2)
                    .map(|c| {
                        let (a, b) = (path_at(points, c[0]), path_at(points, c[1]));
                        Segment { t0: c[0], t1: c[1], p0: a + off, v: (b - a) * (1.0 / (c[1] - c[0])) }
                    })
                    .collect();
                Sampled::Path(segs)
            }
            Truth::Random { mover, shared, brakes_after, execution } => {
                let l = &mover.limits;
                let (speed_min, speed_max) = (wide(l.speed_min), wide(l.speed_max));
                let (accel_max, yaw_rate_max) = (wide(l.accel_max), wide(l.yaw_rate_max));
                let (pitch_rate_max, pitch_max) = (wide(l.pitch_rate_max), wide(l.pitch_max));
                let s = &mover.state;
                let clip = |i: Interval, lo: f64, hi: f64| {
                    let (a, b) = (wide(i.lo).max(lo), wide(i.hi).min(hi));
                    assert!(a <= b, "sensed interval outside the limits");
                    (a, b)
                };
                let mut p = in_box(rng, &s.position);
                let (a, b) = clip(s.speed, speed_min, speed_max);
                let mut speed = rng.range(a, b);
                let mut yaw = in_interval(rng, s.yaw);
                let (a, b) = clip(s.pitch, -pitch_max, pitch_max);
                let mut pitch = rng.range(a, b);
                let dt = wide(mover.dt);
                let mut segs = Vec::new();
                let mut k = 0;
                // Executed within a declared error: its commands `delay` late, errors on top.
                let executed = !execution.is_zero();
                let before = velocity_of(speed, yaw, pitch);
                let delay = if executed { rng.range(0.0, wide(execution.delay)) } else { 0.0 };
                let mut commands = Vec::new();
                while (k as f64) * dt < horizon {
                    (speed, yaw, pitch) = match (k, shared) {
                        (0, Some(c)) => (wide(c.speed), wide(c.yaw), wide(c.pitch)),
                        // The protocol's contingency: one step of deceleration a step.
                        (_, Some(_)) if *brakes_after => ((speed - accel_max * dt).max(speed_min), yaw, pitch),
                        _ => (
                            (speed + rng.range(-1.0, 1.0) * accel_max * dt).clamp(speed_min, speed_max),
                            yaw + rng.range(-1.0, 1.0) * yaw_rate_max * dt,
                            (pitch + rng.range(-1.0, 1.0) * pitch_rate_max * dt).clamp(-pitch_max, pitch_max),
                        ),
                    };
                    if executed {
                        commands.push((speed, yaw, pitch));
                        k += 1;
                        continue;
                    }
                    let (t0, t1) = (k as f64 * dt, ((k + 1) as f64 * dt).min(horizon));
                    let v = velocity_of(speed, yaw, pitch);
                    segs.push(Segment { t0, t1, p0: p, v });
                    p = p + v * (t1 - t0);
                    k += 1;
                }
                if executed {
                    return Sampled::Path(executed_path(rng, p, before, &commands, (dt, delay, horizon), execution));
                }
                Sampled::Path(segs)
            }
        }
    }
}

/// A random unit vector.
pub fn unit(rng: &mut Rng) -> P3 {
    loop {
        let v = P3::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        if v.norm() > 1e-3 && v.norm() <= 1.0 {
            return v * (1.0 / v.norm());
        }
    }
}

/// An execution from `p` within the declared error `e` of step-wise commands (speed, yaw,
/// pitch) `dt` long: velocity `before` over the delay, then the commands `delay` late, with
/// speed and heading errors constant on random pieces (speed `>= 0`, pitch within ±π/2),
/// and a tube deviation `a + t·b`, `|a| <= e.position`, `|b| <= e.position_rate`, on top.
pub fn executed_path(
    rng: &mut Rng,
    p: P3,
    before: P3,
    commands: &[(f64, f64, f64)],
    (dt, delay, horizon): (f64, f64, f64),
    e: &ExecutionError,
) -> Vec<Segment> {
    let delay = delay.min(horizon);
    let mut cuts = vec![0.0, delay, horizon];
    cuts.extend((1..commands.len()).map(|k| delay + k as f64 * dt).filter(|&t| t < horizon));
    cuts.extend((0..rng.below(4)).map(|_| rng.uniform(0.0, horizon)));
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let a = unit(rng) * rng.range(0.0, wide(e.position));
    let b = unit(rng) * rng.range(0.0, wide(e.position_rate));
    let (mut at, mut path) = (p, Vec::new());
    for w in cuts.windows(2).filter(|w| w[1] > w[0]) {
        let (t0, t1) = (w[0], w[1]);
        let v = if t1 <= delay {
            before
        } else {
            let k = (((0.5 * (t0 + t1) - delay) / dt).floor().max(0.0) as usize).min(commands.len() - 1);
            let (speed, yaw, pitch) = commands[k];
            let mut err = |x: f64| rng.range(-x, x);
            let speed = (speed + err(wide(e.speed))).max(0.0);
            let (yaw, pitch) = (yaw + err(wide(e.heading)), pitch + err(wide(e.heading)));
            velocity_of(speed, yaw, pitch.clamp(-FRAC_PI_2, FRAC_PI_2))
        };
        path.push(Segment { t0, t1, p0: at + a + b * t0, v: v + b });
        at = at + v * (t1 - t0);
    }
    path
}

/// Smallest `|dp + t·dv|` for `t` in `[0, duration]`.
fn min_distance_linear(dp: P3, dv: P3, duration: f64) -> f64 {
    let a = dv.dot(dv);
    // d/dt |dp + t dv|² = 0 at t* = -dp·dv / |dv|²; clamp to the interval.
    let t = if a > 0.0 { (-dp.dot(dv) / a).clamp(0.0, duration) } else { 0.0 };
    (dp + dv * t).norm()
}

/// The primary's true path under command `c` from `p`: held over the horizon, or, braking
/// (`brake = Some((accel, speed_min))`), held one step `dt` and then slower by `accel·dt` a
/// step down to `speed_min`, heading held (commands are held a step).
pub fn primary_path(p: P3, c: &Command, dt: f64, horizon: f64, brake: Option<(f64, f64)>) -> Vec<Segment> {
    let v = velocity(c);
    let Some((accel, speed_min)) = brake else { return vec![Segment { t0: 0.0, t1: horizon, p0: p, v }] };
    let (d, mut speed) = (velocity_of(1.0, wide(c.yaw), wide(c.pitch)), wide(c.speed));
    let (mut segs, mut at, mut k) = (Vec::new(), p, 0);
    while (k as f64) * dt < horizon {
        if k > 0 {
            speed = (speed - accel * dt).max(speed_min);
        }
        let (t0, t1) = (k as f64 * dt, ((k + 1) as f64 * dt).min(horizon));
        segs.push(Segment { t0, t1, p0: at, v: d * speed });
        at = at + d * (speed * (t1 - t0));
        k += 1;
    }
    segs
}

/// Smallest distance over the primary's path between it and the sampled secondary (its
/// surface for a box, its centre otherwise): exact, piece by piece where both are linear.
pub fn min_distance(primary: &[Segment], s: &Sampled) -> f64 {
    let mut least = f64::INFINITY;
    for a in primary {
        match s {
            Sampled::Path(segs) => {
                for g in segs {
                    let (t0, t1) = (a.t0.max(g.t0), a.t1.min(g.t1));
                    if t0 <= t1 {
                        let (pa, pg) = (a.p0 + a.v * (t0 - a.t0), g.p0 + g.v * (t0 - g.t0));
                        least = least.min(min_distance_linear(pa - pg, a.v - g.v, t1 - t0));
                    }
                }
            }
            Sampled::Aabb(min, max) => {
                // Distance to a box is convex along a line: ternary search is exact to float precision.
                let d = |t: f64| distance_point_aabb(a.p0 + a.v * (t - a.t0), *min, *max);
                let (mut lo, mut hi) = (a.t0, a.t1);
                for _ in 0..100 {
                    let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
                    if d(m1) <= d(m2) {
                        hi = m2;
                    } else {
                        lo = m1;
                    }
                }
                least = least.min(d(lo).min(d(a.t0)).min(d(a.t1)));
            }
        }
    }
    least
}

fn distance_point_aabb(q: P3, min: P3, max: P3) -> f64 {
    let c = P3::new(q.x.clamp(min.x, max.x), q.y.clamp(min.y, max.y), q.z.clamp(min.z, max.z));
    (q - c).norm()
}
