//! Distance from a segment to an axis-aligned box, exactly.
//!
//! Along the segment `a + t (b - a)`, `t ∈ [0, 1]`, the squared distance to the box is
//! `Σ_k e_k(t)²` with `e_k` the excess of coordinate k beyond the slab `[min_k, max_k]`
//! (0 inside). Between the breakpoints where a coordinate crosses a slab face (at most six)
//! each `e_k` is affine, so the squared distance is one quadratic per piece: we minimise each
//! piece in closed form. No sampling, no iteration.

use intervade::Vec3;

/// Distance from the point `p` to the box `[min, max]` (0 inside).
pub fn point_box_distance(p: Vec3, min: Vec3, max: Vec3) -> f64 {
    let e = |x: f64, lo: f64, hi: f64| (lo - x).max(0.0).max(x - hi);
    Vec3::new(e(p.x, min.x, max.x), e(p.y, min.y, max.y), e(p.z, min.z, max.z)).norm()
}

/// Least distance from the segment `[a, b]` to the box `[min, max]` (0 if they meet).
pub fn segment_box_distance(a: Vec3, b: Vec3, min: Vec3, max: Vec3) -> f64 {
    let d = b - a;
    let axes = [(a.x, d.x, min.x, max.x), (a.y, d.y, min.y, max.y), (a.z, d.z, min.z, max.z)];
    let mut cuts = [0.0; 8];
    let mut n = 0;
    cuts[n] = 0.0;
    n += 1;
    for &(p, v, lo, hi) in &axes {
        if v != 0.0 {
            for face in [lo, hi] {
                let t = (face - p) / v;
                if t > 0.0 && t < 1.0 {
                    cuts[n] = t;
                    n += 1;
                }
            }
        }
    }
    cuts[n] = 1.0;
    n += 1;
    let cuts = &mut cuts[..n];
    cuts.sort_by(f64::total_cmp);
    let point_at = |t: f64| a + d * t;
    let mut best = point_box_distance(a, min, max).min(point_box_distance(b, min, max));
    for w in cuts.windows(2) {
        let (t0, t1) = (w[0], w[1]);
        if t1 <= t0 {
            continue;
        }
        // On this piece, each axis is below, inside or above its slab: read it at the middle.
        let mid = 0.5 * (t0 + t1);
        let (mut qa, mut qb) = (0.0, 0.0); // squared distance = qa t² + 2 qb t + const
        for &(p, v, lo, hi) in &axes {
            let x = p + v * mid;
            let face = if x < lo {
                lo
            } else if x > hi {
                hi
            } else {
                continue;
            };
            qa += v * v;
            qb += v * (p - face);
        }
        let t = if qa > 0.0 { (-qb / qa).clamp(t0, t1) } else { t0 };
        best = best.min(point_box_distance(point_at(t), min, max));
    }
    best
}
