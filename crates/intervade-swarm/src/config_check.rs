//! Validation of the settings, naming the field.

use crate::config::SwarmConfig;
use crate::error::SwarmError;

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

impl SwarmConfig {
    /// Checks every field (and, for the interval methods, the core's configuration).
    pub fn validate(&self) -> Result<(), SwarmError> {
        positive("config.dt", self.dt)?;
        positive("config.horizon", self.horizon)?;
        if self.horizon < self.dt {
            return Err(SwarmError::new("config.horizon", "must be at least config.dt"));
        }
        non_negative("config.margin", self.margin)?;
        positive("config.potential.range", self.potential.range)?;
        non_negative("config.potential.gain", self.potential.gain)?;
        if self.max_rounds == 0 {
            return Err(SwarmError::new("config.max_rounds", "must be at least 1"));
        }
        non_negative("config.sensing_range", self.sensing_range)?;
        non_negative("config.interval.buffer", self.interval.buffer)?;
        non_negative("config.interval.anticipation", self.interval.anticipation)?;
        positive("config.orca.time_horizon", self.orca.time_horizon)?;
        non_negative("config.orca.perturbation", self.orca.perturbation)?;
        if self.orca.max_neighbours == 0 {
            return Err(SwarmError::new("config.orca.max_neighbours", "must be at least 1"));
        }
        if self.max_neighbours == 0 {
            return Err(SwarmError::new("config.max_neighbours", "must be at least 1"));
        }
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
