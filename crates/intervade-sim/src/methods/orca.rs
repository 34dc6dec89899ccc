//! ORCA through `dodgy_3d` (a Rust port of RVO2-3D), the peer of the comparison.
//!
//! ORCA agents get the same radius and top speed as the interval methods, RVO2's time horizon
//! and neighbour count (`SimConfig::orca`), and see the nearest of the same sensed neighbours
//! (point estimates of the sensed values).
//! Cooperative neighbours share the avoidance (responsibility 1 each, RVO2's reciprocity);
//! random and predictable movers and obstacles do not reciprocate (responsibility 0, so the
//! agent takes all of it). `dodgy_3d` has no 3D obstacles: a sphere is a still agent, a box
//! is a still agent of radius 0 at the box's point closest to the agent (an approximation).
//! ORCA is holonomic: its velocity is then clamped to the vehicle's limits (speed range,
//! acceleration, turn rates) by `clamp_velocity`, which ORCA itself does not know about.
//! `dodgy_3d` breaks exact overlaps with `rand::random()` (not seeded): only when two
//! agents' relative velocity is exactly the collision cut-off, which the runs do not hit.

use super::{obstacle_closest, Context};
use crate::rng::{stream, Purpose};
use crate::spec::AgentKind;
use alloc::borrow::Cow;
use dodgy_3d::{Agent as OrcaAgent, AvoidanceOptions, Vec3 as G};
use intervade::Vec3;
use rand::RngExt;

fn g(v: Vec3) -> G {
    G::new(v.x as f32, v.y as f32, v.z as f32)
}

/// ORCA's new velocity for agent `i` (before clamping to the limits), planning with every
/// radius enlarged by `inflate` (m).
pub(crate) fn velocity(ctx: &Context, i: usize, inflate: f64) -> Vec3 {
    let me = &ctx.agents[i];
    let origin = me.state.position;
    // Relative coordinates: f32 keeps its precision near the agent.
    let agent = OrcaAgent {
        position: G::ZERO,
        velocity: g(me.velocity()),
        radius: (me.radius + inflate) as f32,
        avoidance_responsibility: 1.0,
    };
    let near = &ctx.near[i];
    let mut neighbours: Vec<Cow<OrcaAgent>> = Vec::with_capacity(near.movers.len() + near.obstacles.len());
    for &j in near.movers.iter().take(ctx.config.orca.max_neighbours) {
        let s = ctx.sense(i, j);
        let other = &ctx.agents[j];
        let responsibility = if matches!(other.kind, AgentKind::Cooperative) { 1.0 } else { 0.0 };
        neighbours.push(Cow::Owned(OrcaAgent {
            position: g(s.position - origin),
            velocity: g(s.velocity),
            radius: (other.radius + inflate) as f32,
            avoidance_responsibility: responsibility,
        }));
    }
    for &j in &near.obstacles {
        let (c, r) = obstacle_closest(&ctx.agents[j], origin);
        neighbours.push(Cow::Owned(OrcaAgent {
            position: g(c - origin),
            velocity: G::ZERO,
            radius: (r + inflate) as f32,
            avoidance_responsibility: 0.0,
        }));
    }
    let preferred = g(ctx.preferred(i).velocity()) + perturbation(ctx, i);
    let options = AvoidanceOptions { time_horizon: ctx.config.orca.time_horizon as f32 };
    let v = agent.compute_avoiding_velocity(
        &neighbours,
        preferred,
        me.limits.speed_max as f32,
        ctx.config.dt as f32,
        &options,
    );
    Vec3::new(f64::from(v.x), f64::from(v.y), f64::from(v.z))
}

/// RVO2's remedy for deadlocks of perfect symmetry (its Blocks and Circle examples): the
/// preferred velocity moved by a tiny seeded amount, uniform in a cube of half-side
/// `orca.perturbation`. Two robots crossing at right angles otherwise slow down together
/// and never pass.
fn perturbation(ctx: &Context, i: usize) -> G {
    let amp = ctx.config.orca.perturbation as f32;
    if amp <= 0.0 {
        return G::ZERO;
    }
    let mut rng = stream(ctx.config.seed, Purpose::Perturbation, i as u64, ctx.step as u64, 0);
    let mut u = || rng.random_range(-amp..=amp);
    G::new(u(), u(), u())
}
