//! Start and goal positions of the standard layouts.

use crate::rng::{stream, Purpose};
use intervade::Vec3;
use rand::RngExt;

/// `n` points spread evenly on the sphere of radius `r` (Fibonacci lattice): nearly equal
/// areas, so the least spacing is about `sqrt(4π/n)·r·0.9`.
pub fn fibonacci_sphere(n: usize, r: f64) -> Vec<Vec3> {
    let golden = core::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let h = (1.0 - z * z).sqrt();
            let a = golden * i as f64;
            Vec3::new(r * h * a.cos(), r * h * a.sin(), r * z)
        })
        .collect()
}

/// Least distance between two of the points (∞ for fewer than two).
pub fn min_spacing(points: &[Vec3]) -> f64 {
    let mut best = f64::INFINITY;
    for (i, p) in points.iter().enumerate() {
        for q in &points[i + 1..] {
            best = best.min((*q - *p).norm());
        }
    }
    best
}

/// `n` points on the circle of radius `r` in the xy-plane.
pub(crate) fn circle(n: usize, r: f64) -> Vec<Vec3> {
    (0..n)
        .map(|i| {
            let a = core::f64::consts::TAU * i as f64 / n as f64;
            Vec3::new(r * a.cos(), r * a.sin(), 0.0)
        })
        .collect()
}

/// `flows` blocks of `per_flow` agents (a square-ish grid of pitch `spacing`), block k
/// starting `distance` from the origin at angle `k·τ/flows`... and crossing it to the far side.
/// Two flows cross at a right angle.
pub(crate) fn crossing(per_flow: usize, flows: usize, spacing: f64, distance: f64) -> Vec<(Vec3, Vec3)> {
    let cols = (per_flow as f64).sqrt().ceil().max(1.0) as usize;
    let step = if flows == 2 { core::f64::consts::FRAC_PI_2 } else { core::f64::consts::TAU / flows as f64 };
    let mut out = Vec::with_capacity(per_flow * flows);
    for k in 0..flows {
        let a = step * k as f64;
        let (d, side) = (Vec3::new(a.cos(), a.sin(), 0.0), Vec3::new(-a.sin(), a.cos(), 0.0));
        for m in 0..per_flow {
            let (row, col) = (m / cols, m % cols);
            let lateral = (col as f64 - (cols - 1) as f64 / 2.0) * spacing;
            let start = d * -(distance + row as f64 * spacing) + side * lateral;
            out.push((start, start + d * (2.0 * distance)))
        }
    }
    out
}

/// `n` starts in a cube of density `density` agents/m³ (a jittered lattice, so no two start
/// closer than `2·radius + gap`), and goals a seeded permutation of the starts.
pub(crate) fn swarm(n: usize, density: f64, radius: f64, seed: u64) -> Vec<(Vec3, Vec3)> {
    let side = (n as f64 / density).cbrt();
    let m = (n as f64).cbrt().ceil().max(1.0) as usize;
    let pitch = side / m as f64;
    let mut rng = stream(seed, Purpose::Layout.key(), 0, 0, 0);
    // Jitter within the cell keeps 2·radius + 10% of the cell between neighbours.
    let jitter = ((pitch - 2.0 * radius) * 0.45).max(0.0);
    let mut cells: Vec<usize> = (0..m * m * m).collect();
    shuffle(&mut cells, &mut rng);
    let centre = -side / 2.0 + pitch / 2.0;
    let starts: Vec<Vec3> = cells[..n]
        .iter()
        .map(|&c| {
            let (x, y, z) = (c % m, (c / m) % m, c / (m * m));
            let mut j = || if jitter > 0.0 { rng.random_range(-jitter..=jitter) } else { 0.0 };
            let at = |k: usize| centre + k as f64 * pitch;
            Vec3::new(at(x) + j(), at(y) + j(), at(z) + j())
        })
        .collect();
    let mut order: Vec<usize> = (0..n).collect();
    shuffle(&mut order, &mut rng);
    starts.iter().zip(&order).map(|(s, &k)| (*s, starts[k])).collect()
}

/// Fisher–Yates with the given stream.
pub(crate) fn shuffle<T>(v: &mut [T], rng: &mut impl rand::Rng) {
    for i in (1..v.len()).rev() {
        let j = rng.random_range(0..=i);
        v.swap(i, j);
    }
}
