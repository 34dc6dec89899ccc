//! Settings of a decision (the core's `Config`) as a flat C struct.

use crate::error::{intervade_error, Failure};
use crate::limits::INTERVADE_MAX_BOXES;
use crate::model::intervade_execution_error;
use crate::status::intervade_status;
use intervade_core::decide::MAX_STEPS_PER_DIM;
use intervade_core::inclusion::{TimeBisection, MAX_SLICES};
use intervade_core::{Config, Continuation, Fallback, Method, Strategy};

/// Most grid candidates per dimension (`intervade_config.grid`), as the core checks.
const MAX_GRID: usize = 16;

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
    /// Passive safety: brakes after the step down to rest (`speed_min` must be 0), each test
    /// against a random mover ending once every command of its box is at rest (braking
    /// neighbours, known movers and obstacles over the whole horizon).
    /// Needs `fallback = INTERVADE_FALLBACK_BRAKE` and a horizon of at least
    /// `execution.delay + dt + (speed_max + execution.speed)/accel_max`.
    INTERVADE_CONTINUATION_STOP = 2,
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
    /// 1 (default) or 0, nothing else. Bisect: test a candidate that lies inside collision
    /// boxes on its own against those secondaries (the boxes are hulls, so it may still be
    /// free); 0: the free set is the admissible box minus the boxes. Paving: test the
    /// preferred, current and braking commands on their own when no free box holds them.
    /// Costs at most one test per candidate and secondary; with 0 the work bound is that of
    /// `docs/embedded.md` without the refinement term. (An integer, not a `bool`: any other
    /// value is `INTERVADE_STATUS_INVALID_ARGUMENT` on `config.refine`.)
    pub refine: u32,
    /// The primary's declared execution error (all 0 by default: exact execution).
    pub execution: intervade_execution_error,
}

/// The C name of a field the core names after its own `Config` (`config.method.eps` is
/// `config.paving_eps` here).
fn c_field(core: &'static str) -> &'static str {
    match core {
        "config.method.steps" => "config.steps",
        "config.method.eps" => "config.paving_eps",
        "config.method.max_boxes" => "config.paving_max_boxes",
        "config.time.max_slices" => "config.max_slices",
        other => other,
    }
}

impl intervade_config {
    /// The core's config, every field checked (errors name the C field: `config.refine`,
    /// `config.steps[1]`, `config.paving_max_boxes`, ...; counts with their bound and value).
    pub(crate) fn to_core(self) -> Result<Config, Failure> {
        let refine = match self.refine {
            0 => false,
            1 => true,
            _ => {
                return Err(Failure::invalid("config.refine", "must be 0 or 1, not {value}")
                    .with_numbers(1, self.refine as usize))
            }
        };
        if matches!(self.method, 0 | 1) {
            for (d, &n) in self.steps.iter().enumerate() {
                if n > MAX_STEPS_PER_DIM {
                    return Err(Failure {
                        prefix: "config.steps",
                        index: Some(d),
                        ..Failure::invalid("", "must be at most {bound} per dimension, not {value}")
                            .with_numbers(MAX_STEPS_PER_DIM, n)
                    });
                }
            }
        }
        if self.method == 2 {
            if self.paving_max_boxes == 0 {
                return Err(Failure::invalid("config.paving_max_boxes", "must be at least 1"));
            }
            Failure::at_most(
                "config.paving_max_boxes",
                self.paving_max_boxes,
                INTERVADE_MAX_BOXES,
                "must be at most {bound} (INTERVADE_MAX_BOXES), not {value}",
            )?;
        }
        if !(1..=MAX_SLICES).contains(&self.max_slices) {
            return Err(Failure::invalid("config.max_slices", "must be within 1..={bound}, not {value}")
                .with_numbers(MAX_SLICES, self.max_slices));
        }
        if !(1..=MAX_GRID).contains(&self.grid) {
            return Err(Failure::invalid("config.grid", "must be within 1..={bound}, not {value}")
                .with_numbers(MAX_GRID, self.grid));
        }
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
            2 => Continuation::Stop,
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
            refine,
            execution: self.execution.into(),
        };
        // The core's field names already start with `config.`; renamed to the C fields.
        config.validate().map_err(|e| Failure { field: c_field(e.field), ..Failure::core("", e) })?;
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
            refine: u32::from(c.refine),
            execution: c.execution.into(),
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
        Continuation::Stop => intervade_continuation::INTERVADE_CONTINUATION_STOP,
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
        assert_eq!(c.refine, 1);
        for continuation in [Continuation::Hold, Continuation::Brake, Continuation::Stop] {
            for refine in [false, true] {
                let fallback =
                    if continuation == Continuation::Stop { Fallback::Brake } else { Fallback::MaxClearance };
                let core = Config { continuation, refine, fallback, horizon: 0.5, ..Config::default() };
                assert_eq!(intervade_config::from_core(&core).to_core(), Ok(core));
            }
        }
        let brake = intervade_config { continuation: 1, ..c };
        assert_eq!(brake.to_core().map(|k| k.continuation), Ok(Continuation::Brake));
    }

    #[test]
    fn counts_name_the_c_field_their_bound_and_value() {
        let d = intervade_config::from_core(&Config::default());
        let cases = [
            (intervade_config { steps: [8, 65, 8], ..d }, "config.steps[1]"),
            (intervade_config { grid: 17, ..d }, "config.grid"),
            (intervade_config { max_slices: 0, ..d }, "config.max_slices"),
            (intervade_config { method: 2, paving_max_boxes: INTERVADE_MAX_BOXES + 1, ..d }, "config.paving_max_boxes"),
            (intervade_config { method: 2, paving_max_boxes: 0, ..d }, "config.paving_max_boxes"),
            (intervade_config { method: 2, paving_eps: -1.0, ..d }, "config.paving_eps"),
            (intervade_config { refine: 2, ..d }, "config.refine"),
        ];
        for (c, field) in cases {
            let e = c.to_core().unwrap_err();
            assert_eq!(e.status, intervade_status::INTERVADE_STATUS_INVALID_ARGUMENT);
            // Zeroed: `write_to` writes the strings up to their NUL only.
            let mut out = core::mem::MaybeUninit::<intervade_error>::zeroed();
            // SAFETY: a writable, initialised error struct.
            let out = unsafe {
                e.write_to(out.as_mut_ptr());
                out.assume_init()
            };
            // SAFETY: NUL-terminated by `write_to`.
            let text = |b: &[core::ffi::c_char]| {
                unsafe { core::ffi::CStr::from_ptr(b.as_ptr()) }.to_str().unwrap().to_string()
            };
            assert_eq!(text(&out.field), field);
            println!("{field}: {}", text(&out.reason));
        }
        // The paving fields are not read by seed and bisect (a memset struct with method
        // bisect decides), nor the steps by paving.
        assert!(intervade_config { paving_max_boxes: 0, paving_eps: 0.0, ..d }.to_core().is_ok());
        assert!(intervade_config { method: 2, steps: [1000; 3], ..d }.to_core().is_ok());
    }

    #[test]
    fn an_unknown_continuation_names_the_field() {
        let c = intervade_config { continuation: 3, ..intervade_config::from_core(&Config::default()) };
        let e = c.to_core().unwrap_err();
        assert_eq!((e.status, e.field), (intervade_status::INTERVADE_STATUS_INVALID_ARGUMENT, "config.continuation"));
    }
}
