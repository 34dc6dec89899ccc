//! Secondary descriptions for every type of docs/design.md §4, and their conversion to the core.
//!
//! One tagged struct, `intervade_secondary`: `kind` says which member of the union `data`
//! is set; `radius` is the secondary's radius (added to the primary's).

use crate::error::Failure;
use crate::limits::INTERVADE_MAX_WAYPOINTS;
use crate::model::{intervade_command, intervade_ibox3, intervade_interval, intervade_limits, intervade_vec3};
use intervade_core::secondary::{
    ConstantVelocity, Cooperative, Obstacle, RandomMover, SensedState, Waypoint, Waypoints,
};
use intervade_core::{Motion, Secondary};

/// Which member of `intervade_secondary.data` is set.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_secondary_kind {
    /// Static sphere (a point with the secondary's radius): `data.sphere`.
    INTERVADE_SECONDARY_SPHERE = 0,
    /// Static axis-aligned box (the radius is added around it, usually 0): `data.aabb`.
    INTERVADE_SECONDARY_AABB = 1,
    /// Predictable: constant velocity, position and velocity as interval boxes: `data.constant_velocity`.
    INTERVADE_SECONDARY_CONSTANT_VELOCITY = 2,
    /// Predictable: timed waypoints in caller memory: `data.waypoints`.
    INTERVADE_SECONDARY_WAYPOINTS = 3,
    /// Random: anything its limits allow from its sensed state: `data.random`.
    INTERVADE_SECONDARY_RANDOM = 4,
    /// Cooperative: a random mover that may have shared this step's command: `data.cooperative`.
    INTERVADE_SECONDARY_COOPERATIVE = 5,
}

/// A static sphere; its radius is `intervade_secondary.radius`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_sphere {
    /// Centre (m).
    pub center: intervade_vec3,
}

/// A static axis-aligned box `[min, max]`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_aabb {
    /// Lower corner (m).
    pub min: intervade_vec3,
    /// Upper corner (m).
    pub max: intervade_vec3,
}

/// A mover with constant velocity: `q(t) ∈ [position] + t·[velocity]`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_constant_velocity {
    /// Sensed position box at `t = 0` (m).
    pub position: intervade_ibox3,
    /// Sensed velocity box (m/s).
    pub velocity: intervade_ibox3,
}

/// One timed waypoint: the mover is at `position` at time `t` (s, from now).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_waypoint {
    /// Time from now (s).
    pub t: f64,
    /// Position at that time (m).
    pub position: intervade_vec3,
}

/// A mover along straight segments between timed waypoints, each position known within
/// `tolerance` (m, per axis); it stays put before the first and after the last.
/// The array is the caller's: it is read during the call only, never copied or kept.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct intervade_waypoints {
    /// `len` waypoints by strictly increasing time.
    pub points: *const intervade_waypoint,
    /// Number of waypoints, `1..=INTERVADE_MAX_WAYPOINTS`.
    pub len: usize,
    /// Bound on the deviation from the path, per axis (m).
    pub tolerance: f64,
}

/// A sensed state: every quantity an interval (bounded sensing error).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_sensed_state {
    /// Position box (m).
    pub position: intervade_ibox3,
    /// Speed interval (m/s).
    pub speed: intervade_interval,
    /// Yaw interval (rad).
    pub yaw: intervade_interval,
    /// Pitch interval (rad).
    pub pitch: intervade_interval,
}

/// A random mover: anything its limits allow from its sensed state, its command changing
/// every `dt`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_random_mover {
    /// What is known of its state now.
    pub state: intervade_sensed_state,
    /// Its kinematic limits.
    pub limits: intervade_limits,
    /// Its decision step (s).
    pub dt: f64,
}

/// A cooperative neighbour (runs intervade too): random, unless it already decided this
/// step and shared its command (`has_shared != 0`): then it holds `shared` over its first
/// step and is random from there, or brakes from there if `brakes_after != 0`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_cooperative {
    /// Its sensed state, limits and step.
    pub mover: intervade_random_mover,
    /// Non-zero if `shared` is set.
    pub has_shared: u32,
    /// Non-zero: after the shared command's step it brakes (heading held, speed down by
    /// `accel_max·dt` a step to `speed_min`), the protocol's contingency when every agent
    /// decides with `INTERVADE_CONTINUATION_BRAKE`; zero (default): random within its
    /// limits. No effect without `shared`.
    pub brakes_after: u32,
    /// The command it chose for this step.
    pub shared: intervade_command,
}

/// The description selected by `intervade_secondary.kind`.
#[repr(C)]
#[derive(Clone, Copy)]
pub union intervade_secondary_data {
    /// `INTERVADE_SECONDARY_SPHERE`.
    pub sphere: intervade_sphere,
    /// `INTERVADE_SECONDARY_AABB`.
    pub aabb: intervade_aabb,
    /// `INTERVADE_SECONDARY_CONSTANT_VELOCITY`.
    pub constant_velocity: intervade_constant_velocity,
    /// `INTERVADE_SECONDARY_WAYPOINTS`.
    pub waypoints: intervade_waypoints,
    /// `INTERVADE_SECONDARY_RANDOM`.
    pub random: intervade_random_mover,
    /// `INTERVADE_SECONDARY_COOPERATIVE`.
    pub cooperative: intervade_cooperative,
}

/// Another agent or obstacle the primary must avoid.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct intervade_secondary {
    /// An `intervade_secondary_kind` value: which member of `data` is set.
    pub kind: u32,
    /// Its radius (m), `>= 0`, added to the primary's.
    pub radius: f64,
    /// The description of that kind.
    pub data: intervade_secondary_data,
}

// `intervade_waypoint` arrays are read in place as the core's `[Waypoint]` (no copy, no
// allocation). Sound because the two layouts are checked identical here, at compile time,
// for the layout this build actually uses (the core's structs are `repr(Rust)`).
const _: () = {
    use core::mem::{align_of, offset_of, size_of};
    use intervade_core::Vec3;
    assert!(size_of::<Waypoint>() == size_of::<intervade_waypoint>());
    assert!(align_of::<Waypoint>() == align_of::<intervade_waypoint>());
    assert!(offset_of!(Waypoint, t) == offset_of!(intervade_waypoint, t));
    assert!(offset_of!(Waypoint, position) == offset_of!(intervade_waypoint, position));
    assert!(size_of::<Vec3>() == size_of::<intervade_vec3>());
    assert!(offset_of!(Vec3, x) == offset_of!(intervade_vec3, x));
    assert!(offset_of!(Vec3, y) == offset_of!(intervade_vec3, y));
    assert!(offset_of!(Vec3, z) == offset_of!(intervade_vec3, z));
};

impl From<intervade_sensed_state> for SensedState {
    fn from(s: intervade_sensed_state) -> Self {
        SensedState { position: s.position.into(), speed: s.speed.into(), yaw: s.yaw.into(), pitch: s.pitch.into() }
    }
}

impl From<intervade_random_mover> for RandomMover {
    fn from(m: intervade_random_mover) -> Self {
        RandomMover { state: m.state.into(), limits: m.limits.into(), dt: m.dt }
    }
}

impl intervade_secondary {
    /// The core's validated secondary; errors name element `index` of `secondaries`.
    /// Waypoints borrow the caller's array for as long as `self` is borrowed.
    pub(crate) fn as_core(&self, index: usize) -> Result<Secondary<'_>, Failure> {
        let element = |e| Failure::element("secondaries", index, e);
        // SAFETY (each union read): the API contract says the member named by `kind` is
        // initialised, and every member is plain data (f64, u32, usize, a raw pointer),
        // valid for any initialised bytes.
        let motion = match self.kind {
            0 => Motion::Static(Obstacle::Point(unsafe { self.data.sphere }.center.into())),
            1 => {
                let b = unsafe { self.data.aabb };
                Motion::Static(Obstacle::Aabb { min: b.min.into(), max: b.max.into() })
            }
            2 => {
                let cv = unsafe { self.data.constant_velocity };
                Motion::ConstantVelocity(ConstantVelocity {
                    position: cv.position.into(),
                    velocity: cv.velocity.into(),
                })
            }
            3 => {
                let w = unsafe { self.data.waypoints };
                Failure::at_most(
                    "waypoints.len",
                    w.len,
                    INTERVADE_MAX_WAYPOINTS,
                    "must be at most {bound} (INTERVADE_MAX_WAYPOINTS), not {value}",
                )
                .map_err(|f| Failure { prefix: "secondaries", index: Some(index), ..f })?;
                let points = crate::ptr::slice(w.points, w.len, "waypoints.points").map_err(|f| Failure {
                    prefix: "secondaries",
                    index: Some(index),
                    ..f
                })?;
                // SAFETY: same layout (checked at compile time above), same length, and the
                // borrow is tied to `self`, which the caller keeps alive for the call.
                let points = unsafe { core::slice::from_raw_parts(points.as_ptr().cast::<Waypoint>(), points.len()) };
                Motion::Waypoints(Waypoints::new(points, w.tolerance).map_err(element)?)
            }
            4 => Motion::Random(unsafe { self.data.random }.into()),
            5 => {
                let c = unsafe { self.data.cooperative };
                Motion::Cooperative(Cooperative {
                    mover: c.mover.into(),
                    shared: (c.has_shared != 0).then(|| c.shared.into()),
                    brakes_after: c.brakes_after != 0,
                    execution: intervade_core::ExecutionError::ZERO,
                })
            }
            _ => {
                return Err(Failure {
                    prefix: "secondaries",
                    index: Some(index),
                    ..Failure::invalid("kind", "is not an intervade_secondary_kind value")
                })
            }
        };
        Secondary::new(motion, self.radius).map_err(element)
    }
}
