//! Limits as written to the core's [`Limits`].

use super::checks::{angle, core_error, join, non_negative};
use super::schema::LimitsInput;
use crate::cli_error::{CliError, CliResult};
use core::f64::consts::FRAC_PI_2;
use intervade::Limits;

/// Builds and checks limits at `path` (e.g. `primary.limits`).
pub fn build_limits(path: &str, l: &LimitsInput) -> CliResult<Limits> {
    let rad = |name: &str, r: Option<f64>, d: Option<f64>| -> CliResult<f64> {
        let v = angle(path, name, r, d)?.and_then(|s| s.exact()).unwrap_or(0.0);
        non_negative(&join(path, name), v)
    };
    let yaw_rate = angle(path, "yaw_rate_max", l.yaw_rate_max, l.yaw_rate_max_deg)?
        .ok_or_else(|| CliError::field(join(path, "yaw_rate_max"), "is required (or `yaw_rate_max_deg`)"))?
        .exact()
        .unwrap_or(0.0);
    let limits = Limits {
        speed_min: non_negative(&join(path, "speed_min"), l.speed_min)?,
        speed_max: non_negative(&join(path, "speed_max"), l.speed_max)?,
        accel_max: non_negative(&join(path, "accel_max"), l.accel_max)?,
        yaw_rate_max: non_negative(&join(path, "yaw_rate_max"), yaw_rate)?,
        pitch_rate_max: rad("pitch_rate_max", l.pitch_rate_max, l.pitch_rate_max_deg)?,
        pitch_max: rad("pitch_max", l.pitch_max, l.pitch_max_deg)?,
    };
    if limits.speed_min > limits.speed_max {
        return Err(CliError::field(join(path, "speed_min"), "must not exceed `speed_max`"));
    }
    if limits.pitch_max > FRAC_PI_2 {
        return Err(CliError::field(join(path, "pitch_max"), "must be at most pi/2 rad (90 deg)"));
    }
    limits.validate().map_err(|e| core_error(path, e))?;
    Ok(limits)
}
