//! Line charts of per-step series (minimum separation, decision time).

use super::colors::series;
use super::font::{ensure_font, FAMILY};
use super::geometry::Bounds;
use super::{figure_error, refused};
use crate::cli_error::CliResult;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::path::Path;

/// One named line.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend label.
    pub name: String,
    /// Points `(x, y)`; a non-finite one is a gap (the line is broken there).
    pub points: Vec<(f64, f64)>,
}

/// What a series chart draws.
#[derive(Clone, Debug)]
pub struct SeriesFigure {
    /// Title.
    pub title: String,
    /// x axis label.
    pub x_desc: String,
    /// y axis label.
    pub y_desc: String,
    /// The lines.
    pub series: Vec<Series>,
    /// A dashed horizontal line and its label (e.g. separation ratio 1 = contact).
    pub reference: Option<(f64, String)>,
}

/// Writes the chart as a PNG to `file`.
///
/// Values beyond what a figure can show (past ±`FIGURE_LIMIT`; non-finite ones are gaps)
/// are refused as bad input (exit 2) before the file is written.
pub fn draw_series(file: &Path, fig: &SeriesFigure) -> CliResult<()> {
    let mut bounds = Bounds::EMPTY.with_all(fig.series.iter().flat_map(|s| s.points.iter().copied()));
    if let Some((y, _)) = fig.reference {
        bounds = bounds.with(bounds.x0.min(0.0), y);
    }
    // Values start at 0 unless they are all far above it.
    if bounds.y0 > 0.0 && bounds.y0 < 0.5 * bounds.y1 {
        bounds.y0 = 0.0;
    }
    let b = bounds.padded(0.04).drawable(&bounds).map_err(|why| refused(file, &why))?;
    ensure_font();
    let err = |e| figure_error(file, e);
    let root = BitMapBackend::new(file, (1000, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&fig.title, (FAMILY, 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(b.x0..b.x1, b.y0..b.y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(fig.x_desc.as_str())
        .y_desc(fig.y_desc.as_str())
        .light_line_style(WHITE.mix(0.0))
        .label_style((FAMILY, 13))
        .axis_desc_style((FAMILY, 15))
        .draw()
        .map_err(err)?;
    for (i, s) in fig.series.iter().enumerate() {
        let color = series(i);
        for segment in segments(&s.points) {
            chart.draw_series(LineSeries::new(segment, color.stroke_width(2))).map_err(err)?;
        }
        chart
            .draw_series(core::iter::empty::<PathElement<(f64, f64)>>())
            .map_err(err)?
            .label(s.name.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2)));
    }
    if let Some((y, label)) = &fig.reference {
        let line = DashedPathElement::new(vec![(b.x0, *y), (b.x1, *y)], 6, 4, BLACK.stroke_width(1));
        chart
            .draw_series(core::iter::once(line))
            .map_err(err)?
            .label(label.clone())
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK.stroke_width(1)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FAMILY, 13))
        .draw()
        .map_err(err)?;
    root.present().map_err(err)?;
    Ok(())
}

/// The runs of finite points between gaps.
fn segments(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for &p in points {
        if p.0.is_finite() && p.1.is_finite() {
            if let Some(s) = out.last_mut() {
                s.push(p);
            }
        } else if out.last().is_some_and(|s| !s.is_empty()) {
            out.push(Vec::new());
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn gaps_split_lines() {
        let s = super::segments(&[(0.0, 1.0), (1.0, f64::NAN), (2.0, 2.0), (3.0, 3.0), (4.0, f64::NAN)]);
        assert_eq!(s, vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 3.0)]]);
    }
}
