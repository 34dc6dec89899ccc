//! The machine-readable result of `intervade free --json` (documented in docs/cli.md).

use super::solve::Solved;
use crate::problem::{Preference, Problem};
use intervade::collision::PavingCounts;
use intervade::{Command, CommandBox, Fallback, IBox3, Interval, Method, Strategy};
use serde::Serialize;

/// Everything one decision shows.
#[derive(Clone, Debug, Serialize)]
pub struct FreeReport {
    /// The problem file.
    pub problem: String,
    /// `seed`, `bisect` or `paving`.
    pub method: &'static str,
    /// The strategy that chose among free commands.
    pub strategy: Strategy,
    /// Inclusion tests run by the decision.
    pub tests: usize,
    /// The admissible box U.
    pub admissible: BoxOut,
    /// The preferred command (given, or toward `goal`).
    pub preferred: CommandOut,
    /// The goal, if the preference was given as one.
    pub goal: Option<[f64; 3]>,
    /// Per secondary, in input order.
    pub secondaries: Vec<SecondaryOut>,
    /// The free set.
    pub free_set: FreeSetOut,
    /// The chosen command.
    pub command: CommandOut,
    /// Whether the chosen command lies in the method's free set (a proof for bisect, paving).
    pub proved_free: bool,
    /// Whether the preferred command itself was proved free (the core's fast path).
    pub preferred_free: bool,
    /// Whether no command was free and the fallback chose.
    pub fallback_used: bool,
    /// The fallback that chose, if any: `max_clearance` or `brake`.
    pub fallback: Option<Fallback>,
    /// Whether the interval test of the chosen command alone returned 1 for every secondary.
    pub check_all_free: bool,
}

/// One secondary's results.
#[derive(Clone, Debug, Serialize)]
pub struct SecondaryOut {
    /// Position in the input list.
    pub index: usize,
    /// Its label.
    pub name: String,
    /// Its type, as in the input.
    #[serde(rename = "type")]
    pub kind: &'static str,
    /// Its radius (m).
    pub radius: f64,
    /// The inclusion test of the whole of U: `"1"`, `"[0,1]"` or `"0"`.
    pub test: &'static str,
    /// Seed, bisect: the collision box J (commands outside it are free of this secondary);
    /// null when all of U is. Paving: always null. The hull of `pieces`.
    pub collision_box: Option<BoxOut>,
    /// Seed, bisect: up to `MAX_PIECES` boxes inside J holding every command of U not proved
    /// free of this secondary (bisect splits a large J; seed: J alone); empty when all of U
    /// is free of it, and for paving.
    pub pieces: Vec<BoxOut>,
    /// Box of every position it may occupy over `[0, horizon]` (m).
    pub reach_bounds: SpaceBoxOut,
    /// The interval test of the chosen command alone against it.
    pub check: &'static str,
}

/// The free set F.
#[derive(Clone, Debug, Serialize)]
pub struct FreeSetOut {
    /// `"admissible_minus_collision_boxes"` (seed, bisect: F = U minus every piece of every
    /// J) or `"paving"` (F contains the union of `boxes`).
    pub representation: &'static str,
    /// Paving: the proved-free boxes.
    pub boxes: Vec<BoxOut>,
    /// Paving: the counts of the paving.
    pub paving: Option<PavingCounts>,
    /// Bisect with `config.refine`: F also holds the commands inside a J that a test of the
    /// command alone proved free of that J's secondary (text output only).
    #[serde(skip)]
    pub refined: bool,
}

/// A box of commands, each dimension `[lo, hi]` (m/s, rad, rad).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct BoxOut {
    /// Speeds (m/s).
    pub speed: [f64; 2],
    /// Yaws (rad).
    pub yaw: [f64; 2],
    /// Pitches (rad).
    pub pitch: [f64; 2],
}

/// A box of positions (m).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct SpaceBoxOut {
    /// Lower corner.
    pub min: [f64; 3],
    /// Upper corner.
    pub max: [f64; 3],
}

/// A command, with its angles also in degrees and its velocity.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct CommandOut {
    /// Speed (m/s).
    pub speed: f64,
    /// Yaw (rad).
    pub yaw: f64,
    /// Pitch (rad).
    pub pitch: f64,
    /// Yaw (degrees).
    pub yaw_deg: f64,
    /// Pitch (degrees).
    pub pitch_deg: f64,
    /// Velocity (m/s).
    pub velocity: [f64; 3],
}

impl From<Command> for CommandOut {
    fn from(c: Command) -> Self {
        let v = c.velocity();
        Self {
            speed: c.speed,
            yaw: c.yaw,
            pitch: c.pitch,
            yaw_deg: c.yaw.to_degrees(),
            pitch_deg: c.pitch.to_degrees(),
            velocity: [v.x, v.y, v.z],
        }
    }
}

fn pair(i: Interval) -> [f64; 2] {
    [i.lo, i.hi]
}

impl From<CommandBox> for BoxOut {
    fn from(b: CommandBox) -> Self {
        Self { speed: pair(b.speed), yaw: pair(b.yaw), pitch: pair(b.pitch) }
    }
}

impl From<IBox3> for SpaceBoxOut {
    fn from(b: IBox3) -> Self {
        Self { min: [b.x.lo, b.y.lo, b.z.lo], max: [b.x.hi, b.y.hi, b.z.hi] }
    }
}

/// The method's name in files.
pub fn method_name(m: &Method) -> &'static str {
    match m {
        Method::Seed { .. } => "seed",
        Method::Bisect { .. } => "bisect",
        Method::Paving { .. } => "paving",
    }
}

/// Assembles the report.
pub fn build_report(file: &str, p: &Problem, s: &Solved) -> FreeReport {
    let d = &s.decision;
    let secondaries = p
        .secondaries
        .iter()
        .enumerate()
        .map(|(i, sec)| SecondaryOut {
            index: i,
            name: sec.name.clone(),
            kind: sec.kind.as_str(),
            radius: sec.radius,
            test: s.results[i].test.as_str(),
            collision_box: s.results[i].collision_box.map(BoxOut::from),
            pieces: s.results[i].pieces.as_slice().iter().copied().map(BoxOut::from).collect(),
            reach_bounds: s.reach_bounds[i].into(),
            check: s.check[i].as_str(),
        })
        .collect();
    let paving = matches!(p.config.method, Method::Paving { .. });
    let free_set = FreeSetOut {
        representation: if paving { "paving" } else { "admissible_minus_collision_boxes" },
        boxes: s.free_boxes.iter().copied().map(BoxOut::from).collect(),
        paving: d.paving,
        refined: p.config.refine && matches!(p.config.method, Method::Bisect { .. }),
    };
    FreeReport {
        problem: file.to_string(),
        method: method_name(&p.config.method),
        strategy: p.config.strategy,
        tests: d.tests,
        admissible: d.admissible.into(),
        preferred: p.preferred.into(),
        goal: match p.preference {
            Preference::Goal(g) => Some([g.x, g.y, g.z]),
            Preference::Command => None,
        },
        secondaries,
        free_set,
        command: d.command.into(),
        proved_free: d.proved_free,
        preferred_free: d.preferred_free,
        fallback_used: d.fallback.is_some(),
        fallback: d.fallback,
        check_all_free: s.check.iter().all(|c| c.is_free()),
    }
}
