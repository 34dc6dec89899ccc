//! What `Continuation::Stop` asks of the agent and the horizon (`docs/guarantee.md`, "Passive
//! safety"): that it can come to rest, and that the horizon holds its longest stop.

use super::{Config, Continuation};
use crate::error::Error;
use crate::interval::up;
use crate::model::{ExecutionError, Limits};
use crate::real::Real;

/// The longest stop of an agent with `limits` and execution error `e` deciding every `dt`:
/// `delay + dt + (speed_max + e.speed)/accel_max`, rounded up. A command holds its speed for
/// `dt`, then braking at `accel_max` reaches rest by `s/accel_max` later
/// (`BrakingPath::rest_time`, `speed_min = 0`) for every executed speed `s` of `U`, which is
/// at most the limit plus the speed error; the body is `delay` late. Infinite if `accel_max`
/// is 0.
pub fn stop_horizon(limits: &Limits, dt: Real, e: &ExecutionError) -> Real {
    if limits.accel_max <= 0.0 {
        return Real::INFINITY;
    }
    let fastest = up(limits.speed_max + e.speed);
    up(up(e.delay + dt) + up(fastest / limits.accel_max))
}

impl Config {
    /// Under `Continuation::Stop`, that an agent with `limits` can stop and that the horizon
    /// holds its longest stop ([`stop_horizon`]); nothing otherwise. `decide` checks it.
    pub fn check_stop(&self, limits: &Limits) -> Result<(), Error> {
        check_stop(limits, self)
    }
}

/// [`Config::check_stop`].
pub(crate) fn check_stop(l: &Limits, config: &Config) -> Result<(), Error> {
    if config.continuation != Continuation::Stop {
        return Ok(());
    }
    if l.speed_min != 0.0 {
        return Err(Error::new(
            "agent.limits.speed_min",
            "must be 0 under continuation stop: the agent must be able to come to rest",
        ));
    }
    if l.accel_max <= 0.0 {
        return Err(Error::new(
            "agent.limits.accel_max",
            "must be positive under continuation stop: it brakes to rest",
        ));
    }
    if config.horizon < stop_horizon(l, config.dt, &config.execution) {
        return Err(Error::new(
            "config.horizon",
            "must hold the longest stop under continuation stop: at least stop_horizon(limits, dt, execution) \
             = execution.delay + dt + (speed_max + execution.speed)/accel_max",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limits(speed_min: Real) -> Limits {
        Limits::new(speed_min, 2.0, 2.0, 2.0, 1.0, 0.5).unwrap()
    }

    fn stop(horizon: Real) -> Config {
        let fallback = super::super::Fallback::Brake;
        Config { continuation: Continuation::Stop, horizon, fallback, ..Config::default() }
    }

    #[test]
    fn the_horizon_must_hold_the_longest_stop() {
        // dt 0.125 + 2 m/s / 2 m/s² = 1.125 s.
        let needed = stop_horizon(&limits(0.0), 0.125, &ExecutionError::ZERO);
        // Rounded up a few times: within a few ulps above (in both precisions).
        assert!(needed >= 1.125 && needed - 1.125 < 8.0 * Real::EPSILON);
        assert_eq!(stop(needed).check_stop(&limits(0.0)), Ok(()));
        assert_eq!(stop(1.0).check_stop(&limits(0.0)).unwrap_err().field, "config.horizon");
    }

    #[test]
    fn an_agent_that_cannot_rest_is_refused() {
        assert_eq!(stop(2.0).check_stop(&limits(0.5)).unwrap_err().field, "agent.limits.speed_min");
    }

    #[test]
    fn delay_and_speed_error_lengthen_the_stop() {
        let e = ExecutionError { delay: 0.1, speed: 0.2, ..ExecutionError::ZERO };
        let needed = stop_horizon(&limits(0.0), 0.125, &e);
        assert!(needed >= 0.1 + 0.125 + 2.2 / 2.0);
    }
}
