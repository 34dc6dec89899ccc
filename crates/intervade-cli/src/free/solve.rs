//! Runs one decision of the core on a checked problem and keeps everything it shows.

use crate::cli_error::{CliError, CliResult};
use crate::problem::Problem;
use intervade::decide::{primary_motion, primary_reach};
use intervade::decide::{Buffers, Pending, SecondaryResult};
use intervade::inclusion::{test_motion_secondary, TimeBisection, MAX_SLICES};
use intervade::{decide_with, Command, CommandBox, Decision, IBox3, Inclusion, Method, Secondary};

/// The outcome of one decision, with what the output and the figure need.
#[derive(Clone, Debug)]
pub struct Solved {
    /// The core's decision.
    pub decision: Decision,
    /// Per secondary: test of U and collision box.
    pub results: Vec<SecondaryResult>,
    /// Paving: the proved-free boxes (empty for seed and bisect).
    pub free_boxes: Vec<CommandBox>,
    /// Per secondary: box of every position it may occupy over `[0, horizon]`.
    pub reach_bounds: Vec<IBox3>,
    /// Per secondary: the interval test of the chosen command alone, with the most time
    /// slices (an independent check).
    pub check: Vec<Inclusion>,
}

/// Decides; errors are the core's verdict on the input (exit 2).
///
/// When the preferred command is proved free outright the core skips the collision sets
/// (its fast path); they are then computed by a second run, for display only, with the
/// goal-directed cost given explicitly (which disables the fast path).
pub fn solve(p: &Problem) -> CliResult<Solved> {
    let secondaries: Vec<_> = p.secondaries.iter().map(|s| s.secondary()).collect();
    let (decision, mut results, mut free_boxes) = run_core(p, &secondaries, None)?;
    if decision.preferred_free {
        let preferred = p.preferred.velocity();
        let cost = move |c: &Command| {
            let d = c.velocity() - preferred;
            d.dot(d)
        };
        let (_, r, f) = run_core(p, &secondaries, Some(&cost))?;
        (results, free_boxes) = (r, f);
    }
    let prepared: Vec<_> = secondaries
        .iter()
        .map(|s| s.prepare(p.config.horizon))
        .collect::<Result<_, _>>()
        .map_err(|e| CliError::field(e.field, e.reason))?;
    let reach_bounds = prepared.iter().map(|s| s.bounds(p.config.horizon)).collect();
    let motion = primary_motion(&p.agent, &CommandBox::point(decision.command), &p.config);
    let check = prepared
        .iter()
        .map(|s| {
            // The core's contact distance (execution error included): never underestimated.
            let reach = primary_reach(&p.agent, &CommandBox::point(decision.command), &p.config, s.radius);
            // The most time slices: a point is at least as decidable as the box that proved it.
            test_motion_secondary(&motion, s, reach, p.config.horizon, TimeBisection { max_slices: MAX_SLICES })
        })
        .collect();
    Ok(Solved { decision, results, free_boxes, reach_bounds, check })
}

type CoreRun = (Decision, Vec<SecondaryResult>, Vec<CommandBox>);

fn run_core(p: &Problem, secondaries: &[Secondary<'_>], cost: Option<&dyn Fn(&Command) -> f64>) -> CliResult<CoreRun> {
    let n = secondaries.len();
    // `max_boxes <= MAX_BOXES` (checked with the config), so this neither wraps nor
    // allocates more than two buffers of 2^20 + 1 boxes.
    let boxes = match p.config.method {
        Method::Paving { max_boxes, .. } => max_boxes.min(intervade::decide::MAX_BOXES) + 1,
        _ => 0,
    };
    let empty = CommandBox::point(p.preferred);
    let mut prepared = vec![None; n];
    let mut results = vec![SecondaryResult::default(); n];
    let mut free = vec![empty; boxes];
    let mut stack = vec![Pending::EMPTY; boxes];
    let buffers = Buffers { prepared: &mut prepared, results: &mut results, free: &mut free, stack: &mut stack };
    let decision = decide_with(&p.agent, &p.preferred, secondaries, &p.config, buffers, cost)
        .map_err(|e| CliError::field(e.field, format!("rejected by the core: {}", e.reason)))?;
    free.truncate(decision.free_boxes);
    Ok((decision, results, free))
}
