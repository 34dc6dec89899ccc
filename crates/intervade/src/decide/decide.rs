//! The façade: one primary, its secondaries, a configuration → one command (docs/design.md §5).

use super::candidates::{braking, for_each_box_candidate, for_each_paving_candidate, free_of_boxes, outside};
use super::fallback::most_clear;
use super::fast_path::cull_and_try;
use super::problem::Problem;
use super::stop::check_stop;
use super::strategy_cost::{builtin_cost, CostContext};
use super::{Buffers, Config, Decision, Fallback, Method, SecondaryResult};
use crate::collision::{bisect_pieces, pave, seed_collision_box, Active, Pieces};
use crate::error::{finite, yaw, Error};
use crate::inclusion::BrakingMemo;
use crate::interval::Inclusion;
use crate::model::{Agent, Command, CommandBox};
use crate::real::Real;
use crate::secondary::{Motion, Secondary};

/// Chooses the next command of `agent` by `config.strategy`.
///
/// `preferred` is the command the agent would take with nobody around (e.g.
/// [`Command::toward`] its goal). The buffers must hold at least one slot per secondary.
pub fn decide<'s>(
    agent: &Agent,
    preferred: &Command,
    secondaries: &[Secondary<'s>],
    config: &Config,
    buffers: Buffers<'_, 's>,
) -> Result<Decision, Error> {
    decide_with(agent, preferred, secondaries, config, buffers, None)
}

/// As [`decide`], with a user-supplied cost (lower is better) replacing `config.strategy`.
pub fn decide_with<'s>(
    agent: &Agent,
    preferred: &Command,
    secondaries: &[Secondary<'s>],
    config: &Config,
    buffers: Buffers<'_, 's>,
    cost: Option<&dyn Fn(&Command) -> Real>,
) -> Result<Decision, Error> {
    config.validate()?;
    agent.validate()?;
    check_stop(&agent.limits, config)?;
    finite("preferred.speed", preferred.speed)?;
    yaw("preferred.yaw", preferred.yaw)?;
    finite("preferred.pitch", preferred.pitch)?;
    let n = secondaries.len();
    if n > buffers.prepared.len() || n > buffers.results.len() {
        return Err(Error::new("secondaries", "more secondaries than the buffers' capacity"));
    }
    // The admissible box's error is reported after the secondaries' (their preparation ran first).
    let admissible = agent.admissible(config.dt).map(|u| (u, u.clamp(preferred)));
    let results = &mut buffers.results[..n];
    // Fast path: the preferred command itself is proved free. No free set is computed, so
    // each result says so: its box is all of U and its test is the preferred command's.
    // Goal-directed without a user cost: the preferred command is what the choice wants most.
    let goal_directed = cost.is_none() && config.strategy == super::Strategy::GoalDirected;
    let preferred_box = admissible.as_ref().ok().filter(|_| goal_directed).map(|(u, target)| {
        for r in results.iter_mut() {
            (r.test, r.collision_box) = (Inclusion::Undecided, Some(*u));
            r.pieces.set_one(*u);
        }
        CommandBox::point(*target)
    });
    let fast = cull_and_try(agent, secondaries, config, &mut buffers.prepared[..n], results, preferred_box.as_ref())?;
    let (u, target) = admissible?;
    let mut decision = Decision {
        command: target,
        proved_free: fast.all_free,
        fallback: None,
        admissible: u,
        tests: fast.tests,
        free_boxes: 0,
        paving: None,
        preferred_free: fast.all_free,
    };
    if fast.all_free {
        return Ok(decision);
    }
    let current = u.clamp(&Command::new(agent.state.speed, agent.state.yaw, agent.state.pitch));
    let ctx = CostContext::new(preferred.velocity(), current.velocity());
    let score = |p: &Problem, c: &Command| match cost {
        Some(f) => f(c),
        None => builtin_cost(config.strategy, &ctx, c, || p.clearance(c, Real::NEG_INFINITY)),
    };

    // Many tests are coming: cache each secondary's enclosures of the first time slices.
    for p in buffers.prepared[..n].iter_mut().flatten() {
        p.cache_slices(config.horizon);
    }
    let mut braking_memo = config.continuation.brakes().then(BrakingMemo::new);
    let mut problem = Problem::new(agent, config, &u, &buffers.prepared[..n], braking_memo.as_mut());
    problem.tests = fast.tests;
    let mut best: Option<(Real, Command)> = None;
    let mut consider = |p: &Problem, c: Command| {
        let s = score(p, &c);
        if best.is_none_or(|(b, _)| s < b) {
            best = Some((s, c));
        }
    };
    match config.method {
        Method::Seed { steps } | Method::Bisect { steps } => {
            let seed = matches!(config.method, Method::Seed { .. });
            // Goal-directed, only the boxes that hold the preferred command are split
            // (`collision::pieces`).
            let focus = goal_directed.then_some(target);
            for (j, r) in results.iter_mut().enumerate() {
                let mut first = None;
                let mut test = |b: &CommandBox| {
                    let t = problem.test_one(b, j);
                    first.get_or_insert(t);
                    t
                };
                let pieces = if seed {
                    Pieces::one(seed_collision_box(&u, steps, &mut test))
                } else {
                    bisect_pieces(&u, steps, focus.as_ref(), &mut test)
                };
                *r = SecondaryResult::of_pieces(first.unwrap_or(Inclusion::Free), pieces);
            }
            for_each_box_candidate(&u, &target, &current, results, config.grid, |c| {
                if free_of_boxes(results, &c) {
                    consider(&problem, c);
                }
            });
            if config.refine && !seed {
                // A candidate inside some collision boxes may still be free: the boxes enclose
                // the collision sets. Test it alone against those secondaries, when it would
                // beat the best.
                for_each_box_candidate(&u, &target, &current, results, config.grid, |c| {
                    if free_of_boxes(results, &c) {
                        return;
                    }
                    let s = score(&problem, &c);
                    if best.is_some_and(|(b, _)| s >= b) {
                        return;
                    }
                    let inside = |j: usize| results[j].pieces.as_slice().iter().any(|b| !outside(b, &c));
                    if problem.free_of(&CommandBox::point(c), inside) {
                        best = Some((s, c));
                    }
                });
            }
        }
        Method::Paving { eps, max_boxes } => {
            // U's test against each secondary, reported per secondary, is the paving's first.
            let mut root = (Inclusion::Free, Active::NONE);
            for (j, r) in results.iter_mut().enumerate() {
                let test = problem.test_one(&u, j);
                *r = SecondaryResult { test, ..SecondaryResult::default() };
                root.0 = root.0.and(test);
                if !test.is_free() {
                    root.1.insert(j);
                }
            }
            let active = |j: usize| !results[j].test.is_free();
            let counts = pave(&u, eps, max_boxes, root, buffers.stack, buffers.free, &mut problem);
            decision.free_boxes = counts.free;
            decision.paving = Some(counts);
            let free = &buffers.free[..counts.free];
            for_each_paving_candidate(free, &target, |c| consider(&problem, c));
            if config.refine {
                // The commands a protocol relies on may lie in undecided boxes (braking sits
                // on an edge of U): test them on their own, when they would beat the best.
                // Braking while turning toward the target gets a stopped vehicle unstuck.
                let brake = braking(&u, &current);
                let turn = Command::new(u.speed.lo, target.yaw, target.pitch);
                for c in [target, current, brake, turn] {
                    let s = score(&problem, &c);
                    if free.iter().any(|b| b.contains(&c)) || best.is_some_and(|(b, _)| s >= b) {
                        continue;
                    }
                    if problem.free_of(&CommandBox::point(c), active) {
                        best = Some((s, c));
                    }
                }
            }
        }
    }
    decision.tests = problem.tests;
    if let Some((_, c)) = best {
        decision.command = c;
        decision.proved_free = true;
        return Ok(decision);
    }
    decision.fallback = Some(config.fallback);
    decision.command = match config.fallback {
        Fallback::Brake => braking(&u, &current),
        Fallback::MaxClearance => {
            let known = |j: usize| {
                matches!(secondaries[j].motion, Motion::Static(_) | Motion::ConstantVelocity(_) | Motion::Waypoints(_))
            };
            most_clear(&problem, &u, &target, &current, config.grid, known, |c| score(&problem, c))
        }
    };
    Ok(decision)
}
