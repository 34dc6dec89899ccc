//! PNG figures (plotters, bitmap backend, embedded font).

mod colors;
mod command_space;
mod decision_figure;
mod font;
mod geometry;
mod paths_figure;
mod series_figure;
mod top_view;

pub use decision_figure::{draw_decision, DecisionFigure, SecondaryShape};
pub use paths_figure::{draw_paths, ObstacleShape, PathsData, PathsView};
pub use series_figure::{draw_series, Series, SeriesFigure};

use crate::cli_error::CliError;
use std::path::Path;

/// A drawing failure on `path`, as the tool reports it.
pub(crate) fn figure_error(path: &Path, e: impl core::fmt::Display) -> CliError {
    CliError::failure(format!("figure {}: {e}", path.display()))
}

/// A figure refused for its extent (bad input, exit 2): `why` it cannot be drawn.
pub(crate) fn refused(path: &Path, why: &str) -> CliError {
    CliError::input(path, "", format!("cannot draw this figure: {why}; the other outputs do not depend on it"))
}

/// Why a figure with a NaN or infinite coordinate is refused.
pub(crate) const NOT_FINITE: &str = "a point has a coordinate beyond the float range";
