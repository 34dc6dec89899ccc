//! Plane shapes for the figures: bounds, annular sectors and circles as polygons.

use crate::cli_error::number;

/// An axis-aligned rectangle in plot coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Least x.
    pub x0: f64,
    /// Greatest x.
    pub x1: f64,
    /// Least y.
    pub y0: f64,
    /// Greatest y.
    pub y1: f64,
}

impl Bounds {
    /// No points yet.
    pub const EMPTY: Bounds =
        Bounds { x0: f64::INFINITY, x1: f64::NEG_INFINITY, y0: f64::INFINITY, y1: f64::NEG_INFINITY };

    /// Grown to hold `(x, y)` (non-finite points are ignored).
    pub fn with(mut self, x: f64, y: f64) -> Self {
        if x.is_finite() && y.is_finite() {
            self.x0 = self.x0.min(x);
            self.x1 = self.x1.max(x);
            self.y0 = self.y0.min(y);
            self.y1 = self.y1.max(y);
        }
        self
    }

    /// Grown to hold every point.
    pub fn with_all(self, pts: impl IntoIterator<Item = (f64, f64)>) -> Self {
        pts.into_iter().fold(self, |b, (x, y)| b.with(x, y))
    }

    /// Padded by `frac` of each side's own length; a degenerate side becomes one unit (or
    /// the other side's length) wide around its centre; an empty box becomes `[-1, 1]²`.
    pub fn padded(self, frac: f64) -> Self {
        if !(self.x0.is_finite() && self.y0.is_finite()) {
            return Bounds { x0: -1.0, x1: 1.0, y0: -1.0, y1: 1.0 };
        }
        let (w, h) = (self.x1 - self.x0, self.y1 - self.y0);
        let fallback = w.max(h).max(1e-9);
        let pad = |lo: f64, hi: f64| {
            let span = hi - lo;
            if span <= 1e-12 * fallback.max(1.0) {
                let half = 0.5 * if fallback > 1e-9 { fallback } else { 1.0 };
                (lo - half, hi + half)
            } else {
                (lo - frac * span, hi + frac * span)
            }
        };
        let (x0, x1) = pad(self.x0, self.x1);
        let (y0, y1) = pad(self.y0, self.y1);
        Bounds { x0, x1, y0, y1 }
    }

    /// Extra room above, `frac` of the height (for a legend).
    pub fn headroom(mut self, frac: f64) -> Self {
        self.y1 += frac * (self.y1 - self.y0);
        self
    }

    /// The same centre, with the aspect ratio `width / height = aspect` (sides only grow).
    pub fn with_aspect(self, aspect: f64) -> Self {
        let (w, h) = (self.x1 - self.x0, self.y1 - self.y0);
        let (cx, cy) = (0.5 * (self.x0 + self.x1), 0.5 * (self.y0 + self.y1));
        let (w, h) = if w / h > aspect { (w, w / aspect) } else { (h * aspect, h) };
        Bounds { x0: cx - 0.5 * w, x1: cx + 0.5 * w, y0: cy - 0.5 * h, y1: cy + 0.5 * h }
    }
}

/// Largest |coordinate| a figure draws (m, m/s or degrees, whatever its axes show).
///
/// plotters needs finite, moderate ranges: its axis key points and labels loop or panic on
/// ranges near `f64::MAX` or with a NaN end, and its rasteriser walks every pixel of a
/// segment. A figure whose extent reaches beyond this bound is refused with an error
/// (exit 2); the decision or run it illustrates is unaffected.
pub const FIGURE_LIMIT: f64 = 1e9;

/// Narrowest side of a drawable extent, relative to its largest |coordinate| (and absolute
/// near 0): a side narrower is widened around its centre (which only shows more), so that
/// it spans millions of ulps of its coordinates and the axes' ticks stay distinct.
const MIN_RELATIVE_SPAN: f64 = 1e-9;

impl Bounds {
    /// These bounds (padded from `data`, the extent of what is drawn) as a chart's ranges,
    /// if a figure can show them: finite, within ±[`FIGURE_LIMIT`], each side at least
    /// [`MIN_RELATIVE_SPAN`] of its magnitude wide (widened if narrower); else why not, for
    /// an error message.
    pub fn drawable(self, data: &Bounds) -> Result<Bounds, String> {
        let corners = [self.x0, self.x1, self.y0, self.y1];
        let within = corners.iter().all(|c| c.is_finite() && c.abs() <= FIGURE_LIMIT);
        if !within || self.x0 > self.x1 || self.y0 > self.y1 {
            let range = |lo: f64, hi: f64| {
                if lo <= hi {
                    format!("[{}, {}]", number(lo), number(hi))
                } else {
                    "[]".to_string()
                }
            };
            return Err(format!(
                "what it shows spans x {} by y {}, beyond ±1e9 once framed (a figure draws coordinates within ±1e9 only)",
                range(data.x0, data.x1),
                range(data.y0, data.y1)
            ));
        }
        let widen = |lo: f64, hi: f64| {
            let least = MIN_RELATIVE_SPAN * lo.abs().max(hi.abs()).max(1.0);
            if hi - lo >= least {
                (lo, hi)
            } else {
                let c = 0.5 * (lo + hi);
                (c - 0.5 * least, c + 0.5 * least)
            }
        };
        let (x0, x1) = widen(self.x0, self.x1);
        let (y0, y1) = widen(self.y0, self.y1);
        Ok(Bounds { x0, x1, y0, y1 })
    }

    /// Whether `(x, y)` lies inside.
    pub fn contains(&self, (x, y): (f64, f64)) -> bool {
        x >= self.x0 && x <= self.x1 && y >= self.y0 && y <= self.y1
    }
}

/// Whether every point is finite (a figure draws no NaN or infinite coordinate).
pub fn all_finite<'a>(pts: impl IntoIterator<Item = &'a (f64, f64)>) -> bool {
    pts.into_iter().all(|p| p.0.is_finite() && p.1.is_finite())
}

/// The part of the segment `p + t·v`, `t in [0, t_end]`, inside `b` (Liang–Barsky), or
/// `None` when it misses `b`: a line may head far out of view (a preferred velocity beyond
/// the admissible box) but is drawn only where it is seen.
pub fn clip_segment(p: (f64, f64), v: (f64, f64), t_end: f64, b: &Bounds) -> Option<[(f64, f64); 2]> {
    let (mut t0, mut t1) = (0.0f64, t_end);
    for (q, d, lo, hi) in [(p.0, v.0, b.x0, b.x1), (p.1, v.1, b.y0, b.y1)] {
        if d == 0.0 {
            if q < lo || q > hi {
                return None;
            }
            continue;
        }
        let (a, c) = ((lo - q) / d, (hi - q) / d);
        let (enter, leave) = if a <= c { (a, c) } else { (c, a) };
        t0 = t0.max(enter);
        t1 = t1.min(leave);
    }
    let at = |t: f64| (p.0 + v.0 * t, p.1 + v.1 * t);
    (t0 <= t1 && t0.is_finite() && t1.is_finite()).then(|| [at(t0), at(t1)])
}

/// Outline of `{c + r (cos a, sin a) : r in [r0, r1], a in [a0, a1]}` (an annular sector,
/// or a disc sector when `r0 = 0`), `n` points per arc.
pub fn annular_sector(c: (f64, f64), r: (f64, f64), a: (f64, f64), n: usize) -> Vec<(f64, f64)> {
    let n = n.max(2);
    let at = |radius: f64, t: f64| (c.0 + radius * t.cos(), c.1 + radius * t.sin());
    let angles: Vec<f64> = (0..n).map(|k| a.0 + (a.1 - a.0) * k as f64 / (n - 1) as f64).collect();
    let mut pts: Vec<(f64, f64)> = angles.iter().map(|&t| at(r.1, t)).collect();
    if r.0 > 0.0 {
        pts.extend(angles.iter().rev().map(|&t| at(r.0, t)));
    } else {
        pts.push(c);
    }
    pts
}

/// A circle as a closed polygon of `n` points.
pub fn circle(c: (f64, f64), r: f64, n: usize) -> Vec<(f64, f64)> {
    let n = n.max(8);
    (0..=n)
        .map(|k| {
            let t = core::f64::consts::TAU * k as f64 / n as f64;
            (c.0 + r * t.cos(), c.1 + r * t.sin())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_grow_and_pad() {
        let b = Bounds::EMPTY.with(0.0, 0.0).with(2.0, 1.0).padded(0.1);
        assert!((b.x0 + 0.2).abs() < 1e-12 && (b.x1 - 2.2).abs() < 1e-12);
        assert!((b.y0 + 0.1).abs() < 1e-12 && (b.y1 - 1.1).abs() < 1e-12);
        let flat = Bounds::EMPTY.with(0.0, 3.0).with(2.0, 3.0).padded(0.1);
        assert!((flat.y0 - 2.0).abs() < 1e-12 && (flat.y1 - 4.0).abs() < 1e-12);
        let a = b.with_aspect(1.0);
        assert!(((a.x1 - a.x0) - (a.y1 - a.y0)).abs() < 1e-12);
        assert_eq!(Bounds::EMPTY.padded(0.1), Bounds { x0: -1.0, x1: 1.0, y0: -1.0, y1: 1.0 });
    }

    /// Every extent `drawable` accepts is drawn by plotters (axes, ticks, labels) without
    /// a panic and quickly; the others are refused with a reason.
    #[test]
    fn drawable_extents_draw_and_the_others_are_refused() {
        use plotters::prelude::*;
        super::super::font::ensure_font();
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut drawn = 0;
            for centre in [0.0, 1e-300, -1e-9, 1.0, -3e5, 1e6, 9.9e8, -1e9, 1e9, 1e10, 1.7e308] {
                for span in [0.0, 5e-324, 1e-300, 1e-12, 1e-6, 1.0, 1e3, 1e9, 2e9, f64::INFINITY] {
                    let data = Bounds::EMPTY.with(centre, -centre).with(centre + span, span - centre);
                    match data.padded(0.05).drawable(&data) {
                        Ok(b) => {
                            assert!(b.x1 > b.x0 && b.y1 > b.y0, "{b:?}");
                            let mut buf = vec![0u8; 300 * 200 * 3];
                            let root = BitMapBackend::with_buffer(&mut buf, (300, 200)).into_drawing_area();
                            let mut chart = ChartBuilder::on(&root)
                                .x_label_area_size(20)
                                .y_label_area_size(20)
                                .build_cartesian_2d(b.x0..b.x1, b.y0..b.y1)
                                .unwrap_or_else(|e| panic!("{b:?}: {e}"));
                            chart
                                .configure_mesh()
                                .label_style((super::super::font::FAMILY, 10))
                                .draw()
                                .unwrap_or_else(|e| panic!("{b:?}: {e}"));
                            drawn += 1;
                        }
                        Err(why) => assert!(why.contains("1e9"), "{why}"),
                    }
                }
            }
            let _ = tx.send(drawn);
        });
        let drawn = rx.recv_timeout(std::time::Duration::from_secs(60)).expect("drawing hung or panicked");
        assert!(drawn > 40, "{drawn} drawn");
    }

    #[test]
    fn segments_are_clipped_to_the_view() {
        let b = Bounds { x0: -1.0, x1: 1.0, y0: -1.0, y1: 1.0 };
        assert_eq!(clip_segment((0.0, 0.0), (1e300, 0.0), 1.0, &b), Some([(0.0, 0.0), (1.0, 0.0)]));
        assert_eq!(clip_segment((0.0, 0.5), (0.0, 0.25), 1.0, &b), Some([(0.0, 0.5), (0.0, 0.75)]));
        assert_eq!(clip_segment((2.0, 0.0), (1.0, 0.0), 1.0, &b), None);
        assert_eq!(clip_segment((0.0, 0.0), (0.0, 0.0), 1.0, &b), Some([(0.0, 0.0), (0.0, 0.0)]));
    }

    #[test]
    fn sector_outline_has_both_arcs() {
        let pts = annular_sector((0.0, 0.0), (0.5, 1.0), (0.0, 1.0), 5);
        assert_eq!(pts.len(), 10);
        assert!((pts[0].0 - 1.0).abs() < 1e-12);
        assert!((pts[9].0 - 0.5).abs() < 1e-12);
    }
}
