//! The cooperative protocol (`docs/cooperative.md`): rounds of local priority within a step.
//!
//! Each cooperative agent gets a priority from a hash of (seed, id, step), so no agent always
//! yields. In a round, an agent decides once every cooperative neighbour of higher priority
//! has decided; it then sees those as sharing their command, and the undecided ones as
//! random within one step of their limits. A round is one parallel map over the ready
//! agents, reading only what earlier rounds shared, so the result does not depend on the
//! thread count. The last allowed round decides every agent left (still sound: an undecided
//! neighbour is treated as random).

use crate::rng::{key, Purpose};
use intervade::Command;
use rayon::prelude::*;

/// Priority of `id` at `step`: greater decides first; ties broken by lower id.
fn priority(seed: u64, id: usize, step: usize) -> (u64, core::cmp::Reverse<usize>) {
    (key(seed, Purpose::Priority, id as u64, step as u64, 0), core::cmp::Reverse(id))
}

/// Runs the rounds over `members` (agent ids). `neighbours[i]`: the cooperative neighbours
/// of `i` (ids, members only). `decide(i, shared, last)` returns i's outcome and its command,
/// given the commands shared so far (indexed by id); `last` is set in the capped last round,
/// where undecided neighbours decide at the same time (so none can be assumed to yield).
/// Returns the outcomes and the round of each agent (by id), and the rounds used.
pub(crate) fn rounds<T: Send>(
    agent_count: usize,
    members: &[usize],
    neighbours: &[Vec<usize>],
    max_rounds: usize,
    (seed, step): (u64, usize),
    decide: impl Fn(usize, &[Option<Command>], bool) -> (T, Command) + Sync,
) -> (Vec<Option<T>>, Vec<usize>, usize) {
    let prio: Vec<_> = (0..agent_count).map(|i| priority(seed, i, step)).collect();
    let mut shared: Vec<Option<Command>> = vec![None; agent_count];
    let mut out: Vec<Option<T>> = (0..agent_count).map(|_| None).collect();
    let mut round_of = vec![0; agent_count];
    let mut pending: Vec<usize> = members.to_vec();
    let mut used = 0;
    while !pending.is_empty() {
        used += 1;
        let last = used >= max_rounds;
        let (ready, waiting): (Vec<usize>, Vec<usize>) = pending
            .iter()
            .partition(|&&i| last || neighbours[i].iter().all(|&j| shared[j].is_some() || prio[j] < prio[i]));
        let decided: Vec<(T, Command)> = ready.par_iter().map(|&i| decide(i, &shared, last)).collect();
        for (i, (t, c)) in ready.into_iter().zip(decided) {
            shared[i] = Some(c);
            out[i] = Some(t);
            round_of[i] = used;
        }
        pending = waiting;
    }
    (out, round_of, used)
}
