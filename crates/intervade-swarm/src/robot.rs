//! The per-robot decision: one robot decides on board from its own state and what it has
//! received (`docs/swarm.md`). `decide(own state, surroundings, now) -> (decision, message)`.
//! The swarm façade's synchronous rounds are the special case where every message arrives
//! at once.

use crate::anticipation::Anticipation;
use crate::config::{MethodKind, Preference, SwarmConfig};
use crate::decision::AgentDecision;
use crate::entity::{Id, Mover, Obstacle, Target};
use crate::error::SwarmError;
use crate::limits::clamp_velocity;
use crate::measured::{half_diagonal, Measured};
use crate::message::Message;
use crate::near::Near;
use crate::near::{neighbourhood, Me};
use crate::seen::{seen_message, seen_mover, Seen, Source};
use crate::view::View;
use intervade::decide::{Buffers, Pending, SecondaryResult};
use intervade::secondary::SensedState;
use intervade::{Agent, AgentState, Command, CommandBox, Limits};

/// What a robot has received and knows of its surroundings. Anything may be listed, near or
/// far, its own message included: the robot's broad phase keeps what matters.
#[derive(Clone, Copy, Debug, Default)]
pub struct Surroundings<'a> {
    /// The latest message of each cooperative neighbour.
    pub messages: &'a [Message],
    /// Non-cooperative movers.
    pub movers: &'a [Mover],
    /// Static obstacles.
    pub obstacles: &'a [Obstacle],
}

/// What a sight's indices point into: the seen entries, and the messages, movers and
/// obstacles their sources index (one robot's surroundings, or the façade's whole board).
#[derive(Clone, Copy)]
pub(crate) struct Sources<'a> {
    pub(crate) seen: &'a [Seen],
    pub(crate) messages: &'a [Message],
    pub(crate) movers: &'a [Mover],
    pub(crate) obstacles: &'a [Obstacle],
}

/// A robot's own state at a decision's time and its neighbourhood: what its decision reads
/// besides the messages (which the façade's rounds update).
pub(crate) struct Sight {
    pub(crate) own: SensedState,
    pub(crate) near: Near,
}

/// A cooperative robot: its id, body, limits, target and the swarm's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// Its id (unique among the robots that talk to each other).
    pub id: Id,
    /// Body radius (m).
    pub radius: f64,
    /// Declared limits.
    pub limits: Limits,
    /// Where it wants to go.
    pub target: Target,
    config: SwarmConfig,
}

/// The step index of `now` (the priorities' key): `now / dt`, rounded (`now` must be finite:
/// every decision checks it; a non-finite one gives 0).
pub fn tick(now: f64, dt: f64) -> u64 {
    (now / dt).round() as i64 as u64
}

impl Robot {
    /// A robot (its settings are validated).
    pub fn new(id: Id, radius: f64, limits: Limits, target: Target, config: SwarmConfig) -> Result<Self, SwarmError> {
        config.validate()?;
        crate::config_check::body("", radius, Some(&limits))?;
        config.core().check_stop(&limits).map_err(|e| SwarmError::core("", e))?;
        check_target(&target)?;
        Ok(Self { id, radius, limits, target, config })
    }

    /// The settings.
    pub fn config(&self) -> &SwarmConfig {
        &self.config
    }

    /// Its priority for the decision at `now`: a hash of (seed, id, step), so nobody always
    /// yields.
    pub fn priority(&self, now: f64) -> u64 {
        crate::rng::key(self.config.seed, crate::rng::PRIORITY, self.id, tick(now, self.config.dt), 0)
    }

    /// The message before deciding: its state at `own.time`, no command.
    pub fn announce(&self, own: &Measured) -> Message {
        Message {
            id: self.id,
            priority: self.priority(own.time),
            radius: self.radius,
            limits: self.limits,
            state: *own,
            command: None,
            continuation: self.config.interval.continuation,
            execution: self.config.interval.execution,
        }
    }

    /// The ids of the cooperative neighbours of higher priority that it waits for before
    /// deciding at `now`: within the interaction range, with a message of now and no command.
    pub fn waiting_for(&self, own: &Measured, around: &Surroundings, now: f64) -> Result<Vec<Id>, SwarmError> {
        let (seen, sight) = self.checked_sight(own, around, now)?;
        let sources =
            Sources { seen: &seen, messages: around.messages, movers: around.movers, obstacles: around.obstacles };
        let view = self.view(&sight, now, sources);
        Ok(self.waiting_in(&view).into_iter().map(|m| around.messages[m].id).collect())
    }

    /// As [`Robot::waiting_for`], from a view: indices into `view.messages`.
    pub(crate) fn waiting_in(&self, view: &View) -> Vec<usize> {
        if !self.config.method.is_interval() {
            // The other methods do not read shared commands: nobody waits.
            return Vec::new();
        }
        let priority = self.priority(view.now);
        let mut out = Vec::new();
        for &k in &view.near.interacting {
            if let Source::Message(m) = view.kept(k).source {
                let msg = &view.messages[m];
                if msg.is_fresh(view.now) && msg.command.is_none() && msg.outranks(priority, self.id) {
                    out.push(m);
                }
            }
        }
        out
    }

    /// Decides at `now` from its own state and its surroundings: the decision and the message
    /// to send. Lower-priority neighbours that have not decided are taken as yielding when
    /// `config.undecided` is `yield`.
    pub fn decide(
        &self,
        own: &Measured,
        around: &Surroundings,
        now: f64,
    ) -> Result<(AgentDecision, Message), SwarmError> {
        let yielding = self.config.undecided == crate::config::UndecidedModel::Yield;
        self.decide_in_round(own, around, now, yielding)
    }

    /// As [`Robot::decide`], saying whether undecided lower-priority neighbours yield (the
    /// façade's last round, where everyone left decides at once, says no).
    pub fn decide_in_round(
        &self,
        own: &Measured,
        around: &Surroundings,
        now: f64,
        assume_yield: bool,
    ) -> Result<(AgentDecision, Message), SwarmError> {
        let started = std::time::Instant::now();
        let (seen, sight) = self.checked_sight(own, around, now)?;
        let sources =
            Sources { seen: &seen, messages: around.messages, movers: around.movers, obstacles: around.obstacles };
        let view = self.view(&sight, now, sources);
        let mut out = self.decide_view(&view, assume_yield)?;
        out.0.micros = (started.elapsed().as_secs_f64() * 1e6) as f32;
        Ok(out)
    }

    /// The decision from a view (its `micros` left 0 for the caller to time).
    pub(crate) fn decide_view(&self, view: &View, assume_yield: bool) -> Result<(AgentDecision, Message), SwarmError> {
        let priority = self.priority(view.now);
        let agent = self.core_agent(view)?;
        let dt = self.config.dt;
        let mut decision = AgentDecision {
            id: self.id,
            command: view.preferred,
            proved_free: false,
            fallback: false,
            round: 1,
            against: Vec::new(),
            capped: view.near.capped,
            tests: 0,
            micros: 0.0,
        };
        match self.config.method {
            MethodKind::Seed | MethodKind::Bisect | MethodKind::Paving => {
                self.prove(view, &agent, priority, assume_yield, &mut decision)?;
            }
            MethodKind::Orca => decision.command = clamp_velocity(&agent, crate::orca::velocity(view, 0.0), dt),
            MethodKind::PotentialField => {
                decision.command = clamp_velocity(&agent, crate::potential::velocity(view), dt);
            }
            MethodKind::Straight => decision.command = clamp_velocity(&agent, view.preferred.velocity(), dt),
        }
        let message = Message {
            id: self.id,
            priority,
            radius: self.radius,
            limits: self.limits,
            state: Measured { time: view.now, state: view.own },
            command: Some(decision.command),
            continuation: self.config.interval.continuation,
            execution: self.config.interval.execution,
        };
        Ok((decision, message))
    }

    /// The interval methods: prove, with the buffer first, without it if nothing was free.
    fn prove(
        &self,
        view: &View,
        agent: &Agent,
        priority: u64,
        assume_yield: bool,
        decision: &mut AgentDecision,
    ) -> Result<(), SwarmError> {
        let c = &self.config;
        let paths = crate::secondaries::paths(view);
        let mut config = c.core();
        let spread = half_diagonal(&view.own.position);
        if spread > 0.0 {
            // The true position is within `spread` of the centre the core is given.
            config.margin = (config.margin + spread).next_up();
        }
        let preferred = match c.interval.preference {
            Preference::Goal => view.preferred,
            // ORCA proposes for bodies as large as the proof will keep them: each grown by its
            // declared tracking tube over the horizon (a choice, not a proof: 0 changes nothing).
            Preference::Orca => {
                let e = &c.interval.execution;
                let tube = e.position + e.position_rate * c.horizon;
                clamp_velocity(agent, crate::orca::velocity(view, c.interval.buffer + tube), c.dt)
            }
        };
        let anticipate = c.anticipates();
        let look_ahead = anticipate.then(|| Anticipation::new(view));
        let cost = look_ahead.as_ref().map(|a| move |x: &Command| a.cost(x));
        let cost = cost.as_ref().map(|f| f as &dyn Fn(&Command) -> f64);
        let (secondaries, against) =
            crate::secondaries::secondaries(view, priority, assume_yield, &paths, c.interval.buffer)?;
        let n = secondaries.len();
        let boxes = if c.method == MethodKind::Paving { c.interval.max_boxes } else { 0 };
        let empty = CommandBox::point(Command::new(0.0, 0.0, 0.0));
        let (mut prepared, mut results) = (vec![None; n], vec![SecondaryResult::default(); n]);
        let (mut free, mut stack) = (vec![empty; boxes], vec![Pending::EMPTY; boxes]);
        let field = || format!("agents[{}].decision", self.id);
        let buffers = Buffers { prepared: &mut prepared, results: &mut results, free: &mut free, stack: &mut stack };
        let mut d = intervade::decide_with(agent, &preferred, &secondaries, &config, buffers, cost)
            .map_err(|e| SwarmError::core(&field(), e))?;
        let mut tests = d.tests;
        if d.fallback.is_some() && c.interval.buffer > 0.0 {
            let (secondaries, _) = crate::secondaries::secondaries(view, priority, assume_yield, &paths, 0.0)?;
            let buffers =
                Buffers { prepared: &mut prepared, results: &mut results, free: &mut free, stack: &mut stack };
            d = intervade::decide_with(agent, &preferred, &secondaries, &config, buffers, cost)
                .map_err(|e| SwarmError::core(&field(), e))?;
            tests += d.tests;
        }
        decision.command = d.command;
        decision.proved_free = d.proved_free;
        decision.fallback = d.fallback.is_some();
        decision.against = against;
        decision.tests = tests;
        Ok(())
    }

    /// What the robot makes of its surroundings at `now`, every input checked first.
    /// The seen entries (its own message left out) and the sight among them.
    fn checked_sight(&self, own: &Measured, around: &Surroundings, now: f64) -> Result<(Vec<Seen>, Sight), SwarmError> {
        crate::config_check::finite("now", now)?;
        own.validate("state")?;
        // What was received is checked like what is added to a swarm: a corrupt message is
        // an error naming it, never a silently wrong proof.
        for (k, m) in around.messages.iter().enumerate() {
            m.validate("").map_err(|e| e.under(&format!("messages[{k}]")))?;
        }
        for (k, m) in around.movers.iter().enumerate() {
            m.validate("").map_err(|e| e.under(&format!("movers[{k}]")))?;
        }
        for (k, o) in around.obstacles.iter().enumerate() {
            o.validate("").map_err(|e| e.under(&format!("obstacles[{k}]")))?;
        }
        let dt = self.config.dt;
        let messages = around.messages.iter().enumerate().filter(|(_, m)| m.id != self.id);
        let candidates: Vec<Seen> = messages
            .map(|(k, m)| seen_message(k, m, now))
            .chain(around.movers.iter().enumerate().map(|(k, m)| seen_mover(k, m, now, dt)))
            .collect();
        let sight = self.sight(own, now, &candidates, around.obstacles);
        Ok((candidates, sight))
    }

    /// Its own state at `now` and its neighbourhood among `candidates` (checked inputs; any
    /// superset of what matters, in any order).
    fn sight(&self, own: &Measured, now: f64, candidates: &[Seen], obstacles: &[Obstacle]) -> Sight {
        let state = own.aged(now, &self.limits, self.limits.speed_max);
        let me = self.me(&state);
        Sight { own: state, near: neighbourhood(&self.config, &me, candidates, obstacles) }
    }

    /// The robot as its broad phase sees it, in `state` (its own, now).
    pub(crate) fn me(&self, state: &SensedState) -> Me {
        Me {
            radius: self.radius,
            speed_bound: self.limits.speed_max,
            position_box: state.position,
            spread: half_diagonal(&state.position),
        }
    }

    /// The view of one decision: its sight among `sources`.
    pub(crate) fn view<'a>(&'a self, sight: &'a Sight, now: f64, sources: Sources<'a>) -> View<'a> {
        let c = &self.config;
        let state = sight.own;
        let centre = state.position.mid();
        let heading = (state.yaw.mid(), state.pitch.mid());
        let preferred = crate::preferred::preferred(&self.target, centre, heading, &self.limits, c.dt);
        View {
            config: c,
            now,
            tick: tick(now, c.dt),
            id: self.id,
            radius: self.radius,
            limits: self.limits,
            own: state,
            centre,
            messages: sources.messages,
            movers: sources.movers,
            obstacles: sources.obstacles,
            near: &sight.near,
            seen: sources.seen,
            preferred,
        }
    }

    /// The core's agent: the centre of its state, with limits narrowed so that every command
    /// of the admissible box is admissible from every state of the box.
    fn core_agent(&self, view: &View) -> Result<Agent, SwarmError> {
        let s = &view.own;
        let state = AgentState { position: view.centre, speed: s.speed.mid(), yaw: s.yaw.mid(), pitch: s.pitch.mid() };
        let limits = narrowed(&self.limits, s, self.config.dt)?;
        let agent = Agent { state, limits, radius: self.radius };
        agent.validate().map_err(|e| SwarmError::core(&format!("agents[{}]", self.id), e))?;
        Ok(agent)
    }
}

/// Limits whose admissible box around the state's centre lies in that of every state of
/// the box: each rate less half the interval's width per step. A rate that reaches the whole
/// range in one step (every speed, every heading, every pitch) needs no narrowing.
fn narrowed(limits: &Limits, s: &SensedState, dt: f64) -> Result<Limits, SwarmError> {
    let shrink = |rate: f64, width: f64, whole: f64, field: &str, limit: &str| {
        if width == 0.0 || rate * dt >= whole {
            return Ok(rate);
        }
        // The relative slack keeps the narrowed box inside despite the rounding of mid ± rate·dt.
        let r = rate - 0.5 * width / dt * (1.0 + 1e-9) - 1e-12;
        if r < 0.0 {
            return Err(SwarmError::new(
                format!("state.{field}"),
                format!("interval of width {width} is wider than one step of {limit} allows ({})", 2.0 * rate * dt),
            ));
        }
        Ok(r)
    };
    let speeds = limits.speed_max - limits.speed_min;
    Ok(Limits {
        accel_max: shrink(limits.accel_max, s.speed.width(), speeds, "speed", "accel_max")?,
        yaw_rate_max: shrink(limits.yaw_rate_max, s.yaw.width(), core::f64::consts::PI, "yaw", "yaw_rate_max")?,
        pitch_rate_max: shrink(
            limits.pitch_rate_max,
            s.pitch.width(),
            2.0 * limits.pitch_max,
            "pitch",
            "pitch_rate_max",
        )?,
        ..*limits
    })
}

pub(crate) fn check_target(target: &Target) -> Result<(), SwarmError> {
    let (field, v) = match target {
        Target::Goal(v) => ("goal", *v),
        Target::Velocity(v) => ("preferred_velocity", *v),
        Target::Command(c) => ("preferred_command", intervade::Vec3::new(c.speed, c.yaw, c.pitch)),
    };
    if !v.is_finite() {
        return Err(SwarmError::new(field, "must be finite (not NaN or infinite)"));
    }
    // What reaches ORCA as the preferred velocity (f32) is bounded.
    match target {
        Target::Goal(_) => Ok(()),
        Target::Velocity(v) => crate::config_check::velocity(field, *v),
        Target::Command(c) => crate::config_check::speed(&format!("{field}.speed"), c.speed),
    }
}
