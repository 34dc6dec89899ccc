//! The priority rounds of the façade (`docs/swarm.md`): within one decision step, an agent
//! decides once every cooperative neighbour of higher priority that it waits for has
//! decided. A round is one parallel map over the ready agents, reading only what earlier
//! rounds published, so the result does not depend on the thread count. The last allowed
//! round decides every agent left.

use rayon::prelude::*;

/// Runs the rounds over agents `0..n`. `waiting[k]`: the agents `k` waits for.
/// `decide(board, k, last)` decides agent `k` from what was published on `board`;
/// `publish(board, k, out)` makes its outcome visible to the next rounds. Returns the round
/// of each agent, the rounds used and the CPU seconds spent in `decide`.
pub(crate) fn rounds<B: Sync, T: Send>(
    board: &mut B,
    waiting: &[Vec<usize>],
    max_rounds: usize,
    decide: impl Fn(&B, usize, bool) -> T + Sync,
    mut publish: impl FnMut(&mut B, usize, T),
) -> (Vec<usize>, usize, f64) {
    let n = waiting.len();
    let mut done = vec![false; n];
    let mut round_of = vec![0; n];
    let mut pending: Vec<usize> = (0..n).collect();
    let (mut used, mut cpu) = (0, 0.0);
    while !pending.is_empty() {
        used += 1;
        let last = used >= max_rounds;
        let (ready, rest): (Vec<usize>, Vec<usize>) =
            pending.iter().partition(|&&k| last || waiting[k].iter().all(|&j| done[j]));
        let started = crate::cpu::process_cpu_seconds();
        let decided: Vec<T> = {
            let board = &*board;
            ready.par_iter().map(|&k| decide(board, k, last)).collect()
        };
        cpu += crate::cpu::process_cpu_seconds() - started;
        for (k, out) in ready.into_iter().zip(decided) {
            done[k] = true;
            round_of[k] = used;
            publish(board, k, out);
        }
        pending = rest;
    }
    (round_of, used, cpu)
}
