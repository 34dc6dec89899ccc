//! ORCA through `dodgy_3d` (a Rust port of RVO2-3D): the proposal of the interval methods
//! (`interval.preference = "orca"`) and the peer of the comparison.
//!
//! ORCA sees the nearest `orca.max_neighbours` of the movers seen (point estimates).
//! Cooperative neighbours share the avoidance (responsibility 1 each, RVO2's reciprocity);
//! non-cooperative movers and obstacles do not reciprocate (responsibility 0, so the agent
//! takes all of it). `dodgy_3d` has no 3D obstacles: a sphere is a still agent, a box is a
//! still agent of radius 0 at the box's point closest to the agent (an approximation).
//! ORCA is holonomic: its velocity is then clamped to the vehicle's limits by
//! [`crate::clamp_velocity`], which ORCA itself does not know about.
//!
//! **Determinism.** For a neighbour it overlaps (distance ≤ sum of radii) whose relative
//! velocity is exactly the collision cut-off (`v_rel = p_rel / dt` in `f32`: two agents at one
//! point with one velocity, or an agent at rest inside a box, whose closest point is then the
//! agent's centre), ORCA's plane has no normal. RVO2-3D divides by zero there (a NaN plane);
//! `dodgy_3d` 0.5.2 takes two unseeded `rand::random::<f32>()` in `[0, 1)` as `z` and a
//! longitude in radians (`Agent::get_plane_for_neighbour`, its `src/lib.rs` lines 279–294:
//! so not even uniform, always in one wedge of the upper hemisphere), and the same scenario
//! and seed gave different runs. Such a neighbour is never handed to `dodgy_3d` as it is:
//! [`deterministic`] replaces it by an equivalent for which `dodgy_3d` builds the same plane
//! along a seeded direction, uniform on the sphere and opposite for the two agents of a pair.

use crate::entity::Id;
use crate::rng::{stream, PERTURBATION};
use crate::view::View;
use alloc::borrow::Cow;
use dodgy_3d::{Agent as OrcaAgent, AvoidanceOptions, Vec3 as G};
use intervade::Vec3;
use rand::RngExt;

fn g(v: Vec3) -> G {
    G::new(v.x as f32, v.y as f32, v.z as f32)
}

/// ORCA's new velocity (before clamping to the limits), planning with every radius
/// enlarged by `inflate` (m).
pub(crate) fn velocity(view: &View, inflate: f64) -> Vec3 {
    let origin = view.centre;
    // Relative coordinates: f32 keeps its precision near the agent.
    let agent = OrcaAgent {
        position: G::ZERO,
        velocity: g(view.velocity()),
        radius: (view.radius + inflate) as f32,
        avoidance_responsibility: 1.0,
    };
    let near = &view.near;
    let time_step = view.config.dt as f32;
    let mut neighbours: Vec<Cow<OrcaAgent>> = Vec::with_capacity(near.kept.len() + near.obstacles.len());
    let mut push = |other: Id, n: OrcaAgent| {
        let pair = Pair { seed: view.config.seed, tick: view.tick, me: view.id, other };
        if let Some(n) = deterministic(&agent, n, time_step, pair) {
            neighbours.push(Cow::Owned(n));
        }
    };
    for (k, s) in view.kept_movers().enumerate().take(view.config.orca.max_neighbours) {
        let responsibility = if view.is_cooperative(k) { 1.0 } else { 0.0 };
        push(
            s.id,
            OrcaAgent {
                position: g(s.position - origin),
                velocity: g(s.velocity),
                radius: (s.radius + inflate) as f32,
                avoidance_responsibility: responsibility,
            },
        );
    }
    for &k in &near.obstacles {
        let o = &view.obstacles[k];
        push(
            o.id,
            OrcaAgent {
                position: g(o.closest(origin) - origin),
                velocity: G::ZERO,
                radius: (o.radius + inflate) as f32,
                avoidance_responsibility: 0.0,
            },
        );
    }
    let preferred = g(view.preferred.velocity()) + perturbation(view);
    let options = AvoidanceOptions { time_horizon: view.config.orca.time_horizon as f32 };
    let v = agent.compute_avoiding_velocity(&neighbours, preferred, view.limits.speed_max as f32, time_step, &options);
    Vec3::new(f64::from(v.x), f64::from(v.y), f64::from(v.z))
}

/// RVO2's remedy for deadlocks of perfect symmetry (its Blocks and Circle examples): the
/// preferred velocity moved by a tiny seeded amount, uniform in a cube of half-side
/// `orca.perturbation`. Two robots crossing at right angles otherwise slow down together
/// and never pass.
fn perturbation(view: &View) -> G {
    let amp = view.config.orca.perturbation as f32;
    if amp <= 0.0 {
        return G::ZERO;
    }
    let mut rng = stream(view.config.seed, PERTURBATION, view.id, view.tick, 0);
    let mut u = || rng.random_range(-amp..=amp);
    G::new(u(), u(), u())
}

/// Purpose of the seeded directions of [`deterministic`] (distinct from the purposes of
/// `crate::rng` and of the simulator).
const COINCIDENT: u64 = 6;

/// What keys the direction of one pair: the run's seed, the step, the agent deciding and the
/// neighbour (a mover's or an obstacle's id).
#[derive(Clone, Copy)]
struct Pair {
    seed: u64,
    tick: u64,
    me: Id,
    other: Id,
}

impl Pair {
    /// A unit vector uniform on the sphere, from the stream of the unordered pair and the
    /// step, pointing one way for the agent of the lower id and the other way for the other:
    /// the two agents of a coincident pair push apart (ORCA's reciprocity), not along two
    /// unrelated directions as with `dodgy_3d`'s own draws. Rejection in the cube (only `sqrt`,
    /// correctly rounded: the same bits on every platform).
    fn direction(self) -> G {
        let (lo, hi) = (self.me.min(self.other), self.me.max(self.other));
        let mut rng = stream(self.seed, COINCIDENT, lo, hi, self.tick);
        let sign = if self.me <= self.other { 1.0 } else { -1.0 };
        for _ in 0..64 {
            let p = [0; 3].map(|_| rng.random_range(-1.0f64..1.0));
            let r2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
            if r2 > 1e-6 && r2 <= 1.0 {
                let k = sign / r2.sqrt();
                return G::new((p[0] * k) as f32, (p[1] * k) as f32, (p[2] * k) as f32);
            }
        }
        G::new(0.0, 0.0, sign as f32) // after 64 rejections (probability 0.48^64 ≈ 4e-21)
    }
}

/// Whether `dodgy_3d` 0.5.2 would draw a random normal for `neighbour` seen by `agent`: the
/// same `f32` operations as its `Agent::get_plane_for_neighbour`, in the same order. Its
/// collision branch (distance² not above the squared sum of radii) normalises
/// `w = v_rel − p_rel / time_step` and falls back to `rand::random()` when `1/|w|` is not
/// finite and positive: `w = 0`, or `w` overflowing or NaN.
fn draws_random_normal(agent: &OrcaAgent, neighbour: &OrcaAgent, time_step: f32) -> bool {
    let relative_position = neighbour.position - agent.position;
    let relative_velocity = agent.velocity - neighbour.velocity;
    let sum_radius = agent.radius + neighbour.radius;
    if relative_position.length_squared() > sum_radius * sum_radius {
        return false;
    }
    let recip = (relative_velocity - relative_position / time_step).length_recip();
    !(recip.is_finite() && recip > 0.0)
}

/// `neighbour` as handed to `dodgy_3d`: unchanged, unless `dodgy_3d` would draw a random
/// normal for it ([`draws_random_normal`]); then a seeded equivalent, or `None` (left out)
/// if even that has no normal (non-finite states, which validated inputs never give).
///
/// For a direction `u` ([`Pair::direction`]), `dodgy_3d`'s plane there is normal `u` through
/// `v_a + r·(u·R/dt + p_rel/dt − v_rel)` (`R` the sum of radii, `r` the share of the
/// avoidance); with `v_rel = p_rel/dt` that is `v_a + r·u·R/dt`. The equivalent neighbour
/// has its velocity moved by `−s·u` and its radius grown by `s·dt`: then `w = s·u` is a
/// proper normal along `u`, and the plane's point `v_a + r·(u·(R/dt + s) − s·u)` is the same
/// (to `f32` rounding), whatever `s`. `s` only has to make `w = s·u` stand out of the rounding
/// of `v_rel − p_rel/dt` (≈ 10⁻⁷ of the speeds in play): it is 10⁻³ of them
/// (`R/dt + |v_a| + |v_b|`), plus 10⁻⁶ m/s for points of radius 0 at rest.
fn deterministic(agent: &OrcaAgent, neighbour: OrcaAgent, time_step: f32, pair: Pair) -> Option<OrcaAgent> {
    if !draws_random_normal(agent, &neighbour, time_step) {
        return Some(neighbour);
    }
    let u = pair.direction();
    let sum_radius = agent.radius + neighbour.radius;
    let s = 1e-3 * (sum_radius / time_step + agent.velocity.length() + neighbour.velocity.length()) + 1e-6;
    let replaced =
        OrcaAgent { velocity: neighbour.velocity - u * s, radius: neighbour.radius + s * time_step, ..neighbour };
    (!draws_random_normal(agent, &replaced, time_step)).then_some(replaced)
}

#[cfg(test)]
mod tests {
    use super::*;

    const DT: f32 = 0.125;

    fn at(x: f32, v: G) -> OrcaAgent {
        OrcaAgent { position: G::new(x, 0.0, 0.0), velocity: v, radius: 0.5, avoidance_responsibility: 1.0 }
    }

    fn solve(agent: &OrcaAgent, neighbours: &[OrcaAgent]) -> G {
        let n: Vec<Cow<OrcaAgent>> = neighbours.iter().cloned().map(Cow::Owned).collect();
        // Preferring its own velocity: the answer is that velocity pushed onto the plane.
        agent.compute_avoiding_velocity(&n, agent.velocity, 100.0, DT, &AvoidanceOptions { time_horizon: 2.0 })
    }

    fn pair(me: Id, other: Id, tick: u64) -> Pair {
        Pair { seed: 11, tick, me, other }
    }

    /// What the fix is for: `dodgy_3d` itself answers two identical calls differently.
    #[test]
    fn dodgy_3d_draws_a_random_normal_for_a_coincident_pair() {
        let a = at(0.0, G::ZERO);
        assert!(draws_random_normal(&a, &a, DT));
        let answers: Vec<G> = (0..8).map(|_| solve(&a, core::slice::from_ref(&a))).collect();
        assert!(answers.windows(2).any(|w| w[0] != w[1]), "{answers:?}");
    }

    #[test]
    fn the_branch_is_detected_exactly() {
        let v = G::new(0.3, -0.2, 0.1);
        // One point, one velocity; and apart but with v_rel exactly the cut-off p_rel/dt.
        assert!(draws_random_normal(&at(0.0, v), &at(0.0, v), DT));
        assert!(draws_random_normal(&at(0.0, G::new(2.0, 0.0, 0.0)), &at(0.25, G::ZERO), DT));
        // Not: one point but relative motion; apart beyond contact; NaN inputs are.
        assert!(!draws_random_normal(&at(0.0, v), &at(0.0, G::ZERO), DT));
        assert!(!draws_random_normal(&at(0.0, G::ZERO), &at(1.5, G::ZERO), DT));
        assert!(draws_random_normal(&at(0.0, G::ZERO), &at(f32::NAN, G::ZERO), DT));
    }

    #[test]
    fn the_equivalent_gives_dodgy_3d_s_plane_along_the_seeded_direction() {
        for (tick, v) in [(0, G::ZERO), (1, G::new(1.5, -0.7, 0.2)), (2, G::new(-30.0, 4.0, 8.0))] {
            let a = at(0.0, v);
            let p = pair(3, 9, tick);
            let u = p.direction();
            assert!((u.length() - 1.0).abs() < 1e-6);
            let b = deterministic(&a, at(0.0, v), DT, p).unwrap();
            assert!(!draws_random_normal(&a, &b, DT));
            // Share 1/2 of the push out of the cut-off sphere of radius R/dt = 8 m/s, along u.
            let got = solve(&a, &[b]);
            let want = v + u * (0.5 * 1.0 / DT);
            assert!((got - want).length() < 1e-3 * (1.0 + v.length()), "{got} vs {want}");
            // The other agent of the pair pushes the other way.
            assert_eq!(pair(9, 3, tick).direction(), -u);
            // Seeded: the same key gives the same direction; another step another one.
            assert_eq!(pair(3, 9, tick).direction(), u);
            assert_ne!(pair(3, 9, tick + 10).direction(), u);
        }
    }

    #[test]
    fn ordinary_neighbours_are_handed_over_unchanged() {
        let a = at(0.0, G::new(1.0, 0.0, 0.0));
        let b = at(0.7, G::new(-1.0, 0.0, 0.0));
        assert_eq!(deterministic(&a, b.clone(), DT, pair(1, 2, 0)), Some(b));
        // Non-finite states have no equivalent: left out rather than drawn at random.
        assert_eq!(deterministic(&a, at(f32::NAN, G::ZERO), DT, pair(1, 2, 0)), None);
    }
}
