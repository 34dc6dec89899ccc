//! What a node writes down: its true path, every decision, its arrival and its traffic
//! (the fleet's accounting reads these).

use crate::link::Traffic;
use crate::node::NodeSettings;
use crate::trajectory::Segment;
use intervade::{Command, Vec3};
use intervade_swarm::{Against, AgentDecision, Id};
use serde::{Deserialize, Serialize};

/// One decision of a node.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DecisionRecord {
    /// True time (s).
    pub time: f64,
    /// Its clock's reading then (the decision's `now`).
    pub clock: f64,
    /// The command decided (and announced).
    pub command: Command,
    /// The command applied to the body (differs only for a lying node).
    pub applied: Command,
    /// The command was proved free against every secondary of `against`.
    pub proved_free: bool,
    /// Nothing was proved free.
    pub fallback: bool,
    /// The secondaries and how each was taken.
    pub against: Vec<Against>,
    /// Inclusion tests.
    pub tests: usize,
    /// Wall time of the decision (µs).
    pub micros: f32,
}

impl DecisionRecord {
    /// The record of `d`, taken at true time `time`, clock `clock`, with `applied` applied.
    pub fn new(time: f64, clock: f64, d: &AgentDecision, applied: Command) -> Self {
        Self {
            time,
            clock,
            command: d.command,
            applied,
            proved_free: d.proved_free,
            fallback: d.fallback,
            against: d.against.clone(),
            tests: d.tests,
            micros: d.micros,
        }
    }
}

/// A node's whole run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NodeLog {
    /// The robot.
    pub id: Id,
    /// Its radius (m).
    pub radius: f64,
    /// Its goal.
    pub goal: Vec3,
    /// How it ran.
    pub settings: NodeSettings,
    /// Its true path.
    pub path: Vec<Segment>,
    /// Its decisions, in time order.
    pub decisions: Vec<DecisionRecord>,
    /// When it was first home (true time, at a decision).
    pub reached_at: Option<f64>,
    /// Messages and bytes.
    pub traffic: Traffic,
    /// Ticks of its clock it missed (it was late by more than a step).
    pub late_ticks: u64,
}

impl NodeLog {
    /// An empty log.
    pub fn new(id: Id, radius: f64, goal: Vec3, settings: NodeSettings) -> Self {
        Self {
            id,
            radius,
            goal,
            settings,
            path: Vec::new(),
            decisions: Vec::new(),
            reached_at: None,
            traffic: Traffic::default(),
            late_ticks: 0,
        }
    }
}
