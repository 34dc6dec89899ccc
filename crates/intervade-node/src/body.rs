//! A simulated body that a node drives: the kinematic model the proof assumes (a command
//! applied at once and held), integrated exactly, in true time. A physics engine or a real
//! robot takes its place behind the same two calls (`state_at`, `apply`).

use crate::trajectory::Segment;
use intervade::{AgentState, Command, Vec3};

/// A point robot that moves straight at its command's velocity.
#[derive(Clone, Debug)]
pub struct KinematicBody {
    command: Command,
    path: Vec<Segment>,
}

impl KinematicBody {
    /// At rest at `position` facing `yaw`, from true time `time`.
    pub fn new(time: f64, position: Vec3, yaw: f64) -> Self {
        Self { command: Command::new(0.0, yaw, 0.0), path: vec![Segment { time, position, velocity: Vec3::ZERO }] }
    }

    /// Its exact state at true time `t` (at or after the last command).
    pub fn state_at(&self, t: f64) -> AgentState {
        let c = self.command;
        AgentState { position: self.position_at(t), speed: c.speed, yaw: c.yaw, pitch: c.pitch }
    }

    /// Its position at `t`.
    pub fn position_at(&self, t: f64) -> Vec3 {
        self.last().position_at(t)
    }

    /// Takes `command` at true time `t` (not before the last one).
    pub fn apply(&mut self, t: f64, command: Command) {
        let position = self.position_at(t.max(self.last().time));
        self.command = command;
        self.path.push(Segment { time: t, position, velocity: command.velocity() });
    }

    /// Its path so far.
    pub fn path(&self) -> &[Segment] {
        &self.path
    }

    fn last(&self) -> &Segment {
        self.path.last().unwrap_or_else(|| unreachable!("a body starts with a segment"))
    }
}
