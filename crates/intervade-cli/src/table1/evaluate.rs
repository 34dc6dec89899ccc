//! Both inclusion tests on one Table 1 case.

use super::vectors::{Case, SectorSpec};
use intervade::inclusion::{test_motion_secondary, test_sector_sector, PrimaryMotion, TimeBisection, MAX_SLICES};
use intervade::secondary::ConstantVelocity;
use intervade::{CommandBox, IBox3, Inclusion, Interval, Motion, Secondary, Sector, Vec3};

/// The step the sectors are taken over: range = speed · `STEP` (1 s, so range = speed).
pub const STEP: f64 = 1.0;

/// Results of one case.
#[derive(Clone, Debug)]
pub struct Evaluated {
    /// The geometric test (the report's), or its error.
    pub geometric: Result<Inclusion, intervade::Error>,
    /// The sound interval test of the swept motions (see [`interval_verdict`]), or its error.
    pub interval: Result<Inclusion, intervade::Error>,
}

fn sector(origin: Vec3, s: &SectorSpec) -> Result<Sector, intervade::Error> {
    let range = Interval::new(s.range[0], s.range[1]).ok_or(intervade::Error::new("sector.range", "is empty"))?;
    let yaw = Interval::new(s.yaw_deg[0].to_radians(), s.yaw_deg[1].to_radians())
        .ok_or(intervade::Error::new("sector.yaw", "is empty"))?;
    Sector::new(origin, range, yaw, Interval::point(0.0))
}

/// Both tests on `case`.
pub fn evaluate(case: &Case) -> Evaluated {
    let o = case.secondary_origin;
    let origin = Vec3::new(o[0], o[1], o[2]);
    let primary = sector(Vec3::ZERO, &case.primary);
    let secondary = sector(origin, &case.secondary);
    let geometric = primary.and_then(|p| secondary.and_then(|s| test_sector_sector(&p, &s)));
    let interval = primary.and_then(|p| secondary.and_then(|s| interval_verdict(&p, &s)));
    Evaluated { geometric, interval }
}

/// The sound interval test on the same sectors read as motions: each agent holds some
/// command of its sector's box (speed = range / `STEP`) over `[0, STEP]`, radii 0.
/// It answers a different question from the geometric test (any time of the step, not
/// end positions only), so its `0` and `[0,1]` differ from the report's (docs/design.md §3).
pub fn interval_verdict(primary: &Sector, secondary: &Sector) -> Result<Inclusion, intervade::Error> {
    let velocities =
        |s: &Sector| CommandBox::new(s.range.scale(1.0 / STEP), s.yaw, s.pitch).map(|b| b.velocity_enclosure());
    let motion =
        PrimaryMotion { position: primary.origin, velocity: velocities(primary)?, then: None, rest_after: None };
    let cv = ConstantVelocity { position: IBox3::point(secondary.origin), velocity: velocities(secondary)? };
    let prepared = Secondary::new(Motion::ConstantVelocity(cv), 0.0)?.prepare(STEP)?;
    Ok(test_motion_secondary(&motion, &prepared, 0.0, STEP, TimeBisection { max_slices: MAX_SLICES }))
}
