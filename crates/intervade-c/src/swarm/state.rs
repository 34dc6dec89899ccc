//! What the swarm is told of an agent: its measured state (`Measured`) and its target
//! (`Target`), as plain C structs; and the holonomic limits helper.

use super::error::{core, Fail};
use crate::error::intervade_error;
use crate::model::{intervade_limits, intervade_vec3};
use crate::secondary::intervade_sensed_state;
use crate::status::intervade_status;
use intervade_core::secondary::SensedState;
use intervade_core::{IBox3, Limits};
use intervade_swarm::{Measured, Target};

/// A state measured at `time`: every quantity an interval containing the truth at `time`
/// (`Measured`). An exactly known state has `lo == hi` everywhere.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_measured {
    /// When it was measured (s, the swarm's clock).
    pub time: f64,
    /// Position box, speed, yaw and pitch intervals.
    pub state: intervade_sensed_state,
}

/// Which member of `intervade_target` is meant (`intervade_target.kind`).
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_target_kind {
    /// `value` is a position to reach: the preferred velocity heads there at top speed.
    INTERVADE_TARGET_GOAL = 0,
    /// `value` is a velocity to hold (m/s), as RVO2's preferred velocity; zero brakes.
    INTERVADE_TARGET_VELOCITY = 1,
}

/// What a cooperative agent wants (`Target`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct intervade_target {
    /// An `intervade_target_kind` value.
    pub kind: i32,
    /// The goal (m) or the preferred velocity (m/s).
    pub value: intervade_vec3,
}

impl intervade_measured {
    /// The swarm's measured state (validated by the swarm, which names the field).
    pub(crate) fn to_rust(self) -> Measured {
        Measured { time: self.time, state: self.state.into() }
    }

    /// The C form.
    pub(crate) fn from_rust(m: &Measured) -> Self {
        Self { time: m.time, state: sensed_to_c(&m.state) }
    }
}

impl intervade_target {
    /// The swarm's target; an unknown `kind` is an error on `field.kind` (the swarm checks
    /// the value).
    pub(crate) fn to_rust(self, field: &str) -> Result<Target, Fail> {
        match self.kind {
            0 => Ok(Target::Goal(self.value.into())),
            1 => Ok(Target::Velocity(self.value.into())),
            k => Err(Fail::invalid(format!("{field}.kind"), format!("{k} is not an intervade_target_kind value"))),
        }
    }
}

/// The C form of a sensed state.
pub(crate) fn sensed_to_c(s: &SensedState) -> intervade_sensed_state {
    intervade_sensed_state {
        position: ibox_to_c(&s.position),
        speed: s.speed.into(),
        yaw: s.yaw.into(),
        pitch: s.pitch.into(),
    }
}

/// The C form of an interval box.
pub(crate) fn ibox_to_c(b: &IBox3) -> crate::model::intervade_ibox3 {
    crate::model::intervade_ibox3 { x: b.x.into(), y: b.y.into(), z: b.z.into() }
}

/// The C form of limits.
pub(crate) fn limits_to_c(l: &Limits) -> intervade_limits {
    let Limits { speed_min, speed_max, accel_max, yaw_rate_max, pitch_rate_max, pitch_max } = *l;
    intervade_limits { speed_min, speed_max, accel_max, yaw_rate_max, pitch_rate_max, pitch_max }
}

/// Writes into `*out` the limits of a holonomic robot (ORCA's sphere) of top speed
/// `speed_max` deciding every `dt`, in the core's unicycle model (`intervade_swarm::holonomic`):
/// turn rates so large that one step covers every heading, `pitch_max = π/2`, and
/// `accel_max = speed_max / dt`. For a planar robot set `pitch_rate_max = pitch_max = 0`.
#[no_mangle]
pub extern "C" fn intervade_holonomic_limits(
    speed_max: f64,
    dt: f64,
    out: *mut intervade_limits,
    error: *mut intervade_error,
) -> intervade_status {
    super::error::guard(error, || {
        intervade_swarm::non_negative("speed_max", speed_max)?;
        intervade_swarm::positive("dt", dt)?;
        let l = intervade_swarm::holonomic(speed_max, dt);
        l.validate().map_err(|e| core("", e).renamed("limits", "out"))?;
        Ok(crate::ptr::write(out, "out", limits_to_c(&l))?)
    })
}
