//! The grid against brute force: a query visits every member within its radius, and after
//! each ring every member not visited yet is farther than the bound it reports; on clusters,
//! sparse clouds, one point, coincident points and extents beyond f64.

use intervade::Vec3;
use intervade_swarm::grid::Grid;
use rand::rngs::Xoshiro256PlusPlus as StdRng;
use rand::{RngExt, SeedableRng};

fn cloud(rng: &mut StdRng, n: usize, spread: f64) -> Vec<Vec3> {
    let mut u = |s: f64| rng.random_range(-s..=s);
    (0..n).map(|_| Vec3::new(u(spread), u(spread), u(spread * 0.1))).collect()
}

fn check(points: &[Vec3], cell: f64, queries: &[(Vec3, f64)]) {
    let grid = Grid::build(points, 0..points.len(), cell);
    assert!(grid.cell() >= cell || !cell.is_finite());
    for &(p, radius) in queries {
        let mut seen = vec![false; points.len()];
        grid.for_each_near(p, radius, |j| seen[j] = true);
        for (j, q) in points.iter().enumerate() {
            assert!(seen[j] || (*q - p).norm() > radius, "missed {j} at {} within {radius}", (*q - p).norm());
        }
        let mut visited = vec![false; points.len()];
        let mut rings = 0;
        grid.for_each_by_rings(
            p,
            &mut visited,
            |v, j, q| {
                assert_eq!(q, points[j], "the point beside its member");
                assert!(!v[j], "visited {j} twice");
                v[j] = true;
            },
            |v, bound| {
                rings += 1;
                for (j, q) in points.iter().enumerate() {
                    assert!(v[j] || (*q - p).norm() > bound, "{j} unvisited at {} <= bound {bound}", (*q - p).norm());
                }
                true
            },
        );
        assert!(visited.iter().all(|&v| v), "every member once the rings are done");
        assert!(rings >= 1);
    }
}

#[test]
fn queries_cover_every_member_within_their_radius() {
    let mut rng = StdRng::seed_from_u64(11);
    for (n, spread, cell) in [(500, 100.0, 5.0), (500, 3.0, 5.0), (2000, 1000.0, 1.0), (50, 1e5, 0.1)] {
        let points = cloud(&mut rng, n, spread);
        let queries: Vec<(Vec3, f64)> = (0..40)
            .map(|k| {
                let p = if k % 2 == 0 { points[k % n] } else { cloud(&mut rng, 1, spread * 1.5)[0] };
                (p, rng.random_range(0.0..spread * 0.3))
            })
            .collect();
        check(&points, cell, &queries);
    }
}

#[test]
fn degenerate_clouds_are_handled() {
    let q = |p: Vec3| vec![(p, 1.0), (p, 0.0), (p + Vec3::new(1e3, 0.0, 0.0), 2e3)];
    // One point, coincident points, no point.
    check(&[Vec3::new(1.0, 2.0, 3.0)], 1.0, &q(Vec3::new(1.0, 2.0, 3.0)));
    check(&[Vec3::ZERO; 20], 0.5, &q(Vec3::ZERO));
    check(&[], 1.0, &q(Vec3::ZERO));
    // An extent beyond f64 (one cell), and a cell that is not a positive number.
    let far = [Vec3::new(-1.7e308, 0.0, 0.0), Vec3::new(1.7e308, 0.0, 0.0), Vec3::ZERO];
    check(&far, 1.0, &[(Vec3::ZERO, 1.0), (Vec3::new(1.7e308, 0.0, 0.0), 1e308)]);
    check(&far[2..], f64::NAN, &q(Vec3::ZERO));
}
