//! The façade, in the RVO2 style: add agents, step, read back states and metrics.

use crate::accounting::{KeptProofs, Totals};
use crate::config::SimConfig;
use crate::error::SimError;
use crate::metrics::{Metrics, StepSeries};
use crate::replay::ReplayWriter;
use crate::sensing::History;
use crate::spec::{AgentId, AgentKind, AgentSpec};
use intervade::{AgentState, Command, Continuation, Limits, Vec3};
use intervade_swarm::{Localiser, Swarm};
use std::path::{Path, PathBuf};

/// An agent as the simulation holds it (read back with [`Simulation::agents`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SimAgent {
    /// Its id (index).
    pub id: AgentId,
    /// How it moves.
    pub kind: AgentKind,
    /// State now: position, and the speed, yaw and pitch of the last command.
    pub state: AgentState,
    /// Body radius (m).
    pub radius: f64,
    /// Kinematic limits.
    pub limits: Limits,
    /// Goal (cooperative agents).
    pub goal: Option<Vec3>,
    /// Start position.
    pub start: Vec3,
    /// Time (s) at which it first came within `goal_tolerance` of its goal.
    pub reached_at: Option<f64>,
    /// Path length travelled so far (m).
    pub path_length: f64,
    /// Path length when it reached its goal (m).
    pub path_length_at_reach: Option<f64>,
    /// Command applied during the last step.
    pub last_command: Option<Command>,
    /// Whether that command was proved free (interval methods).
    pub last_proved_free: bool,
}

impl SimAgent {
    /// Whether it runs the run's method (cooperative).
    pub fn is_cooperative(&self) -> bool {
        matches!(self.kind, AgentKind::Cooperative)
    }

    /// Whether it is a static obstacle.
    pub fn is_static(&self) -> bool {
        matches!(self.kind, AgentKind::Static(_))
    }

    /// Velocity of the state (last command held).
    pub fn velocity(&self) -> Vec3 {
        Command::new(self.state.speed, self.state.yaw, self.state.pitch).velocity()
    }
}

/// What one step did.
#[derive(Clone, Debug, PartialEq)]
pub struct StepReport {
    /// Index of the step just done (0-based).
    pub step: usize,
    /// Simulation time at its end (s).
    pub time: f64,
    /// Priority rounds of the cooperative protocol used.
    pub rounds: usize,
    /// New collision episodes.
    pub collisions: usize,
    /// Pair-steps in collision that a cooperative agent's proof in force covered.
    pub guarantee_violations: usize,
    /// Verdicts on the cooperative agents of the new episodes: moving, at fault.
    pub at_fault_contacts: usize,
    /// At rest, not at fault.
    pub not_at_fault_contacts: usize,
    /// Least separation ratio during the step.
    pub min_separation_ratio: Option<f64>,
    /// Decisions that used the fallback.
    pub fallbacks: usize,
    /// Decisions whose neighbour list was capped.
    pub neighbour_cap_hits: usize,
    /// Wall time of the step (s).
    pub wall_time_s: f64,
}

/// A simulation: agents, their states, and what was measured so far.
pub struct Simulation {
    pub(crate) config: SimConfig,
    pub(crate) scenario: String,
    pub(crate) agents: Vec<SimAgent>,
    pub(crate) steps_done: usize,
    pub(crate) history: History,
    /// What each agent knows of its own position, step to step.
    pub(crate) localisers: Vec<Localiser>,
    pub(crate) trajectories: Vec<Vec<Vec3>>,
    pub(crate) series: StepSeries,
    pub(crate) totals: Totals,
    /// The swarm that decides for the cooperative agents (ids are the agents' indices).
    pub(crate) swarm: Swarm,
    /// The replay file being written, if asked for.
    pub(crate) replay: Option<ReplayWriter>,
}

impl Simulation {
    /// An empty simulation (the configuration is validated).
    pub fn new(config: SimConfig) -> Result<Self, SimError> {
        config.validate()?;
        let swarm = Swarm::new(config.swarm())?;
        let kept_proofs = KeptProofs::new(config.interval.continuation == Continuation::Stop);
        Ok(Self {
            swarm,
            config,
            scenario: String::new(),
            agents: Vec::new(),
            steps_done: 0,
            history: History::default(),
            localisers: Vec::new(),
            trajectories: Vec::new(),
            series: StepSeries::default(),
            totals: Totals { kept_proofs, ..Totals::default() },
            replay: None,
        })
    }

    /// Name reported as `Metrics::scenario`.
    pub fn set_scenario_name(&mut self, name: &str) {
        self.scenario = name.to_string();
    }

    /// Adds an agent (validated); agents must be added before the first step.
    pub fn add_agent(&mut self, spec: AgentSpec) -> Result<AgentId, SimError> {
        if self.steps_done > 0 {
            return Err(SimError::new("add_agent", "agents must be added before the first step"));
        }
        let id = self.agents.len();
        let agent = crate::step::admit(&self.config, id, spec)?;
        let added = crate::members::join(&mut self.swarm, &agent)?;
        debug_assert_eq!(added, id as u64, "the swarm's ids are the simulation's indices");
        self.trajectories.push(vec![agent.state.position]);
        self.localisers.push(Localiser::new(self.config.dt, self.config.interval.execution)?);
        self.agents.push(agent);
        Ok(id)
    }

    /// Sets the goal of a cooperative agent.
    pub fn set_goal(&mut self, id: AgentId, goal: Vec3) -> Result<(), SimError> {
        let field = format!("agents[{id}].goal");
        if !goal.is_finite() {
            return Err(SimError::new(field, "must be finite (not NaN or infinite)"));
        }
        let a = self.agents.get_mut(id).ok_or_else(|| SimError::new(field.clone(), "no such agent"))?;
        if !a.is_cooperative() {
            return Err(SimError::new(field, "only cooperative agents have goals"));
        }
        self.swarm.set_target(id as u64, intervade_swarm::Target::Goal(goal))?;
        a.goal = Some(goal);
        a.reached_at = None;
        a.path_length_at_reach = None;
        Ok(())
    }

    /// Records the run into a replay file at `path` (created now; docs/replay.md), one line
    /// per step from the first; call it before the first step, then [`Self::finish_replay`]
    /// after the last. Without it nothing is recorded and nothing is paid.
    pub fn record_replay(&mut self, path: impl AsRef<Path>) -> Result<(), SimError> {
        if self.steps_done > 0 {
            return Err(SimError::new("replay", "must be asked for before the first step"));
        }
        if let Some(r) = &self.replay {
            return Err(SimError::new("replay", format!("already recorded to {}", r.path().display())));
        }
        self.replay = Some(ReplayWriter::create(path.as_ref())?);
        Ok(())
    }

    /// Completes the replay file (its header alone if no step was taken) and returns its
    /// path; `None` if none was being recorded. A replay dropped unfinished is completed
    /// too, but its errors are lost.
    pub fn finish_replay(&mut self) -> Result<Option<PathBuf>, SimError> {
        match self.replay.take() {
            Some(r) => r.finish(&self.config, &self.scenario, &self.agents).map(Some),
            None => Ok(None),
        }
    }

    /// One step: sense, decide (in parallel rounds), move, account.
    pub fn step(&mut self) -> Result<StepReport, SimError> {
        crate::step::step(self)
    }

    /// Steps until every cooperative agent has reached its goal, or `max_steps` steps.
    pub fn run(&mut self, max_steps: usize) -> Result<Metrics, SimError> {
        for _ in 0..max_steps {
            if self.all_reached() {
                break;
            }
            self.step()?;
        }
        Ok(self.metrics())
    }

    /// Whether every cooperative agent has reached its goal (false if there is none).
    pub fn all_reached(&self) -> bool {
        let mut coop = self.agents.iter().filter(|a| a.is_cooperative()).peekable();
        coop.peek().is_some() && coop.all(|a| a.reached_at.is_some())
    }

    /// Every agent, by id.
    pub fn agents(&self) -> &[SimAgent] {
        &self.agents
    }

    /// The swarm that decides for the cooperative agents (its ids are the agents' indices).
    pub fn swarm(&self) -> &Swarm {
        &self.swarm
    }

    /// The configuration.
    pub fn config(&self) -> &SimConfig {
        &self.config
    }

    /// Simulation time (s).
    pub fn time(&self) -> f64 {
        self.steps_done as f64 * self.config.dt
    }

    /// Steps done.
    pub fn steps_done(&self) -> usize {
        self.steps_done
    }

    /// Per-step series.
    pub fn series(&self) -> &StepSeries {
        &self.series
    }

    /// Per agent, its position at the start and after each step (empty past the start if
    /// `record_trajectories` is false).
    pub fn trajectories(&self) -> &[Vec<Vec3>] {
        &self.trajectories
    }

    /// The summary so far.
    pub fn metrics(&self) -> Metrics {
        crate::accounting::summarise(self)
    }
}
