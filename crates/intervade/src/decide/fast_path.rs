//! The broad phase and the fast path of a decision (docs/design.md §6).
//!
//! Broad phase: a secondary whose coarse bounds stay out of the primary's reach over the
//! horizon is free of every command and is not prepared (its slot stays `None`).
//!
//! Fast path: the preferred command is tested against each kept secondary in turn, until one
//! is not proved free. A random or cooperative mover is first tested by its speed limit alone
//! ([`free_of_reach_ball`]: no reachable sets, no trigonometry); proved free that way, it is
//! prepared only if the fast path fails later, when the full method needs it.

use super::problem::{executed, execution_inflation, inflated, primary_motion};
use super::{Config, SecondaryResult};
use crate::error::Error;
use crate::inclusion::{free_of_reach_ball, test_free_or_not};
use crate::interval::{IBox3, Inclusion};
use crate::model::{contact_distance, Agent, CommandBox, Vec3};
use crate::secondary::{Prepared, Secondary};

/// What the fast path did: the tests it ran, and whether the preferred command was proved
/// free of every secondary.
pub(crate) struct FastPath {
    pub(crate) tests: usize,
    pub(crate) all_free: bool,
}

/// Culls and prepares the secondaries into `prepared`; with `preferred` (a point box), runs
/// the fast path too, writing each test into `results` (a secondary it did not reach keeps
/// its result).
pub(crate) fn cull_and_try<'s>(
    agent: &Agent,
    secondaries: &[Secondary<'s>],
    config: &Config,
    prepared: &mut [Option<Prepared<'s>>],
    results: &mut [SecondaryResult],
    preferred: Option<&CommandBox>,
) -> Result<FastPath, Error> {
    let horizon = config.horizon;
    // The factor 1.000001 (1 + 2^-20 = 1 + 8ε in `f32`) exceeds the relative error of the
    // products and sums below (at most 7 roundings of ε/2 for the squared reach) in both
    // precisions.
    let primary_reach = IBox3::centered(agent.state.position, agent.limits.speed_max * horizon * 1.000001);
    // An executed command may be `speed` faster, and the body off its path by the inflation:
    // both widen the primary's reach (exact execution: 0, the bounds unchanged).
    let e = &config.execution;
    let slack = execution_inflation(agent, config, agent.limits.speed_max + e.speed)
        .map_or(0.0, |i| (e.speed * horizon + i) * 1.000001);
    let primary_reach = if slack > 0.0 { primary_reach + IBox3::centered(Vec3::ZERO, slack) } else { primary_reach };
    let far = |s: &Secondary| {
        let reach = (agent.radius + s.radius + config.margin) * 1.000001;
        s.coarse_bounds(horizon).is_some_and(|b| (primary_reach - b).norm2_lower() > reach * reach)
    };
    let motion = preferred.map(|b| primary_motion(agent, b, config));
    // The inflation of the contact distances, for the executed speeds of the preferred command.
    let inflation = preferred.and_then(|b| execution_inflation(agent, config, executed(b, e).speed.hi));
    let mut fast = FastPath { tests: 0, all_free: motion.is_some() };
    let mut deferred = false;
    for (j, (slot, s)) in prepared.iter_mut().zip(secondaries).enumerate() {
        if far(s) {
            *slot = None;
            if fast.all_free {
                results[j].test = Inclusion::Free;
            }
            continue;
        }
        let reach = inflated(contact_distance(agent.radius, s.radius, config.margin), inflation);
        let motion = motion.as_ref().filter(|_| fast.all_free);
        if let (Some(m), Some(ball)) = (motion, s.reach_ball()) {
            if free_of_reach_ball(m, &ball, reach, m.test_horizon(horizon, s.watched_at_rest())) {
                // Its preparation's errors are still reported.
                s.check_horizon(horizon)?;
                *slot = None;
                deferred = true;
                fast.tests += 1;
                results[j].test = Inclusion::Free;
                continue;
            }
        }
        s.prepare_into(horizon, slot)?;
        if let (Some(m), Some(p)) = (motion, slot.as_ref()) {
            // Only `Free` is kept: when the fast path fails, the method's tests replace every result.
            let test = test_free_or_not(m, p, reach, horizon, config.time);
            fast.tests += 1;
            results[j].test = test;
            fast.all_free = test.is_free();
        }
    }
    if deferred && !fast.all_free {
        // The full method tests every kept secondary: prepare those the fast path skipped.
        for (slot, s) in prepared.iter_mut().zip(secondaries) {
            if slot.is_none() && !far(s) {
                s.prepare_into(horizon, slot)?;
            }
        }
    }
    Ok(fast)
}
