//! Agents' paths, seen from above (x, y) or from the side (x, z), with the obstacles.

use super::colors::{series, UNKNOWN};
use super::font::{ensure_font, FAMILY};
use super::geometry::{all_finite, circle, Bounds};
use super::{figure_error, refused, NOT_FINITE};
use crate::cli_error::CliResult;
use plotters::prelude::*;
use std::path::Path;

/// Which plane the paths are projected on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathsView {
    /// x, y (from above).
    Top,
    /// x, z (from the side, z up).
    Side,
}

impl PathsView {
    fn project(self, p: [f64; 3]) -> (f64, f64) {
        match self {
            PathsView::Top => (p[0], p[1]),
            PathsView::Side => (p[0], p[2]),
        }
    }

    fn axes(self) -> (&'static str, &'static str) {
        match self {
            PathsView::Top => ("x (m)", "y (m)"),
            PathsView::Side => ("x (m)", "z (m)"),
        }
    }
}

/// A static obstacle: a sphere, or a box inflated by a radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ObstacleShape {
    /// Centre and radius.
    Sphere {
        /// Centre (m).
        center: [f64; 3],
        /// Radius (m).
        radius: f64,
    },
    /// Corners and inflation radius.
    Box {
        /// Lower corner (m).
        min: [f64; 3],
        /// Upper corner (m).
        max: [f64; 3],
        /// Inflation (m).
        radius: f64,
    },
}

/// What a paths figure draws (positions step by step, per agent).
#[derive(Clone, Debug, Default)]
pub struct PathsData {
    /// Controlled agents: one colour each.
    pub cooperative: Vec<Vec<[f64; 3]>>,
    /// Random and predictable movers: grey.
    pub others: Vec<Vec<[f64; 3]>>,
    /// Static obstacles.
    pub obstacles: Vec<ObstacleShape>,
}

fn obstacle_points(view: PathsView, o: &ObstacleShape) -> Vec<(f64, f64)> {
    match *o {
        ObstacleShape::Sphere { center, radius } => circle(view.project(center), radius.max(1e-3), 48),
        ObstacleShape::Box { min, max, radius } => {
            let (a, b) = (view.project(min), view.project(max));
            let (x0, x1, y0, y1) = (a.0 - radius, b.0 + radius, a.1 - radius, b.1 + radius);
            vec![(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        }
    }
}

/// Writes one PNG: a line per agent, a dot at its start, a cross at its end.
///
/// Paths or obstacles beyond what a figure can show (coordinates past ±`FIGURE_LIMIT`, or
/// not finite) are refused as bad input (exit 2) before the file is written.
pub fn draw_paths(file: &Path, title: &str, view: PathsView, data: &PathsData) -> CliResult<()> {
    let moving = data.cooperative.iter().chain(&data.others);
    let projected: Vec<(f64, f64)> = moving.clone().flatten().map(|&p| view.project(p)).collect();
    let shapes: Vec<(f64, f64)> = data.obstacles.iter().flat_map(|o| obstacle_points(view, o)).collect();
    let extent = Bounds::EMPTY.with_all(projected.iter().copied()).with_all(shapes.iter().copied());
    let b = extent
        .padded(0.05)
        .with_aspect(1.0)
        .drawable(&extent)
        .and_then(|b| if all_finite(&projected) && all_finite(&shapes) { Ok(b) } else { Err(NOT_FINITE.into()) })
        .map_err(|why| refused(file, &why))?;
    ensure_font();
    let err = |e| figure_error(file, e);
    let root = BitMapBackend::new(file, (900, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (x_desc, y_desc) = view.axes();
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FAMILY, 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(b.x0..b.x1, b.y0..b.y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .light_line_style(WHITE.mix(0.0))
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style((FAMILY, 13))
        .axis_desc_style((FAMILY, 15))
        .draw()
        .map_err(err)?;
    chart
        .draw_series(data.obstacles.iter().map(|o| Polygon::new(obstacle_points(view, o), UNKNOWN.filled())))
        .map_err(err)?;
    // Many agents: more transparent lines so the crowd stays readable.
    let alpha = if data.cooperative.len() > 100 { 0.35 } else { 0.9 };
    let grey = RGBColor(90, 90, 90);
    let colored = data.cooperative.iter().enumerate().map(|(i, p)| (series(i).mix(alpha), p));
    let greys = data.others.iter().map(|p| (grey.mix(0.7), p));
    for (color, path) in colored.chain(greys) {
        let pts: Vec<(f64, f64)> = path.iter().map(|&p| view.project(p)).collect();
        chart.draw_series(core::iter::once(PathElement::new(pts.clone(), color.stroke_width(1)))).map_err(err)?;
        if let (Some(&first), Some(&last)) = (pts.first(), pts.last()) {
            chart.draw_series(core::iter::once(Circle::new(first, 2, color.filled()))).map_err(err)?;
            chart.draw_series(core::iter::once(Cross::new(last, 3, color.stroke_width(1)))).map_err(err)?;
        }
    }
    root.present().map_err(err)?;
    Ok(())
}
