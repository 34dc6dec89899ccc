//! Robots deciding each from the messages it has received, over a network that delivers at
//! once, one step late, or drops and delays at random: a late or missing message never
//! breaks a proof (0 guarantee violations). The effect on arrivals is printed (and written
//! down in docs/swarm.md). Run with `--nocapture` to see the table.

mod common;

use common::{fibonacci_sphere, new_tally, Bodies, Noise, Tally};
use intervade::Vec3;
use intervade_swarm::{holonomic, AgentDecision, Measured, Message, Robot, Surroundings, SwarmConfig, Target};

const DT: f64 = 0.125;

#[derive(Clone, Copy, Debug)]
enum Network {
    AtOnce,
    OneStepLate,
    /// Each message to each receiver: dropped with probability `drop`, else one step late
    /// with probability `late`, else at once.
    Lossy {
        drop: f64,
        late: f64,
    },
}

/// Every robot's latest message from every other (by stamp), and the messages in flight.
struct Net {
    inbox: Vec<Vec<Option<Message>>>,
    in_flight: Vec<(usize, usize, Message)>,
    mode: Network,
    dice: Noise,
}

impl Net {
    fn receive(&mut self, to: usize, m: Message) {
        let slot = &mut self.inbox[to][m.id as usize];
        if slot.is_none_or(|old| old.stamp() <= m.stamp()) {
            *slot = Some(m);
        }
    }

    fn send(&mut self, step: usize, m: Message) {
        for to in 0..self.inbox.len() {
            if to == m.id as usize {
                continue;
            }
            let roll = 0.5 * (self.dice.next() + 1.0);
            match self.mode {
                Network::AtOnce => self.receive(to, m),
                Network::OneStepLate => self.in_flight.push((step + 1, to, m)),
                Network::Lossy { drop, .. } if roll < drop => {}
                Network::Lossy { drop, late } if roll < drop + late => self.in_flight.push((step + 1, to, m)),
                Network::Lossy { .. } => self.receive(to, m),
            }
        }
    }

    fn deliver(&mut self, step: usize) {
        let (due, later): (Vec<_>, Vec<_>) = self.in_flight.drain(..).partition(|f| f.0 <= step);
        self.in_flight = later;
        for (_, to, m) in due {
            self.receive(to, m);
        }
    }

    fn messages(&self, to: usize) -> Vec<Message> {
        self.inbox[to].iter().flatten().copied().collect()
    }
}

fn run(mode: Network) -> Tally {
    let n = 30;
    let start = fibonacci_sphere(n, 8.0);
    let goal: Vec<Vec3> = start.iter().map(|p| *p * -1.0).collect();
    let mut bodies = Bodies::new(start, goal.clone(), 0.4);
    let config = SwarmConfig { dt: DT, horizon: DT, seed: 5, ..SwarmConfig::default() };
    let limits = holonomic(1.0, DT);
    let robots: Vec<Robot> = goal
        .iter()
        .enumerate()
        .map(|(i, g)| Robot::new(i as u64, 0.4, limits, Target::Goal(*g), config).unwrap())
        .collect();
    let mut net = Net { inbox: vec![vec![None; n]; n], in_flight: Vec::new(), mode, dice: Noise::new(99) };
    // The hand-shake: everyone hears from everyone once before the start.
    for (r, i) in robots.iter().zip(0..) {
        let hello = r.announce(&Measured::exact(0.0, &bodies.state(i)));
        (0..n).filter(|&to| to != i).for_each(|to| net.receive(to, hello));
    }
    let mut noise = Noise::new(3);
    let mut tally = new_tally();
    for step in 0..1500 {
        let now = step as f64 * DT;
        net.deliver(step);
        let own: Vec<Measured> = (0..n).map(|i| bodies.measured(i, now, 0.01, &mut noise)).collect();
        for (r, m) in robots.iter().zip(&own) {
            net.send(step, r.announce(m));
        }
        let mut decided: Vec<Option<AgentDecision>> = vec![None; n];
        let max_rounds = config.max_rounds;
        for round in 1..=max_rounds {
            let last = round == max_rounds;
            let mut ready = Vec::new();
            for k in (0..n).filter(|&k| decided[k].is_none()) {
                let messages = net.messages(k);
                let around = Surroundings { messages: &messages, ..Surroundings::default() };
                if last || robots[k].waiting_for(&own[k], &around, now).unwrap().is_empty() {
                    ready.push((k, robots[k].decide_in_round(&own[k], &around, now, !last).unwrap()));
                }
            }
            for (k, (d, m)) in ready {
                decided[k] = Some(d);
                net.send(step, m);
            }
            if decided.iter().all(Option::is_some) {
                break;
            }
        }
        let decisions: Vec<AgentDecision> = decided.into_iter().map(Option::unwrap).collect();
        bodies.step(&decisions, now, DT, 0.4, &mut tally);
        if bodies.all_home() {
            break;
        }
    }
    tally
}

#[test]
fn late_and_missing_messages_never_break_a_proof() {
    println!("| network | contacts | violations | fallbacks | reached | makespan (s) |");
    for mode in [
        Network::AtOnce,
        Network::OneStepLate,
        Network::Lossy { drop: 0.1, late: 0.1 },
        Network::Lossy { drop: 0.3, late: 0.2 },
    ] {
        let t = run(mode);
        println!(
            "| {mode:?} | {} | {} | {} | {}/30 | {:.2} |",
            t.contacts, t.violations, t.fallbacks, t.reached, t.makespan
        );
        assert_eq!(t.violations, 0, "{mode:?}: {t:?}");
        if matches!(mode, Network::AtOnce) {
            assert_eq!((t.contacts, t.reached), (0, 30), "{t:?}");
        }
    }
}
