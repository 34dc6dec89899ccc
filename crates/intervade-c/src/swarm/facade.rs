//! The swarm façade's handle (`intervade_swarm`): made by `intervade_swarm_new`, freed by
//! `intervade_swarm_free`; agents, movers and obstacles added (→ id), removed, and their
//! states and targets set. Deciding and reading the decisions: `decide.rs`.

use super::config::intervade_swarm_config;
use super::error::{guard, guard_new, Fail};
use super::handles::{self, Handle};
use super::state::{intervade_measured, intervade_target};
use crate::error::intervade_error;
use crate::limits::INTERVADE_MAX_WAYPOINTS;
use crate::model::{intervade_ibox3, intervade_limits, intervade_vec3};
use crate::secondary::intervade_waypoint;
use crate::status::intervade_status;
use ::intervade_swarm::{Id, MoverMotion, Swarm, Target, TimedPoint};
use intervade_core::secondary::Obstacle as Shape;
use intervade_core::{IBox3, Limits};

/// Opaque handle to a swarm: cooperative agents, non-cooperative movers and static
/// obstacles, each under an id. Made by `intervade_swarm_new`, freed by
/// `intervade_swarm_free`. One call at a time per handle (a concurrent call fails).
pub struct intervade_swarm {
    _opaque: [u8; 0],
}

/// What an `intervade_swarm` points to.
pub(crate) struct Facade {
    pub(crate) swarm: Swarm,
    /// Whether the swarm's outcome is that of the last `intervade_swarm_decide` (false
    /// before the first and after a failed one).
    pub(crate) decided: bool,
}

const TAG: u64 = u64::from_le_bytes(*b"ivswarm1");

// A handle may be used from any thread (one call at a time): what it holds must be `Send`.
const _: fn() = || {
    fn send<T: Send>() {}
    send::<Facade>();
};

/// Runs `f` on the swarm behind `swarm`.
pub(crate) fn with<R>(
    swarm: *const intervade_swarm,
    f: impl FnOnce(&mut Facade) -> Result<R, Fail>,
) -> Result<R, Fail> {
    handles::with(swarm.cast::<Handle<Facade>>(), TAG, "swarm", "intervade_swarm", f)
}

/// A new, empty swarm with the settings `*config` (checked: an error names
/// `config.<field>`). Returns NULL on failure; `*status` (if non-NULL) receives the status
/// and `*error` (if non-NULL) the details. Free it with `intervade_swarm_free`.
#[no_mangle]
pub extern "C" fn intervade_swarm_new(
    config: *const intervade_swarm_config,
    status: *mut intervade_status,
    error: *mut intervade_error,
) -> *mut intervade_swarm {
    guard_new(status, error, || {
        let config = crate::ptr::read(config, "config")?.to_rust()?;
        let swarm = Swarm::new(config)?;
        Ok(handles::make(TAG, Facade { swarm, decided: false }).cast::<intervade_swarm>())
    })
}

/// Frees a swarm made by `intervade_swarm_new`, with everything it holds. NULL: nothing.
/// The pointer must not be used afterwards. A handle in use by a call (another thread) is
/// not freed.
#[no_mangle]
pub extern "C" fn intervade_swarm_free(swarm: *mut intervade_swarm) {
    handles::free(swarm.cast::<Handle<Facade>>(), TAG);
}

/// Adds to `swarm`, writes the new id into `*id_out`. Ids are unique in a swarm across
/// agents, movers and obstacles, increasing from 0, never reused.
fn add(
    swarm: *mut intervade_swarm,
    id_out: *mut u64,
    error: *mut intervade_error,
    f: impl FnOnce(&mut Swarm) -> Result<Id, Fail>,
) -> intervade_status {
    guard(error, || {
        crate::ptr::check_out(id_out, "id_out")?;
        let id = with(swarm, |s| f(&mut s.swarm))?;
        Ok(crate::ptr::write(id_out, "id_out", id)?)
    })
}

/// Adds a cooperative agent: body radius (m), declared limits, measured state and target;
/// its id in `*id_out`. Errors name the would-be agent: `agents[<id>].radius`,
/// `agents[<id>].limits.speed_max`, `agents[<id>].state.time`, `agents[<id>].goal`, ...
#[no_mangle]
pub extern "C" fn intervade_swarm_add_agent(
    swarm: *mut intervade_swarm,
    radius: f64,
    limits: *const intervade_limits,
    state: *const intervade_measured,
    target: *const intervade_target,
    id_out: *mut u64,
    error: *mut intervade_error,
) -> intervade_status {
    add(swarm, id_out, error, |s| {
        let limits: Limits = crate::ptr::read(limits, "limits")?.into();
        let state = crate::ptr::read(state, "state")?.to_rust();
        let target = crate::ptr::read(target, "target")?.to_rust("target")?;
        Ok(s.add_agent(radius, limits, state, target)?)
    })
}

/// Adds a non-cooperative mover that may do anything its declared `limits` allow from its
/// measured `state` (a random mover); its id in `*id_out`. Update it each step with
/// `intervade_swarm_set_random_mover`.
#[no_mangle]
pub extern "C" fn intervade_swarm_add_random_mover(
    swarm: *mut intervade_swarm,
    radius: f64,
    limits: *const intervade_limits,
    state: *const intervade_measured,
    id_out: *mut u64,
    error: *mut intervade_error,
) -> intervade_status {
    add(swarm, id_out, error, |s| Ok(s.add_mover(radius, random(limits, state)?)?))
}

/// Adds a non-cooperative mover at a constant velocity within the box `*velocity` (m/s),
/// from the position box `*position` measured at `time` (s); its id in `*id_out`.
#[no_mangle]
pub extern "C" fn intervade_swarm_add_constant_velocity_mover(
    swarm: *mut intervade_swarm,
    radius: f64,
    time: f64,
    position: *const intervade_ibox3,
    velocity: *const intervade_ibox3,
    id_out: *mut u64,
    error: *mut intervade_error,
) -> intervade_status {
    add(swarm, id_out, error, |s| Ok(s.add_mover(radius, constant_velocity(time, position, velocity)?)?))
}

/// Adds a non-cooperative mover along straight segments between `len` timed waypoints
/// (`t` on the swarm's clock, strictly increasing; still before the first and after the
/// last), followed within `tolerance` (m); its id in `*id_out`. The array is copied;
/// `len <= INTERVADE_MAX_WAYPOINTS`.
#[no_mangle]
pub extern "C" fn intervade_swarm_add_waypoints_mover(
    swarm: *mut intervade_swarm,
    radius: f64,
    points: *const intervade_waypoint,
    len: usize,
    tolerance: f64,
    id_out: *mut u64,
    error: *mut intervade_error,
) -> intervade_status {
    add(swarm, id_out, error, |s| {
        super::config::at_most("len", len, INTERVADE_MAX_WAYPOINTS, "INTERVADE_MAX_WAYPOINTS")?;
        let points = crate::ptr::slice(points, len, "points")?
            .iter()
            .map(|w| TimedPoint { t: w.t, position: w.position.into() })
            .collect();
        Ok(s.add_mover(radius, MoverMotion::Waypoints { points, tolerance })?)
    })
}

/// Adds a static sphere of `radius` (m) around `center`; its id in `*id_out`.
#[no_mangle]
pub extern "C" fn intervade_swarm_add_sphere(
    swarm: *mut intervade_swarm,
    center: intervade_vec3,
    radius: f64,
    id_out: *mut u64,
    error: *mut intervade_error,
) -> intervade_status {
    add(swarm, id_out, error, |s| Ok(s.add_obstacle(Shape::Point(center.into()), radius)?))
}

/// Adds a static axis-aligned box `[min, max]`; its id in `*id_out`.
#[no_mangle]
pub extern "C" fn intervade_swarm_add_box(
    swarm: *mut intervade_swarm,
    min: intervade_vec3,
    max: intervade_vec3,
    id_out: *mut u64,
    error: *mut intervade_error,
) -> intervade_status {
    add(swarm, id_out, error, |s| Ok(s.add_obstacle(Shape::Aabb { min: min.into(), max: max.into() }, 0.0)?))
}

/// Removes the agent, mover or obstacle `id` (its id is not reused). An unknown or removed
/// id is `INTERVADE_STATUS_INVALID_ARGUMENT` on `agents[<id>]`.
#[no_mangle]
pub extern "C" fn intervade_swarm_remove(
    swarm: *mut intervade_swarm,
    id: u64,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || with(swarm, |s| Ok(s.swarm.remove(id)?)))
}

/// Sets agent `id`'s measured state (each quantity may be an interval).
#[no_mangle]
pub extern "C" fn intervade_swarm_set_state(
    swarm: *mut intervade_swarm,
    id: u64,
    state: *const intervade_measured,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        let state = crate::ptr::read(state, "state")?.to_rust();
        with(swarm, |s| Ok(s.swarm.set_state(id, state)?))
    })
}

/// Sets agent `id`'s target to the goal `goal` (m).
#[no_mangle]
pub extern "C" fn intervade_swarm_set_goal(
    swarm: *mut intervade_swarm,
    id: u64,
    goal: intervade_vec3,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || with(swarm, |s| Ok(s.swarm.set_target(id, Target::Goal(goal.into()))?)))
}

/// Sets agent `id`'s target to the preferred velocity `velocity` (m/s), as RVO2's.
#[no_mangle]
pub extern "C" fn intervade_swarm_set_preferred_velocity(
    swarm: *mut intervade_swarm,
    id: u64,
    velocity: intervade_vec3,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || with(swarm, |s| Ok(s.swarm.set_target(id, Target::Velocity(velocity.into()))?)))
}

/// Replaces mover `id`'s motion by a random one from its new measured `state` and declared
/// `limits` (a mover of any kind may be changed to it).
#[no_mangle]
pub extern "C" fn intervade_swarm_set_random_mover(
    swarm: *mut intervade_swarm,
    id: u64,
    limits: *const intervade_limits,
    state: *const intervade_measured,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        let motion = random(limits, state)?;
        with(swarm, |s| Ok(s.swarm.set_mover_motion(id, motion)?))
    })
}

/// Replaces mover `id`'s motion by a constant velocity within `*velocity` from the position
/// box `*position` measured at `time`.
#[no_mangle]
pub extern "C" fn intervade_swarm_set_constant_velocity_mover(
    swarm: *mut intervade_swarm,
    id: u64,
    time: f64,
    position: *const intervade_ibox3,
    velocity: *const intervade_ibox3,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        let motion = constant_velocity(time, position, velocity)?;
        with(swarm, |s| Ok(s.swarm.set_mover_motion(id, motion)?))
    })
}

fn random(limits: *const intervade_limits, state: *const intervade_measured) -> Result<MoverMotion, Fail> {
    let limits: Limits = crate::ptr::read(limits, "limits")?.into();
    let state = crate::ptr::read(state, "state")?.to_rust();
    Ok(MoverMotion::Random { state, limits })
}

fn constant_velocity(
    time: f64,
    position: *const intervade_ibox3,
    velocity: *const intervade_ibox3,
) -> Result<MoverMotion, Fail> {
    let position: IBox3 = crate::ptr::read(position, "position")?.into();
    let velocity: IBox3 = crate::ptr::read(velocity, "velocity")?.into();
    Ok(MoverMotion::ConstantVelocity { time, position, velocity })
}
