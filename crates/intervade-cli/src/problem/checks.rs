//! Range checks of input values, each naming the field path it rejects.

use crate::cli_error::{number, CliError, CliResult};
use crate::input::Scalar;
use core::f64::consts::FRAC_PI_2;
use intervade::model::MAX_YAW;

/// `x >= 0`.
pub fn non_negative(path: &str, x: f64) -> CliResult<f64> {
    if x < 0.0 {
        return Err(CliError::field(path, format!("must be non-negative, got {}", number(x))));
    }
    Ok(x)
}

/// `x > 0`.
pub fn positive(path: &str, x: f64) -> CliResult<f64> {
    if x <= 0.0 {
        return Err(CliError::field(path, format!("must be positive, got {}", number(x))));
    }
    Ok(x)
}

/// Every value of the scalar `>= 0`.
pub fn non_negative_scalar(path: &str, s: Scalar) -> CliResult<Scalar> {
    non_negative(path, s.interval().lo)?;
    Ok(s)
}

/// A pitch (rad) within `[-pi/2, pi/2]`.
pub fn pitch(path: &str, s: Scalar) -> CliResult<Scalar> {
    let i = s.interval();
    if i.lo < -FRAC_PI_2 || i.hi > FRAC_PI_2 {
        return Err(CliError::field(path, "must be within [-pi/2, pi/2] rad ([-90, 90] deg)"));
    }
    Ok(s)
}

/// An angle given in radians (`name`) or in degrees (`name_deg`), not both; `None` if neither.
pub fn angle<T: Into<Scalar> + Copy>(
    prefix: &str,
    name: &str,
    radians: Option<T>,
    degrees: Option<T>,
) -> CliResult<Option<Scalar>> {
    match (radians, degrees) {
        (Some(_), Some(_)) => Err(CliError::field(
            join(prefix, name),
            format!("give `{name}` (radians) or `{name}_deg` (degrees), not both"),
        )),
        (Some(r), None) => Ok(Some(r.into())),
        (None, Some(d)) => Ok(Some(d.into().scaled(core::f64::consts::PI / 180.0))),
        (None, None) => Ok(None),
    }
}

/// A yaw given in radians (`yaw`) or degrees (`yaw_deg`), not both, within `±MAX_YAW`
/// (2^20 rad: the core's bound, beyond which a step's yaw range loses its width to
/// rounding); `None` if neither is given. Errors name the field as written, and its value.
pub fn yaw<T: Into<Scalar> + Copy>(prefix: &str, radians: Option<T>, degrees: Option<T>) -> CliResult<Option<Scalar>> {
    let Some(s) = angle(prefix, "yaw", radians, degrees)? else { return Ok(None) };
    let i = s.interval();
    if i.lo.abs().max(i.hi.abs()) <= MAX_YAW {
        return Ok(Some(s));
    }
    let (name, given) = match (radians, degrees) {
        (Some(r), _) => ("yaw", r.into()),
        (None, Some(d)) => ("yaw_deg", d.into()),
        (None, None) => ("yaw", s),
    };
    let given = match given {
        Scalar::Exact(x) => number(x),
        Scalar::Range(lo, hi) => format!("[{}, {}]", number(lo), number(hi)),
    };
    Err(CliError::field(
        join(prefix, name),
        format!(
            "must be within ±2^20 rad (±{} deg, the core's MAX_YAW: farther out a step's yaw range rounds \
             toward a point), got {given}",
            number(MAX_YAW.to_degrees().floor())
        ),
    ))
}

/// `prefix.name` (or `name` when the prefix is empty).
pub fn join(prefix: &str, name: &str) -> String {
    if prefix.is_empty() {
        name.to_string()
    } else {
        format!("{prefix}.{name}")
    }
}

impl From<f64> for Scalar {
    fn from(x: f64) -> Self {
        Scalar::Exact(x)
    }
}

/// A core validation error, placed at `path` of the input.
pub fn core_error(path: &str, e: intervade::Error) -> CliError {
    CliError::field(path, format!("{} ({})", e.reason, e.field))
}
