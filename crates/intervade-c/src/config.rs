//! Settings of a decision (the core's `Config`) as a flat C struct.

use crate::error::{intervade_error, Failure};
use crate::status::intervade_status;
use intervade_core::inclusion::TimeBisection;
use intervade_core::{Config, Continuation, Fallback, Method, Strategy};

/// How the collision sets are computed (docs/design.md §5).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_method {
    /// Algorithm 1 of the seed report as written (not sound); uses `steps`.
    INTERVADE_METHOD_SEED = 0,
    /// Sound per-dimension bisection (default); uses `steps`.
    INTERVADE_METHOD_BISECT = 1,
    /// SIVIA paving of the admissible box; uses `paving_eps`, `paving_max_boxes`, and the
    /// workspace's box capacity.
    INTERVADE_METHOD_PAVING = 2,
}

/// Which proved-free command to pick.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_strategy {
    /// Closest velocity to the preferred one (default).
    INTERVADE_STRATEGY_GOAL_DIRECTED = 0,
    /// Greatest speed, then closest to the preferred velocity.
    INTERVADE_STRATEGY_FASTEST = 1,
    /// Closest velocity to the current one.
    INTERVADE_STRATEGY_LEAST_CHANGE = 2,
    /// Greatest proved clearance from every secondary.
    INTERVADE_STRATEGY_MOST_CLEARANCE = 3,
}

/// What to do when no command is proved free (always reported in the decision).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_fallback {
    /// The candidate with the greatest clearance lower bound (default).
    INTERVADE_FALLBACK_MAX_CLEARANCE = 0,
    /// Least admissible speed on the current heading.
    INTERVADE_FALLBACK_BRAKE = 1,
}

/// What the primary does after the step, over the rest of the horizon `[dt, horizon]`.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_continuation {
    /// Holds the command over the whole horizon (the report's reading; default).
    INTERVADE_CONTINUATION_HOLD = 0,
    /// Brakes after the step: heading held, speed down by `accel_max·dt` a step to
    /// `speed_min`. A proof then keeps braking open for the next step; with cooperative
    /// neighbours that brake too (`intervade_cooperative.brakes_after`), a horizon of
    /// `2·dt + (speed_max − speed_min)/accel_max` makes braking always provable.
    INTERVADE_CONTINUATION_BRAKE = 1,
}

/// Settings of a decision. Start from `intervade_config_default`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct intervade_config {
    /// Step (s): how long a command is held.
    pub dt: f64,
    /// Look-ahead (s), `>= dt`, over which a command must be proved free.
    pub horizon: f64,
    /// Extra distance (m) added to the sum of radii.
    pub margin: f64,
    /// An `intervade_method` value.
    pub method: u32,
    /// Seed and bisect: bisections per dimension (`N_r`, `N_theta`, `N_gamma`), each <= 64.
    pub steps: [usize; 3],
    /// Paving: smallest box width, relative to the admissible box's.
    pub paving_eps: f64,
    /// Paving: most boxes tested.
    pub paving_max_boxes: usize,
    /// An `intervade_strategy` value.
    pub strategy: u32,
    /// An `intervade_fallback` value.
    pub fallback: u32,
    /// Time slices evaluated at most per inclusion test, 1..=32.
    pub max_slices: usize,
    /// Seed and bisect: candidates per dimension of the grid over the admissible box, 1..=16.
    pub grid: usize,
    /// An `intervade_continuation` value: what the primary does over `[dt, horizon]`.
    pub continuation: u32,
    /// Bisect: test a candidate that lies inside collision boxes on its own against those
    /// secondaries (the boxes are hulls, so it may still be free; default true). Costs at most
    /// one test per candidate and secondary; false: the free set is the admissible box minus
    /// the boxes, and the work bound is that of `docs/embedded.md` without the refinement term.
    pub refine: bool,
}

impl intervade_config {
    /// The core's config (validated by the core's `decide`).
    pub(crate) fn to_core(self) -> Result<Config, Failure> {
        let method = match self.method {
            0 => Method::Seed { steps: self.steps },
            1 => Method::Bisect { steps: self.steps },
            2 => Method::Paving { eps: self.paving_eps, max_boxes: self.paving_max_boxes },
            _ => return Err(Failure::invalid("config.method", "is not an intervade_method value")),
        };
        let strategy = match self.strategy {
            0 => Strategy::GoalDirected,
            1 => Strategy::Fastest,
            2 => Strategy::LeastChange,
            3 => Strategy::MostClearance,
            _ => return Err(Failure::invalid("config.strategy", "is not an intervade_strategy value")),
        };
        let fallback = match self.fallback {
            0 => Fallback::MaxClearance,
            1 => Fallback::Brake,
            _ => return Err(Failure::invalid("config.fallback", "is not an intervade_fallback value")),
        };
        let continuation = match self.continuation {
            0 => Continuation::Hold,
            1 => Continuation::Brake,
            _ => return Err(Failure::invalid("config.continuation", "is not an intervade_continuation value")),
        };
        let config = Config {
            dt: self.dt,
            horizon: self.horizon,
            continuation,
            margin: self.margin,
            method,
            strategy,
            fallback,
            time: TimeBisection { max_slices: self.max_slices },
            grid: self.grid,
            refine: self.refine,
        };
        // The core's field names already start with `config.`.
        config.validate().map_err(|e| Failure::core("", e))?;
        Ok(config)
    }

    /// The C form of a core config.
    pub(crate) fn from_core(c: &Config) -> Self {
        let (method, steps, paving_eps, paving_max_boxes) = match c.method {
            // The fields of the other methods hold the core's defaults.
            Method::Seed { steps } => {
                (intervade_method::INTERVADE_METHOD_SEED, steps, Method::DEFAULT_EPS, Method::DEFAULT_MAX_BOXES)
            }
            Method::Bisect { steps } => {
                (intervade_method::INTERVADE_METHOD_BISECT, steps, Method::DEFAULT_EPS, Method::DEFAULT_MAX_BOXES)
            }
            Method::Paving { eps, max_boxes } => {
                (intervade_method::INTERVADE_METHOD_PAVING, Method::DEFAULT_STEPS, eps, max_boxes)
            }
        };
        let strategy = match c.strategy {
            Strategy::GoalDirected => intervade_strategy::INTERVADE_STRATEGY_GOAL_DIRECTED,
            Strategy::Fastest => intervade_strategy::INTERVADE_STRATEGY_FASTEST,
            Strategy::LeastChange => intervade_strategy::INTERVADE_STRATEGY_LEAST_CHANGE,
            Strategy::MostClearance => intervade_strategy::INTERVADE_STRATEGY_MOST_CLEARANCE,
        };
        Self {
            dt: c.dt,
            horizon: c.horizon,
            margin: c.margin,
            method: method as u32,
            steps,
            paving_eps,
            paving_max_boxes,
            strategy: strategy as u32,
            fallback: fallback_code(c.fallback) as u32,
            max_slices: c.time.max_slices,
            grid: c.grid,
            continuation: continuation_code(c.continuation) as u32,
            refine: c.refine,
        }
    }
}

/// The C value of a fallback.
pub(crate) fn fallback_code(f: Fallback) -> intervade_fallback {
    match f {
        Fallback::MaxClearance => intervade_fallback::INTERVADE_FALLBACK_MAX_CLEARANCE,
        Fallback::Brake => intervade_fallback::INTERVADE_FALLBACK_BRAKE,
    }
}

/// The C value of a continuation.
pub(crate) fn continuation_code(c: Continuation) -> intervade_continuation {
    match c {
        Continuation::Hold => intervade_continuation::INTERVADE_CONTINUATION_HOLD,
        Continuation::Brake => intervade_continuation::INTERVADE_CONTINUATION_BRAKE,
    }
}

/// Writes the core's default settings (`Config::default()`, `Method::DEFAULT_*`) into `*out`:
/// dt = horizon = 0.125 s, continuation hold, margin 0, bisect with 8 steps per dimension,
/// goal-directed, max-clearance fallback, 16 time slices, grid 5, refine true (paving fields:
/// eps 0.05, 256 boxes, used only if `method` is changed to paving).
#[no_mangle]
pub extern "C" fn intervade_config_default(
    out: *mut intervade_config,
    error: *mut intervade_error,
) -> intervade_status {
    crate::guard::guard(error, || crate::ptr::write(out, "out", intervade_config::from_core(&Config::default())))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn continuation_and_refine_map_both_ways() {
        let c = intervade_config::from_core(&Config::default());
        assert_eq!(c.continuation, intervade_continuation::INTERVADE_CONTINUATION_HOLD as u32);
        assert!(c.refine);
        for continuation in [Continuation::Hold, Continuation::Brake] {
            for refine in [false, true] {
                let core = Config { continuation, refine, horizon: 0.5, ..Config::default() };
                assert_eq!(intervade_config::from_core(&core).to_core(), Ok(core));
            }
        }
        let brake = intervade_config { continuation: 1, ..c };
        assert_eq!(brake.to_core().map(|k| k.continuation), Ok(Continuation::Brake));
    }

    #[test]
    fn an_unknown_continuation_names_the_field() {
        let c = intervade_config { continuation: 2, ..intervade_config::from_core(&Config::default()) };
        let e = c.to_core().unwrap_err();
        assert_eq!((e.status, e.field), (intervade_status::INTERVADE_STATUS_INVALID_ARGUMENT, "config.continuation"));
    }
}
