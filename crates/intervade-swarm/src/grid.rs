//! Uniform grid over positions (cells hashed), so a neighbour query costs what the
//! neighbourhood holds, not N.

use intervade::Vec3;
use std::collections::HashMap;

type Cell = (i64, i64, i64);

/// Points bucketed in cubic cells of side `cell`.
pub struct Grid {
    cell: f64,
    buckets: HashMap<Cell, Vec<u32>>,
}

impl Grid {
    /// The grid of `points[i]` for `i` in `members`, cells of side `cell` (> 0).
    pub fn build(points: &[Vec3], members: impl Iterator<Item = usize>, cell: f64) -> Self {
        let cell = if cell.is_finite() && cell > 0.0 { cell } else { 1.0 };
        let mut buckets: HashMap<Cell, Vec<u32>> = HashMap::new();
        for i in members {
            buckets.entry(cell_of(points[i], cell)).or_default().push(i as u32);
        }
        Self { cell, buckets }
    }

    /// Calls `f` on every member in the cells that a ball of `radius` around `p` touches
    /// (a superset of the members within `radius`; the caller filters exactly). When the
    /// ball spans more cells than the grid has buckets (a huge or infinite radius, or a
    /// position near the limits of f64, where the cell indices saturate), the buckets are
    /// scanned instead: the cost stays bounded by the members, never by the cells.
    pub fn for_each_near(&self, p: Vec3, radius: f64, mut f: impl FnMut(usize)) {
        let lo = cell_of(p - Vec3::new(radius, radius, radius), self.cell);
        let hi = cell_of(p + Vec3::new(radius, radius, radius), self.cell);
        let span = |a: i64, b: i64| u128::try_from(i128::from(b) - i128::from(a) + 1).unwrap_or(0);
        let cells = span(lo.0, hi.0).saturating_mul(span(lo.1, hi.1)).saturating_mul(span(lo.2, hi.2));
        if cells > self.buckets.len() as u128 {
            let inside =
                |c: &Cell| (lo.0..=hi.0).contains(&c.0) && (lo.1..=hi.1).contains(&c.1) && (lo.2..=hi.2).contains(&c.2);
            // Sorted: the order does not depend on the hash map's (random) iteration order.
            let mut found: Vec<u32> =
                self.buckets.iter().filter(|(c, _)| inside(c)).flat_map(|(_, b)| b.iter().copied()).collect();
            found.sort_unstable();
            found.into_iter().for_each(|j| f(j as usize));
            return;
        }
        for x in lo.0..=hi.0 {
            for y in lo.1..=hi.1 {
                for z in lo.2..=hi.2 {
                    if let Some(b) = self.buckets.get(&(x, y, z)) {
                        b.iter().for_each(|&j| f(j as usize));
                    }
                }
            }
        }
    }
}

fn cell_of(p: Vec3, cell: f64) -> Cell {
    let c = |x: f64| (x / cell).floor() as i64;
    (c(p.x), c(p.y), c(p.z))
}
