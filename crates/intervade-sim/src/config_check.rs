//! Validation of a run's settings, naming the field.

use crate::config::SimConfig;
use crate::error::SimError;

fn finite(field: &str, x: f64) -> Result<f64, SimError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(SimError::new(field, "must be finite (not NaN or infinite)"))
    }
}

fn non_negative(field: &str, x: f64) -> Result<(), SimError> {
    if finite(field, x)? < 0.0 {
        return Err(SimError::new(field, "must be non-negative"));
    }
    Ok(())
}

fn positive(field: &str, x: f64) -> Result<(), SimError> {
    if finite(field, x)? <= 0.0 {
        return Err(SimError::new(field, "must be positive"));
    }
    Ok(())
}

impl SimConfig {
    /// Checks every field (and, for the interval methods, the core's configuration).
    pub fn validate(&self) -> Result<(), SimError> {
        positive("config.dt", self.dt)?;
        positive("config.horizon", self.horizon)?;
        if self.horizon < self.dt {
            return Err(SimError::new("config.horizon", "must be at least config.dt"));
        }
        non_negative("config.margin", self.margin)?;
        non_negative("config.noise.position", self.noise.position)?;
        non_negative("config.noise.velocity", self.noise.velocity)?;
        non_negative("config.goal_tolerance", self.goal_tolerance)?;
        positive("config.potential.range", self.potential.range)?;
        non_negative("config.potential.gain", self.potential.gain)?;
        if self.max_rounds == 0 {
            return Err(SimError::new("config.max_rounds", "must be at least 1"));
        }
        non_negative("config.sensing_range", self.sensing_range)?;
        positive("config.orca.time_horizon", self.orca.time_horizon)?;
        non_negative("config.orca.perturbation", self.orca.perturbation)?;
        if self.orca.max_neighbours == 0 {
            return Err(SimError::new("config.orca.max_neighbours", "must be at least 1"));
        }
        if self.max_neighbours == 0 {
            return Err(SimError::new("config.max_neighbours", "must be at least 1"));
        }
        if self.method.is_interval() {
            let core = crate::methods::core_config(self);
            core.validate().map_err(|e| {
                let field = e
                    .field
                    .replace("config.method.", "config.interval.")
                    .replace("config.time.max_slices", "config.interval.time_slices")
                    .replace("config.grid", "config.interval.grid");
                SimError::new(field, e.reason)
            })?;
        }
        Ok(())
    }
}
