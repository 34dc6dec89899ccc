//! The asynchronous protocol's premise, tried on random senders: what `sender_state` makes of
//! a message holds the sender's true state at the receiver's `now`, and the random mover from
//! that state holds its true path over the horizon, whatever it did after its command, for
//! any true age and any clock offsets within the bound. The senders are driven by their own
//! steps, at their own phase, with extreme changes (full rate) as often as random ones.

mod common;

use common::Noise;
use intervade::secondary::{RandomMover, Reach};
use intervade::{AgentState, Command, IBox3, Interval, Limits, Vec3};
use intervade_swarm::{sender_state, Measured, Message, Model};

/// A sender's limits, drawn wide: slow to fast, gentle to holonomic.
fn limits(n: &mut Noise) -> Limits {
    let u = |n: &mut Noise| 0.5 * (n.next() + 1.0);
    let speed_max = 0.5 + 2.5 * u(n);
    Limits {
        speed_min: if u(n) < 0.3 { 0.2 * speed_max * u(n) } else { 0.0 },
        speed_max,
        accel_max: 0.2 + 6.0 * u(n),
        yaw_rate_max: 0.2 + 5.0 * u(n),
        pitch_rate_max: 0.2 + 3.0 * u(n),
        pitch_max: 0.1 + 1.4 * u(n),
    }
}

/// The next command from `c` within one step of `l`'s rates (an extreme one half the time).
fn next_command(c: Command, l: &Limits, dt: f64, n: &mut Noise) -> Command {
    let change = |n: &mut Noise| if n.next() > 0.0 { n.next().signum() } else { n.next() };
    let speed = (c.speed + change(n) * l.accel_max * dt).clamp(l.speed_min, l.speed_max);
    let yaw = c.yaw + change(n) * l.yaw_rate_max * dt;
    let pitch = (c.pitch + change(n) * l.pitch_rate_max * dt).clamp(-l.pitch_max, l.pitch_max);
    Command::new(speed, yaw, pitch)
}

fn within(i: Interval, x: f64) -> bool {
    i.lo <= x && x <= i.hi
}

fn in_box(b: &IBox3, p: Vec3) -> bool {
    within(b.x, p.x) && within(b.y, p.y) && within(b.z, p.z)
}

/// A yaw interval holds `y` up to whole turns.
fn yaw_within(i: Interval, y: f64) -> bool {
    use core::f64::consts::TAU;
    i.hi - i.lo >= TAU || (-4..=4).any(|k| within(i, y + k as f64 * TAU))
}

/// The sender's true path: command `c` from true time 0 for `dt`, then a new command every `dt`.
struct Path {
    start: Vec3,
    commands: Vec<Command>,
    dt: f64,
}

impl Path {
    fn state_at(&self, t: f64) -> AgentState {
        let k = ((t / self.dt).floor() as usize).min(self.commands.len() - 1);
        let mut p = self.start;
        for c in &self.commands[..k] {
            p = p + c.velocity() * self.dt;
        }
        let c = self.commands[k];
        AgentState { position: p + c.velocity() * (t - k as f64 * self.dt), speed: c.speed, yaw: c.yaw, pitch: c.pitch }
    }
}

#[test]
fn a_message_holds_its_sender_now_and_over_the_horizon() {
    let mut n = Noise::new(12);
    let (mut committed, mut stale) = (0, 0);
    for case in 0..100_000 {
        let l = limits(&mut n);
        let dt = 0.05 + 0.45 * 0.5 * (n.next() + 1.0);
        let clock_offset = if case % 4 == 0 { 0.0 } else { 0.4 * dt * 0.5 * (n.next() + 1.0) };
        let (sender_off, receiver_off) = (0.5 * clock_offset * n.next(), 0.5 * clock_offset * n.next());
        let start = Vec3::new(20.0 * n.next(), 20.0 * n.next(), 20.0 * n.next());
        let before =
            Command::new(l.speed_min + (l.speed_max - l.speed_min) * 0.5 * (n.next() + 1.0), 3.0 * n.next(), 0.0);
        let first = next_command(before, &l, dt, &mut n);
        let mut commands = vec![first];
        for _ in 0..12 {
            commands.push(next_command(*commands.last().unwrap(), &l, dt, &mut n));
        }
        let path = Path { start, commands, dt };
        // Stamp: the sender's clock at true time 0 (when it took `first`); its state then
        // measured within ±b.
        let stamp = 100.0 + sender_off;
        let b = 0.05 * 0.5 * (n.next() + 1.0);
        let exact = Measured::exact(
            stamp,
            &AgentState { position: start, ..AgentState::new(start, before.speed, before.yaw, before.pitch).unwrap() },
        );
        let mut state = exact.state;
        let off = Vec3::new(b * n.next(), b * n.next(), b * n.next());
        state.position = IBox3::new(
            Interval::new_unchecked(start.x + off.x - b - 1e-9, start.x + off.x + b + 1e-9),
            Interval::new_unchecked(start.y + off.y - b - 1e-9, start.y + off.y + b + 1e-9),
            Interval::new_unchecked(start.z + off.z - b - 1e-9, start.z + off.z + b + 1e-9),
        );
        let command = if case % 7 == 0 { None } else { Some(first) };
        let m = Message {
            id: 1,
            priority: 0,
            radius: 0.5,
            limits: l,
            state: Measured { time: stamp, state },
            command,
            continuation: intervade::Continuation::Hold,
            execution: intervade::ExecutionError::ZERO,
        };
        // The receiver hears it at true time `age` (>= 0: nothing arrives before it is sent).
        let age = 4.0 * dt * 0.5 * (n.next() + 1.0);
        let now = 100.0 + age + receiver_off;
        let (seen, model) = sender_state(&m, now, dt, clock_offset);
        match model {
            Model::Committed => committed += 1,
            Model::Stale => stale += 1,
            other => panic!("case {case}: model {other:?}"),
        }
        // With or without the command in the message, the sender took `first` at true time 0.
        let truth = intervade::secondary::SensedState::exact(&path.state_at(age));
        let at = |s: &intervade::secondary::SensedState| (s.position.mid(), s.speed.lo, s.yaw.lo, s.pitch.lo);
        let (p, speed, yaw, pitch) = at(&truth);
        assert!(in_box(&seen.position, p), "case {case} {model:?}: position {p:?} not in {:?}", seen.position);
        assert!(within(seen.speed, speed), "case {case} {model:?}: speed {speed} not in {:?}", seen.speed);
        assert!(yaw_within(seen.yaw, yaw), "case {case} {model:?}: yaw {yaw} not in {:?}", seen.yaw);
        assert!(within(seen.pitch, pitch), "case {case} {model:?}: pitch {pitch} not in {:?}", seen.pitch);
        // From now on a random mover from that state holds its path over the horizon.
        let mover = RandomMover { state: seen, limits: l, dt };
        let horizon = 3.0 * dt;
        let mut reach = Reach::EMPTY;
        mover.reach_into(horizon, &mut reach).unwrap();
        for k in 0..=12 {
            let tau = horizon * k as f64 / 12.0;
            let b = reach.enclose(tau, tau).hull_over(0.0);
            let p = path.state_at(age + tau).position;
            assert!(in_box(&b, p), "case {case} {model:?}: at +{tau} position {p:?} not in {b:?}");
        }
    }
    println!("{committed} committed, {stale} stale");
    assert!(committed > 50_000 && stale > 10_000, "{committed} committed, {stale} stale");
}
