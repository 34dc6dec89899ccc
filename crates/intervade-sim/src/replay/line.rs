//! One step of the replay file: per mover (in the header's order) its state after the step,
//! the decision behind it, its closest neighbour, and the step's events (docs/replay.md).
//! Floats are rounded to what a viewer shows, which keeps the file small.

use super::closest::Closest;
use crate::accounting::PairContact;
use crate::simulation::SimAgent;
use intervade::Vec3;
use intervade_swarm::AgentDecision;
use serde::Serialize;

/// The unit each kind of float of a step line is rounded to (the header says them too).
#[derive(Clone, Copy, Serialize)]
pub(crate) struct Rounding {
    position_m: f64,
    velocity_m_s: f64,
    speed_m_s: f64,
    angle_rad: f64,
    ratio: f64,
}

impl Rounding {
    pub(crate) const OF_STEP_LINES: Rounding =
        Rounding { position_m: 1e-3, velocity_m_s: 1e-3, speed_m_s: 1e-3, angle_rad: 1e-4, ratio: 1e-4 };
}

/// Beyond this many units a double's spacing is at least half a unit: rounding gains nothing,
/// and scaling could overflow to infinity (which JSON cannot hold).
const EXACT_BEYOND_UNITS: f64 = 4_503_599_627_370_496.0; // 2^52

/// `x` rounded to a multiple of `unit` (a power of ten below 1) by `to_integer`, written
/// shortest by serde_json: dividing by the integer `1 / unit` gives the double nearest the
/// decimal. `+ 0.0` turns -0 into 0.
fn rounded(x: f64, unit: f64, to_integer: fn(f64) -> f64) -> f64 {
    let scale = (1.0 / unit).round();
    if (x * scale).abs() < EXACT_BEYOND_UNITS {
        to_integer(x * scale) / scale + 0.0
    } else {
        x
    }
}

/// `x` to the nearest multiple of `unit`.
fn round(x: f64, unit: f64) -> f64 {
    rounded(x, unit, f64::round)
}

/// `x` down to a multiple of `unit`: a separation ratio so rounded is below 1 exactly when
/// the pair was in contact.
fn round_down(x: f64, unit: f64) -> f64 {
    rounded(x, unit, f64::floor)
}

/// What a step line shows of a controlled agent's decision.
#[derive(Clone, Copy)]
pub(crate) struct Verdict {
    proved_free: bool,
    fallback: bool,
}

impl Verdict {
    pub(crate) fn of(d: &AgentDecision) -> Self {
        Self { proved_free: d.proved_free, fallback: d.fallback }
    }
}

/// What the step hands the replay: everything after the move, and what decided it.
pub(crate) struct StepRecord<'a> {
    /// 1-based, as `series.csv`.
    pub(crate) step: usize,
    /// Time at the end of the step (s).
    pub(crate) time: f64,
    /// Every agent after the step.
    pub(crate) agents: &'a [SimAgent],
    /// The velocity each held during the step.
    pub(crate) velocity: &'a [Vec3],
    /// The decisions of the controlled agents, by agent id.
    pub(crate) verdicts: &'a [Option<Verdict>],
    /// Whether the method proves its commands (else nothing is proved, nor disproved).
    pub(crate) interval_method: bool,
    /// Closest neighbours during the step, by agent id.
    pub(crate) closest: &'a [Option<Closest>],
    pub(crate) contacts: &'a [PairContact],
}

/// Something that happened during a step; `agents` are ids, obstacles' included.
#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
enum Event {
    /// A pair in contact (every step of an episode; `new` on its first).
    Contact { agents: [usize; 2], new: bool, at_fault: Vec<usize>, not_at_fault: Vec<usize> },
    /// A pair in contact that a proof in force covered.
    Violation { agents: [usize; 2] },
    /// The controlled agents whose free set was empty: the fallback chose.
    Fallback { agents: Vec<usize> },
}

/// A step line, columnar: mover `k`'s values at `[k]` (or `[3k..3k+3]` for triples).
#[derive(Serialize)]
pub(crate) struct StepLine {
    step: usize,
    t: f64,
    position: Vec<f64>,
    velocity: Vec<f64>,
    /// Speed, yaw, pitch: the command held during the step, which is also the heading after
    /// it (yaw in (-π, π]).
    command: Vec<f64>,
    /// 1 proved free, 0 not, -1 not decided by an interval method.
    proved: Vec<i8>,
    /// 1 the fallback chose, 0 not, -1 not decided by the method.
    fallback: Vec<i8>,
    /// Id of the closest neighbour, -1 if none.
    closest: Vec<i64>,
    closest_ratio: Vec<Option<f64>>,
    events: Vec<Event>,
}

impl StepLine {
    pub(crate) fn of(r: &StepRecord<'_>) -> Self {
        let u = Rounding::OF_STEP_LINES;
        let movers: Vec<&SimAgent> = r.agents.iter().filter(|a| !a.is_static()).collect();
        let triples = |f: &dyn Fn(&SimAgent) -> [f64; 3], unit: f64| -> Vec<f64> {
            movers.iter().flat_map(|&a| f(a)).map(|x| round(x, unit)).collect()
        };
        let flag = |f: fn(Verdict) -> bool| -> Vec<i8> {
            movers.iter().map(|a| r.verdicts[a.id].map_or(-1, |v| i8::from(f(v)))).collect()
        };
        let mut line = StepLine {
            step: r.step,
            t: r.time,
            position: triples(&|a| [a.state.position.x, a.state.position.y, a.state.position.z], u.position_m),
            velocity: triples(&|a| [r.velocity[a.id].x, r.velocity[a.id].y, r.velocity[a.id].z], u.velocity_m_s),
            command: movers
                .iter()
                .flat_map(|a| {
                    let s = &a.state;
                    [round(s.speed, u.speed_m_s), round(s.yaw, u.angle_rad), round(s.pitch, u.angle_rad)]
                })
                .collect(),
            proved: if r.interval_method { flag(|v| v.proved_free) } else { vec![-1; movers.len()] },
            fallback: flag(|v| v.fallback),
            closest: movers.iter().map(|a| r.closest[a.id].map_or(-1, |c| c.id as i64)).collect(),
            closest_ratio: movers.iter().map(|a| r.closest[a.id].map(|c| round_down(c.ratio, u.ratio))).collect(),
            events: Vec::new(),
        };
        for c in r.contacts {
            let agents = [c.pair.0, c.pair.1];
            let (at_fault, not_at_fault) = (c.at_fault.clone(), c.not_at_fault.clone());
            line.events.push(Event::Contact { agents, new: c.new, at_fault, not_at_fault });
            if c.violation {
                line.events.push(Event::Violation { agents });
            }
        }
        let fell_back: Vec<usize> =
            movers.iter().filter(|a| r.verdicts[a.id].is_some_and(|v| v.fallback)).map(|a| a.id).collect();
        if !fell_back.is_empty() {
            line.events.push(Event::Fallback { agents: fell_back });
        }
        line
    }
}

#[cfg(test)]
mod tests {
    use super::{round, round_down};

    #[test]
    fn rounded_values_print_as_their_decimals() {
        let printed = |x: f64| serde_json::to_string(&x).unwrap();
        assert_eq!(printed(round(12.345_67, 1e-3)), "12.346");
        assert_eq!(printed(round(-0.000_4, 1e-3)), "0.0", "no -0");
        assert_eq!(printed(round(-1.234_56, 1e-4)), "-1.2346");
        assert_eq!(round(1e300, 1e-3), 1e300, "too large to round: kept, never infinite");
        assert_eq!(round(-4.6e12, 1e-3), -4.6e12);
    }

    #[test]
    fn a_ratio_rounds_down_so_contact_stays_below_one() {
        assert_eq!(round_down(0.999_99, 1e-4), 0.9999);
        assert_eq!(round_down(1.0, 1e-4), 1.0);
        assert_eq!(round_down(1.000_09, 1e-4), 1.0);
        assert_eq!(round_down(2.345_67, 1e-4), 2.3456);
    }
}
