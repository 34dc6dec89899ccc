//! Range checks of input values, each naming the field path it rejects.

use crate::cli_error::{CliError, CliResult};
use crate::input::Scalar;
use core::f64::consts::FRAC_PI_2;

/// `x >= 0`.
pub fn non_negative(path: &str, x: f64) -> CliResult<f64> {
    if x < 0.0 {
        return Err(CliError::field(path, format!("must be non-negative, got {x}")));
    }
    Ok(x)
}

/// `x > 0`.
pub fn positive(path: &str, x: f64) -> CliResult<f64> {
    if x <= 0.0 {
        return Err(CliError::field(path, format!("must be positive, got {x}")));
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
