//! ORCA through `dodgy_3d` (a Rust port of RVO2-3D): the proposal of the interval methods
//! (`interval.preference = "orca"`) and the peer of the comparison.
//!
//! ORCA sees the nearest `orca.max_neighbours` of the movers seen (point estimates).
//! Cooperative neighbours share the avoidance (responsibility 1 each, RVO2's reciprocity);
//! non-cooperative movers and obstacles do not reciprocate (responsibility 0, so the agent
//! takes all of it). `dodgy_3d` has no 3D obstacles: a sphere is a still agent, a box is a
//! still agent of radius 0 at the box's point closest to the agent (an approximation).
//! ORCA is holonomic: its velocity is then clamped to the vehicle's limits by
//! [`crate::clamp_velocity`], which ORCA itself does not know about. `dodgy_3d` breaks exact
//! overlaps with `rand::random()` (not seeded): only when two agents' relative velocity is
//! exactly the collision cut-off.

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
    let mut neighbours: Vec<Cow<OrcaAgent>> = Vec::with_capacity(near.movers.len() + near.obstacles.len());
    for &k in near.movers.iter().take(view.config.orca.max_neighbours) {
        let s = &view.seen[k];
        let responsibility = if view.is_cooperative(k) { 1.0 } else { 0.0 };
        neighbours.push(Cow::Owned(OrcaAgent {
            position: g(s.position - origin),
            velocity: g(s.velocity),
            radius: (s.radius + inflate) as f32,
            avoidance_responsibility: responsibility,
        }));
    }
    for &k in &near.obstacles {
        let o = &view.obstacles[k];
        neighbours.push(Cow::Owned(OrcaAgent {
            position: g(o.closest(origin) - origin),
            velocity: G::ZERO,
            radius: (o.radius + inflate) as f32,
            avoidance_responsibility: 0.0,
        }));
    }
    let preferred = g(view.preferred.velocity()) + perturbation(view);
    let options = AvoidanceOptions { time_horizon: view.config.orca.time_horizon as f32 };
    let v = agent.compute_avoiding_velocity(
        &neighbours,
        preferred,
        view.limits.speed_max as f32,
        view.config.dt as f32,
        &options,
    );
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
