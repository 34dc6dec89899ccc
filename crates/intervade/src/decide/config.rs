//! Settings of one decision: step, horizon, margin, method, strategy and fallback.

use crate::error::{non_negative, positive, Error};
use crate::inclusion::{TimeBisection, MAX_SLICES};
use crate::model::{ExecutionError, DIMS};
use crate::real::Real;

/// How the collision sets are computed (docs/design.md §5).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case", tag = "kind"))]
pub enum Method {
    /// Algorithm 1 of the report as written (not sound: see `docs/seed-algorithm.md`).
    Seed {
        /// `N_r`, `N_theta`, `N_gamma`.
        steps: [usize; DIMS],
    },
    /// Sound per-dimension bisection.
    Bisect {
        /// Bisections from each side, per dimension.
        steps: [usize; DIMS],
    },
    /// SIVIA paving of `U`.
    Paving {
        /// Smallest box width, relative to `U`'s (`> 0`; below the float resolution a box
        /// is halved until its midpoint rounds to an end, then left undecided).
        eps: Real,
        /// Most boxes tested, within `1..=MAX_BOXES` (2^20). The buffers hold up to
        /// `max_boxes + 1` boxes each, which callers often allocate: hence the bound.
        max_boxes: usize,
    },
}

impl Method {
    /// Default bisections per dimension of seed and bisect: 8, the setting of every
    /// published simulation result (the simulator's default too).
    pub const DEFAULT_STEPS: [usize; DIMS] = [8, 8, 8];
    /// Default smallest paving box width, relative to `U`'s.
    pub const DEFAULT_EPS: Real = 0.05;
    /// Default most boxes a paving tests.
    pub const DEFAULT_MAX_BOXES: usize = 256;

    /// Seed with [`Method::DEFAULT_STEPS`].
    pub const fn seed() -> Self {
        Method::Seed { steps: Self::DEFAULT_STEPS }
    }

    /// Bisect with [`Method::DEFAULT_STEPS`] (the default method).
    pub const fn bisect() -> Self {
        Method::Bisect { steps: Self::DEFAULT_STEPS }
    }

    /// Paving with [`Method::DEFAULT_EPS`] and [`Method::DEFAULT_MAX_BOXES`].
    pub const fn paving() -> Self {
        Method::Paving { eps: Self::DEFAULT_EPS, max_boxes: Self::DEFAULT_MAX_BOXES }
    }
}

/// Which proved-free command to pick (docs/design.md §5, the report's objective 2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Strategy {
    /// Closest velocity to the preferred one (default).
    GoalDirected,
    /// Greatest speed, then closest to the preferred velocity.
    Fastest,
    /// Closest velocity to the current one.
    LeastChange,
    /// Greatest proved clearance from every secondary.
    MostClearance,
}

/// What to do when no command is proved free (always reported in the decision).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Fallback {
    /// The candidate with the greatest clearance lower bound from the static obstacles and
    /// known movers (capped at 0), then from every secondary, then the strategy's choice
    /// (`decide/fallback.rs`).
    MaxClearance,
    /// Least admissible speed on the current heading.
    Brake,
}

/// What the primary does after the step, over the rest of the horizon (`docs/guarantee.md`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Continuation {
    /// Holds the command over the whole horizon (the report's reading).
    Hold,
    /// Brakes after the step: heading held, speed down by `accel_max·dt` a step to
    /// `speed_min`. A proof then keeps braking open for the next step; with cooperative
    /// neighbours that brake too (`Cooperative::brakes_after`), a horizon of
    /// `2·dt + (speed_max − speed_min)/accel_max` makes braking always provable.
    Brake,
    /// Passive safety: brakes after the step as under `Brake`, down to rest (the agent's
    /// `speed_min` must be 0), and a test against a mover that may do anything (random) ends
    /// when every command of its box is at rest (`PrimaryMotion::rest_after`); braking
    /// neighbours, known movers and obstacles are kept clear of over the whole horizon. The horizon is lifted to the longest stop, and the fallback
    /// must be `Brake`: it continues the last proved stop (`docs/guarantee.md`, "Passive
    /// safety").
    Stop,
}

impl Continuation {
    /// Whether the primary brakes after its step (`Brake` or `Stop`).
    pub fn brakes(self) -> bool {
        matches!(self, Continuation::Brake | Continuation::Stop)
    }
}

/// Settings of a decision.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct Config {
    /// Step `dt` (s): how long a command is held before the next decision.
    pub dt: Real,
    /// Look-ahead `H >= dt` (s) over which a command must be proved free.
    pub horizon: Real,
    /// What the primary does over `[dt, H]`.
    pub continuation: Continuation,
    /// Extra distance (m) added to the sum of radii.
    pub margin: Real,
    /// Collision-set method.
    pub method: Method,
    /// Choice among proved-free commands.
    pub strategy: Strategy,
    /// Choice when none is proved free.
    pub fallback: Fallback,
    /// Time-bisection budget of each inclusion test.
    pub time: TimeBisection,
    /// Candidates per dimension of the grid over `U` (seed and bisect).
    pub grid: usize,
    /// Test candidates on their own where the method's sets hide them. Bisect: a candidate
    /// inside collision boxes, against those secondaries (the boxes are hulls, so it may
    /// still be free); off, the free set is `U` minus the boxes. Paving: the preferred, the
    /// current and the braking command, and braking while turning toward the preferred
    /// heading, when no free box holds them (braking lies on an edge of `U`, in boxes that
    /// stay undecided). At most one test per candidate and secondary.
    pub refine: bool,
    /// The primary's declared execution error: every proof holds for every execution within
    /// it (`docs/guarantee.md`, "Execution error"). Zero (the default): exact execution.
    pub execution: ExecutionError,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            dt: 0.125,
            horizon: 0.125,
            continuation: Continuation::Hold,
            margin: 0.0,
            method: Method::bisect(),
            strategy: Strategy::GoalDirected,
            fallback: Fallback::MaxClearance,
            time: TimeBisection::default(),
            grid: 5,
            refine: true,
            execution: ExecutionError::ZERO,
        }
    }
}

/// Most bisection steps per dimension (the work bound of a decision depends on it).
pub const MAX_STEPS_PER_DIM: usize = 64;

/// Most boxes a paving may test, `2^20` (`Method::Paving::max_boxes`): a bound on a
/// decision's work (at most this many box tests per secondary) and on the buffers a caller
/// sizes from it (two of `max_boxes + 1` boxes, 48 MiB each in `f64` at the bound), so that
/// no count derived from it can overflow or exhaust memory.
pub const MAX_BOXES: usize = 1 << 20;

impl Config {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), Error> {
        positive("config.dt", self.dt)?;
        positive("config.horizon", self.horizon)?;
        if self.horizon < self.dt {
            return Err(Error::new("config.horizon", "must be at least config.dt"));
        }
        non_negative("config.margin", self.margin)?;
        match self.method {
            Method::Seed { steps } | Method::Bisect { steps } => {
                if steps.iter().any(|&n| n > MAX_STEPS_PER_DIM) {
                    return Err(Error::new(
                        "config.method.steps",
                        "must be at most 64 per dimension (MAX_STEPS_PER_DIM)",
                    ));
                }
            }
            Method::Paving { eps, max_boxes } => {
                positive("config.method.eps", eps)?;
                if max_boxes == 0 || max_boxes > MAX_BOXES {
                    return Err(Error::new("config.method.max_boxes", "must be within 1..=1048576 (2^20, MAX_BOXES)"));
                }
            }
        }
        if self.time.max_slices == 0 || self.time.max_slices > MAX_SLICES {
            return Err(Error::new("config.time.max_slices", "must be within 1..=32"));
        }
        if self.grid == 0 || self.grid > 16 {
            return Err(Error::new("config.grid", "must be within 1..=16"));
        }
        if self.continuation == Continuation::Stop && self.fallback != Fallback::Brake {
            return Err(Error::new(
                "config.fallback",
                "must be brake under continuation stop: the fallback continues the last proved stop",
            ));
        }
        self.execution.validate()
    }
}
