//! Uniform grid over positions, so a neighbour query costs what the neighbourhood holds, not
//! N. The cells are a dense box over the members (counting-sorted into one array: no hashing,
//! no allocation per cell); where that box would hold far more cells than members, the cells
//! are made coarser, which costs queries more candidates, never a miss.

use intervade::Vec3;

/// Cells per member, at most (plus a constant): bounds the grid's memory by the members.
const CELLS_PER_MEMBER: usize = 8;

/// Points bucketed in cubic cells of side `cell`.
pub struct Grid {
    cell: f64,
    /// Lowest corner of the box of members.
    origin: Vec3,
    /// Cells per axis.
    dims: [usize; 3],
    /// `items[starts[c]..starts[c + 1]]`: the members of cell `c`, by increasing index, and
    /// their points beside them (a query reads them in order, not scattered).
    starts: Vec<u32>,
    items: Vec<u32>,
    points: Vec<Vec3>,
}

impl Grid {
    /// The grid of `points[i]` for `i` in `members`, cells of side `cell` (> 0) or coarser.
    pub fn build(points: &[Vec3], members: impl Iterator<Item = usize>, cell: f64) -> Self {
        let members: Vec<u32> = members.map(|i| i as u32).collect();
        let mut cell = if cell.is_finite() && cell > 0.0 { cell } else { 1.0 };
        let (mut lo, mut hi) = (Vec3::new(f64::MAX, f64::MAX, f64::MAX), Vec3::new(f64::MIN, f64::MIN, f64::MIN));
        for &i in &members {
            let p = points[i as usize];
            lo = Vec3::new(lo.x.min(p.x), lo.y.min(p.y), lo.z.min(p.z));
            hi = Vec3::new(hi.x.max(p.x), hi.y.max(p.y), hi.z.max(p.z));
        }
        if members.is_empty() {
            (lo, hi) = (Vec3::ZERO, Vec3::ZERO);
        }
        let budget = CELLS_PER_MEMBER * members.len() + 64;
        let count = |e: f64, cell: f64| ((e / cell).floor() as usize).saturating_add(1);
        let dims = loop {
            let d = [count(hi.x - lo.x, cell), count(hi.y - lo.y, cell), count(hi.z - lo.z, cell)];
            if d[0].saturating_mul(d[1]).saturating_mul(d[2]) <= budget {
                break d;
            }
            // Coarser until the box fits: at an infinite side (an extent beyond f64) every
            // member is in one cell.
            cell *= 2.0;
        };
        let starts = vec![0; dims[0] * dims[1] * dims[2] + 1];
        let mut grid = Self { cell, origin: lo, dims, starts, items: Vec::new(), points: Vec::new() };
        let cells: Vec<usize> = members.iter().map(|&i| grid.flat(grid.index(points[i as usize]))).collect();
        for &c in &cells {
            grid.starts[c + 1] += 1;
        }
        for c in 1..grid.starts.len() {
            grid.starts[c] += grid.starts[c - 1];
        }
        let mut next = grid.starts.clone();
        grid.items = vec![0; members.len()];
        grid.points = vec![Vec3::ZERO; members.len()];
        for (&i, &c) in members.iter().zip(&cells) {
            grid.items[next[c] as usize] = i;
            grid.points[next[c] as usize] = points[i as usize];
            next[c] += 1;
        }
        grid
    }

    /// Renumbers the members by their place in cell order: member `order[i]` becomes `i`
    /// (callers store their data in that order, so that a query reads memory in sequence).
    /// Returns `order`.
    pub fn renumber(&mut self) -> Vec<u32> {
        let order = core::mem::take(&mut self.items);
        self.items = (0..order.len() as u32).collect();
        order
    }

    /// The members' points by member, once renumbered ([`Grid::renumber`]): stored in cell
    /// order, they are then in member order too.
    pub fn renumbered_points(&self) -> &[Vec3] {
        &self.points
    }

    /// Side of the cells (m): at least the one asked for.
    pub fn cell(&self) -> f64 {
        self.cell
    }

    /// Calls `f` on every member in the cells that a ball of `radius` around `p` touches
    /// (a superset of the members within `radius`; the caller filters exactly).
    pub fn for_each_near(&self, p: Vec3, radius: f64, mut f: impl FnMut(usize)) {
        let r = Vec3::new(radius, radius, radius);
        let (Some(lo), Some(hi)) = (self.range_index(p - r, p + r, 0), self.range_index(p - r, p + r, 1)) else {
            return;
        };
        for x in lo[0]..=hi[0] {
            for y in lo[1]..=hi[1] {
                self.visit_row(x, y, lo[2], hi[2], &mut |j, _| f(j));
            }
        }
    }

    /// Visits the members ring by ring around `p`'s cell (ring `m`: the cells `m` cells away
    /// in the largest axis), calling `f` on each; after ring `m`, every member not visited
    /// yet is farther than about `m·cell` from `p` (a bound a little below it, to cover the
    /// rounding of the cell indices), and `more` says whether to go on (`p` must be finite).
    /// `state` is what both read: `f(state, member, its point)`, `more(state, bound)`.
    pub fn for_each_by_rings<S>(
        &self,
        p: Vec3,
        state: &mut S,
        mut f: impl FnMut(&mut S, usize, Vec3),
        mut more: impl FnMut(&S, f64) -> bool,
    ) {
        let c = self.index(p);
        let rings = (0..3).map(|a| c[a].max(self.dims[a] - 1 - c[a])).max().unwrap_or(0);
        for m in 0..=rings {
            let lo = [0, 1, 2].map(|a| c[a].saturating_sub(m));
            let hi = [0, 1, 2].map(|a| (c[a] + m).min(self.dims[a] - 1));
            // Only the shell, the cells one of whose axes is m away: whole z-rows where x or
            // y is, else the row's two ends.
            for x in lo[0]..=hi[0] {
                for y in lo[1]..=hi[1] {
                    if x.abs_diff(c[0]) == m || y.abs_diff(c[1]) == m {
                        self.visit_row(x, y, lo[2], hi[2], &mut |j, q| f(state, j, q));
                    } else {
                        if c[2] >= m {
                            self.visit_row(x, y, c[2] - m, c[2] - m, &mut |j, q| f(state, j, q));
                        }
                        if m > 0 && c[2] + m < self.dims[2] {
                            self.visit_row(x, y, c[2] + m, c[2] + m, &mut |j, q| f(state, j, q));
                        }
                    }
                }
            }
            // m·cell, less a relative 1e-9 for the rounding of the cell indices (whose error
            // is ~1e-16 of the index, far below 1e-9·m for any grid that fits in memory).
            if !more(state, m as f64 * self.cell * (1.0 - 1e-9)) {
                return;
            }
        }
    }

    /// The members of cells `(x, y, z0..=z1)`: one contiguous run of `items`.
    fn visit_row(&self, x: usize, y: usize, z0: usize, z1: usize, f: &mut impl FnMut(usize, Vec3)) {
        let row = self.flat([x, y, 0]);
        let (a, b) = (self.starts[row + z0] as usize, self.starts[row + z1 + 1] as usize);
        self.items[a..b].iter().zip(&self.points[a..b]).for_each(|(&j, &q)| f(j as usize, q));
    }

    /// The cell of `p`, clamped to the box.
    fn index(&self, p: Vec3) -> [usize; 3] {
        let at = |x: f64, o: f64, n: usize| (((x - o) / self.cell).floor().max(0.0) as usize).min(n - 1);
        [
            at(p.x, self.origin.x, self.dims[0]),
            at(p.y, self.origin.y, self.dims[1]),
            at(p.z, self.origin.z, self.dims[2]),
        ]
    }

    /// The lowest (`end` 0) or highest (1) cell of the box `[lo, hi]` of space, clamped to
    /// the grid; `None` when that box misses the grid's.
    fn range_index(&self, lo: Vec3, hi: Vec3, end: usize) -> Option<[usize; 3]> {
        let mut out = [0; 3];
        let axes = [(lo.x, hi.x, self.origin.x), (lo.y, hi.y, self.origin.y), (lo.z, hi.z, self.origin.z)];
        for (a, (l, h, o)) in axes.into_iter().enumerate() {
            // An infinite cell (an extent beyond f64) is the whole grid: ∞/∞ would be NaN.
            let at = |x: f64| if self.cell.is_finite() { ((x - o) / self.cell).floor() } else { 0.0 };
            let (l, h) = (at(l), at(h));
            let top = (self.dims[a] - 1) as f64;
            // NaN bounds (a NaN query) select nothing.
            if !(h >= 0.0 && l <= top) {
                return None;
            }
            out[a] = if end == 0 { l.max(0.0) as usize } else { h.min(top) as usize };
        }
        Some(out)
    }

    fn flat(&self, c: [usize; 3]) -> usize {
        (c[0] * self.dims[1] + c[1]) * self.dims[2] + c[2]
    }
}
