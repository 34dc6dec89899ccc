//! Settings as written to the core's [`Config`]; unset method parameters take the core's
//! defaults (`Method::DEFAULT_STEPS`, `DEFAULT_EPS`, `DEFAULT_MAX_BOXES`).

use super::checks::{core_error, non_negative, positive};
use super::schema::{ConfigInput, MethodKind};
use crate::cli_error::{CliError, CliResult};
use intervade::decide::{MAX_BOXES, MAX_STEPS_PER_DIM};
use intervade::inclusion::{TimeBisection, MAX_SLICES};
use intervade::{Config, Method};

/// Builds and checks the settings at `config`.
pub fn build_config(c: &ConfigInput) -> CliResult<Config> {
    let dt = positive("config.dt", c.dt)?;
    let horizon = positive("config.horizon", c.horizon.unwrap_or(dt))?;
    if horizon < dt {
        return Err(CliError::field("config.horizon", format!("must be at least config.dt ({dt} s), got {horizon}")));
    }
    let m = &c.method;
    let only = |field: &str, set: bool| -> CliResult<()> {
        if set {
            let kind = serde_json::to_value(m.kind).map(|v| v.to_string()).unwrap_or_default();
            return Err(CliError::field(format!("config.method.{field}"), format!("does not apply to kind {kind}")));
        }
        Ok(())
    };
    let method = match m.kind {
        MethodKind::Seed | MethodKind::Bisect => {
            only("eps", m.eps.is_some())?;
            only("max_boxes", m.max_boxes.is_some())?;
            let steps = m.steps.unwrap_or(Method::DEFAULT_STEPS);
            if steps.iter().any(|&n| n > MAX_STEPS_PER_DIM) {
                return Err(CliError::field(
                    "config.method.steps",
                    format!("must be at most {MAX_STEPS_PER_DIM} per dimension, got {steps:?}"),
                ));
            }
            if m.kind == MethodKind::Seed {
                Method::Seed { steps }
            } else {
                Method::Bisect { steps }
            }
        }
        MethodKind::Paving => {
            only("steps", m.steps.is_some())?;
            let eps = positive("config.method.eps", m.eps.unwrap_or(Method::DEFAULT_EPS))?;
            let max_boxes = m.max_boxes.unwrap_or(Method::DEFAULT_MAX_BOXES);
            if max_boxes == 0 || max_boxes > MAX_BOXES {
                return Err(CliError::field(
                    "config.method.max_boxes",
                    format!("must be within 1..={MAX_BOXES} (2^20, the core's MAX_BOXES), got {max_boxes}"),
                ));
            }
            Method::Paving { eps, max_boxes }
        }
    };
    if c.time_slices == 0 || c.time_slices > MAX_SLICES {
        return Err(CliError::field(
            "config.time_slices",
            format!("must be within 1..={MAX_SLICES}, got {}", c.time_slices),
        ));
    }
    if c.grid == 0 || c.grid > 16 {
        return Err(CliError::field("config.grid", format!("must be within 1..=16, got {}", c.grid)));
    }
    let config = Config {
        dt,
        horizon,
        continuation: c.continuation,
        margin: non_negative("config.margin", c.margin)?,
        method,
        strategy: c.strategy,
        fallback: c.fallback,
        time: TimeBisection { max_slices: c.time_slices },
        grid: c.grid,
        refine: c.refine,
        execution: c.execution,
    };
    config.validate().map_err(|e| core_error("config", e))?;
    Ok(config)
}
