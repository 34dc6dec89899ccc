//! Right panel of the decision figure: the sectors in space, seen from above (x, y).

use super::colors::{CHOSEN, COLLISION, PREFERRED, PRIMARY, REACH};
use super::decision_figure::DecisionFigure;
use super::font::FAMILY;
use super::geometry::{all_finite, annular_sector, circle, clip_segment, Bounds};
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

/// What the panel draws, computed (and checked) before plotters sees any of it.
pub struct Layout {
    /// The chart's ranges.
    pub bounds: Bounds,
    sector_dt: Vec<(f64, f64)>,
    sector_h: Vec<(f64, f64)>,
}

/// The panel's shapes and extent for a drawing area of `size` pixels, or why a figure
/// cannot show them (see [`Bounds::drawable`]).
pub fn layout(size: (u32, u32), fig: &DecisionFigure) -> Result<Layout, String> {
    let u = &fig.admissible;
    let p = (fig.position.x, fig.position.y);
    let yaw = (u.yaw.lo, u.yaw.hi);
    let sector_dt = annular_sector(p, horizontal_range(u, fig.dt), yaw, 48);
    let sector_h = annular_sector(p, horizontal_range(u, fig.horizon), yaw, 48);
    let primary = circle(p, fig.radius, 16);
    let mut bounds = Bounds::EMPTY.with_all(sector_h.iter().copied()).with_all(primary.iter().copied());
    let mut finite = all_finite(&sector_dt) && all_finite(&sector_h) && all_finite(&primary);
    for s in &fig.secondaries {
        let [a, b] = rect(&s.reach, s.radius);
        let c = s.now.mid();
        finite &= all_finite(&[a, b, (c.x, c.y)]) && all_finite(&rect(&s.now, s.radius));
        bounds = bounds.with(a.0, a.1).with(b.0, b.1);
    }
    let (w, h) = size;
    let aspect = (w.saturating_sub(80)) as f64 / (h.saturating_sub(90)).max(1) as f64;
    let bounds = bounds.padded(0.06).headroom(0.35).with_aspect(aspect).drawable(&bounds)?;
    if !finite {
        return Err(super::NOT_FINITE.into());
    }
    Ok(Layout { bounds, sector_dt, sector_h })
}

/// Draws the panel as laid out by [`layout`].
pub fn draw<DB: DrawingBackend>(
    area: &Area<'_, DB>,
    fig: &DecisionFigure,
    layout: &Layout,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let Layout { bounds: b, sector_dt, sector_h } = layout;
    let p = (fig.position.x, fig.position.y);
    let v = fig.chosen.velocity();
    let end = |t: f64| (p.0 + v.x * t, p.1 + v.y * t);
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
    // Lines are clipped to the view: the preferred velocity may lie far outside U.
    let pv = fig.preferred.velocity();
    let line = |v: (f64, f64)| clip_segment(p, v, fig.horizon, b).map(Vec::from).unwrap_or_default();
    chart
        .draw_series(core::iter::once(PathElement::new(line((pv.x, pv.y)), PREFERRED.stroke_width(2))))?
        .label("preferred over H")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], PREFERRED.stroke_width(2)));
    chart
        .draw_series(core::iter::once(PathElement::new(line((v.x, v.y)), CHOSEN.stroke_width(2))))?
        .label("chosen over H (x: after dt)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], CHOSEN.stroke_width(2)));
    if b.contains(end(fig.dt)) {
        chart.draw_series(core::iter::once(Cross::new(end(fig.dt), 7, CHOSEN.stroke_width(2))))?;
    }
    if let Some(g) = fig.goal.filter(|g| b.contains((g.x, g.y))) {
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
