//! Plane shapes for the figures: bounds, annular sectors and circles as polygons.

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

    #[test]
    fn sector_outline_has_both_arcs() {
        let pts = annular_sector((0.0, 0.0), (0.5, 1.0), (0.0, 1.0), 5);
        assert_eq!(pts.len(), 10);
        assert!((pts[0].0 - 1.0).abs() < 1e-12);
        assert!((pts[9].0 - 0.5).abs() < 1e-12);
    }
}
