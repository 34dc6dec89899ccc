//! The standard scenarios, embedded so that names work from any directory.

use crate::spec::AgentSpec;
use intervade::{Limits, Vec3};

/// Names of the embedded scenarios.
pub(crate) const NAMES: &[&str] = &[
    "table1",
    "sphere",
    "sphere-limited",
    "circle-2d",
    "crossing",
    "obstacles",
    "intruders",
    "intruders-fast",
    "predictable",
    "mixed",
    "pedestrians",
    "swarm-10k",
    "swarm-100k",
];

/// The TOML text of an embedded scenario.
pub(crate) fn text(name: &str) -> Option<&'static str> {
    Some(match name {
        "table1" => include_str!("../../../../scenarios/table1.toml"),
        "sphere" => include_str!("../../../../scenarios/sphere.toml"),
        "sphere-limited" => include_str!("../../../../scenarios/sphere-limited.toml"),
        "circle-2d" => include_str!("../../../../scenarios/circle-2d.toml"),
        "crossing" => include_str!("../../../../scenarios/crossing.toml"),
        "obstacles" => include_str!("../../../../scenarios/obstacles.toml"),
        "intruders" => include_str!("../../../../scenarios/intruders.toml"),
        "intruders-fast" => include_str!("../../../../scenarios/intruders-fast.toml"),
        "pedestrians" => include_str!("../../../../scenarios/pedestrians.toml"),
        "predictable" => include_str!("../../../../scenarios/predictable.toml"),
        "mixed" => include_str!("../../../../scenarios/mixed.toml"),
        "swarm-10k" => include_str!("../../../../scenarios/swarm-10k.toml"),
        "swarm-100k" => include_str!("../../../../scenarios/swarm-100k.toml"),
        _ => return None,
    })
}

/// The seed report's Table 1 as three tiny simulations, 100 m apart in y so they never
/// interact: a primary at the origin of its case with admissible sector range [0.5, 1] ×
/// yaw [0°, 90°] over `dt` (speed 0.75 ± 0.25/dt·dt, yaw 45° ± 45°), and the case's
/// secondary as a random mover whose one-step sector is the table's. Radii 0.05 (the report
/// has none; a collision needs a positive sum). With `dt = 1` the sectors are the table's.
pub(crate) fn table1(dt: f64) -> Vec<AgentSpec> {
    use core::f64::consts::FRAC_PI_4;
    let sector = |range: (f64, f64), yaw_deg: (f64, f64)| {
        let (r0, r1) = (range.0 / dt, range.1 / dt);
        let (y0, y1) = (yaw_deg.0.to_radians(), yaw_deg.1.to_radians());
        let limits = Limits {
            speed_min: r0,
            speed_max: r1,
            accel_max: (r1 - r0) / 2.0 / dt,
            yaw_rate_max: (y1 - y0) / 2.0 / dt,
            pitch_rate_max: 0.0,
            pitch_max: 0.0,
        };
        (limits, (r0 + r1) / 2.0, (y0 + y1) / 2.0)
    };
    let cases = [
        (Vec3::new(2.0, 0.0, 0.0), (0.5, 1.0), (0.0, 90.0)),
        (Vec3::new(2.0, 0.0, 0.0), (0.5, 2.0), (0.0, 180.0)),
        (Vec3::new(0.75, 0.0, 0.0), (0.1, 0.2), (0.0, 90.0)),
    ];
    let mut out = Vec::new();
    for (k, (offset, range, yaw)) in cases.into_iter().enumerate() {
        let origin = Vec3::new(0.0, 100.0 * k as f64, 0.0);
        let (lp, sp, yp) = sector((0.5, 1.0), (0.0, 90.0));
        let goal = origin + Vec3::new(FRAC_PI_4.cos(), FRAC_PI_4.sin(), 0.0) * 10.0;
        let mut primary = AgentSpec::cooperative(origin, goal, 0.05, lp);
        primary.speed = sp;
        primary.yaw = yp;
        let (ls, ss, ys) = sector(range, yaw);
        let mut secondary = AgentSpec::random(origin + offset, ys, 0.05, ls);
        secondary.speed = ss;
        out.push(primary);
        out.push(secondary);
    }
    out
}
