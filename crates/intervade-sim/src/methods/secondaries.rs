//! What agent `i` gives the core about each neighbour (docs/design.md §4): cooperative neighbours as
//! `Cooperative` (with the shared command once decided), random ones as `Random`, predictable
//! ones as `ConstantVelocity` / `Waypoints`, obstacles as `Static`; all from sensed boxes.

use super::Context;
use crate::error::SimError;
use crate::spec::{AgentKind, Path, Shape};
use intervade::secondary::{ConstantVelocity, Cooperative, Motion, Obstacle, RandomMover, Waypoints};
use intervade::{Command, Continuation, Secondary};

/// The secondary that agent `i` sees for agent `j`.
pub(crate) fn secondary<'w>(
    ctx: &Context<'w>,
    i: usize,
    j: usize,
    shared: &[Option<Command>],
    assume_yield: bool,
    buffer: f64,
) -> Result<Secondary<'w>, SimError> {
    let margin = pair_margin(ctx, i, j, buffer);
    let t = &ctx.agents[j];
    let dt = ctx.config.dt;
    let motion = match &t.kind {
        AgentKind::Static(Shape::Sphere) => Motion::Static(Obstacle::Point(t.state.position)),
        AgentKind::Static(Shape::Aabb { min, max }) => Motion::Static(Obstacle::Aabb { min: *min, max: *max }),
        AgentKind::Predictable(Path::Waypoints(_)) => {
            // The path is known; its rounding is covered by the tolerance.
            let w = Waypoints::new(&ctx.waypoints[j], 1e-9).map_err(|e| SimError::core(&format!("agents[{j}]"), e))?;
            Motion::Waypoints(w)
        }
        AgentKind::Predictable(Path::ConstantVelocity(_)) => {
            // With a delay, the position box already covers speed_bound · age of motion.
            let s = ctx.sense(i, j);
            Motion::ConstantVelocity(ConstantVelocity { position: s.position_box, velocity: s.velocity_box })
        }
        AgentKind::Random => Motion::Random(RandomMover { state: ctx.sense(i, j).state, limits: t.limits, dt }),
        AgentKind::Cooperative => {
            let mover = RandomMover { state: ctx.sense(i, j).state, limits: t.limits, dt };
            let assumed = || assume_yield.then(|| braking(&mover));
            let brakes_after = ctx.config.interval.continuation == Continuation::Brake;
            Motion::Cooperative(Cooperative { mover, shared: shared[j].or_else(assumed), brakes_after })
        }
    };
    let radius = t.radius + margin;
    Secondary::new(motion, radius).map_err(|e| SimError::core(&format!("agents[{i}].neighbour[{j}]"), e))
}

/// The command a yielding neighbour can always take: its heading held, at the least speed
/// one step of deceleration reaches (a stop for a holonomic robot). Only its sensed state is
/// known here; an estimate off by the noise costs freedom, never soundness, since the pair is
/// proved by the neighbour's own decision.
fn braking(mover: &RandomMover) -> Command {
    let s = &mover.state;
    let l = &mover.limits;
    let speed = (s.speed.lo - l.accel_max * mover.dt).max(l.speed_min);
    Command::new(speed, s.yaw.mid(), s.pitch.mid())
}

/// The clearance kept from `j` on top of the radii (m). From afar, the buffer. A pair already
/// within it may close to half its gap, down to a floor of a tenth of the buffer, and a pair
/// within the floor (after a fallback) may not close at all: gaps never shrink to nothing,
/// where not even holding still could be proved for the next step.
fn pair_margin(ctx: &Context, i: usize, j: usize, buffer: f64) -> f64 {
    if buffer <= 0.0 {
        return 0.0;
    }
    let me = ctx.agents[i].state.position;
    let t = &ctx.agents[j];
    let gap = match t.kind {
        AgentKind::Static(_) => {
            let (q, r) = super::obstacle_closest(t, me);
            (me - q).norm() - r
        }
        _ => {
            let b = ctx.sense(i, j).position_box;
            (b - intervade::IBox3::point(me)).norm2_lower().sqrt() - t.radius
        }
    } - ctx.agents[i].radius;
    let floor = 0.1 * buffer;
    // The slack keeps the margin below the gap despite the rounding of the distance.
    let kept = (0.5 * gap).max(gap.min(floor)) - 1e-9 * (1.0 + me.norm());
    kept.clamp(0.0, buffer)
}
