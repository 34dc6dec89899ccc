//! Right panel of the decision figure: the sectors in space, seen from above (x, y).

use super::colors::{CHOSEN, COLLISION, PREFERRED, PRIMARY, REACH};
use super::decision_figure::DecisionFigure;
use super::font::FAMILY;
use super::geometry::{annular_sector, circle, Bounds};
use intervade::{CommandBox, IBox3};
use plotters::coord::Shift;
use plotters::prelude::*;

type Area<'a, DB> = DrawingArea<DB, Shift>;

/// Horizontal ranges reached by the box's commands held for `t`: `speed · t · cos(pitch)`.
fn horizontal_range(u: &CommandBox, t: f64) -> (f64, f64) {
    let c = u.pitch.cos();
    (u.speed.lo * t * c.lo.max(0.0), u.speed.hi * t * c.hi)
}

fn rect(b: &IBox3, grow: f64) -> [(f64, f64); 2] {
    [(b.x.lo - grow, b.y.lo - grow), (b.x.hi + grow, b.y.hi + grow)]
}

/// Draws the panel.
pub fn draw<DB: DrawingBackend>(
    area: &Area<'_, DB>,
    fig: &DecisionFigure,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let u = &fig.admissible;
    let p = (fig.position.x, fig.position.y);
    let yaw = (u.yaw.lo, u.yaw.hi);
    let sector_dt = annular_sector(p, horizontal_range(u, fig.dt), yaw, 48);
    let sector_h = annular_sector(p, horizontal_range(u, fig.horizon), yaw, 48);
    let v = fig.chosen.velocity();
    let end = |t: f64| (p.0 + v.x * t, p.1 + v.y * t);
    let mut bounds = Bounds::EMPTY.with_all(sector_h.iter().copied()).with_all(circle(p, fig.radius, 16));
    for s in &fig.secondaries {
        let [a, b] = rect(&s.reach, s.radius);
        bounds = bounds.with(a.0, a.1).with(b.0, b.1);
    }
    let (w, h) = area.dim_in_pixel();
    let aspect = (w.saturating_sub(80)) as f64 / (h.saturating_sub(90)).max(1) as f64;
    let b = bounds.padded(0.06).headroom(0.35).with_aspect(aspect);
    let mut chart = ChartBuilder::on(area)
        .caption("sectors in space (top view)", (FAMILY, 18))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(b.x0..b.x1, b.y0..b.y1)?;
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .light_line_style(WHITE.mix(0.0))
        .label_style((FAMILY, 13))
        .axis_desc_style((FAMILY, 15))
        .draw()?;

    for s in &fig.secondaries {
        chart.draw_series(core::iter::once(Rectangle::new(rect(&s.reach, s.radius), REACH.mix(0.18).filled())))?;
        chart.draw_series(core::iter::once(Rectangle::new(rect(&s.reach, s.radius), REACH.stroke_width(1))))?;
    }
    chart
        .draw_series(core::iter::empty::<Rectangle<(f64, f64)>>())?
        .label("secondary: reachable over [0, H] (+ radius)")
        .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], REACH.mix(0.4).filled()));
    for s in &fig.secondaries {
        let c = s.now.mid();
        let degenerate = s.now.x.lo == s.now.x.hi && s.now.y.lo == s.now.y.hi;
        if degenerate {
            chart.draw_series(core::iter::once(Polygon::new(
                circle((c.x, c.y), s.radius.max(1e-3), 48),
                COLLISION.mix(0.55).filled(),
            )))?;
        } else {
            chart
                .draw_series(core::iter::once(Rectangle::new(rect(&s.now, s.radius), COLLISION.mix(0.55).filled())))?;
        }
        let label =
            EmptyElement::at((c.x, c.y)) + Text::new(s.name.clone(), (6, -16), (FAMILY, 13).into_font().color(&BLACK));
        chart.draw_series(core::iter::once(label))?;
    }
    chart
        .draw_series(core::iter::empty::<Rectangle<(f64, f64)>>())?
        .label("secondary now (+ radius)")
        .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], COLLISION.mix(0.55).filled()));

    chart
        .draw_series(core::iter::once(Polygon::new(circle(p, fig.radius.max(1e-3), 48), PRIMARY.mix(0.15).filled())))?;
    chart.draw_series(core::iter::once(PathElement::new(
        circle(p, fig.radius.max(1e-3), 48),
        PRIMARY.stroke_width(1),
    )))?;
    chart
        .draw_series(core::iter::once(Polygon::new(sector_dt.clone(), PRIMARY.mix(0.6).filled())))?
        .label("primary: end positions of U after dt")
        .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], PRIMARY.mix(0.6).filled()));
    let mut closed = sector_h.clone();
    closed.push(sector_h[0]);
    chart
        .draw_series(core::iter::once(PathElement::new(closed, PRIMARY.stroke_width(1))))?
        .label("primary: ... after H")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], PRIMARY.stroke_width(1)));
    let pv = fig.preferred.velocity();
    chart
        .draw_series(core::iter::once(PathElement::new(
            vec![p, (p.0 + pv.x * fig.horizon, p.1 + pv.y * fig.horizon)],
            PREFERRED.stroke_width(2),
        )))?
        .label("preferred over H")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], PREFERRED.stroke_width(2)));
    chart
        .draw_series(core::iter::once(PathElement::new(vec![p, end(fig.horizon)], CHOSEN.stroke_width(2))))?
        .label("chosen over H (x: after dt)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], CHOSEN.stroke_width(2)));
    chart.draw_series(core::iter::once(Cross::new(end(fig.dt), 7, CHOSEN.stroke_width(2))))?;
    let inside = |x: f64, y: f64| x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1;
    if let Some(g) = fig.goal.filter(|g| inside(g.x, g.y)) {
        chart
            .draw_series(core::iter::once(TriangleMarker::new((g.x, g.y), 8, PREFERRED.filled())))?
            .label("goal")
            .legend(|(x, y)| TriangleMarker::new((x + 7, y), 5, PREFERRED.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FAMILY, 12))
        .draw()?;
    Ok(())
}
