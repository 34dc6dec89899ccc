//! The asynchronous protocol (`docs/decentralised.md`): robots decide on their own clocks from
//! the last message heard of each neighbour, however late, with clocks that differ by at most
//! `clock_offset`. Each message becomes what it proves of its sender at the receiver's `now`;
//! the decision is then the per-robot decision against those states, every neighbour random
//! from there. No rounds, no priorities: every decision covers every pair on its own.
//!
//! A message stamped `t` with command `c` says its sender took `c` at `t` (its clock) and
//! holds it until `t + dt`. On the receiver's clock the message's age `a = now − t` is known up
//! to the offset: the true age lies in `[a − ε, a + ε]`, `ε = clock_offset`.
//! - **Committed** (`0 <= a − ε` and `a + ε <= dt`): the sender is on its command now, at
//!   `p + v(c)·[a − ε, a + ε]` with the command's speed and heading. From now on it is random
//!   within its limits: during the receiver's step `k` it has changed its command at most `k + 1`
//!   times (its steps are `dt` long too), which is what the random model allows.
//! - **Committed, then aged** (`a − ε >= 0`, `a + ε > dt`): at `t + dt` it was at `p + v(c)·dt`
//!   with the command's speed and heading; since then it obeyed its limits: that state aged by
//!   `a + ε − dt`, its positions joined with `p + v(c)·[a − ε, dt]` when the true age may still
//!   be within the command's step.
//! - **Stale** (no command, or `a − ε < 0`: the command may not have started): the message's
//!   state aged by `|a| + ε`.
//!
//! A sender's declared execution error (`Message::execution`, `docs/guarantee.md`,
//! "Execution error") widens all of it: its command to the box its executions may take,
//! joined with the velocity it had while its delay may last; its limits by its speed and
//! heading errors; its position by the tube at the message's greatest age. (The core then
//! widens the state it gets by the same error again, from now: room to spare, never less.)
//!
//! Aging here counts whole steps for the rates (`aged_in_steps`): a sender changes its command
//! at once at each step start, so over an age that holds part of a step it may have changed by a
//! whole step.

use crate::decision::{AgentDecision, Model};
use crate::error::SwarmError;
use crate::measured::{grow, Measured};
use crate::message::Message;
use crate::robot::{Robot, Surroundings};
use intervade::model::direction_enclosure;
use intervade::secondary::SensedState;
use intervade::{CommandBox, ExecutionError, IBox3, Interval};

/// A yaw interval at least this wide holds every heading.
const FULL_TURN: f64 = 2.0 * core::f64::consts::PI;

/// What `m` proves of its sender's state at `now`, and how ([`Model::Committed`] or
/// [`Model::Stale`]). `dt`: every robot's step; `clock_offset`: the bound on the difference of
/// the two clocks (s, `>= 0`).
pub fn sender_state(m: &Message, now: f64, dt: f64, clock_offset: f64) -> (SensedState, Model) {
    let e = m.execution;
    let m = &executing(m);
    let age = now - m.stamp();
    let (first, last) = (age - clock_offset, age + clock_offset);
    let Some(c) = m.command.filter(|_| first >= 0.0) else {
        let aged = aged_in_steps(&m.state.state, m, age.abs() + clock_offset, dt);
        return (tube(aged, &e, age.abs() + clock_offset), Model::Stale);
    };
    let executed = if e.is_zero() { CommandBox::point(c) } else { e.widen(&CommandBox::point(c)) };
    let mut velocity = executed.velocity_enclosure();
    if e.delay > 0.0 {
        // Until the command reaches the body it keeps the velocity it had.
        let s = &m.state.state;
        velocity = velocity.hull(direction_enclosure(s.yaw, s.pitch).mul_interval(s.speed));
    }
    let on_command = |ages: Interval| SensedState {
        // p + v·[ages]: outward-rounded interval products and sums (v's mean over any time
        // lies in the box, which is convex).
        position: m.state.state.position + velocity.mul_interval(ages),
        speed: executed.speed,
        yaw: executed.yaw,
        pitch: executed.pitch,
    };
    if last <= dt {
        let state = with_slack(on_command(Interval::new_unchecked(first, last)));
        return (tube(state, &e, last), Model::Committed);
    }
    let at_end = with_slack(on_command(Interval::point(dt)));
    let mut after = aged_in_steps(&at_end, m, last - dt, dt);
    if first < dt {
        // The true age may still be within the command's step: its path up to the step's end.
        after.position = after.position.hull(with_slack(on_command(Interval::new_unchecked(first, dt))).position);
    }
    (tube(after, &e, last), Model::Committed)
}

/// `m` with the limits its execution error lets its body reach: speeds `± speed` past its
/// limits, pitch `± heading` past its limit (within π/2). Unchanged when exact.
fn executing(m: &Message) -> Message {
    let e = &m.execution;
    if e.is_zero() {
        return *m;
    }
    let mut limits = m.limits;
    limits.speed_min = (limits.speed_min - e.speed).max(0.0);
    limits.speed_max += e.speed;
    limits.pitch_max = (limits.pitch_max + e.heading).min(core::f64::consts::FRAC_PI_2);
    Message { limits, ..*m }
}

/// `s` with its position widened by the tube at `age`, `position + position_rate·age` (a
/// ball, inside the box of the same half-side; four ε relative absorb the sum's rounding);
/// unchanged when exact.
fn tube(mut s: SensedState, e: &ExecutionError, age: f64) -> SensedState {
    if e.is_zero() {
        return s;
    }
    let r = (e.position + e.position_rate * age.max(0.0)) * (1.0 + 4.0 * f64::EPSILON);
    s.position = s.position + IBox3::centered(intervade::Vec3::ZERO, r);
    s
}

/// `state` aged by `age` (`>= 0`) for a sender whose command changes once a step: its position
/// by `speed_max·age`; its speed, yaw and pitch by their rates times whole steps,
/// `dt·⌈age/dt⌉`, since a step-wise sender may change by a whole step at each of the
/// `⌈age/dt⌉` step starts the age can hold (and the random model from now allows one more per
/// step of the horizon, the one at the start of each).
fn aged_in_steps(state: &SensedState, m: &Message, age: f64, dt: f64) -> SensedState {
    let at = Measured { time: 0.0, state: *state };
    let position = at.aged(age, &m.limits, m.limits.speed_max).position;
    let rates = at.aged(dt * (age / dt).ceil(), &m.limits, m.limits.speed_max);
    full_turn(SensedState { position, ..rates })
}

/// `first`, `last` and `dt` are differences of clock readings, rounded: one slack of the aging's
/// arithmetic on each side of the box absorbs their error times the speed.
fn with_slack(mut s: SensedState) -> SensedState {
    let p: IBox3 = s.position;
    s.position = IBox3::new(grow(p.x, f64::EPSILON), grow(p.y, f64::EPSILON), grow(p.z, f64::EPSILON));
    s
}

/// A yaw interval of a full turn or more holds every heading: kept at `[−π, π]`, so that a
/// long age never takes it past the core's bound on yaw.
fn full_turn(mut s: SensedState) -> SensedState {
    if s.yaw.hi - s.yaw.lo >= FULL_TURN {
        s.yaw = Interval::new_unchecked(-core::f64::consts::PI, core::f64::consts::PI);
    }
    s
}

impl Robot {
    /// Decides at `now` (its own clock) from the last message heard of each neighbour, on
    /// clocks that differ from its own by at most `clock_offset` (s): each message taken by
    /// [`sender_state`] (`Committed` or `Stale` in the decision's `against`), nobody waited for
    /// or taken as yielding. Every robot of a group must decide with the same `dt` (its
    /// config's) and hold each command for that long.
    pub fn decide_asynchronous(
        &self,
        own: &Measured,
        around: &Surroundings,
        now: f64,
        clock_offset: f64,
    ) -> Result<(AgentDecision, Message), SwarmError> {
        crate::config_check::finite("now", now)?;
        crate::config_check::non_negative("clock_offset", clock_offset)?;
        let dt = self.config().dt;
        let mut models = Vec::with_capacity(around.messages.len());
        let mut heard = Vec::with_capacity(around.messages.len());
        for (k, m) in around.messages.iter().enumerate().filter(|(_, m)| m.id != self.id) {
            m.validate("").map_err(|e| e.under(&format!("messages[{k}]")))?;
            let (state, model) = sender_state(m, now, dt, clock_offset);
            heard.push(Message { state: Measured { time: now, state }, command: None, ..*m });
            models.push((m.id, model));
        }
        let around = Surroundings { messages: &heard, ..*around };
        let (mut decision, message) = self.decide_in_round(own, &around, now, false)?;
        for a in &mut decision.against {
            if let Some(&(_, model)) = models.iter().find(|(id, _)| *id == a.id) {
                a.model = model;
            }
        }
        Ok((decision, message))
    }
}
