//! Boxes of commands: the admissible box `U` and its sub-boxes (docs/design.md §2).

use super::{AgentState, Command, Limits};
use crate::error::{positive, Error};
use crate::interval::{IBox3, Interval};
use crate::real::{Real, PI, TAU};

/// Number of command dimensions: speed, yaw, pitch.
pub const DIMS: usize = 3;

/// `[speed] × [yaw] × [pitch]`. Yaw is unwrapped: `[3, 3.5]` and `[-0.2, 0.2]` are both
/// valid, and a span of at most 2π is kept.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CommandBox {
    /// Speeds (m/s).
    pub speed: Interval,
    /// Yaws (rad).
    pub yaw: Interval,
    /// Pitches (rad).
    pub pitch: Interval,
}

impl CommandBox {
    /// A validated box: finite bounds, `lo <= hi`, speed `>= 0`, yaw within `±MAX_YAW` and
    /// of span `<= 2π`, pitch within `[-π/2, π/2]`.
    pub fn new(speed: Interval, yaw: Interval, pitch: Interval) -> Result<Self, Error> {
        validate_interval("command_box.speed", speed)?;
        validate_interval("command_box.yaw", yaw)?;
        validate_interval("command_box.pitch", pitch)?;
        crate::error::yaw("command_box.yaw", yaw.lo)?;
        crate::error::yaw("command_box.yaw", yaw.hi)?;
        if speed.lo < 0.0 {
            return Err(Error::new("command_box.speed", "must be non-negative"));
        }
        // A few ulps of slack: `[y, y + 2π]` computed in floats may exceed 2π by rounding.
        if yaw.hi - yaw.lo > TAU * (1.0 + 8.0 * Real::EPSILON) {
            return Err(Error::new("command_box.yaw", "span must be at most 2*pi"));
        }
        if pitch.lo < -crate::real::FRAC_PI_2 || pitch.hi > crate::real::FRAC_PI_2 {
            return Err(Error::new("command_box.pitch", "must be within [-pi/2, pi/2]"));
        }
        Ok(Self { speed, yaw, pitch })
    }

    /// The degenerate box of one command.
    #[inline]
    pub const fn point(c: Command) -> Self {
        Self { speed: Interval::point(c.speed), yaw: Interval::point(c.yaw), pitch: Interval::point(c.pitch) }
    }

    /// `U = [s ± a dt] ∩ [s_min, s_max] × [yaw ± w_yaw dt] × [pitch ± w_pitch dt] ∩ [±pitch_max]`.
    pub fn admissible(state: &AgentState, limits: &Limits, dt: Real) -> Result<Self, Error> {
        positive("dt", dt)?;
        state.validate()?;
        limits.validate()?;
        let dv = limits.accel_max * dt;
        let speed = Interval::new_unchecked(state.speed - dv, state.speed + dv)
            .intersect(Interval::new_unchecked(limits.speed_min, limits.speed_max))
            .ok_or(Error::new("state.speed", "is farther from [speed_min, speed_max] than one step of accel_max"))?;
        let turn = (limits.yaw_rate_max * dt).min(PI);
        let yaw = Interval::new_unchecked(state.yaw - turn, state.yaw + turn);
        let pitch =
            Interval::new_unchecked(state.pitch - limits.pitch_rate_max * dt, state.pitch + limits.pitch_rate_max * dt)
                .intersect(Interval::new_unchecked(-limits.pitch_max, limits.pitch_max))
                .ok_or(Error::new(
                    "state.pitch",
                    "is farther from [-pitch_max, pitch_max] than one step of pitch_rate_max",
                ))?;
        Ok(Self { speed, yaw, pitch })
    }

    /// Interval of dimension `i` (0 speed, 1 yaw, 2 pitch).
    #[inline]
    pub fn get(&self, i: usize) -> Interval {
        match i {
            0 => self.speed,
            1 => self.yaw,
            _ => self.pitch,
        }
    }

    /// The same box with dimension `i` replaced.
    #[inline]
    pub fn with(mut self, i: usize, v: Interval) -> Self {
        match i {
            0 => self.speed = v,
            1 => self.yaw = v,
            _ => self.pitch = v,
        }
        self
    }

    /// The two halves along dimension `i`.
    #[inline]
    pub fn bisect(&self, i: usize) -> (Self, Self) {
        let (a, b) = self.get(i).bisect();
        (self.with(i, a), self.with(i, b))
    }

    /// Enclosure of the velocities `s · d(yaw, pitch)` of the box's commands.
    #[inline]
    pub fn velocity_enclosure(&self) -> IBox3 {
        direction_enclosure(self.yaw, self.pitch).mul_interval(self.speed)
    }

    /// `yaw + 2kπ` closest to the box's yaw midpoint.
    #[inline]
    pub fn unwrap_yaw(&self, yaw: Real) -> Real {
        let m = self.yaw.mid();
        yaw - TAU * crate::real::floor((yaw - m + PI) / TAU)
    }

    /// Whether the command lies in the box (yaw compared modulo 2π).
    pub fn contains(&self, c: &Command) -> bool {
        self.speed.contains(c.speed) && self.yaw.contains(self.unwrap_yaw(c.yaw)) && self.pitch.contains(c.pitch)
    }

    /// The command of the box closest to `c`, dimension by dimension.
    pub fn clamp(&self, c: &Command) -> Command {
        Command::new(
            crate::real::clamp(c.speed, self.speed.lo, self.speed.hi),
            crate::real::clamp(self.unwrap_yaw(c.yaw), self.yaw.lo, self.yaw.hi),
            crate::real::clamp(c.pitch, self.pitch.lo, self.pitch.hi),
        )
    }

    /// The command at the box's centre.
    pub fn center(&self) -> Command {
        Command::new(self.speed.mid(), self.yaw.mid(), self.pitch.mid())
    }
}

/// Enclosure of the unit directions `d(yaw, pitch)` over the two intervals.
#[inline]
pub fn direction_enclosure(yaw: Interval, pitch: Interval) -> IBox3 {
    direction_from(yaw.sin_cos(), pitch.sin_cos())
}

/// The direction enclosure from the sines and cosines of yaw and pitch.
#[inline]
pub(crate) fn direction_from((sy, cy): (Interval, Interval), (sp, cp): (Interval, Interval)) -> IBox3 {
    IBox3::new(cp * cy, cp * sy, sp)
}

pub(crate) fn validate_interval(field: &'static str, i: Interval) -> Result<(), Error> {
    if !(i.lo.is_finite() && i.hi.is_finite()) {
        return Err(Error::new(field, "bounds must be finite (not NaN or infinite)"));
    }
    if i.lo > i.hi {
        return Err(Error::new(field, "is empty (lo > hi)"));
    }
    Ok(())
}
