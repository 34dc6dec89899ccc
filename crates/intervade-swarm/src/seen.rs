//! What one robot makes of its surroundings at `now`: each message and mover aged to now,
//! with its point estimates (for ORCA and the choice) and its sound box (for the proof).

use crate::entity::{Id, Mover, MoverMotion};
use crate::measured::{half_diagonal, widen_box};
use crate::message::Message;
use intervade::secondary::{SensedState, Waypoint};
use intervade::{IBox3, Vec3};

/// A mover or a cooperative neighbour, as seen at `now`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Seen {
    pub(crate) id: Id,
    pub(crate) source: Source,
    pub(crate) radius: f64,
    /// Greatest speed it can have (its limits, or its known motion).
    pub(crate) speed_bound: f64,
    /// Box of its position now (sound), its centre and its half-diagonal.
    pub(crate) position_box: IBox3,
    pub(crate) centre: Vec3,
    pub(crate) spread: f64,
    /// Point estimates of its position and velocity now.
    pub(crate) position: Vec3,
    pub(crate) velocity: Vec3,
}

/// Where a seen entry comes from (an index into the surroundings).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Source {
    Message(usize),
    Mover(usize),
}

/// The message aged to `now`: its state box then.
pub(crate) fn message_state(m: &Message, now: f64) -> SensedState {
    m.state.aged(now, &m.limits, m.limits.speed_max)
}

pub(crate) fn seen_message(k: usize, m: &Message, now: f64) -> Seen {
    let (position, velocity) = m.state.estimate(now);
    let position_box = message_state(m, now).position;
    Seen {
        id: m.id,
        source: Source::Message(k),
        radius: m.radius,
        speed_bound: m.limits.speed_max,
        position_box,
        centre: position_box.mid(),
        spread: half_diagonal(&position_box),
        position,
        velocity,
    }
}

pub(crate) fn seen_mover(k: usize, m: &Mover, now: f64, dt: f64) -> Seen {
    let (speed_bound, position_box, position, velocity) = match &m.motion {
        MoverMotion::Random { state, limits } => {
            let (p, v) = state.estimate(now);
            (limits.speed_max, state.aged(now, limits, limits.speed_max).position, p, v)
        }
        MoverMotion::ConstantVelocity { time, position, velocity } => {
            let top = velocity.norm2_upper().sqrt();
            let age = now - time;
            let v = velocity.mid();
            (top, widen_box(*position, top * age.abs()), position.mid() + v * age, v)
        }
        MoverMotion::Waypoints { points, tolerance } => {
            let p = path_position(points, now);
            let top = path_speed(points);
            // The velocity it held over the last step (what a sensor of it would report).
            let v = (p - path_position(points, now - dt)) * (1.0 / dt);
            (top, widen_box(IBox3::point(p), *tolerance), p, v)
        }
    };
    let (centre, spread) = (position_box.mid(), half_diagonal(&position_box));
    Seen {
        id: m.id,
        source: Source::Mover(k),
        radius: m.radius,
        speed_bound,
        position_box,
        centre,
        spread,
        position,
        velocity,
    }
}

/// Position on a piecewise-linear path at `t` (still before the first point and after the last).
pub fn path_position(points: &[crate::TimedPoint], t: f64) -> Vec3 {
    let i = points.partition_point(|w| w.t <= t);
    if i == 0 {
        return points.first().map_or(Vec3::ZERO, |w| w.position);
    }
    if i == points.len() {
        return points[i - 1].position;
    }
    let (a, b) = (points[i - 1], points[i]);
    a.position + (b.position - a.position) * ((t - a.t) / (b.t - a.t))
}

/// Greatest segment speed of a path.
pub(crate) fn path_speed(points: &[crate::TimedPoint]) -> f64 {
    points.windows(2).map(|w| (w[1].position - w[0].position).norm() / (w[1].t - w[0].t)).fold(0.0, f64::max)
}

/// A path from `now` on, in the core's time (0 = now), up to the first point at or past
/// the horizon.
pub(crate) fn relative_path(points: &[crate::TimedPoint], now: f64, horizon: f64) -> Vec<Waypoint> {
    let mut out = vec![Waypoint { t: 0.0, position: path_position(points, now) }];
    for w in points.iter().filter(|w| w.t > now) {
        out.push(Waypoint { t: w.t - now, position: w.position });
        if w.t - now >= horizon {
            break;
        }
    }
    out
}
