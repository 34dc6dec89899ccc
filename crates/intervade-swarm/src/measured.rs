//! A measured state and its age: what is known of an agent at the time it was measured, and
//! what that implies now. Aging is sound because every agent obeys its declared limits: over
//! an age `a` its position moves at most `speed_bound·a`, its speed by `accel_max·a`, its
//! yaw and pitch by their rates times `a` (backward in time too, for a stamp in the future).

use crate::config_check::{finite, show, MAX_LENGTH, MAX_SPEED, MEASURED};
use crate::error::SwarmError;
use intervade::secondary::SensedState;
use intervade::{AgentState, Command, IBox3, Interval, Limits, Vec3};
use serde::{Deserialize, Serialize};

/// A state measured at `time`: every quantity may be an interval (sensing bounds).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Measured {
    /// When it was measured (s, the swarm's clock).
    pub time: f64,
    /// Position box, speed, yaw and pitch intervals, each containing the truth at `time`.
    pub state: SensedState,
}

/// Relative widening for the rounding of the aging arithmetic.
pub(crate) fn slack(x: f64) -> f64 {
    1e-9 * (1.0 + x.abs())
}

impl Measured {
    /// A state known exactly at `time`.
    pub fn exact(time: f64, state: &AgentState) -> Self {
        Self { time, state: SensedState::exact(state) }
    }

    /// Checks the time and every interval (`field` names it in errors), and the protocol's
    /// bounds on what reaches ORCA (`crate::config_check`, a measurement's: `MEASURED` times
    /// the declared ones): speeds at most `MEASURED·MAX_SPEED`, the position box at most
    /// `MEASURED·MAX_LENGTH` wide on each axis.
    pub fn validate(&self, field: &str) -> Result<(), SwarmError> {
        let check = || {
            finite("time", self.time)?;
            self.state.validate().map_err(|e| SwarmError::core("", e))?;
            let bound = MEASURED * MAX_SPEED;
            if self.state.speed.hi > bound {
                return Err(SwarmError::new(
                    "speed",
                    format!("must be at most {bound} m/s (ORCA computes in f32), got {}", show(self.state.speed.hi)),
                ));
            }
            check_spread("position", &self.state.position)
        };
        check().map_err(|e| e.under(field))
    }

    /// Checks that the measured speed is consistent with `limits` over a step of `dt`: within
    /// one step of `accel_max` of `[speed_min, speed_max]`, the rule of a controlled agent's
    /// state (`intervade::CommandBox::admissible`). A mover sensed faster (or slower) than
    /// its limits allow breaks their promise: its reach, clipped to them, would not hold it.
    pub fn check_speed(&self, field: &str, limits: &Limits, dt: f64) -> Result<(), SwarmError> {
        let step = (limits.accel_max * dt).next_up();
        let s = self.state.speed;
        if s.lo - step > limits.speed_max || s.hi + step < limits.speed_min {
            return Err(SwarmError::new(
                format!("{field}.speed"),
                format!(
                    "[{}, {}] is farther from [speed_min, speed_max] = [{}, {}] than one step of accel_max",
                    s.lo, s.hi, limits.speed_min, limits.speed_max
                ),
            ));
        }
        Ok(())
    }

    /// Whether it was measured at `now` (up to the rounding of clock arithmetic).
    pub fn is_fresh(&self, now: f64) -> bool {
        is_same_time(self.time, now)
    }

    /// The box of states at `now` of an agent with these `limits` and speed bound.
    pub fn aged(&self, now: f64, limits: &Limits, speed_bound: f64) -> SensedState {
        let age = (now - self.time).abs();
        let s = self.state;
        if age == 0.0 {
            return s;
        }
        let speeds = Interval::new_unchecked(limits.speed_min, limits.speed_max.max(limits.speed_min));
        SensedState {
            position: widen_box(s.position, speed_bound * age),
            speed: grow(s.speed, limits.accel_max * age).intersect(speeds).unwrap_or(s.speed),
            yaw: grow(s.yaw, limits.yaw_rate_max * age),
            pitch: clip_pitch(grow(s.pitch, limits.pitch_rate_max * age)),
        }
    }

    /// Point estimates at `now`: the box's centre moved along the central velocity.
    pub fn estimate(&self, now: f64) -> (Vec3, Vec3) {
        let v = central_velocity(&self.state);
        (self.state.position.mid() + v * (now - self.time), v)
    }
}

/// Whether two clock readings are the same instant, up to rounding.
pub fn is_same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

/// The velocity of the central speed, yaw and pitch.
pub(crate) fn central_velocity(s: &SensedState) -> Vec3 {
    Command::new(s.speed.mid(), s.yaw.mid(), s.pitch.mid()).velocity()
}

/// Half-diagonal of a box, rounded up: no point of it is farther from its centre.
pub(crate) fn half_diagonal(b: &IBox3) -> f64 {
    if b.x.lo == b.x.hi && b.y.lo == b.y.hi && b.z.lo == b.z.hi {
        // A point (a state known exactly): the common case, without a root.
        return 0.0;
    }
    let c = IBox3::point(b.mid());
    // Both corners' distance to the centre, whichever rounding made the centre off-centre.
    let d = (*b - c).norm2_upper().sqrt();
    if d == 0.0 {
        0.0
    } else {
        (d * (1.0 + 1e-12)).next_up()
    }
}

/// Checks that a position box is at most `MEASURED·MAX_LENGTH` wide on each axis (what is
/// known of a position: its uncertainty is a length).
pub(crate) fn check_spread(field: &str, b: &IBox3) -> Result<(), SwarmError> {
    let bound = MEASURED * MAX_LENGTH;
    for (axis, i) in [("x", b.x), ("y", b.y), ("z", b.z)] {
        if i.hi - i.lo > bound {
            return Err(SwarmError::new(
                format!("{field}.{axis}"),
                format!("must be at most {bound} m wide (ORCA computes in f32), got {}", show(i.hi - i.lo)),
            ));
        }
    }
    Ok(())
}

pub(crate) fn widen_box(b: IBox3, r: f64) -> IBox3 {
    IBox3::new(grow(b.x, r), grow(b.y, r), grow(b.z, r))
}

pub(crate) fn grow(i: Interval, r: f64) -> Interval {
    if r == 0.0 {
        return i;
    }
    Interval::new_unchecked(i.lo - r - slack(i.lo), i.hi + r + slack(i.hi))
}

pub(crate) fn clip_pitch(i: Interval) -> Interval {
    use core::f64::consts::FRAC_PI_2;
    Interval::new_unchecked(i.lo.max(-FRAC_PI_2), i.hi.min(FRAC_PI_2))
}
