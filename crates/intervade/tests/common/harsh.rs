//! The harsher mix of `docs/methods.md`: secondaries known exactly (static, or at a constant
//! velocity), placed where a box approximation of a collision set loses most. Each is within
//! the primary's reach over the horizon, and one of:
//! - close: a sphere or box toward a heading of `U`;
//! - behind: a sphere behind a primary that can turn almost about (`U`'s yaw spans 1.5π to
//!   2π): its collision set is two regions, one at each end of `U`'s yaw, whose hull is all
//!   of the yaw range while the headings between them are free;
//! - a gap: two spheres on both sides of a heading of `U`, the gap between their surfaces
//!   the primary's diameter plus up to half its radius;
//! - crossing: a mover passing through the primary's path at the time the primary would be
//!   there, so that the collision set is a slanted band of speed and heading.

use super::problem::{limits, state_within, uniform, Problem, Truth};
use super::rng::Rng;
use super::{real, wide};
use intervade::{Agent, Continuation, IBox3, Interval, Vec3};
use std::f64::consts::PI;

/// A random problem of the harsher mix around `origin`.
pub fn random(rng: &mut Rng, origin: Vec3) -> Problem {
    let mut l = limits(rng);
    let dt = uniform(rng, 0.05, 0.3);
    let about = rng.below(3) == 0;
    if about {
        l.yaw_rate_max = real(rng.uniform(0.75, 1.0) * PI / wide(dt));
    }
    let state = state_within(rng, origin, &l);
    let agent = Agent::new(state, l, uniform(rng, 0.05, 0.6)).unwrap();
    let (continuation, steps) = if rng.below(3) == 0 {
        (Continuation::Brake, 1 + rng.below(12))
    } else {
        (Continuation::Hold, 1 + rng.below(3))
    };
    let horizon = real(wide(dt) * steps as f64);
    let mut problem = Problem { agent, dt, horizon, continuation, truths: Vec::new() };
    let u = problem.admissible();
    // Farthest the primary gets: the fastest speed of U held over the whole horizon.
    let reach = wide(u.speed.hi) * wide(horizon);
    let rho = wide(agent.radius);
    let heading =
        |rng: &mut Rng| (rng.uniform(wide(u.yaw.lo), wide(u.yaw.hi)), rng.uniform(wide(u.pitch.lo), wide(u.pitch.hi)));
    let at = |yaw: f64, pitch: f64, dist: f64| origin + Vec3::direction(real(yaw), real(pitch)) * real(dist);
    for _ in 0..1 + rng.below(3) {
        let r = rng.uniform(0.0, 0.6);
        let dist = rho + r + reach * rng.uniform(0.1, 0.9);
        let truths = &mut problem.truths;
        match rng.below(if about { 5 } else { 4 }) {
            0 => truths.push((Truth::Sphere(at(heading(rng).0, heading(rng).1, dist)), real(r))),
            1 => {
                let (yaw, pitch) = heading(rng);
                let c = at(yaw, pitch, dist + 0.2);
                let half = Vec3::new(uniform(rng, 0.05, 0.4), uniform(rng, 0.05, 0.4), uniform(rng, 0.05, 0.4));
                truths.push((Truth::Aabb(c - half, c + half), 0.0));
            }
            2 => {
                // Centres `gap/2 + r` to each side of the heading's line at `dist`.
                let gap = 2.0 * rho + rng.uniform(0.02, 0.5) * rho;
                let (yaw, pitch) = heading(rng);
                let ahead = at(yaw, pitch, dist);
                let side = Vec3::direction(real(yaw + PI / 2.0), 0.0) * real(gap / 2.0 + r);
                truths.push((Truth::Sphere(ahead + side), real(r)));
                truths.push((Truth::Sphere(ahead - side), real(r)));
            }
            3 => {
                // At the point the primary reaches at speed `s` at time `t`, at time `t`.
                let (yaw, pitch) = heading(rng);
                let (s, t) = (rng.uniform(wide(u.speed.lo), wide(u.speed.hi)), rng.uniform(0.2, 1.0) * wide(horizon));
                let meet = at(yaw, pitch, s * t);
                let v = Vec3::direction(real(yaw + rng.uniform(0.5, 2.6)), real(rng.uniform(-0.3, 0.3)))
                    * real(rng.uniform(0.5, 3.0));
                let start = meet - v * real(t);
                let point = |p: Vec3| IBox3::new(Interval::point(p.x), Interval::point(p.y), Interval::point(p.z));
                let (position, velocity) = (point(start), point(v));
                truths.push((Truth::Linear { position, velocity }, real(r)));
            }
            _ => {
                let yaw = wide(agent.state.yaw) + PI + rng.uniform(-0.3, 0.3);
                truths.push((Truth::Sphere(at(yaw, heading(rng).1, dist)), real(r)));
            }
        }
    }
    problem
}
