//! The figure of one decision, like the report's Fig. 1: the command space (collision
//! boxes' pieces red, a J split in pieces outlined, free boxes green, chosen command marked) beside the sectors in space (top
//! view: the primary's sector of end positions, the secondaries' positions and reachable
//! boxes).

use super::font::ensure_font;
use super::{command_space, figure_error, top_view};
use crate::cli_error::{CliError, CliResult};
use intervade::{Command, CommandBox, IBox3, Vec3};
use plotters::prelude::*;
use std::path::Path;

/// One secondary as the figure shows it.
#[derive(Clone, Debug)]
pub struct SecondaryShape {
    /// Label.
    pub name: String,
    /// Positions it may occupy now (a point or a box).
    pub now: IBox3,
    /// Every position it may occupy over `[0, horizon]`.
    pub reach: IBox3,
    /// Radius (m).
    pub radius: f64,
    /// Collision box J in the command space (seed, bisect), if any: the hull of `pieces`.
    pub collision_box: Option<CommandBox>,
    /// The boxes inside J that hold its collision set (bisect: up to 4; seed: J alone).
    pub pieces: Vec<CommandBox>,
}

/// What the decision figure draws.
#[derive(Clone, Debug)]
pub struct DecisionFigure {
    /// Title (e.g. the problem file and method).
    pub title: String,
    /// Admissible box U.
    pub admissible: CommandBox,
    /// Whether the free set is a paving (`free_boxes`) rather than U minus the J's.
    pub paving: bool,
    /// Whether the method's free set is a proof (false for the seed's algorithm).
    pub sound: bool,
    /// Paving: proved-free boxes.
    pub free_boxes: Vec<CommandBox>,
    /// Chosen command.
    pub chosen: Command,
    /// Whether the chosen command is in the free set (else the fallback chose it).
    pub chosen_free: bool,
    /// Preferred command.
    pub preferred: Command,
    /// Primary position (m).
    pub position: Vec3,
    /// Primary radius (m).
    pub radius: f64,
    /// Step (s): the sector of end positions is `U` held for `dt`.
    pub dt: f64,
    /// Horizon (s).
    pub horizon: f64,
    /// Goal, if given.
    pub goal: Option<Vec3>,
    /// Secondaries.
    pub secondaries: Vec<SecondaryShape>,
}

/// Width and height of the decision figure (px).
pub const SIZE: (u32, u32) = (1400, 640);

/// Height of the title strip (px).
const TITLE: u32 = 40;

/// Writes the figure as a PNG to `path`. A figure whose extent is beyond what can be drawn
/// (coordinates past ±`FIGURE_LIMIT`, e.g. radii or positions near 1e308) is bad input for
/// `--figure` (exit 2), refused before anything is drawn or written.
pub fn draw_decision(path: &Path, fig: &DecisionFigure) -> CliResult<()> {
    let refuse = |panel: &str, why: String| {
        let path = path.display();
        CliError::usage("--figure", format!("cannot draw {path} ({panel}): {why}; the decision does not depend on it"))
    };
    let left_bounds = command_space::layout(fig).map_err(|why| refuse("command space", why))?;
    let right_size = (SIZE.0 - SIZE.0 / 2, SIZE.1 - TITLE);
    let right_layout = top_view::layout(right_size, fig).map_err(|why| refuse("top view", why))?;
    ensure_font();
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    let err = |e| figure_error(path, e);
    root.fill(&WHITE).map_err(err)?;
    let (title, body) = root.split_vertically(TITLE);
    title.titled(&fig.title, (super::font::FAMILY, 22)).map_err(err)?;
    let (left, right) = body.split_horizontally(SIZE.0 / 2);
    debug_assert_eq!(right.dim_in_pixel(), right_size);
    command_space::draw(&left, fig, &left_bounds).map_err(err)?;
    top_view::draw(&right, fig, &right_layout).map_err(err)?;
    root.present().map_err(err)?;
    Ok(())
}
