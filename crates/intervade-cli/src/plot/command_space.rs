//! Left panel of the decision figure: the command space, speed over yaw (degrees).

use super::colors::{CHOSEN, COLLISION, FREE, PREFERRED, UNKNOWN};
use super::decision_figure::DecisionFigure;
use super::font::FAMILY;
use super::geometry::{all_finite, Bounds};
use intervade::{Command, CommandBox};
use plotters::coord::Shift;
use plotters::prelude::*;

type Area<'a, DB> = DrawingArea<DB, Shift>;

fn corners(b: &CommandBox) -> [(f64, f64); 2] {
    [(b.yaw.lo.to_degrees(), b.speed.lo), (b.yaw.hi.to_degrees(), b.speed.hi)]
}

fn point(u: &CommandBox, c: &Command) -> (f64, f64) {
    (u.unwrap_yaw(c.yaw).to_degrees(), c.speed)
}

/// The panel's ranges, or why a figure cannot show them (see [`Bounds::drawable`]).
pub fn layout(fig: &DecisionFigure) -> Result<Bounds, String> {
    let u = &fig.admissible;
    let [a, b] = corners(u);
    let points = [a, b, point(u, &fig.chosen), point(u, &fig.preferred)];
    let data = Bounds::EMPTY.with_all(points);
    let bounds = data.padded(0.08).headroom(0.25).drawable(&data)?;
    // Free and collision boxes lie in U; the markers are in the bounds.
    if !all_finite(&points) {
        return Err(super::NOT_FINITE.into());
    }
    Ok(bounds)
}

/// Draws the panel within `bounds` (from [`layout`]).
pub fn draw<DB: DrawingBackend>(
    area: &Area<'_, DB>,
    fig: &DecisionFigure,
    bounds: &Bounds,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let u = &fig.admissible;
    let pitch_note = if u.pitch.hi > u.pitch.lo { " (projection over pitch)" } else { "" };
    let mut chart = ChartBuilder::on(area)
        .caption(format!("command space{pitch_note}"), (FAMILY, 18))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(bounds.x0..bounds.x1, bounds.y0..bounds.y1)?;
    chart
        .configure_mesh()
        .x_desc("yaw (deg)")
        .y_desc("speed (m/s)")
        .light_line_style(WHITE.mix(0.0))
        .label_style((FAMILY, 13))
        .axis_desc_style((FAMILY, 15))
        .draw()?;

    let (u_color, u_label) = match (fig.paving, fig.sound) {
        (true, _) => (UNKNOWN, "U: not proved free"),
        (false, true) => (FREE, "U minus the pieces: proved free"),
        (false, false) => (FREE, "U minus J's: claimed free (seed, unproved)"),
    };
    chart
        .draw_series(core::iter::once(Rectangle::new(corners(u), u_color.mix(0.55).filled())))?
        .label(u_label)
        .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], u_color.mix(0.55).filled()));
    if fig.paving {
        chart
            .draw_series(fig.free_boxes.iter().map(|b| Rectangle::new(corners(b), FREE.mix(0.9).filled())))?
            .label("paving: proved-free boxes")
            .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], FREE.mix(0.9).filled()));
    }
    let pieces: Vec<_> = fig.secondaries.iter().flat_map(|s| s.pieces.iter()).collect();
    if !pieces.is_empty() {
        chart
            .draw_series(pieces.iter().map(|p| Rectangle::new(corners(p), COLLISION.mix(0.45).filled())))?
            .label("collision boxes J (their pieces)")
            .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], COLLISION.mix(0.45).filled()));
        chart.draw_series(pieces.iter().map(|p| Rectangle::new(corners(p), COLLISION.stroke_width(1))))?;
    }
    // A J split in pieces: its hull outlined, the commands between its pieces free.
    let split: Vec<_> = fig.secondaries.iter().filter(|s| s.pieces.len() > 1).filter_map(|s| s.collision_box).collect();
    if !split.is_empty() {
        chart
            .draw_series(split.iter().map(|j| Rectangle::new(corners(j), COLLISION.stroke_width(3))))?
            .label("J split in pieces: its hull")
            .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], COLLISION.stroke_width(3)));
    }
    let boxes: Vec<_> = fig.secondaries.iter().filter_map(|s| s.collision_box.map(|j| (s.name.as_str(), j))).collect();
    // Names just above each J's lower-left corner, staggered so that equal corners stay readable.
    chart.draw_series(boxes.iter().enumerate().map(|(i, (name, j))| {
        let [lo, _] = corners(j);
        let offset = (4 + 60 * i as i32, -18);
        EmptyElement::at(lo) + Text::new(name.to_string(), offset, (FAMILY, 13).into_font().color(&BLACK))
    }))?;
    chart.draw_series(core::iter::once(Rectangle::new(corners(u), BLACK.stroke_width(1))))?;
    chart
        .draw_series(core::iter::once(Circle::new(point(u, &fig.preferred), 7, PREFERRED.stroke_width(2))))?
        .label("preferred")
        .legend(|(x, y)| Circle::new((x + 7, y), 5, PREFERRED.stroke_width(2)));
    let chosen_label = if fig.chosen_free { "chosen (free)" } else { "chosen (fallback)" };
    chart
        .draw_series(core::iter::once(Cross::new(point(u, &fig.chosen), 8, CHOSEN.stroke_width(3))))?
        .label(chosen_label)
        .legend(|(x, y)| Cross::new((x + 7, y), 5, CHOSEN.stroke_width(2)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FAMILY, 13))
        .draw()?;
    Ok(())
}
