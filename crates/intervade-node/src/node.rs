//! A robot node: one robot deciding on board on its own clock (`docs/decentralised.md`). It
//! reads its body's state, keeps the last message heard of each neighbour, decides with the
//! asynchronous protocol (`Robot::decide_asynchronous`), sends its message and applies its
//! command to its body. Nothing in it assumes that other nodes decide in lockstep: the caller
//! says when to hear and when to decide (a real-time loop, or a test's virtual time).

use crate::body::KinematicBody;
use crate::codec::{decode, encode};
use crate::error::NodeError;
use crate::faults::Faulty;
use crate::inbox::Inbox;
use crate::link::Link;
use crate::record::{DecisionRecord, NodeLog};
use intervade::secondary::SensedState;
use intervade::{AgentState, Command, IBox3, Interval, Vec3};
use intervade_swarm::{Localiser, Measured, Robot, Surroundings, Target};
use serde::{Deserialize, Serialize};

/// How a node measures, what it assumes of the clocks, and whether it lies.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NodeSettings {
    /// Bound on the difference between any two robots' clocks (s): what every decision assumes.
    pub clock_offset: f64,
    /// This node's clock minus true time (s; injected). Every pair stays within
    /// `clock_offset` when every node's is within `±clock_offset / 2`.
    pub own_offset: f64,
    /// Half-width (m) of the box its position is measured in (the noise is within it).
    pub position_noise: f64,
    /// Distance to the goal (m) at which it counts as home.
    pub tolerance: f64,
    /// The negative control: it says it stays parked where it started (its messages carry
    /// that state and a stop) but drives straight to its goal at top speed.
    pub lie: bool,
    /// Seed of its measurement noise.
    pub seed: u64,
}

/// One robot, its body and its link.
pub struct RobotNode<L> {
    robot: Robot,
    /// Robots in the fleet: it stays at rest, announcing, until it has heard from every other.
    fleet: usize,
    body: KinematicBody,
    /// What it knows of its position: each measurement intersected with the prediction.
    localiser: Localiser,
    link: Faulty<L>,
    inbox: Inbox,
    settings: NodeSettings,
    noise: u64,
    log: NodeLog,
    /// Its state at the start: what a lying node claims.
    start: AgentState,
}

impl<L: Link> RobotNode<L> {
    /// A node for `robot` whose body starts at rest in `start` (true time `t0`), facing its goal.
    pub fn new(
        robot: Robot,
        fleet: usize,
        start: Vec3,
        t0: f64,
        link: Faulty<L>,
        settings: NodeSettings,
    ) -> Result<Self, NodeError> {
        check_settings(&settings, robot.config().dt)?;
        let goal = match robot.target {
            Target::Goal(g) => g,
            _ => return Err(NodeError::new("target", "a node drives to a goal")),
        };
        let yaw = Command::toward(start, goal, 1.0, 1.0).yaw;
        let log = NodeLog::new(robot.id, robot.radius, goal, settings);
        let noise = settings.seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        let body = KinematicBody::new(t0, start, yaw);
        let start = body.state_at(t0);
        let localiser = Localiser::of(robot.config())?;
        Ok(Self { body, localiser, robot, fleet, link, inbox: Inbox::default(), settings, noise, log, start })
    }

    /// Its clock at true time `t`.
    pub fn clock(&self, t: f64) -> f64 {
        t + self.settings.own_offset
    }

    /// Sends its state (no command): the hand-shake before the start, so that everyone has
    /// heard from everyone near it once.
    pub fn announce(&mut self, t: f64) -> Result<(), NodeError> {
        let own = self.measure(t);
        self.link.send(&encode(&self.robot.announce(&own)))
    }

    /// Takes in what has arrived by true time `t`.
    pub fn hear(&mut self, t: f64) -> Result<(), NodeError> {
        for payload in self.link.receive(t)? {
            match decode(&payload) {
                Ok(m) if m.id != self.robot.id => self.inbox.hear(m),
                Ok(_) => {}
                Err(_) => self.link.count_undecodable(),
            }
        }
        Ok(())
    }

    /// Whether it has heard from every other robot of the fleet (the hand-shake is over).
    pub fn is_ready(&self) -> bool {
        self.inbox.len() + 1 >= self.fleet
    }

    /// Decides at true time `t` (its clock's reading then), applies the command, sends its
    /// message. Before the hand-shake is over it only announces itself, at rest: a robot that
    /// has not heard from everyone does not move, so nobody it could meet is unknown to it.
    pub fn decide(&mut self, t: f64) -> Result<Option<&DecisionRecord>, NodeError> {
        self.hear(t)?;
        if !self.is_ready() {
            self.announce(t)?;
            return Ok(None);
        }
        let now = self.clock(t);
        let measured = self.measure(t);
        let own = self.localiser.localise(measured)?;
        let messages = self.inbox.messages();
        let around = Surroundings { messages: &messages, ..Surroundings::default() };
        let (decision, mut message) = self.robot.decide_asynchronous(&own, &around, now, self.settings.clock_offset)?;
        let applied = if self.settings.lie { self.straight_to_goal(t) } else { decision.command };
        if self.settings.lie {
            message.state = Measured::exact(now, &self.start);
            message.command = Some(Command::new(0.0, self.start.yaw, 0.0));
        }
        self.body.apply(t, applied);
        self.localiser.executes(applied)?;
        self.link.send(&encode(&message))?;
        let position = self.body.position_at(t);
        if self.log.reached_at.is_none() && (position - self.log.goal).norm() <= self.settings.tolerance {
            self.log.reached_at = Some(t);
        }
        self.log.decisions.push(DecisionRecord::new(t, now, &decision, applied));
        Ok(self.log.decisions.last())
    }

    /// Whether it has reached its goal.
    pub fn is_home(&self) -> bool {
        self.log.reached_at.is_some()
    }

    /// When its link next delivers a held message (true time), if any.
    pub fn next_delivery(&self) -> Option<f64> {
        self.link.next_delivery()
    }

    /// Its log: path, decisions, arrival, traffic.
    pub fn log(&self) -> NodeLog {
        NodeLog { path: self.body.path().to_vec(), traffic: self.link.traffic(), ..self.log.clone() }
    }

    /// Its measured state at true time `t`, stamped on its clock: the position within
    /// `position_noise` per axis, speed and heading exact.
    fn measure(&mut self, t: f64) -> Measured {
        let truth = self.body.state_at(t);
        let mut m = Measured::exact(self.clock(t), &truth);
        let b = self.settings.position_noise;
        if b > 0.0 {
            let p = truth.position;
            let (x, y, z) = (p.x + b * self.unit(), p.y + b * self.unit(), p.z + b * self.unit());
            // The slack covers the rounding of the measurement's arithmetic.
            let w = |c: f64| Interval::new_unchecked(c - b - 1e-9 * (1.0 + c.abs()), c + b + 1e-9 * (1.0 + c.abs()));
            m.state = SensedState { position: IBox3::new(w(x), w(y), w(z)), ..m.state };
        }
        m
    }

    fn straight_to_goal(&self, t: f64) -> Command {
        let l = &self.robot.limits;
        Command::toward(self.body.position_at(t), self.log.goal, l.speed_max, self.robot.config().dt)
    }

    /// Uniform in `[-1, 1]` (xorshift64*).
    fn unit(&mut self) -> f64 {
        self.noise ^= self.noise >> 12;
        self.noise ^= self.noise << 25;
        self.noise ^= self.noise >> 27;
        let x = self.noise.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        2.0 * (x as f64 / (1u64 << 53) as f64) - 1.0
    }
}

/// Checks a node's settings against the protocol's step `dt`.
pub fn check_settings(s: &NodeSettings, dt: f64) -> Result<(), NodeError> {
    for (field, x) in
        [("clock_offset", s.clock_offset), ("position_noise", s.position_noise), ("tolerance", s.tolerance)]
    {
        if !x.is_finite() || x < 0.0 {
            return Err(NodeError::new(format!("node.{field}"), format!("must be finite and >= 0, got {x}")));
        }
    }
    if !s.own_offset.is_finite() || 2.0 * s.own_offset.abs() > s.clock_offset {
        return Err(NodeError::new(
            "node.own_offset",
            format!("must be within ±clock_offset/2 = ±{} s, got {}", s.clock_offset / 2.0, s.own_offset),
        ));
    }
    if s.clock_offset >= dt {
        return Err(NodeError::new(
            "node.clock_offset",
            format!("must be below the step dt = {dt} s, got {}", s.clock_offset),
        ));
    }
    Ok(())
}
