//! The interval methods: the intervade core on the sensed neighbourhood.

use super::anticipation::Anticipation;
use super::secondaries::secondary;
use super::Context;
use crate::config::{MethodKind, Preference, SimConfig};
use crate::error::SimError;
use intervade::decide::{Buffers, SecondaryResult};
use intervade::inclusion::TimeBisection;
use intervade::{Command, CommandBox, Config, Method, Secondary, Strategy};

/// The core's configuration for the run's interval method.
pub(crate) fn core_config(c: &SimConfig) -> Config {
    let p = &c.interval;
    let method = match c.method {
        MethodKind::Seed => Method::Seed { steps: p.steps },
        MethodKind::Paving => Method::Paving { eps: p.eps, max_boxes: p.max_boxes },
        _ => Method::Bisect { steps: p.steps },
    };
    Config {
        dt: c.dt,
        horizon: c.horizon,
        continuation: p.continuation,
        margin: c.margin,
        method,
        strategy: c.strategy,
        fallback: p.fallback,
        time: TimeBisection { max_slices: p.time_slices },
        grid: p.grid,
        refine: p.refine,
    }
}

/// Agent `i`'s decision: (command, proved free, fallback used).
pub(crate) fn decide(
    ctx: &Context,
    i: usize,
    shared: &[Option<Command>],
    assume_yield: bool,
) -> Result<(Command, bool, bool), SimError> {
    let near = &ctx.near[i];
    let with_buffer = |buffer: f64| -> Result<Vec<Secondary>, SimError> {
        let ids = near.interacting.iter().chain(&near.obstacles);
        ids.map(|&j| secondary(ctx, i, j, shared, assume_yield, buffer)).collect()
    };
    let secondaries = with_buffer(ctx.config.interval.buffer)?;
    let n = secondaries.len();
    let boxes = if ctx.config.method == MethodKind::Paving { ctx.config.interval.max_boxes } else { 0 };
    let empty = CommandBox::point(Command::new(0.0, 0.0, 0.0));
    let (mut prepared, mut results) = (vec![None; n], vec![SecondaryResult::default(); n]);
    let (mut free, mut stack) = (vec![empty; boxes], vec![empty; boxes]);
    let buffers = Buffers { prepared: &mut prepared, results: &mut results, free: &mut free, stack: &mut stack };
    let config = core_config(ctx.config);
    let agent = ctx.core_agent(i);
    let preferred = match ctx.config.interval.preference {
        Preference::Goal => ctx.preferred(i),
        Preference::Orca => crate::limits::clamp_velocity(
            &agent,
            super::orca::velocity(ctx, i, ctx.config.interval.buffer),
            ctx.config.dt,
        ),
    };
    let anticipate = ctx.config.interval.anticipation > 0.0
        && config.strategy == Strategy::GoalDirected
        && ctx.config.interval.preference == Preference::Goal;
    let look_ahead = anticipate.then(|| Anticipation::new(ctx, i, shared));
    let cost = look_ahead.as_ref().map(|a| move |c: &Command| a.cost(c));
    let cost = cost.as_ref().map(|f| f as &dyn Fn(&Command) -> f64);
    let mut d = intervade::decide_with(&agent, &preferred, &secondaries, &config, buffers, cost)
        .map_err(|e| SimError::core(&format!("agents[{i}].decision"), e))?;
    if d.fallback.is_some() && ctx.config.interval.buffer > 0.0 {
        let secondaries = with_buffer(0.0)?;
        let buffers = Buffers { prepared: &mut prepared, results: &mut results, free: &mut free, stack: &mut stack };
        d = intervade::decide_with(&agent, &preferred, &secondaries, &config, buffers, cost)
            .map_err(|e| SimError::core(&format!("agents[{i}].decision"), e))?;
    }
    Ok((d.command, d.proved_free, d.fallback.is_some()))
}
