//! The per-robot decision with every message delivered at once gives the façade's commands,
//! rounds and models, bit for bit: the façade's rounds are that special case. Twin:
//! python/tests/test_robot.py.

mod common;

use common::{fibonacci_sphere, Bodies, Noise};
use intervade::secondary::Obstacle as Shape;
use intervade::{AgentState, Vec3};
use intervade_swarm::{
    holonomic, AgentDecision, Measured, Message, Mover, MoverMotion, Obstacle, Robot, Surroundings, Swarm, SwarmConfig,
    Target,
};

const DT: f64 = 0.125;

/// The rounds run by hand: each robot decides once every neighbour it waits for has decided,
/// reading every message published in the earlier rounds.
fn by_hand(
    robots: &[Robot],
    own: &[Measured],
    movers: &[Mover],
    obstacles: &[Obstacle],
    now: f64,
) -> (Vec<AgentDecision>, usize) {
    let mut board: Vec<Message> = robots.iter().zip(own).map(|(r, m)| r.announce(m)).collect();
    let waiting: Vec<Vec<u64>> = robots
        .iter()
        .zip(own)
        .map(|(r, m)| r.waiting_for(m, &around(&board, movers, obstacles), now).unwrap())
        .collect();
    let max_rounds = robots[0].config().max_rounds;
    let mut out: Vec<Option<AgentDecision>> = vec![None; robots.len()];
    let mut rounds = 0;
    while out.iter().any(Option::is_none) {
        rounds += 1;
        let last = rounds >= max_rounds;
        let ready: Vec<usize> = (0..robots.len())
            .filter(|&k| out[k].is_none() && (last || waiting[k].iter().all(|id| out[*id as usize].is_some())))
            .collect();
        let decided: Vec<_> = ready
            .iter()
            .map(|&k| robots[k].decide_in_round(&own[k], &around(&board, movers, obstacles), now, !last).unwrap())
            .collect();
        for (k, (mut d, m)) in ready.into_iter().zip(decided) {
            d.round = rounds;
            board[k] = m;
            out[k] = Some(d);
        }
    }
    (out.into_iter().map(Option::unwrap).collect(), rounds)
}

fn around<'a>(messages: &'a [Message], movers: &'a [Mover], obstacles: &'a [Obstacle]) -> Surroundings<'a> {
    Surroundings { messages, movers, obstacles }
}

fn same(a: &AgentDecision, b: &AgentDecision) -> bool {
    let bits = |c: &intervade::Command| (c.speed.to_bits(), c.yaw.to_bits(), c.pitch.to_bits());
    bits(&a.command) == bits(&b.command)
        && (a.id, a.proved_free, a.fallback, a.round, a.capped, a.tests)
            == (b.id, b.proved_free, b.fallback, b.round, b.capped, b.tests)
        && a.against == b.against
}

#[test]
fn per_robot_rounds_equal_the_facade() {
    let n = 40;
    let start = fibonacci_sphere(n, 10.0);
    let goal: Vec<Vec3> = start.iter().map(|p| *p * -1.0).collect();
    let mut bodies = Bodies::new(start, goal.clone(), 0.5);
    let config = SwarmConfig { dt: DT, horizon: DT, seed: 3, ..SwarmConfig::default() };
    let limits = holonomic(1.0, DT);
    let mut swarm = Swarm::new(config).unwrap();
    let mut noise = Noise::new(11);
    let robots: Vec<Robot> = goal
        .iter()
        .enumerate()
        .map(|(i, g)| Robot::new(i as u64, 0.5, limits, Target::Goal(*g), config).unwrap())
        .collect();
    for (i, g) in goal.iter().enumerate() {
        swarm.add_agent(0.5, limits, bodies.measured(i, 0.0, 0.01, &mut noise), Target::Goal(*g)).unwrap();
    }
    // A random mover and a sphere obstacle near the centre, where the robots meet.
    let mover_state = AgentState::new(Vec3::new(0.0, 0.0, 3.0), 0.5, 0.0, 0.0).unwrap();
    let motion = MoverMotion::Random { state: Measured::exact(0.0, &mover_state), limits: holonomic(0.5, DT) };
    let mover_id = swarm.add_mover(0.3, motion.clone()).unwrap();
    let obstacle_id = swarm.add_obstacle(Shape::Point(Vec3::new(0.0, 0.0, -2.0)), 1.0).unwrap();
    let obstacles = [Obstacle { id: obstacle_id, shape: Shape::Point(Vec3::new(0.0, 0.0, -2.0)), radius: 1.0 }];
    let mut interacting_rounds = 0;
    let mut tally = common::new_tally();
    for k in 0..160 {
        let now = k as f64 * DT;
        let own: Vec<Measured> = (0..n).map(|i| bodies.measured(i, now, 0.01, &mut noise)).collect();
        for (i, m) in own.iter().enumerate() {
            swarm.set_state(i as u64, *m).unwrap();
        }
        let state = AgentState::new(Vec3::new(0.0, 0.0, 3.0), 0.5, now, 0.0).unwrap();
        let motion = MoverMotion::Random { state: Measured::exact(now, &state), limits: holonomic(0.5, DT) };
        swarm.set_mover_motion(mover_id, motion.clone()).unwrap();
        let movers = [Mover { id: mover_id, radius: 0.3, motion }];
        let facade = swarm.decide(now).unwrap().clone();
        let (hand, rounds) = by_hand(&robots, &own, &movers, &obstacles, now);
        assert_eq!(rounds, facade.rounds, "step {k}");
        for (a, b) in facade.decisions.iter().zip(&hand) {
            assert!(same(a, b), "step {k}: façade {a:?}\nper robot {b:?}");
        }
        interacting_rounds += usize::from(rounds > 1);
        bodies.step(&facade.decisions, now, DT, 0.5, &mut tally);
    }
    // The comparison saw the protocol at work, not only robots alone.
    assert!(interacting_rounds > 20, "{interacting_rounds}");
    assert_eq!(tally.violations, 0);
}
