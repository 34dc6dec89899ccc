//! Settings of a swarm (`intervade_swarm::SwarmConfig`) as plain C structs: every field a
//! double or an integer, every enum an `int32_t` code checked on entry. The defaults are
//! `SwarmConfig::default()`'s, converted (never restated here).

use super::error::Fail;
use crate::config::{continuation_code, fallback_code};
use crate::error::intervade_error;
use crate::limits::{INTERVADE_MAX_BOXES, INTERVADE_MAX_ROUNDS, INTERVADE_MAX_SECONDARIES};
use crate::model::intervade_execution_error;
use crate::status::intervade_status;
use intervade_core::{Continuation, Fallback, Strategy};
use intervade_swarm::{
    IntervalParams, MethodKind, OrcaParams, PotentialParams, Preference, SwarmConfig, UndecidedModel,
};

/// How the agents of a swarm choose their commands (`intervade_swarm_config.method`).
/// The first three are the interval methods (the same codes as `intervade_method`).
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_swarm_method {
    /// intervade, Algorithm 1 of the seed report as written (not sound).
    INTERVADE_SWARM_METHOD_SEED = 0,
    /// intervade, sound per-dimension bisection (default).
    INTERVADE_SWARM_METHOD_BISECT = 1,
    /// intervade, SIVIA paving of the admissible box.
    INTERVADE_SWARM_METHOD_PAVING = 2,
    /// ORCA (RVO2-3D), its velocity clamped to the limits: no proof.
    INTERVADE_SWARM_METHOD_ORCA = 3,
    /// Attractive goal and repulsive neighbours, clamped to the limits: no proof.
    INTERVADE_SWARM_METHOD_POTENTIAL_FIELD = 4,
    /// Straight to the goal, no avoidance.
    INTERVADE_SWARM_METHOD_STRAIGHT = 5,
}

/// What the interval methods are given as the preferred command
/// (`intervade_swarm_interval_params.preference`).
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_preference {
    /// Straight to the goal at top speed.
    INTERVADE_PREFERENCE_GOAL = 0,
    /// ORCA's reciprocal velocity, clamped to the limits (default): ORCA proposes, the
    /// interval method proves.
    INTERVADE_PREFERENCE_ORCA = 1,
}

/// How a decider models the cooperative neighbours that decide after it in the same step
/// (`intervade_swarm_config.undecided`).
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_undecided {
    /// As braking (default): their own decisions, which know this one's command, cover the
    /// pair. Needs the protocol's rounds.
    INTERVADE_UNDECIDED_YIELD = 0,
    /// As random within their limits: every decision covers every neighbour on its own.
    INTERVADE_UNDECIDED_RANDOM = 1,
}

/// Parameters of the interval methods (`IntervalParams`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct intervade_swarm_interval_params {
    /// Seed and bisect: bisections per dimension (speed, yaw, pitch), each <= 64.
    pub steps: [usize; 3],
    /// Paving: smallest box width relative to the admissible box.
    pub eps: f64,
    /// Paving: most boxes tested, `1..=INTERVADE_MAX_BOXES`.
    pub max_boxes: usize,
    /// Seed and bisect: candidates per dimension over the admissible box, 1..=16.
    pub grid: usize,
    /// An `intervade_fallback` value: what the core does when nothing is proved free.
    pub fallback: i32,
    /// Time slices per inclusion test, 1..=32.
    pub time_slices: usize,
    /// Extra clearance (m) a decision first tries to keep, on top of `margin`.
    pub buffer: f64,
    /// Bisect: test candidates inside collision boxes on their own: 0 or 1.
    pub refine: i32,
    /// Look-ahead (s) of the goal-directed choice among proved-free commands (preference
    /// goal only); 0: off.
    pub anticipation: f64,
    /// An `intervade_preference` value.
    pub preference: i32,
    /// An `intervade_continuation` value: what a decision assumes of its agent after the
    /// step (with brake, cooperative neighbours are taken to brake after theirs too).
    pub continuation: i32,
    /// The execution error every robot declares (all 0: exact execution).
    pub execution: intervade_execution_error,
}

/// Parameters of the potential-field method (`PotentialParams`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct intervade_swarm_potential_params {
    /// Neighbours closer than this surface distance repel (m), `> 0`.
    pub range: f64,
    /// Gain of the repulsion (m²/s), `>= 0`.
    pub gain: f64,
}

/// Parameters of ORCA, the method and the `orca` preference (`OrcaParams`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct intervade_swarm_orca_params {
    /// Time horizon (s) of the velocity obstacles, `> 0`.
    pub time_horizon: f64,
    /// Nearest neighbours taken into account, `1..=INTERVADE_MAX_SECONDARIES`.
    pub max_neighbours: usize,
    /// Half-side (m/s) of the seeded perturbation of the preferred velocity; 0: none.
    pub perturbation: f64,
}

/// Settings of a swarm (and of a robot): `SwarmConfig`, field for field. Start from
/// `intervade_swarm_config_default`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct intervade_swarm_config {
    /// Step (s): each command is held this long.
    pub dt: f64,
    /// Look-ahead of the interval methods (s), `>= dt`.
    pub horizon: f64,
    /// Extra distance (m) added to the sum of radii by the interval methods.
    pub margin: f64,
    /// An `intervade_swarm_method` value.
    pub method: i32,
    /// An `intervade_strategy` value: the choice among proved-free commands.
    pub strategy: i32,
    /// Interval-method parameters.
    pub interval: intervade_swarm_interval_params,
    /// Potential-field parameters.
    pub potential: intervade_swarm_potential_params,
    /// ORCA parameters.
    pub orca: intervade_swarm_orca_params,
    /// Seed of the priorities and of ORCA's perturbation.
    pub seed: u64,
    /// Cap on the priority rounds per decision, `1..=INTERVADE_MAX_ROUNDS`.
    pub max_rounds: usize,
    /// An `intervade_undecided` value.
    pub undecided: i32,
    /// Most movers given to one decision (the nearest are kept),
    /// `1..=INTERVADE_MAX_SECONDARIES`.
    pub max_neighbours: usize,
    /// Movers this close (m) are seen even beyond the interaction range.
    pub sensing_range: f64,
}

fn method_code(m: MethodKind) -> intervade_swarm_method {
    use intervade_swarm_method::*;
    match m {
        MethodKind::Seed => INTERVADE_SWARM_METHOD_SEED,
        MethodKind::Bisect => INTERVADE_SWARM_METHOD_BISECT,
        MethodKind::Paving => INTERVADE_SWARM_METHOD_PAVING,
        MethodKind::Orca => INTERVADE_SWARM_METHOD_ORCA,
        MethodKind::PotentialField => INTERVADE_SWARM_METHOD_POTENTIAL_FIELD,
        MethodKind::Straight => INTERVADE_SWARM_METHOD_STRAIGHT,
    }
}

fn strategy_code(s: Strategy) -> i32 {
    use crate::config::intervade_strategy::*;
    (match s {
        Strategy::GoalDirected => INTERVADE_STRATEGY_GOAL_DIRECTED,
        Strategy::Fastest => INTERVADE_STRATEGY_FASTEST,
        Strategy::LeastChange => INTERVADE_STRATEGY_LEAST_CHANGE,
        Strategy::MostClearance => INTERVADE_STRATEGY_MOST_CLEARANCE,
    }) as i32
}

/// The value of the code `code` among `values` (`(code, value)` pairs), else an error on
/// `field` naming the C enum `what`.
fn decode<T: Copy>(field: &str, code: i32, what: &str, values: &[(i32, T)]) -> Result<T, Fail> {
    values
        .iter()
        .find(|(c, _)| *c == code)
        .map(|(_, v)| *v)
        .ok_or_else(|| Fail::invalid(field, format!("{code} is not an {what} value")))
}

/// `Ok(())` if the count `value` of `field` is at most `bound` (the ABI constant `name`),
/// else an error naming the field, the bound and the value.
pub(crate) fn at_most(field: &str, value: usize, bound: usize, name: &str) -> Result<(), Fail> {
    if value <= bound {
        return Ok(());
    }
    Err(Fail::invalid(field, format!("must be at most {bound} ({name}), not {value}")))
}

/// A C flag that must be 0 or 1.
pub(crate) fn flag(field: &str, x: i32) -> Result<bool, Fail> {
    match x {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(Fail::invalid(field, format!("must be 0 or 1, not {x}"))),
    }
}

/// The continuation of a C code (`intervade_continuation`).
pub(crate) fn continuation(field: &str, code: i32) -> Result<Continuation, Fail> {
    use crate::config::intervade_continuation::*;
    decode(
        field,
        code,
        "intervade_continuation",
        &[
            (INTERVADE_CONTINUATION_HOLD as i32, Continuation::Hold),
            (INTERVADE_CONTINUATION_BRAKE as i32, Continuation::Brake),
            (INTERVADE_CONTINUATION_STOP as i32, Continuation::Stop),
        ],
    )
}

/// The C code of a continuation.
pub(crate) fn continuation_to_c(c: Continuation) -> i32 {
    continuation_code(c) as i32
}

impl intervade_swarm_config {
    /// The C form of a swarm's settings. Destructured in full: a field added to
    /// `SwarmConfig` (or its parameter structs) fails to compile here until mirrored.
    pub(crate) fn from_rust(c: &SwarmConfig) -> Self {
        let SwarmConfig {
            dt,
            horizon,
            margin,
            method,
            strategy,
            interval,
            potential,
            orca,
            seed,
            max_rounds,
            undecided,
            max_neighbours,
            sensing_range,
        } = *c;
        let IntervalParams {
            steps,
            eps,
            max_boxes,
            grid,
            fallback,
            time_slices,
            buffer,
            refine,
            anticipation,
            preference,
            continuation,
            execution,
        } = interval;
        let PotentialParams { range, gain } = potential;
        let OrcaParams { time_horizon, max_neighbours: orca_neighbours, perturbation } = orca;
        Self {
            dt,
            horizon,
            margin,
            method: method_code(method) as i32,
            strategy: strategy_code(strategy),
            interval: intervade_swarm_interval_params {
                steps,
                eps,
                max_boxes,
                grid,
                fallback: fallback_code(fallback) as i32,
                time_slices,
                buffer,
                refine: i32::from(refine),
                anticipation,
                preference: match preference {
                    Preference::Goal => intervade_preference::INTERVADE_PREFERENCE_GOAL,
                    Preference::Orca => intervade_preference::INTERVADE_PREFERENCE_ORCA,
                } as i32,
                continuation: continuation_to_c(continuation),
                execution: execution.into(),
            },
            potential: intervade_swarm_potential_params { range, gain },
            orca: intervade_swarm_orca_params { time_horizon, max_neighbours: orca_neighbours, perturbation },
            seed,
            max_rounds,
            undecided: match undecided {
                UndecidedModel::Yield => intervade_undecided::INTERVADE_UNDECIDED_YIELD,
                UndecidedModel::Random => intervade_undecided::INTERVADE_UNDECIDED_RANDOM,
            } as i32,
            max_neighbours,
            sensing_range,
        }
    }

    /// The swarm's settings: every code decoded (errors name `config.<field>`), then
    /// `SwarmConfig::validate` (which names its fields the same way).
    pub(crate) fn to_rust(self) -> Result<SwarmConfig, Fail> {
        use crate::config::intervade_fallback::*;
        use crate::config::intervade_strategy::*;
        use intervade_swarm_method::*;
        let p = &self.interval;
        let method = decode(
            "config.method",
            self.method,
            "intervade_swarm_method",
            &[
                (INTERVADE_SWARM_METHOD_SEED as i32, MethodKind::Seed),
                (INTERVADE_SWARM_METHOD_BISECT as i32, MethodKind::Bisect),
                (INTERVADE_SWARM_METHOD_PAVING as i32, MethodKind::Paving),
                (INTERVADE_SWARM_METHOD_ORCA as i32, MethodKind::Orca),
                (INTERVADE_SWARM_METHOD_POTENTIAL_FIELD as i32, MethodKind::PotentialField),
                (INTERVADE_SWARM_METHOD_STRAIGHT as i32, MethodKind::Straight),
            ],
        )?;
        let strategy = decode(
            "config.strategy",
            self.strategy,
            "intervade_strategy",
            &[
                (INTERVADE_STRATEGY_GOAL_DIRECTED as i32, Strategy::GoalDirected),
                (INTERVADE_STRATEGY_FASTEST as i32, Strategy::Fastest),
                (INTERVADE_STRATEGY_LEAST_CHANGE as i32, Strategy::LeastChange),
                (INTERVADE_STRATEGY_MOST_CLEARANCE as i32, Strategy::MostClearance),
            ],
        )?;
        let fallback = decode(
            "config.interval.fallback",
            p.fallback,
            "intervade_fallback",
            &[
                (INTERVADE_FALLBACK_MAX_CLEARANCE as i32, Fallback::MaxClearance),
                (INTERVADE_FALLBACK_BRAKE as i32, Fallback::Brake),
            ],
        )?;
        let preference = decode(
            "config.interval.preference",
            p.preference,
            "intervade_preference",
            &[
                (intervade_preference::INTERVADE_PREFERENCE_GOAL as i32, Preference::Goal),
                (intervade_preference::INTERVADE_PREFERENCE_ORCA as i32, Preference::Orca),
            ],
        )?;
        let undecided = decode(
            "config.undecided",
            self.undecided,
            "intervade_undecided",
            &[
                (intervade_undecided::INTERVADE_UNDECIDED_YIELD as i32, UndecidedModel::Yield),
                (intervade_undecided::INTERVADE_UNDECIDED_RANDOM as i32, UndecidedModel::Random),
            ],
        )?;
        // The counts, before anything is sized from them (a paving decision allocates
        // `max_boxes` boxes twice).
        at_most("config.interval.max_boxes", p.max_boxes, INTERVADE_MAX_BOXES, "INTERVADE_MAX_BOXES")?;
        at_most("config.max_neighbours", self.max_neighbours, INTERVADE_MAX_SECONDARIES, "INTERVADE_MAX_SECONDARIES")?;
        at_most(
            "config.orca.max_neighbours",
            self.orca.max_neighbours,
            INTERVADE_MAX_SECONDARIES,
            "INTERVADE_MAX_SECONDARIES",
        )?;
        at_most("config.max_rounds", self.max_rounds, INTERVADE_MAX_ROUNDS, "INTERVADE_MAX_ROUNDS")?;
        let config = SwarmConfig {
            dt: self.dt,
            horizon: self.horizon,
            margin: self.margin,
            method,
            strategy,
            interval: IntervalParams {
                steps: p.steps,
                eps: p.eps,
                max_boxes: p.max_boxes,
                grid: p.grid,
                fallback,
                time_slices: p.time_slices,
                buffer: p.buffer,
                refine: flag("config.interval.refine", p.refine)?,
                anticipation: p.anticipation,
                preference,
                continuation: continuation("config.interval.continuation", p.continuation)?,
                execution: p.execution.into(),
            },
            potential: PotentialParams { range: self.potential.range, gain: self.potential.gain },
            orca: OrcaParams {
                time_horizon: self.orca.time_horizon,
                max_neighbours: self.orca.max_neighbours,
                perturbation: self.orca.perturbation,
            },
            seed: self.seed,
            max_rounds: self.max_rounds,
            undecided,
            max_neighbours: self.max_neighbours,
            sensing_range: self.sensing_range,
        };
        config.validate()?;
        Ok(config)
    }
}

/// Writes the swarm's default settings (`SwarmConfig::default()`, converted) into `*out`.
#[no_mangle]
pub extern "C" fn intervade_swarm_config_default(
    out: *mut intervade_swarm_config,
    error: *mut intervade_error,
) -> intervade_status {
    super::error::guard(error, || {
        Ok(crate::ptr::write(out, "out", intervade_swarm_config::from_rust(&SwarmConfig::default()))?)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_round_trips() {
        let d = SwarmConfig::default();
        assert_eq!(intervade_swarm_config::from_rust(&d).to_rust(), Ok(d));
        for method in MethodKind::ALL {
            let mut c = SwarmConfig { method, strategy: Strategy::MostClearance, seed: 9, ..d };
            c.interval.preference = Preference::Goal;
            c.interval.continuation = Continuation::Brake;
            c.interval.fallback = Fallback::Brake;
            c.interval.refine = false;
            c.undecided = UndecidedModel::Random;
            assert_eq!(intervade_swarm_config::from_rust(&c).to_rust(), Ok(c));
        }
    }

    #[test]
    fn unknown_codes_name_their_field() {
        let d = intervade_swarm_config::from_rust(&SwarmConfig::default());
        let cases: [(intervade_swarm_config, &str); 7] = [
            (intervade_swarm_config { method: 6, ..d }, "config.method"),
            (intervade_swarm_config { strategy: -1, ..d }, "config.strategy"),
            (intervade_swarm_config { undecided: 2, ..d }, "config.undecided"),
            (
                intervade_swarm_config { interval: intervade_swarm_interval_params { fallback: 2, ..d.interval }, ..d },
                "config.interval.fallback",
            ),
            (
                intervade_swarm_config {
                    interval: intervade_swarm_interval_params { preference: 2, ..d.interval },
                    ..d
                },
                "config.interval.preference",
            ),
            (
                intervade_swarm_config {
                    interval: intervade_swarm_interval_params { continuation: 3, ..d.interval },
                    ..d
                },
                "config.interval.continuation",
            ),
            (
                intervade_swarm_config { interval: intervade_swarm_interval_params { refine: 2, ..d.interval }, ..d },
                "config.interval.refine",
            ),
        ];
        for (c, field) in cases {
            let e = c.to_rust().unwrap_err();
            assert_eq!((e.status, e.field.as_str()), (intervade_status::INTERVADE_STATUS_INVALID_ARGUMENT, field));
        }
    }

    #[test]
    fn counts_beyond_their_bound_name_field_bound_and_value() {
        let d = intervade_swarm_config::from_rust(&SwarmConfig::default());
        let huge = 1_000_000_000;
        let cases: [(intervade_swarm_config, &str, usize); 4] = [
            (
                intervade_swarm_config {
                    method: intervade_swarm_method::INTERVADE_SWARM_METHOD_PAVING as i32,
                    interval: intervade_swarm_interval_params { max_boxes: huge, ..d.interval },
                    ..d
                },
                "config.interval.max_boxes",
                INTERVADE_MAX_BOXES,
            ),
            (intervade_swarm_config { max_neighbours: huge, ..d }, "config.max_neighbours", INTERVADE_MAX_SECONDARIES),
            (
                intervade_swarm_config { orca: intervade_swarm_orca_params { max_neighbours: huge, ..d.orca }, ..d },
                "config.orca.max_neighbours",
                INTERVADE_MAX_SECONDARIES,
            ),
            (intervade_swarm_config { max_rounds: huge, ..d }, "config.max_rounds", INTERVADE_MAX_ROUNDS),
        ];
        for (c, field, bound) in cases {
            let e = c.to_rust().unwrap_err();
            assert_eq!((e.status, e.field.as_str()), (intervade_status::INTERVADE_STATUS_INVALID_ARGUMENT, field));
            assert!(
                e.reason.contains(&format!("at most {bound}")) && e.reason.ends_with(&format!("not {huge}")),
                "{}",
                e.reason
            );
        }
    }
}
