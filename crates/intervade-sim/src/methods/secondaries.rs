//! What agent `i` gives the core about each neighbour (DESIGN §4): cooperative neighbours as
//! `Cooperative` (with the shared command once decided), random ones as `Random`, predictable
//! ones as `ConstantVelocity` / `Waypoints`, obstacles as `Static`; all from sensed boxes.

use super::Context;
use crate::error::SimError;
use crate::spec::{AgentKind, Path, Shape};
use intervade::secondary::{ConstantVelocity, Cooperative, Motion, Obstacle, RandomMover, Waypoints};
use intervade::{Command, Secondary};

/// The secondary that agent `i` sees for agent `j`.
pub(crate) fn secondary<'w>(
    ctx: &Context<'w>,
    i: usize,
    j: usize,
    shared: &[Option<Command>],
    assume_yield: bool,
) -> Result<Secondary<'w>, SimError> {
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
            Motion::Cooperative(Cooperative { mover, shared: shared[j].or_else(assumed) })
        }
    };
    Secondary::new(motion, t.radius).map_err(|e| SimError::core(&format!("agents[{i}].neighbour[{j}]"), e))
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
