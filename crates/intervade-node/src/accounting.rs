//! The fleet's continuous-time accounting, from every node's true path and decisions
//! (the simulator's own geometry, not the proof's): contacts, guarantee violations, arrivals.
//!
//! Two paths are straight between the union of their breakpoints, so the least distance of a
//! pair over each such piece is exact (`moving_points_distance`). A pair is in contact on a
//! piece when it is below the sum of radii; a contact episode is a run of such pieces. A piece
//! in contact is a guarantee violation when a decision of either robot covers it: proved free,
//! applied as decided,
//! in force (its last decision at or before the piece's start), and the piece starts
//! within that decision's horizon.
//!
//! Each episode gives each of its two robots a verdict on the piece where it began: not at
//! fault if the robot was at rest, or if it moved under a decision covering the pair while
//! the other is the liar (`NodeSettings::lie`: it broke what its messages declared); at
//! fault otherwise.

use crate::record::NodeLog;
use crate::trajectory::{segment_at, Segment};
use intervade_sim::geometry::moving_points_distance;
use serde::{Deserialize, Serialize};

/// What a fleet run shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FleetOutcome {
    /// Robots.
    pub robots: usize,
    /// Contact episodes (pairs closer than the sum of radii).
    pub collisions: usize,
    /// Contact episodes during which a proved-free decision of either robot was in force.
    pub violations: usize,
    /// Verdicts, two per episode: the robot moved when it began (and not under a proof
    /// that the liar broke).
    pub at_fault_contacts: usize,
    /// It was at rest, or moved under a proof that the other, the liar, broke.
    pub not_at_fault_contacts: usize,
    /// Least distance over the sum of radii (`> 1`: never touched).
    pub min_separation: f64,
    /// Robots home.
    pub reached: usize,
    /// When the last robot got home (s after the start), if all did.
    pub makespan: Option<f64>,
    /// Decisions, and those where nothing was proved free.
    pub decisions: usize,
    pub fallbacks: usize,
    /// Messages sent per robot per second, and bytes per message (means).
    pub messages_per_robot_second: f64,
    pub bytes_per_message: f64,
    /// Messages lost by the fault injector, over those received from the wire.
    pub loss_seen: f64,
}

/// Accounts for `logs`, run from true time `start` to `end`; `horizon`: the proofs' look-ahead.
pub fn account(logs: &[NodeLog], start: f64, end: f64, horizon: f64) -> FleetOutcome {
    let mut out = FleetOutcome { robots: logs.len(), min_separation: f64::INFINITY, ..FleetOutcome::default() };
    for (i, a) in logs.iter().enumerate() {
        for b in &logs[i + 1..] {
            let pair = account_pair(a, b, start, end, horizon);
            out.collisions += pair.episodes;
            out.violations += pair.violations;
            out.at_fault_contacts += pair.at_fault;
            out.not_at_fault_contacts += 2 * pair.episodes - pair.at_fault;
            out.min_separation = out.min_separation.min(pair.least / (a.radius + b.radius));
        }
    }
    out.reached = logs.iter().filter(|l| l.reached_at.is_some()).count();
    out.makespan = if out.reached == logs.len() {
        logs.iter().filter_map(|l| l.reached_at).map(|t| t - start).reduce(f64::max)
    } else {
        None
    };
    out.decisions = logs.iter().map(|l| l.decisions.len()).sum();
    out.fallbacks = logs.iter().map(|l| l.decisions.iter().filter(|d| d.fallback).count()).sum();
    let sent: u64 = logs.iter().map(|l| l.traffic.sent).sum();
    let bytes: u64 = logs.iter().map(|l| l.traffic.sent_bytes).sum();
    let (kept, lost): (u64, u64) =
        logs.iter().fold((0, 0), |(k, d), l| (k + l.traffic.received, d + l.traffic.dropped));
    let robot_seconds = logs.len() as f64 * (end - start);
    out.messages_per_robot_second = if robot_seconds > 0.0 { sent as f64 / robot_seconds } else { 0.0 };
    out.bytes_per_message = if sent > 0 { bytes as f64 / sent as f64 } else { 0.0 };
    out.loss_seen = if kept + lost > 0 { lost as f64 / (kept + lost) as f64 } else { 0.0 };
    out
}

/// What one pair shows.
struct PairAccount {
    /// Contact episodes.
    episodes: usize,
    /// Episodes with a covered piece.
    violations: usize,
    /// Verdicts at fault (of the `2 · episodes`).
    at_fault: usize,
    /// Least distance.
    least: f64,
}

/// One pair's episodes, violations, verdicts and least distance.
fn account_pair(a: &NodeLog, b: &NodeLog, start: f64, end: f64, horizon: f64) -> PairAccount {
    let mut cuts: Vec<f64> = a.path.iter().chain(&b.path).map(|s| s.time).filter(|&t| t > start && t < end).collect();
    cuts.push(start);
    cuts.push(end);
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let sum = a.radius + b.radius;
    let (mut episodes, mut violations, mut at_fault, mut least) = (0, 0, 0, f64::INFINITY);
    let (mut touching, mut covered) = (false, false);
    for w in cuts.windows(2) {
        let (t0, t1) = (w[0], w[1]);
        let (Some(sa), Some(sb)) = (segment_at(&a.path, t0), segment_at(&b.path, t0)) else { continue };
        let d = moving_points_distance(sa.position_at(t0), sa.velocity, sb.position_at(t0), sb.velocity, t1 - t0);
        least = least.min(d);
        let contact = d < sum;
        if contact && !touching {
            episodes += 1;
            covered = false;
            let moving = |s: &Segment| s.velocity.norm() > 0.0;
            let excused = |r: &NodeLog, o: &NodeLog| o.settings.lie && covers(r, o.id, t0, horizon);
            at_fault += usize::from(moving(sa) && !excused(a, b)) + usize::from(moving(sb) && !excused(b, a));
        }
        if contact && !covered && (covers(a, b.id, t0, horizon) || covers(b, a.id, t0, horizon)) {
            covered = true;
            violations += 1;
        }
        touching = contact;
    }
    PairAccount { episodes, violations, at_fault, least }
}

/// Whether `log`'s decision in force at `t` covers the pair with `other`.
fn covers(log: &NodeLog, other: u64, t: f64, horizon: f64) -> bool {
    let i = log.decisions.partition_point(|d| d.time <= t);
    let Some(d) = i.checked_sub(1).map(|i| &log.decisions[i]) else { return false };
    // A decision proves the command it decided, not another one applied (a lying node's).
    d.proved_free
        && d.applied == d.command
        && t < d.time + horizon
        && !d.against.iter().any(|s| s.id == other && s.model == intervade_swarm::Model::Yielding)
}

#[cfg(test)]
mod tests {
    use super::account;
    use crate::node::NodeSettings;
    use crate::record::{DecisionRecord, NodeLog};
    use crate::trajectory::Segment;
    use intervade::{Command, Vec3};

    /// Robot `id` of radius 0.5 from `position` at `velocity` from time 0, its decision then
    /// proved free (or not) and applied as decided; a liar if `lie`.
    fn robot(id: u64, position: Vec3, velocity: Vec3, proved_free: bool, lie: bool) -> NodeLog {
        let settings =
            NodeSettings { clock_offset: 0.0, own_offset: 0.0, position_noise: 0.0, tolerance: 0.5, lie, seed: 1 };
        let mut log = NodeLog::new(id, 0.5, position, settings);
        log.path.push(Segment { time: 0.0, position, velocity });
        let command = Command::from_velocity(velocity);
        log.decisions.push(DecisionRecord {
            time: 0.0,
            clock: 0.0,
            command,
            applied: command,
            proved_free,
            fallback: !proved_free,
            against: Vec::new(),
            tests: 0,
            micros: 0.0,
        });
        log
    }

    /// (at fault, not at fault) of robot 1 driving at 2 m/s into robot 0, which holds
    /// `velocity_0` from the origin.
    fn verdicts(velocity_0: Vec3, proved_0: bool, liar_1: bool) -> (usize, usize) {
        let logs = [
            robot(0, Vec3::ZERO, velocity_0, proved_0, false),
            robot(1, Vec3::new(-5.0, 0.0, 0.0), Vec3::new(2.0, 0.0, 0.0), false, liar_1),
        ];
        let out = account(&logs, 0.0, 10.0, 20.0);
        assert_eq!(out.collisions, 1, "{out:?}");
        (out.at_fault_contacts, out.not_at_fault_contacts)
    }

    #[test]
    fn a_robot_at_rest_is_not_at_fault() {
        assert_eq!(verdicts(Vec3::ZERO, true, false), (1, 1));
    }

    #[test]
    fn a_robot_moving_under_a_proof_the_liar_broke_is_not_at_fault() {
        let slow = Vec3::new(0.0, 0.1, 0.0);
        assert_eq!(verdicts(slow, true, true), (1, 1), "the liar alone is at fault");
        assert_eq!(verdicts(slow, true, false), (2, 0), "no liar: both moved");
        assert_eq!(verdicts(slow, false, true), (2, 0), "no proof in force: both moved");
    }
}
