//! Continuous-time collision accounting per step (docs/design.md §7) and the run's summary.
//!
//! During a step every agent moves from `p` to `p + v·dt`. For each pair with a cooperative
//! agent whose paths can come within reach, the least distance over the step is exact, from
//! the simulator's own geometry (not the core's, which the proofs use; see [`crate::geometry`]):
//! the closest approach of the two straight-line motions (agent–agent), the distance from the
//! agent's path to the sphere's centre (agent–sphere), or the segment–box distance
//! (agent–box). A pair is in contact during a step when that distance is below
//! `rho_i + rho_j`; a collision is counted once per episode (the pair was not in
//! contact the step before); a guarantee violation is counted per pair-step in contact that
//! a proof in force covered (`AgentDecision::covers`): this step's proved-free decision, or
//! under `Continuation::Stop` the last one while the agent brakes on fallbacks, and none while
//! it is at rest ([`KeptProofs`]).
//!
//! Each new episode gives each controlled agent in it a verdict: at fault if it moved during
//! the step the episode began, not at fault if it was at rest. The other excuse,
//! moving under a proof that the other broke its declared limits, never applies here: every
//! mover keeps its declared model, and `[config.actual_execution]` beyond the declared
//! execution applies to every robot alike, so a robot hit then broke its own model too and
//! stays at fault.

use crate::geometry::{moving_points_distance, segment_box_distance, segment_point_distance};
use crate::metrics::{quantile, Metrics};
use crate::simulation::{SimAgent, Simulation};
use crate::spec::{AgentKind, Shape};
use intervade::Vec3;
use intervade_swarm::grid::Grid;
use intervade_swarm::AgentDecision;
use rayon::prelude::*;
use std::collections::HashSet;

/// Running totals of a simulation.
#[derive(Default)]
pub(crate) struct Totals {
    pub(crate) collisions: usize,
    pub(crate) violations: usize,
    pub(crate) at_fault: usize,
    pub(crate) not_at_fault: usize,
    pub(crate) min_separation: Option<f64>,
    pub(crate) fallbacks: usize,
    pub(crate) cap_hits: usize,
    pub(crate) rounds_sum: usize,
    pub(crate) rounds_max: usize,
    pub(crate) decision_us: Vec<f32>,
    pub(crate) wall_time_s: f64,
    pub(crate) contacts: HashSet<(usize, usize)>,
    /// Proofs still in force under `Continuation::Stop`.
    pub(crate) kept_proofs: KeptProofs,
    /// CPU time by phase, summed over the steps.
    pub(crate) cpu: StepCpu,
    /// Decisions made (cooperative agent-steps).
    pub(crate) agent_steps: usize,
}

/// CPU seconds of one step (or of all steps) by phase: the façade's three
/// ([`intervade_swarm::PhaseCpu`]), the simulator's own work, and the accounting.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct StepCpu {
    pub(crate) broad_phase_s: f64,
    pub(crate) protocol_s: f64,
    pub(crate) decisions_s: f64,
    pub(crate) simulator_s: f64,
    pub(crate) accounting_s: f64,
}

impl StepCpu {
    pub(crate) fn add(&mut self, o: &StepCpu) {
        self.broad_phase_s += o.broad_phase_s;
        self.protocol_s += o.protocol_s;
        self.decisions_s += o.decisions_s;
        self.simulator_s += o.simulator_s;
        self.accounting_s += o.accounting_s;
    }
}

/// One pair in contact during a step (what the replay file's contact events show).
pub(crate) struct PairContact {
    pub(crate) pair: (usize, usize),
    /// A proof in force covered the pair: a guarantee violation.
    pub(crate) violation: bool,
    /// The pair was not in contact the step before: a new episode.
    pub(crate) new: bool,
    /// The controlled agents of a new episode that moved during the step (at fault), and
    /// those at rest (not at fault); empty when the episode is not new.
    pub(crate) at_fault: Vec<usize>,
    pub(crate) not_at_fault: Vec<usize>,
}

/// What one step's accounting found.
pub(crate) struct StepContacts {
    pub(crate) contacts: HashSet<(usize, usize)>,
    /// The pairs of `contacts`, in the order found (deterministic, unlike the set's).
    pub(crate) pairs: Vec<PairContact>,
    pub(crate) new_collisions: usize,
    pub(crate) violations: usize,
    /// Verdicts on the controlled agents of the new episodes.
    pub(crate) at_fault: usize,
    pub(crate) not_at_fault: usize,
    pub(crate) min_separation: Option<f64>,
}

fn min_opt(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(x), Some(y)) => Some(x.min(y)),
        (x, None) => x,
        (None, y) => y,
    }
}

/// Under `Continuation::Stop`, each controlled agent's last proved-free decision, kept while
/// it brakes on fallbacks: that proof covered its command and then braking to rest, which
/// `Fallback::Brake` carries out, so it stays in force until the agent is at rest. Empty
/// (never kept) under `Hold` and `Brake`, whose proofs end with their step.
#[derive(Default)]
pub(crate) struct KeptProofs {
    stop: bool,
    last: Vec<Option<AgentDecision>>,
}

impl KeptProofs {
    /// Kept proofs for a run whose continuation braking to rest is `stop`.
    pub(crate) fn new(stop: bool) -> Self {
        Self { stop, last: Vec::new() }
    }

    /// Per agent, the decision whose proof is in force this step: this step's, or the kept
    /// one when this step's is a fallback and the agent still moves (`velocity` over the step).
    /// Under `Stop` none while the agent is at rest: its proofs end there (a contact then
    /// finds it still, which passive safety allows).
    pub(crate) fn in_force<'a>(
        &'a self,
        decided: &[Option<&'a AgentDecision>],
        velocity: &[Vec3],
    ) -> Vec<Option<&'a AgentDecision>> {
        decided
            .iter()
            .enumerate()
            .map(|(i, &d)| match (d, self.last.get(i)) {
                _ if self.stop && velocity[i].norm() == 0.0 => None,
                (Some(now), Some(Some(kept))) if self.continues(now, velocity[i]) => Some(kept),
                _ => d,
            })
            .collect()
    }

    /// Keeps this step's proved-free decisions, and the kept ones that stay in force.
    pub(crate) fn update(&mut self, decided: &[Option<&AgentDecision>], velocity: &[Vec3]) {
        if !self.stop {
            return;
        }
        self.last.resize(decided.len(), None);
        for (i, d) in decided.iter().enumerate() {
            match d {
                Some(now) if now.proved_free => self.last[i] = Some((*now).clone()),
                Some(now) if self.continues(now, velocity[i]) => {}
                _ => self.last[i] = None,
            }
        }
    }

    /// Whether a kept proof stays in force through a step decided `now` at `velocity`: a
    /// fallback while the agent has not come to rest.
    fn continues(&self, now: &AgentDecision, velocity: Vec3) -> bool {
        self.stop && now.fallback && !now.proved_free && velocity.norm() > 0.0
    }
}

/// Whether the proof of agent `i` covers its pair with `j`: `i`'s command was proved free
/// and `j` was not taken as yielding (then `j`'s decision covers the pair).
fn covers(decided: &[Option<&AgentDecision>], i: usize, j: usize) -> bool {
    decided[i].is_some_and(|d| d.covers(j as u64))
}

/// Per cooperative agent: least separation ratio, and pairs in contact with a violation flag.
type AgentContacts = (Option<f64>, Vec<((usize, usize), bool)>);

/// Least distance during the step between agent `a` (velocity `va`) and `b` (`vb`): between
/// centres, or to a box's surface (radius 0).
pub(crate) fn pair_distance(a: &SimAgent, va: Vec3, b: &SimAgent, vb: Vec3, dt: f64) -> f64 {
    let p = a.state.position;
    match b.kind {
        AgentKind::Static(Shape::Aabb { min, max }) => segment_box_distance(p, p + va * dt, min, max),
        AgentKind::Static(Shape::Sphere) => segment_point_distance(p, p + va * dt, b.state.position),
        _ => moving_points_distance(p, va, b.state.position, vb, dt),
    }
}

/// Checks the step about to be taken: `velocity[i]` held by agent `i` for `dt`;
/// `decided` holds each cooperative agent's decision in force ([`KeptProofs::in_force`]),
/// which says which pairs its proof covers.
pub(crate) fn check_step(
    agents: &[SimAgent],
    velocity: &[Vec3],
    decided: &[Option<&AgentDecision>],
    dt: f64,
    previous: &HashSet<(usize, usize)>,
) -> StepContacts {
    let movers = || agents.iter().filter(|a| !a.is_static());
    let r_max = movers().map(|a| a.radius).fold(0.0, f64::max);
    let v_max = movers().map(|a| velocity[a.id].norm()).fold(0.0, f64::max);
    // Pairs farther apart than this cannot come within 2·r_max during the step: skip them,
    // keeping a margin so the separation ratio is measured near contact too.
    let range = 2.0 * r_max + 2.0 * v_max * dt + 1.0;
    let positions: Vec<_> = agents.iter().map(|a| a.state.position).collect();
    let grid = Grid::build(&positions, movers().map(|a| a.id), range);
    let obstacles: Vec<&SimAgent> = agents.iter().filter(|a| a.is_static()).collect();
    let per_agent: Vec<AgentContacts> = agents
        .par_iter()
        .filter(|a| a.is_cooperative())
        .map(|a| {
            let i = a.id;
            let mut min_ratio = None;
            let mut hits = Vec::new();
            let mut visit = |b: &SimAgent| {
                let sum = a.radius + b.radius;
                let d = pair_distance(a, velocity[i], b, velocity[b.id], dt);
                if sum > 0.0 {
                    min_ratio = min_opt(min_ratio, Some(d / sum));
                }
                if d < sum {
                    let coop = b.is_cooperative();
                    let violation = covers(decided, i, b.id) || (coop && covers(decided, b.id, i));
                    hits.push(((i.min(b.id), i.max(b.id)), violation));
                }
            };
            grid.for_each_near(a.state.position, range, |j| {
                let b = &agents[j];
                let counted_by_other = b.is_cooperative() && j < i;
                if j != i && !counted_by_other && (b.state.position - a.state.position).norm() <= range {
                    visit(b);
                }
            });
            let reach = a.radius + velocity[i].norm() * dt + 1.0;
            for o in &obstacles {
                let (q, r) = obstacle_closest(o, a.state.position);
                if (q - a.state.position).norm() - r <= reach {
                    visit(o);
                }
            }
            (min_ratio, hits)
        })
        .collect();
    let mut out = StepContacts {
        contacts: HashSet::new(),
        pairs: Vec::new(),
        new_collisions: 0,
        violations: 0,
        at_fault: 0,
        not_at_fault: 0,
        min_separation: None,
    };
    for (ratio, hits) in per_agent {
        out.min_separation = min_opt(out.min_separation, ratio);
        for (pair, violation) in hits {
            if out.contacts.insert(pair) {
                out.violations += usize::from(violation);
                let new = !previous.contains(&pair);
                let mut contact = PairContact { pair, violation, new, at_fault: Vec::new(), not_at_fault: Vec::new() };
                if new {
                    out.new_collisions += 1;
                    for k in [pair.0, pair.1].into_iter().filter(|&k| agents[k].is_cooperative()) {
                        if velocity[k].norm() > 0.0 {
                            contact.at_fault.push(k);
                        } else {
                            contact.not_at_fault.push(k);
                        }
                    }
                    out.at_fault += contact.at_fault.len();
                    out.not_at_fault += contact.not_at_fault.len();
                }
                out.pairs.push(contact);
            }
        }
    }
    out
}

/// The run's summary so far.
pub(crate) fn summarise(sim: &Simulation) -> Metrics {
    let t = &sim.totals;
    let coop: Vec<&SimAgent> = sim.agents.iter().filter(|a| a.is_cooperative()).collect();
    let reached: Vec<&&SimAgent> = coop.iter().filter(|a| a.reached_at.is_some()).collect();
    let ratios: Vec<f64> = reached
        .iter()
        .filter_map(|a| {
            let straight = (a.goal? - a.start).norm();
            (straight > 0.0).then(|| a.path_length_at_reach.unwrap_or(a.path_length) / straight)
        })
        .collect();
    let mut us = t.decision_us.clone();
    let steps = sim.steps_done;
    // µs per decision made.
    let per = |s: f64| if t.agent_steps == 0 { 0.0 } else { s * 1e6 / t.agent_steps as f64 };
    let c = &t.cpu;
    Metrics {
        method: sim.config.method.name().to_string(),
        scenario: sim.scenario.clone(),
        agents: sim.agents.iter().filter(|a| !a.is_static()).count(),
        steps,
        collisions: t.collisions,
        guarantee_violations: t.violations,
        at_fault_contacts: t.at_fault,
        not_at_fault_contacts: t.not_at_fault,
        min_separation_ratio: t.min_separation,
        reached_fraction: if coop.is_empty() { 0.0 } else { reached.len() as f64 / coop.len() as f64 },
        reached: reached.len(),
        makespan_s: reached.iter().filter_map(|a| a.reached_at).fold(0.0, f64::max),
        path_ratio: (!ratios.is_empty()).then(|| ratios.iter().sum::<f64>() / ratios.len() as f64),
        empty_free_set_steps: t.fallbacks,
        us_per_agent_step_median: quantile(&mut us, 0.5),
        us_per_agent_step_p99: quantile(&mut us, 0.99),
        wall_time_s: t.wall_time_s,
        cpu_us_per_agent_step: per(c.broad_phase_s + c.protocol_s + c.decisions_s + c.simulator_s),
        cpu_us_broad_phase: per(c.broad_phase_s),
        cpu_us_protocol: per(c.protocol_s),
        cpu_us_decisions: per(c.decisions_s),
        cpu_us_simulator: per(c.simulator_s),
        cpu_us_accounting: per(c.accounting_s),
        neighbour_cap_hits: t.cap_hits,
        rounds_max: t.rounds_max,
        rounds_mean: if steps == 0 { 0.0 } else { t.rounds_sum as f64 / steps as f64 },
    }
}

/// Closest point of a static obstacle to `p`, and the obstacle's own radius.
pub(crate) fn obstacle_closest(o: &SimAgent, p: Vec3) -> (Vec3, f64) {
    match o.kind {
        AgentKind::Static(Shape::Aabb { min, max }) => {
            let c = Vec3::new(p.x.clamp(min.x, max.x), p.y.clamp(min.y, max.y), p.z.clamp(min.z, max.z));
            (c, 0.0)
        }
        _ => (o.state.position, o.radius),
    }
}

#[cfg(test)]
mod tests {
    use super::KeptProofs;
    use intervade::{Command, Vec3};
    use intervade_swarm::{Against, AgentDecision, Model};

    /// Agent 0's decision: proved free against agent 1 taken as `model`, or a fallback.
    fn decision(proved_free: bool, model: Model) -> AgentDecision {
        AgentDecision {
            id: 0,
            command: Command::new(1.0, 0.0, 0.0),
            proved_free,
            fallback: !proved_free,
            round: 1,
            against: vec![Against { id: 1, model }],
            capped: false,
            tests: 0,
            micros: 0.0,
        }
    }

    /// Whether agent 0's proof in force this step covers agent 1, then the step is kept.
    fn step(kept: &mut KeptProofs, now: &AgentDecision, speed: f64) -> bool {
        let velocity = [Vec3::new(speed, 0.0, 0.0)];
        let covered = kept.in_force(&[Some(now)], &velocity)[0].is_some_and(|d| d.covers(1));
        kept.update(&[Some(now)], &velocity);
        covered
    }

    #[test]
    fn under_stop_a_proof_covers_the_fallbacks_after_it_until_rest() {
        let (proved, fallback) = (decision(true, Model::Committed), decision(false, Model::Committed));
        let mut kept = KeptProofs::new(true);
        assert!(!step(&mut kept, &fallback, 1.0), "no proof yet");
        assert!(step(&mut kept, &proved, 1.0));
        assert!(step(&mut kept, &fallback, 0.5), "braking on the fallback after the proof");
        assert!(step(&mut kept, &fallback, 0.25), "still braking");
        assert!(!step(&mut kept, &fallback, 0.0), "at rest: the proof ended");
        assert!(!step(&mut kept, &fallback, 0.5), "moving again after rest: no proof in force");
        assert!(!step(&mut kept, &proved, 0.0), "a proof at rest covers no contact: it ends at rest");
        assert!(step(&mut kept, &proved, 1.0));
        assert!(step(&mut kept, &fallback, 0.5));
    }

    #[test]
    fn a_kept_proof_covers_what_it_covered() {
        let mut kept = KeptProofs::new(true);
        assert!(!step(&mut kept, &decision(true, Model::Yielding), 1.0), "the yielding one's decision covers it");
        assert!(!step(&mut kept, &decision(false, Model::Committed), 0.5));
    }

    #[test]
    fn under_hold_and_brake_a_proof_ends_with_its_step() {
        let (proved, fallback) = (decision(true, Model::Committed), decision(false, Model::Committed));
        let mut kept = KeptProofs::new(false);
        assert!(step(&mut kept, &proved, 1.0));
        assert!(!step(&mut kept, &fallback, 0.5));
    }
}
