//! How a run's cost grows with the agents: the least-squares slope of ln(CPU time per step)
//! against ln(agents), over the sizes of one method and thread count (1: linear).

/// The exponent `b` of `cost ≈ a·N^b` fitted to `(N, cost)` points with `N, cost > 0`;
/// `None` with fewer than two distinct sizes.
pub fn exponent(points: &[(f64, f64)]) -> Option<f64> {
    let logs: Vec<(f64, f64)> =
        points.iter().filter(|(n, c)| *n > 0.0 && *c > 0.0).map(|(n, c)| (n.ln(), c.ln())).collect();
    let k = logs.len() as f64;
    let (mx, my) = (logs.iter().map(|p| p.0).sum::<f64>() / k, logs.iter().map(|p| p.1).sum::<f64>() / k);
    let sxx: f64 = logs.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    let sxy: f64 = logs.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (logs.len() >= 2 && sxx > 0.0).then(|| sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::exponent;

    #[test]
    fn the_exponent_of_a_power_law_is_recovered() {
        let points: Vec<(f64, f64)> = [1e3, 1e4, 1e5].iter().map(|&n: &f64| (n, 3.0 * n.powf(1.25))).collect();
        assert!((exponent(&points).unwrap() - 1.25).abs() < 1e-9);
        assert_eq!(exponent(&points[..1]), None);
        assert_eq!(exponent(&[(10.0, 1.0), (10.0, 2.0)]), None, "one size: no slope");
    }
}
