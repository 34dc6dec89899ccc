//! The swarm façade, in RVO2's shape: add agents (→ id), movers and obstacles, set states and
//! targets from outside, then `decide(now)` for everyone. It owns the broad phase, the
//! priority rounds, the margins and the proposal; it does not move anything: the caller
//! moves the robots (a simulator, a physics engine, real hardware) and sets their new states.
//! Each round is the per-robot decision ([`Robot::decide_in_round`]) with every message of
//! the earlier rounds delivered at once.

use crate::config::{SwarmConfig, UndecidedModel};
use crate::cpu::{process_cpu_seconds, PhaseCpu};
use crate::decision::AgentDecision;
use crate::entity::{Id, Mover, MoverMotion, Obstacle, Target};
use crate::error::SwarmError;
use crate::gather::Gather;
use crate::grid::Grid;
use crate::measured::Measured;
use crate::message::Message;
use crate::near::{pair_reach, Me};
use crate::robot::{check_target, Robot, Sight, Sources};
use crate::seen::{seen_message, seen_mover, Seen};
use intervade::secondary::Obstacle as Shape;
use intervade::Limits;
use rayon::prelude::*;

/// What a swarm holds under one id.
#[derive(Clone, Debug)]
enum Entity {
    Agent(Box<Member>),
    Mover(Mover),
    Obstacle(Obstacle),
    Removed,
}

#[derive(Clone, Debug)]
struct Member {
    robot: Robot,
    state: Measured,
}

/// One decision step of the swarm.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outcome {
    /// Priority rounds used.
    pub rounds: usize,
    /// One decision per agent, by increasing id.
    pub decisions: Vec<AgentDecision>,
    /// CPU time of each phase.
    pub cpu: PhaseCpu,
}

/// A swarm of cooperative agents, with non-cooperative movers and obstacles.
#[derive(Clone, Debug)]
pub struct Swarm {
    config: SwarmConfig,
    entities: Vec<Entity>,
    outcome: Outcome,
}

impl Swarm {
    /// An empty swarm (the settings are validated).
    pub fn new(config: SwarmConfig) -> Result<Self, SwarmError> {
        config.validate()?;
        Ok(Self { config, entities: Vec::new(), outcome: Outcome::default() })
    }

    /// The settings.
    pub fn config(&self) -> &SwarmConfig {
        &self.config
    }

    fn next_id(&self) -> Id {
        self.entities.len() as Id
    }

    fn field(id: Id, what: &str) -> String {
        format!("agents[{id}].{what}")
    }

    /// Adds a cooperative agent: body radius, declared limits, measured state, target.
    pub fn add_agent(
        &mut self,
        radius: f64,
        limits: Limits,
        state: Measured,
        target: Target,
    ) -> Result<Id, SwarmError> {
        let id = self.next_id();
        let at = |e: SwarmError| SwarmError::new(Self::field(id, &e.field), e.reason);
        let robot = Robot::new(id, radius, limits, target, self.config).map_err(at)?;
        state.validate("state").map_err(at)?;
        self.entities.push(Entity::Agent(Box::new(Member { robot, state })));
        Ok(id)
    }

    /// Adds a non-cooperative mover.
    pub fn add_mover(&mut self, radius: f64, motion: MoverMotion) -> Result<Id, SwarmError> {
        let id = self.next_id();
        let mover = Mover { id, radius, motion };
        check_mover(&mover, self.config.dt)?;
        self.entities.push(Entity::Mover(mover));
        Ok(id)
    }

    /// Adds a static obstacle: a sphere (a point and its radius) or a box (radius 0).
    pub fn add_obstacle(&mut self, shape: Shape, radius: f64) -> Result<Id, SwarmError> {
        let id = self.next_id();
        let obstacle = Obstacle { id, shape, radius };
        obstacle.validate(&format!("agents[{id}]"))?;
        self.entities.push(Entity::Obstacle(obstacle));
        Ok(id)
    }

    /// Removes an agent, mover or obstacle (its id is not reused).
    pub fn remove(&mut self, id: Id) -> Result<(), SwarmError> {
        let slot = self.slot(id)?;
        *slot = Entity::Removed;
        Ok(())
    }

    fn slot(&mut self, id: Id) -> Result<&mut Entity, SwarmError> {
        match self.entities.get_mut(id as usize) {
            Some(Entity::Removed) | None => {
                Err(SwarmError::new(format!("agents[{id}]"), "no such agent, mover or obstacle"))
            }
            Some(e) => Ok(e),
        }
    }

    fn member(&mut self, id: Id) -> Result<&mut Member, SwarmError> {
        match self.slot(id)? {
            Entity::Agent(m) => Ok(m),
            _ => Err(SwarmError::new(format!("agents[{id}]"), "is not a cooperative agent")),
        }
    }

    /// Sets an agent's measured state (each quantity may be an interval).
    pub fn set_state(&mut self, id: Id, state: Measured) -> Result<(), SwarmError> {
        state.validate("state").map_err(|e| e.under(&format!("agents[{id}]")))?;
        self.member(id)?.state = state;
        Ok(())
    }

    /// Sets an agent's target (a goal, or a preferred velocity).
    pub fn set_target(&mut self, id: Id, target: Target) -> Result<(), SwarmError> {
        check_target(&target).map_err(|e| SwarmError::new(Self::field(id, &e.field), e.reason))?;
        self.member(id)?.robot.target = target;
        Ok(())
    }

    /// Replaces a mover's motion (its new measurement, or a new path).
    pub fn set_mover_motion(&mut self, id: Id, motion: MoverMotion) -> Result<(), SwarmError> {
        let dt = self.config.dt;
        let Entity::Mover(m) = self.slot(id)? else {
            return Err(SwarmError::new(format!("agents[{id}]"), "is not a mover"));
        };
        let mover = Mover { motion, ..m.clone() };
        check_mover(&mover, dt)?;
        *m = mover;
        Ok(())
    }

    /// The agent's robot (id, radius, limits, target) and its state.
    pub fn agent(&self, id: Id) -> Option<(&Robot, &Measured)> {
        match self.entities.get(id as usize) {
            Some(Entity::Agent(m)) => Some((&m.robot, &m.state)),
            _ => None,
        }
    }

    /// The ids of the cooperative agents, increasing.
    pub fn agent_ids(&self) -> impl Iterator<Item = Id> + '_ {
        self.entities.iter().enumerate().filter(|(_, e)| matches!(e, Entity::Agent(_))).map(|(i, _)| i as Id)
    }

    /// The last decision step's outcome.
    pub fn outcome(&self) -> &Outcome {
        &self.outcome
    }

    /// Decides every agent's command for the step starting at `now`.
    pub fn decide(&mut self, now: f64) -> Result<&Outcome, SwarmError> {
        crate::config_check::finite("now", now)?;
        let started = process_cpu_seconds();
        let members: Vec<&Member> =
            self.entities.iter().filter_map(|e| if let Entity::Agent(m) = e { Some(&**m) } else { None }).collect();
        let movers: Vec<Mover> = self
            .entities
            .iter()
            .filter_map(|e| if let Entity::Mover(m) = e { Some(m.clone()) } else { None })
            .collect();
        let obstacles: Vec<Obstacle> =
            self.entities.iter().filter_map(|e| if let Entity::Obstacle(o) = e { Some(*o) } else { None }).collect();
        let c = &self.config;
        // Everything here was checked when it was added or set: no per-decision checks.
        let mut board: Vec<Message> = members.iter().map(|m| m.robot.announce(&m.state)).collect();
        let (seen, sights) = broad_phase(c, &members, &board, &movers, &obstacles, now);
        let seen_all = process_cpu_seconds();
        let waiting: Vec<Vec<usize>> = (0..members.len())
            .into_par_iter()
            .map(|k| {
                let sources = Sources { seen: &seen, messages: &board, movers: &movers, obstacles: &obstacles };
                let view = members[k].robot.view(&sights[k], now, sources);
                members[k].robot.waiting_in(&view)
            })
            .collect();
        let yielding = c.undecided == UndecidedModel::Yield;
        let mut results: Vec<Option<Result<AgentDecision, SwarmError>>> = vec![None; members.len()];
        let (round_of, rounds, decisions_s) = crate::rounds::rounds(
            &mut board,
            &waiting,
            c.max_rounds,
            |board, k, last| {
                let started = std::time::Instant::now();
                let robot = &members[k].robot;
                let sources = Sources { seen: &seen, messages: board, movers: &movers, obstacles: &obstacles };
                let view = robot.view(&sights[k], now, sources);
                let mut out = robot.decide_view(&view, yielding && !last);
                if let Ok((d, _)) = &mut out {
                    d.micros = (started.elapsed().as_secs_f64() * 1e6) as f32;
                }
                out
            },
            |board, k, out| match out {
                Ok((d, m)) => {
                    board[k] = m;
                    results[k] = Some(Ok(d));
                }
                Err(e) => results[k] = Some(Err(e)),
            },
        );
        let mut decisions = Vec::with_capacity(results.len());
        for (k, r) in results.into_iter().enumerate() {
            let id = members[k].robot.id;
            let named = |e: SwarmError| {
                if e.field.starts_with("agents[") {
                    e
                } else {
                    SwarmError::new(Self::field(id, &e.field), e.reason)
                }
            };
            let mut d = r.expect("every agent decides in some round").map_err(named)?;
            d.round = round_of[k];
            decisions.push(d);
        }
        let broad_phase_s = seen_all - started;
        let protocol_s = (process_cpu_seconds() - seen_all - decisions_s).max(0.0);
        self.outcome = Outcome { rounds, decisions, cpu: PhaseCpu { broad_phase_s, protocol_s, decisions_s } };
        Ok(&self.outcome)
    }
}

/// A mover's checks (`Mover::validate`), and for a random one, that its measured speed is
/// consistent with its limits over one step of `dt`, as a controlled agent's must be.
fn check_mover(mover: &Mover, dt: f64) -> Result<(), SwarmError> {
    let field = format!("agents[{}]", mover.id);
    mover.validate(&field)?;
    if let MoverMotion::Random { state, limits } = &mover.motion {
        state.check_speed(&format!("{field}.state"), limits, dt)?;
    }
    Ok(())
}

/// Every message and mover seen once, for everyone; per agent, its sight: its
/// neighbourhood among them, gathered from the grid cells around it ring by ring until the
/// rest cannot change it. The seen entries are returned in the grid's cell order (neighbours
/// lie near each other in memory), and the agents are gathered in that order.
fn broad_phase(
    c: &SwarmConfig,
    members: &[&Member],
    board: &[Message],
    movers: &[Mover],
    obstacles: &[Obstacle],
    now: f64,
) -> (Vec<Seen>, Vec<Sight>) {
    let by_source: Vec<Seen> = board
        .par_iter()
        .enumerate()
        .map(|(k, m)| seen_message(k, m, now))
        .chain(movers.par_iter().enumerate().map(|(k, m)| seen_mover(k, m, now, c.dt)))
        .collect();
    let fold = |f: fn(&Seen) -> f64| by_source.iter().map(f).fold(0.0, f64::max);
    let (r_max, s_max, spread_max) = (fold(|s| s.radius), fold(|s| s.speed_bound), fold(|s| s.spread));
    let me = |k: usize, s: &Seen| {
        let m = members[k];
        Me {
            radius: m.robot.radius,
            speed_bound: m.robot.limits.speed_max,
            position_box: s.position_box,
            spread: s.spread,
        }
    };
    // Estimates farther apart than this are not interacting.
    let interaction = |me: &Me| (pair_reach(c, me, r_max, s_max) + me.spread + spread_max) * (1.0 + 1e-9);
    let widest = (0..members.len()).map(|k| interaction(&me(k, &by_source[k]))).fold(0.0, f64::max);
    // Cells at least the widest interaction range, and a whole fraction of the sensing range
    // (up to a quarter), so that whole rings cover it: a robot with few neighbours scans
    // exactly its sensing range (the grid may coarsen the cells by doubling, which keeps that).
    let parts = (c.sensing_range / widest).floor().clamp(1.0, 4.0);
    let cell = if c.sensing_range > widest { c.sensing_range / parts * (1.0 + 1e-8) } else { widest };
    let points: Vec<_> = by_source.iter().map(|s| s.centre).collect();
    let mut grid = Grid::build(&points, 0..points.len(), cell);
    let order = grid.renumber();
    let seen: Vec<Seen> = order.iter().map(|&i| by_source[i as usize]).collect();
    let points = grid.renumbered_points();
    // The agents (the first entries by source), in cell order: (agent, its seen entry).
    let agents: Vec<(usize, usize)> = order
        .iter()
        .enumerate()
        .filter(|(_, &i)| (i as usize) < members.len())
        .map(|(at, &i)| (i as usize, at))
        .collect();
    let mut gathered: Vec<(usize, Sight)> = agents
        .into_par_iter()
        .map(|(k, at)| {
            let robot = &members[k].robot;
            let own = members[k].state.aged(now, &robot.limits, robot.limits.speed_max);
            let me = robot.me(&own);
            let reach = interaction(&me);
            let mut gather = Gather::new(c, &me, reach);
            grid.for_each_by_rings(
                points[at],
                &mut gather,
                |g, j, q| {
                    let o = q - points[at];
                    if j != at && g.may_take(o.dot(o)) {
                        g.offer(j, &seen[j]);
                    }
                },
                |g, bound| !g.is_complete_beyond(bound),
            );
            (k, Sight { own, near: gather.finish(obstacles) })
        })
        .collect();
    // Back to the agents' order (each agent once: `order` is a permutation).
    gathered.sort_unstable_by_key(|g| g.0);
    (seen, gathered.into_iter().map(|g| g.1).collect())
}
