//! Validation of the settings, naming the field, and the protocol's bounds on what reaches
//! ORCA.
//!
//! ORCA (`dodgy_3d`) computes in `f32`, with squares and products of lengths, speeds and
//! their ratios to the time step and time horizon: a value beyond `f32` (or one whose square
//! is) makes NaN there, and a NaN panics inside the crate. So every length, speed and time
//! that reaches it is bounded, for every client (the simulator, Python, C): lengths to
//! [`MAX_LENGTH`], speeds to [`MAX_SPEED`], times to [`MIN_TIME`]..=[`MAX_TIME`]; a run with
//! everything at its bound at once stays finite in `f32` (the tests run one). The bounds are
//! far beyond any robot's (1000 km, 10 km/s, a microsecond to 11 days).

use crate::config::SwarmConfig;
use crate::error::SwarmError;
use intervade::Limits;

/// Largest length (m) the protocol accepts: radii, margin, buffer, sensing range, position
/// uncertainty, path tolerance.
pub const MAX_LENGTH: f64 = 1e6;
/// Largest speed (m/s) the protocol accepts: `speed_max`, measured speeds, velocities,
/// preferred velocities, ORCA's perturbation.
pub const MAX_SPEED: f64 = 1e4;
/// Shortest step and ORCA time horizon (s).
pub const MIN_TIME: f64 = 1e-6;
/// Longest step, horizon and ORCA time horizon (s).
pub const MAX_TIME: f64 = 1e6;
/// What is measured may exceed what is declared by sensing errors: measured speeds and
/// velocity boxes are bounded by `MEASURED·MAX_SPEED`, position boxes by `MEASURED·MAX_LENGTH`
/// in width (room for a sensing error up to the bound itself on each axis).
pub const MEASURED: f64 = 4.0;

/// `x` for an error message: plain, or in scientific notation when very large or small.
pub(crate) fn show(x: f64) -> String {
    if x != 0.0 && !(1e-4..1e7).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}
/// Most steps of `dt` a horizon may span: the core's bound on the reach of a mover (beyond
/// it every decision fails, "spans more than 2^20 steps of the secondary's dt").
pub const MAX_HORIZON_STEPS: f64 = 1_048_576.0;

/// `Ok(())` for a declared execution error: every bound finite and `>= 0` (errors name
/// `execution.<bound>`; a caller puts them under its own field).
pub(crate) fn execution(e: &intervade::ExecutionError) -> Result<(), SwarmError> {
    e.validate_as([
        "execution.delay",
        "execution.speed",
        "execution.heading",
        "execution.position",
        "execution.position_rate",
    ])
    .map_err(|e| SwarmError::core("", e))
}

/// `Ok(x)` if `x` is finite, else an error naming `field`.
pub fn finite(field: &str, x: f64) -> Result<f64, SwarmError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(SwarmError::new(field, "must be finite (not NaN or infinite)"))
    }
}

/// `Ok(())` if `x` is finite and `>= 0`.
pub fn non_negative(field: &str, x: f64) -> Result<(), SwarmError> {
    if finite(field, x)? < 0.0 {
        return Err(SwarmError::new(field, "must be non-negative"));
    }
    Ok(())
}

/// `Ok(())` if `x` is finite and `> 0`.
pub fn positive(field: &str, x: f64) -> Result<(), SwarmError> {
    if finite(field, x)? <= 0.0 {
        return Err(SwarmError::new(field, "must be positive"));
    }
    Ok(())
}

/// `Ok(())` if `x` is finite, `>= 0` and at most `bound` (`unit` names its unit in errors).
fn at_most(field: &str, x: f64, bound: f64, unit: &str) -> Result<(), SwarmError> {
    non_negative(field, x)?;
    if x > bound {
        return Err(SwarmError::new(
            field,
            format!("must be at most {bound} {unit} (ORCA computes in f32), got {}", show(x)),
        ));
    }
    Ok(())
}

/// `Ok(())` for a length (m): finite, `>= 0`, at most [`MAX_LENGTH`].
pub fn length(field: &str, x: f64) -> Result<(), SwarmError> {
    at_most(field, x, MAX_LENGTH, "m")
}

/// `Ok(())` for a speed (m/s): finite, `>= 0`, at most [`MAX_SPEED`].
pub fn speed(field: &str, x: f64) -> Result<(), SwarmError> {
    at_most(field, x, MAX_SPEED, "m/s")
}

/// `Ok(())` for a time (s): finite, within [`MIN_TIME`]..=[`MAX_TIME`].
pub fn time(field: &str, x: f64) -> Result<(), SwarmError> {
    positive(field, x)?;
    let bound = if x < MIN_TIME {
        format!("at least {MIN_TIME}")
    } else if x > MAX_TIME {
        format!("at most {MAX_TIME}")
    } else {
        return Ok(());
    };
    Err(SwarmError::new(field, format!("must be {bound} s (ORCA computes in f32), got {}", show(x))))
}

/// `Ok(())` if every component of `v` (m/s) is within ±[`MAX_SPEED`].
pub fn velocity(field: &str, v: intervade::Vec3) -> Result<(), SwarmError> {
    velocity_within(field, v, MAX_SPEED)
}

/// `Ok(())` if every component of `v` (m/s) is within ±`bound`.
pub(crate) fn velocity_within(field: &str, v: intervade::Vec3, bound: f64) -> Result<(), SwarmError> {
    for (axis, x) in [("x", v.x), ("y", v.y), ("z", v.z)] {
        finite(field, x)?;
        if x.abs() > bound {
            return Err(SwarmError::new(
                field,
                format!("must be within ±{bound} m/s per axis (ORCA computes in f32), got {} in {axis}", show(x)),
            ));
        }
    }
    Ok(())
}

/// The protocol's bounds on a body: its radius (`{prefix}.radius`) and, if any, its limits'
/// `speed_max` (`{prefix}.limits.speed_max`), which ORCA takes as its speed bound. The
/// limits are otherwise the core's to check.
pub(crate) fn body(prefix: &str, radius: f64, limits: Option<&Limits>) -> Result<(), SwarmError> {
    let check = || {
        length("radius", radius)?;
        if let Some(l) = limits {
            l.validate().map_err(|e| SwarmError::core("", e))?;
            speed("limits.speed_max", l.speed_max)?;
        }
        Ok(())
    };
    check().map_err(|e: SwarmError| e.under(prefix))
}

impl SwarmConfig {
    /// Checks every field (and, for the interval methods, the core's configuration).
    pub fn validate(&self) -> Result<(), SwarmError> {
        time("config.dt", self.dt)?;
        time("config.horizon", self.horizon)?;
        if self.horizon < self.dt {
            return Err(SwarmError::new("config.horizon", "must be at least config.dt"));
        }
        if (self.horizon / self.dt).floor() >= MAX_HORIZON_STEPS {
            return Err(SwarmError::new(
                "config.horizon",
                format!(
                    "must span fewer than {MAX_HORIZON_STEPS} steps of config.dt (the core's reach of a mover), got {}",
                    show((self.horizon / self.dt).floor())
                ),
            ));
        }
        length("config.margin", self.margin)?;
        positive("config.potential.range", self.potential.range)?;
        length("config.potential.range", self.potential.range)?;
        non_negative("config.potential.gain", self.potential.gain)?;
        if self.max_rounds == 0 {
            return Err(SwarmError::new("config.max_rounds", "must be at least 1"));
        }
        length("config.sensing_range", self.sensing_range)?;
        length("config.interval.buffer", self.interval.buffer)?;
        non_negative("config.interval.anticipation", self.interval.anticipation)?;
        time("config.orca.time_horizon", self.orca.time_horizon)?;
        speed("config.orca.perturbation", self.orca.perturbation)?;
        if self.orca.max_neighbours == 0 {
            return Err(SwarmError::new("config.orca.max_neighbours", "must be at least 1"));
        }
        if self.max_neighbours == 0 {
            return Err(SwarmError::new("config.max_neighbours", "must be at least 1"));
        }
        // Every method: the execution error is declared in every message.
        self.interval.execution.validate().map_err(|e| {
            SwarmError::new(e.field.replace("config.execution.", "config.interval.execution."), e.reason)
        })?;
        if self.method.is_interval() {
            self.core().validate().map_err(|e| {
                let field = e
                    .field
                    .replace("config.method.", "config.interval.")
                    .replace("config.time.max_slices", "config.interval.time_slices")
                    .replace("config.grid", "config.interval.grid");
                SwarmError::new(field, e.reason)
            })?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{holonomic, Measured, MethodKind, MoverMotion, Swarm, Target};
    use intervade::{AgentState, Vec3};

    #[test]
    fn values_beyond_the_bounds_name_the_field_the_bound_and_the_value() {
        let e = length("config.interval.buffer", 1e39).unwrap_err();
        assert_eq!(e.field, "config.interval.buffer");
        assert!(e.reason.contains("at most 1000000 m") && e.reason.contains("1e39"), "{e}");
        assert!(speed("s", 2e4).unwrap_err().reason.contains("at most 10000 m/s"));
        assert!(time("t", 1e-7).unwrap_err().reason.contains("at least 0.000001 s"));
        assert!(time("t", 2e6).unwrap_err().reason.contains("at most 1000000 s"));
        assert!(velocity("v", Vec3::new(0.0, -2e4, 0.0)).unwrap_err().reason.contains("in y"));
        assert!(length("l", f64::NAN).unwrap_err().reason.contains("finite"));
        assert!(length("l", MAX_LENGTH).is_ok() && speed("s", MAX_SPEED).is_ok() && time("t", MIN_TIME).is_ok());
        let mut c = SwarmConfig { horizon: 2.0, dt: 2.0 / MAX_HORIZON_STEPS, ..SwarmConfig::default() };
        assert_eq!(c.validate().unwrap_err().field, "config.horizon");
        c.dt = 2.0 / (MAX_HORIZON_STEPS - 1.0);
        assert!(c.validate().is_ok());
    }

    /// Every combination of extremes the bounds allow, through the façade (ORCA alone and as
    /// the interval methods' proposal): errors are fine, a panic inside `dodgy_3d` is not.
    #[test]
    fn extremes_within_the_bounds_never_panic_in_orca() {
        let exact = |time: f64, x: f64, speed: f64, yaw: f64| {
            Measured::exact(time, &AgentState::new(Vec3::new(x, 0.0, 0.0), speed, yaw, 0.0).unwrap())
        };
        let mut runs = 0;
        for method in [MethodKind::Orca, MethodKind::Bisect] {
            for dt in [MIN_TIME, 0.125, MAX_TIME] {
                for time_horizon in [MIN_TIME, MAX_TIME] {
                    for (radius, buffer) in [(0.0, 0.0), (MAX_LENGTH, MAX_LENGTH), (0.0, MAX_LENGTH)] {
                        for speed_max in [0.0, 1.0, MAX_SPEED] {
                            for gap in [0.0, 1e-3, 2.0 * radius + buffer, MAX_LENGTH] {
                                let mut c = SwarmConfig { method, dt, horizon: dt, ..SwarmConfig::default() };
                                c.interval.buffer = buffer;
                                c.orca.time_horizon = time_horizon;
                                c.orca.perturbation = MAX_SPEED;
                                c.sensing_range = MAX_LENGTH;
                                c.margin = MAX_LENGTH;
                                let mut s = Swarm::new(c).unwrap();
                                let l = holonomic(speed_max, dt);
                                let far = Target::Goal(Vec3::new(1e300, 0.0, 0.0));
                                let back = Target::Velocity(Vec3::new(-MAX_SPEED, 0.0, 0.0));
                                s.add_agent(radius, l, exact(0.0, 0.0, speed_max, 0.0), far).unwrap();
                                s.add_agent(radius, l, exact(0.0, gap, speed_max, 3.0), back).unwrap();
                                let mover = MoverMotion::Random { state: exact(0.0, -gap, speed_max, 0.0), limits: l };
                                s.add_mover(radius, mover).unwrap();
                                s.add_obstacle(intervade::secondary::Obstacle::Point(Vec3::new(0.0, gap, 0.0)), radius)
                                    .unwrap();
                                for now in [0.0, dt, MAX_TIME] {
                                    let _ = s.decide(now);
                                    runs += 1;
                                }
                            }
                        }
                    }
                }
            }
        }
        assert!(runs > 0);
    }
}
