//! What a decision gives the core about each neighbour (docs/design.md §4): cooperative
//! neighbours by the protocol's model of them (`Model`), non-cooperative movers by their
//! motion, obstacles as static; every radius enlarged by the pair's margin.

use crate::decision::{Against, Model};
use crate::entity::MoverMotion;
use crate::error::SwarmError;
use crate::margin::pair_margin;
use crate::message::Message;
use crate::near::box_distance;
use crate::seen::{message_state, relative_path, Source};
use crate::view::View;
use intervade::secondary::{ConstantVelocity, Cooperative, Motion, RandomMover, Waypoint, Waypoints};
use intervade::{Command, Secondary};

/// How a decision at `now` of an agent of `priority` and `id` takes a neighbour's message.
pub(crate) fn model_of(m: &Message, now: f64, priority: u64, id: u64, assume_yield: bool) -> Model {
    if !m.is_fresh(now) {
        Model::Stale
    } else if m.command.is_some() {
        Model::Shared
    } else if assume_yield && !m.outranks(priority, id) {
        Model::Yielding
    } else {
        Model::Undecided
    }
}

/// The command a yielding neighbour can always take: its heading held, at the least speed
/// one step of deceleration reaches (a stop for a holonomic robot). Only its measured state
/// is known here; an estimate off by the noise costs freedom, never soundness, since the
/// pair is proved by the neighbour's own decision.
fn braking(mover: &RandomMover) -> Command {
    let s = &mover.state;
    let l = &mover.limits;
    let speed = (s.speed.lo - l.accel_max * mover.dt).max(l.speed_min);
    Command::new(speed, s.yaw.mid(), s.pitch.mid())
}

/// The relative paths (core time, 0 = now) of the interacting movers that follow waypoints,
/// one per interacting entry (empty for the others): what their secondaries borrow.
pub(crate) fn paths(view: &View) -> Vec<Vec<Waypoint>> {
    let path = |&k: &usize| match view.kept(k).source {
        Source::Mover(j) => match &view.movers[j].motion {
            MoverMotion::Waypoints { points, .. } => relative_path(points, view.now, view.config.horizon),
            _ => Vec::new(),
        },
        Source::Message(_) => Vec::new(),
    };
    view.near.interacting.iter().map(path).collect()
}

/// The secondaries of a decision (with margins from `buffer`) and how each was modelled.
/// `paths`: from [`paths`].
pub(crate) fn secondaries<'p>(
    view: &View,
    priority: u64,
    assume_yield: bool,
    paths: &'p [Vec<Waypoint>],
    buffer: f64,
) -> Result<(Vec<Secondary<'p>>, Vec<Against>), SwarmError> {
    let c = view.config;
    let mut out = Vec::with_capacity(view.near.interacting.len() + view.near.obstacles.len());
    let mut against = Vec::with_capacity(out.capacity());
    let scale = view.centre.norm();
    for (i, &k) in view.near.interacting.iter().enumerate() {
        let s = view.kept(k);
        let gap = box_distance(&s.position_box, &view.own.position) - s.radius - view.radius;
        let radius = s.radius + pair_margin(gap, scale, buffer);
        let (motion, model) = match s.source {
            Source::Message(m) => {
                let m = &view.messages[m];
                let mover = RandomMover { state: message_state(m, view.now), limits: m.limits, dt: c.dt };
                let model = model_of(m, view.now, priority, view.id, assume_yield);
                let brakes_after = m.continuation.brakes();
                // Its declared execution error widens every model of it (a stale one, random,
                // too: its body may run past its limits by it).
                let execution = m.execution;
                let cooperative = |shared| Motion::Cooperative(Cooperative { mover, shared, brakes_after, execution });
                let motion = match model {
                    Model::Stale if execution.is_zero() => Motion::Random(mover),
                    Model::Stale => cooperative(None),
                    Model::Shared => cooperative(m.command),
                    Model::Yielding => cooperative(Some(braking(&mover))),
                    _ => cooperative(None),
                };
                (motion, model)
            }
            Source::Mover(j) => match &view.movers[j].motion {
                MoverMotion::Random { state, limits } => {
                    let state = state.aged(view.now, limits, limits.speed_max);
                    (Motion::Random(RandomMover { state, limits: *limits, dt: c.dt }), Model::Random)
                }
                MoverMotion::ConstantVelocity { velocity, .. } => {
                    let cv = ConstantVelocity { position: s.position_box, velocity: *velocity };
                    (Motion::ConstantVelocity(cv), Model::ConstantVelocity)
                }
                MoverMotion::Waypoints { tolerance, .. } => {
                    let w = Waypoints::new(&paths[i], *tolerance).map_err(|e| SwarmError::core(&field(s.id), e))?;
                    (Motion::Waypoints(w), Model::Waypoints)
                }
            },
        };
        out.push(Secondary::new(motion, radius).map_err(|e| SwarmError::core(&field(s.id), e))?);
        against.push(Against { id: s.id, model });
    }
    for &k in &view.near.obstacles {
        let o = &view.obstacles[k];
        let gap = o.surface_distance(view.centre) - crate::measured::half_diagonal(&view.own.position) - view.radius;
        let radius = o.radius + pair_margin(gap, scale, buffer);
        let motion = Motion::Static(o.shape);
        out.push(Secondary::new(motion, radius).map_err(|e| SwarmError::core(&field(o.id), e))?);
        against.push(Against { id: o.id, model: Model::Obstacle });
    }
    Ok((out, against))
}

fn field(id: u64) -> String {
    format!("neighbour[{id}]")
}
