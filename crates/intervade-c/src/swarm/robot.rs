//! The per-robot decision (`intervade_swarm::Robot`) for robots that decide on board: a
//! handle per robot, its message before deciding, whom it waits for, and its decision from
//! the messages it received, the movers it senses and the obstacles it knows, given as
//! arrays of plain structs (read during the call only).

use super::config::{at_most, intervade_swarm_config};
use super::decision::{against, intervade_agent_decision};
use super::error::{guard, guard_new, Fail};
use super::handles::{self, Handle};
use super::message::intervade_message;
use super::state::{intervade_measured, intervade_target};
use crate::error::intervade_error;
use crate::limits::INTERVADE_MAX_SECONDARIES;
use crate::model::{intervade_limits, intervade_vec3};
use crate::status::intervade_status;
use intervade_core::secondary::Obstacle as Shape;
use intervade_core::Limits;
use intervade_swarm::{AgentDecision, Measured, Message, Mover, MoverMotion, Obstacle, Robot, Surroundings};

/// Opaque handle to one cooperative robot: its id, body, limits, target and settings, and
/// its last decision. Made by `intervade_robot_new`, freed by `intervade_robot_free`. One
/// call at a time per handle (a concurrent call fails).
pub struct intervade_robot {
    _opaque: [u8; 0],
}

/// A non-cooperative mover the robot senses: anything its declared `limits` allow from its
/// measured `state` (a random mover).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_mover {
    /// Its id (distinct from the cooperative robots' ids).
    pub id: u64,
    /// Body radius (m), `>= 0`.
    pub radius: f64,
    /// Its declared limits.
    pub limits: intervade_limits,
    /// Its measured state.
    pub state: intervade_measured,
}

/// Which shape an `intervade_obstacle` is (`intervade_obstacle.kind`).
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_obstacle_kind {
    /// A sphere: `center` and `radius`.
    INTERVADE_OBSTACLE_SPHERE = 0,
    /// An axis-aligned box `[min, max]` (`radius`, usually 0, is added around it).
    INTERVADE_OBSTACLE_BOX = 1,
}

/// A static obstacle the robot knows.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_obstacle {
    /// Its id.
    pub id: u64,
    /// An `intervade_obstacle_kind` value.
    pub kind: i32,
    /// Sphere: its radius; box: added around it (m), `>= 0`.
    pub radius: f64,
    /// Sphere: its centre (m).
    pub center: intervade_vec3,
    /// Box: lower corner (m).
    pub min: intervade_vec3,
    /// Box: upper corner (m).
    pub max: intervade_vec3,
}

/// What an `intervade_robot` points to.
struct Onboard {
    robot: Robot,
    /// Its last decision, for `intervade_robot_decision_against`.
    last: Option<AgentDecision>,
}

const TAG: u64 = u64::from_le_bytes(*b"ivrobot1");

// A handle may be used from any thread (one call at a time): what it holds must be `Send`.
const _: fn() = || {
    fn send<T: Send>() {}
    send::<Onboard>();
};

fn with<R>(robot: *const intervade_robot, f: impl FnOnce(&mut Onboard) -> Result<R, Fail>) -> Result<R, Fail> {
    handles::with(robot.cast::<Handle<Onboard>>(), TAG, "robot", "intervade_robot", f)
}

/// A robot `id` (unique among the robots that talk to each other) of body `radius` (m),
/// declared `limits` and `target`, deciding with the settings `*config` (every robot of a
/// group must use the same). Returns NULL on failure; `*status` (if non-NULL) receives the
/// status and `*error` (if non-NULL) the details. Free it with `intervade_robot_free`.
#[no_mangle]
pub extern "C" fn intervade_robot_new(
    id: u64,
    radius: f64,
    limits: *const intervade_limits,
    target: *const intervade_target,
    config: *const intervade_swarm_config,
    status: *mut intervade_status,
    error: *mut intervade_error,
) -> *mut intervade_robot {
    guard_new(status, error, || {
        let limits: Limits = crate::ptr::read(limits, "limits")?.into();
        let target = crate::ptr::read(target, "target")?.to_rust("target")?;
        let config = crate::ptr::read(config, "config")?.to_rust()?;
        let robot = Robot::new(id, radius, limits, target, config)?;
        Ok(handles::make(TAG, Onboard { robot, last: None }).cast::<intervade_robot>())
    })
}

/// Frees a robot made by `intervade_robot_new`. NULL: nothing. The pointer must not be used
/// afterwards. A handle in use by a call (another thread) is not freed.
#[no_mangle]
pub extern "C" fn intervade_robot_free(robot: *mut intervade_robot) {
    handles::free(robot.cast::<Handle<Onboard>>(), TAG);
}

/// Sets the robot's target (a goal or a preferred velocity).
#[no_mangle]
pub extern "C" fn intervade_robot_set_target(
    robot: *mut intervade_robot,
    target: *const intervade_target,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        let target = crate::ptr::read(target, "target")?.to_rust("target")?;
        with(robot, |r| {
            let b = &r.robot;
            // Robot::new checks the target as the swarm does (its field named `goal`, ...).
            r.robot = Robot::new(b.id, b.radius, b.limits, target, *b.config())?;
            Ok(())
        })
    })
}

/// The robot's message before deciding into `*out`: its state `*own` (measured at
/// `own->time`, the message's time stamp), its priority for that step, no command.
#[no_mangle]
pub extern "C" fn intervade_robot_announce(
    robot: *const intervade_robot,
    own: *const intervade_measured,
    out: *mut intervade_message,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        let own = read_own(own)?;
        crate::ptr::check_out(out, "out")?;
        let m = with(robot, |r| Ok(intervade_message::from_rust(&r.robot.announce(&own))))?;
        Ok(crate::ptr::write(out, "out", m)?)
    })
}

/// The ids of the cooperative neighbours of higher priority the robot waits for before
/// deciding at `now`: within its interaction range, with a message of `now` and no command.
/// Up to `capacity` ids go to `ids_out` (NULL if `capacity` is 0); their total number to
/// `*count_out`, also when it exceeds `capacity` (then `INTERVADE_STATUS_CAPACITY`). Each
/// array length and `capacity` is at most `INTERVADE_MAX_SECONDARIES`.
#[no_mangle]
pub extern "C" fn intervade_robot_waiting_for(
    robot: *const intervade_robot,
    own: *const intervade_measured,
    messages: *const intervade_message,
    messages_len: usize,
    movers: *const intervade_mover,
    movers_len: usize,
    obstacles: *const intervade_obstacle,
    obstacles_len: usize,
    now: f64,
    ids_out: *mut u64,
    capacity: usize,
    count_out: *mut usize,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        let own = read_own(own)?;
        let (messages, movers, obstacles) =
            read_surroundings(messages, messages_len, movers, movers_len, obstacles, obstacles_len)?;
        crate::ptr::check_out(count_out, "count_out")?;
        at_most("capacity", capacity, INTERVADE_MAX_SECONDARIES, "INTERVADE_MAX_SECONDARIES")?;
        let out = out_slice(ids_out, capacity, "ids_out")?;
        let around = Surroundings { messages: &messages, movers: &movers, obstacles: &obstacles };
        let ids = with(robot, |r| Ok(r.robot.waiting_for(&own, &around, now)?))?;
        for (dst, id) in out.iter_mut().zip(&ids) {
            *dst = *id;
        }
        crate::ptr::write(count_out, "count_out", ids.len())?;
        if ids.len() > capacity {
            return Err(Fail::new(
                intervade_status::INTERVADE_STATUS_CAPACITY,
                "capacity",
                format!("is less than the {} ids to write (the first {capacity} were written)", ids.len()),
            ));
        }
        Ok(())
    })
}

/// Decides the robot's command at `now` from its own state `*own`, the latest message of
/// each cooperative neighbour (`messages`, its own may be among them), the movers it senses
/// and the obstacles it knows (each array may be NULL when its length is 0). Writes the
/// decision into `*out` and the message to send into `*message_out` (its state aged to
/// `now`, its command). Lower-priority neighbours that have not decided are taken as
/// yielding when `config.undecided` is yield. The decision's secondaries:
/// `intervade_robot_decision_against`.
#[no_mangle]
pub extern "C" fn intervade_robot_decide(
    robot: *mut intervade_robot,
    own: *const intervade_measured,
    messages: *const intervade_message,
    messages_len: usize,
    movers: *const intervade_mover,
    movers_len: usize,
    obstacles: *const intervade_obstacle,
    obstacles_len: usize,
    now: f64,
    out: *mut intervade_agent_decision,
    message_out: *mut intervade_message,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        let own = read_own(own)?;
        let (messages, movers, obstacles) =
            read_surroundings(messages, messages_len, movers, movers_len, obstacles, obstacles_len)?;
        crate::ptr::check_out(out, "out")?;
        crate::ptr::check_out(message_out, "message_out")?;
        let around = Surroundings { messages: &messages, movers: &movers, obstacles: &obstacles };
        let (d, m) = with(robot, |r| {
            r.last = None;
            let (d, m) = r.robot.decide(&own, &around, now)?;
            let c = (intervade_agent_decision::from_rust(&d), intervade_message::from_rust(&m));
            r.last = Some(d);
            Ok(c)
        })?;
        crate::ptr::write(out, "out", d)?;
        Ok(crate::ptr::write(message_out, "message_out", m)?)
    })
}

/// Secondary `k` (0-based, `< against_count`) of the robot's last decision: its id into
/// `*id_out`, how the proof modelled it (an `intervade_model` value) into `*model_out`.
/// `INTERVADE_STATUS_OUT_OF_RANGE` past the end or before any decision.
#[no_mangle]
pub extern "C" fn intervade_robot_decision_against(
    robot: *const intervade_robot,
    k: usize,
    id_out: *mut u64,
    model_out: *mut i32,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        crate::ptr::check_out(id_out, "id_out")?;
        crate::ptr::check_out(model_out, "model_out")?;
        let (id, model) = with(robot, |r| match &r.last {
            Some(d) => against(d, k, "k"),
            None => Err(Fail::new(intervade_status::INTERVADE_STATUS_OUT_OF_RANGE, "robot", "has not decided yet")),
        })?;
        crate::ptr::write(id_out, "id_out", id)?;
        Ok(crate::ptr::write(model_out, "model_out", model)?)
    })
}

/// The caller's output array `(p, len)`: empty for `len == 0`, whatever `p` is.
fn out_slice<'a>(p: *mut u64, len: usize, name: &'static str) -> Result<&'a mut [u64], Fail> {
    if len == 0 {
        return Ok(&mut []);
    }
    // Checks NULL, alignment and that `len` elements fit in the address space.
    crate::ptr::slice(p.cast_const(), len, name)?;
    // SAFETY: non-NULL, aligned, size within isize::MAX (checked just above); `len` writable
    // elements by the API contract, used by nobody else during the call; any bit pattern is
    // a valid u64, so nothing of the old contents is read as a value.
    Ok(unsafe { core::slice::from_raw_parts_mut(p, len) })
}

/// The robot's own measured state, checked (errors name `own.time`, `own.sensed.speed`, ...).
fn read_own(own: *const intervade_measured) -> Result<Measured, Fail> {
    let own = crate::ptr::read(own, "own")?.to_rust();
    own.validate("own")?;
    Ok(own)
}

type Around = (Vec<Message>, Vec<Mover>, Vec<Obstacle>);

/// The caller's arrays, every element checked (errors name `messages[2].radius`, ...).
fn read_surroundings(
    messages: *const intervade_message,
    messages_len: usize,
    movers: *const intervade_mover,
    movers_len: usize,
    obstacles: *const intervade_obstacle,
    obstacles_len: usize,
) -> Result<Around, Fail> {
    for (field, len) in [("messages_len", messages_len), ("movers_len", movers_len), ("obstacles_len", obstacles_len)] {
        at_most(field, len, INTERVADE_MAX_SECONDARIES, "INTERVADE_MAX_SECONDARIES")?;
    }
    let messages = crate::ptr::slice(messages, messages_len, "messages")?
        .iter()
        .enumerate()
        .map(|(k, m)| m.to_rust(&format!("messages[{k}]")))
        .collect::<Result<Vec<_>, _>>()?;
    let movers = crate::ptr::slice(movers, movers_len, "movers")?
        .iter()
        .enumerate()
        .map(|(k, m)| mover(k, m))
        .collect::<Result<Vec<_>, _>>()?;
    let obstacles = crate::ptr::slice(obstacles, obstacles_len, "obstacles")?
        .iter()
        .enumerate()
        .map(|(k, o)| obstacle(k, o))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((messages, movers, obstacles))
}

fn mover(k: usize, m: &intervade_mover) -> Result<Mover, Fail> {
    let field = format!("movers[{k}]");
    intervade_swarm::non_negative(&format!("{field}.radius"), m.radius)?;
    let limits: Limits = m.limits.into();
    limits.validate().map_err(|e| super::error::core(&field, e))?;
    let state = m.state.to_rust();
    state.validate(&format!("{field}.state"))?;
    Ok(Mover { id: m.id, radius: m.radius, motion: MoverMotion::Random { state, limits } })
}

fn obstacle(k: usize, o: &intervade_obstacle) -> Result<Obstacle, Fail> {
    let field = format!("obstacles[{k}]");
    intervade_swarm::non_negative(&format!("{field}.radius"), o.radius)?;
    let shape = match o.kind {
        0 => Shape::Point(o.center.into()),
        1 => Shape::Aabb { min: o.min.into(), max: o.max.into() },
        c => {
            return Err(Fail::invalid(format!("{field}.kind"), format!("{c} is not an intervade_obstacle_kind value")))
        }
    };
    // The core names the shape `obstacle.position` / `obstacle.aabb`: name the C member.
    let member = if o.kind == 0 { "center" } else { "min" };
    shape.validate().map_err(|e| Fail::invalid(format!("{field}.{member}"), e.reason))?;
    Ok(Obstacle { id: o.id, shape, radius: o.radius })
}
