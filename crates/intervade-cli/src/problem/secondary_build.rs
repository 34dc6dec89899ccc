//! From a secondary as written to the core's types, checking which fields its type uses.

use super::checks::{angle, core_error, join, non_negative, non_negative_scalar, pitch, positive, yaw};
use super::limits_build::build_limits;
use super::primary_build::build_command;
use super::secondary_schema::{SecondaryInput, SecondaryKind};
use crate::cli_error::{CliError, CliResult};
use crate::input::Scalar;
use intervade::secondary::{ConstantVelocity, Cooperative, Obstacle, RandomMover, SensedState, Waypoint, Waypoints};
use intervade::{Motion, Secondary, Vec3};

/// A secondary that owns its data (waypoints); [`OwnedSecondary::secondary`] borrows it.
#[derive(Clone, Debug)]
pub struct OwnedSecondary {
    /// Label (`name`, or `#index`).
    pub name: String,
    /// Its type.
    pub kind: SecondaryKind,
    /// Radius (m).
    pub radius: f64,
    motion: OwnedMotion,
}

#[derive(Clone, Debug)]
enum OwnedMotion {
    Static(Obstacle),
    ConstantVelocity(ConstantVelocity),
    Waypoints(Vec<Waypoint>, f64),
    Random(RandomMover),
    Cooperative(Cooperative),
}

impl OwnedSecondary {
    /// The core's view of it.
    pub fn secondary(&self) -> Secondary<'_> {
        let motion = match &self.motion {
            OwnedMotion::Static(o) => Motion::Static(*o),
            OwnedMotion::ConstantVelocity(c) => Motion::ConstantVelocity(*c),
            OwnedMotion::Waypoints(points, tolerance) => Motion::Waypoints(Waypoints { points, tolerance: *tolerance }),
            OwnedMotion::Random(r) => Motion::Random(*r),
            OwnedMotion::Cooperative(c) => Motion::Cooperative(*c),
        };
        Secondary { motion, radius: self.radius }
    }
}

/// Fields each type uses (besides `name`, `type`, `radius`).
fn allowed(kind: SecondaryKind) -> &'static [&'static str] {
    const MOVER: &[&str] = &["position", "speed", "yaw", "yaw_deg", "pitch", "pitch_deg", "limits", "dt"];
    match kind {
        SecondaryKind::StaticSphere => &["center"],
        SecondaryKind::StaticBox => &["min", "max"],
        SecondaryKind::ConstantVelocity => &["position", "velocity"],
        SecondaryKind::Waypoints => &["points", "tolerance"],
        SecondaryKind::Random => MOVER,
        SecondaryKind::Cooperative => {
            &["position", "speed", "yaw", "yaw_deg", "pitch", "pitch_deg", "limits", "dt", "shared", "brakes_after"]
        }
    }
}

/// The optional fields that are set, by name.
fn present(s: &SecondaryInput) -> Vec<&'static str> {
    let flags = [
        ("center", s.center.is_some()),
        ("min", s.min.is_some()),
        ("max", s.max.is_some()),
        ("position", s.position.is_some()),
        ("velocity", s.velocity.is_some()),
        ("points", s.points.is_some()),
        ("tolerance", s.tolerance.is_some()),
        ("speed", s.speed.is_some()),
        ("yaw", s.yaw.is_some()),
        ("yaw_deg", s.yaw_deg.is_some()),
        ("pitch", s.pitch.is_some()),
        ("pitch_deg", s.pitch_deg.is_some()),
        ("limits", s.limits.is_some()),
        ("dt", s.dt.is_some()),
        ("shared", s.shared.is_some()),
        ("brakes_after", s.brakes_after.is_some()),
    ];
    flags.iter().filter(|(_, on)| *on).map(|(n, _)| *n).collect()
}

fn required<T: Copy>(path: &str, name: &str, kind: SecondaryKind, v: Option<T>) -> CliResult<T> {
    v.ok_or_else(|| CliError::field(join(path, name), format!("is required for type `{}`", kind.as_str())))
}

/// Builds secondary number `index` (path `secondaries[index]`); `dt` is the decision's step.
pub fn build_secondary(index: usize, s: &SecondaryInput, dt: f64) -> CliResult<OwnedSecondary> {
    let path = format!("secondaries[{index}]");
    let kind = s.kind;
    let ok = allowed(kind);
    if let Some(bad) = present(s).into_iter().find(|f| !ok.contains(f)) {
        return Err(CliError::field(
            join(&path, bad),
            format!("does not apply to type `{}` (its fields: name, type, radius, {})", kind.as_str(), ok.join(", ")),
        ));
    }
    let radius = match (kind, s.radius) {
        (SecondaryKind::StaticSphere, None) => {
            return Err(CliError::field(join(&path, "radius"), "is required for type `static_sphere`"))
        }
        (_, r) => non_negative(&join(&path, "radius"), r.unwrap_or(0.0))?,
    };
    let motion = match kind {
        SecondaryKind::StaticSphere => {
            let c = required(&path, "center", kind, s.center)?;
            OwnedMotion::Static(match c.point() {
                Some(p) => Obstacle::Point(p),
                None => {
                    let b = c.ibox();
                    Obstacle::Aabb { min: Vec3::new(b.x.lo, b.y.lo, b.z.lo), max: Vec3::new(b.x.hi, b.y.hi, b.z.hi) }
                }
            })
        }
        SecondaryKind::StaticBox => {
            let min = required(&path, "min", kind, s.min)?;
            let max = required(&path, "max", kind, s.max)?;
            if let Some(axis) = (0..3).find(|&i| min[i] > max[i]) {
                return Err(CliError::field(
                    join(&path, "max"),
                    format!("is below `min` on axis {} (box is empty)", ["x", "y", "z"][axis]),
                ));
            }
            OwnedMotion::Static(Obstacle::Aabb { min: vec3(min), max: vec3(max) })
        }
        SecondaryKind::ConstantVelocity => OwnedMotion::ConstantVelocity(ConstantVelocity {
            position: required(&path, "position", kind, s.position)?.ibox(),
            velocity: required(&path, "velocity", kind, s.velocity)?.ibox(),
        }),
        SecondaryKind::Waypoints => {
            let points = s
                .points
                .as_ref()
                .ok_or_else(|| CliError::field(join(&path, "points"), "is required for type `waypoints`"))?;
            let tolerance = non_negative(&join(&path, "tolerance"), s.tolerance.unwrap_or(0.0))?;
            OwnedMotion::Waypoints(build_waypoints(&join(&path, "points"), points)?, tolerance)
        }
        SecondaryKind::Random => OwnedMotion::Random(build_mover(&path, s, dt)?),
        SecondaryKind::Cooperative => {
            let mover = build_mover(&path, s, dt)?;
            let shared = s.shared.as_ref().map(|c| build_command(&join(&path, "shared"), c)).transpose()?;
            let brakes_after = s.brakes_after.unwrap_or(false);
            OwnedMotion::Cooperative(Cooperative {
                mover,
                shared,
                brakes_after,
                execution: intervade::ExecutionError::ZERO,
            })
        }
    };
    let name = s.name.clone().unwrap_or_else(|| format!("#{index}"));
    let owned = OwnedSecondary { name, kind, radius, motion };
    Secondary::new(owned.secondary().motion, radius).map_err(|e| core_error(&path, e))?;
    Ok(owned)
}

fn build_waypoints(path: &str, points: &[super::secondary_schema::WaypointInput]) -> CliResult<Vec<Waypoint>> {
    if points.is_empty() {
        return Err(CliError::field(path, "must hold at least one waypoint"));
    }
    for (i, w) in points.iter().enumerate().skip(1) {
        if w.t <= points[i - 1].t {
            return Err(CliError::field(format!("{path}[{i}].t"), "times must be strictly increasing"));
        }
    }
    Ok(points.iter().map(|w| Waypoint { t: w.t, position: vec3(w.position) }).collect())
}

fn build_mover(path: &str, s: &SecondaryInput, dt: f64) -> CliResult<RandomMover> {
    let kind = s.kind;
    let position = required(path, "position", kind, s.position)?.ibox();
    let speed = non_negative_scalar(&join(path, "speed"), required(path, "speed", kind, s.speed)?)?;
    let yaw = yaw(path, s.yaw, s.yaw_deg)?.unwrap_or(Scalar::Exact(0.0));
    let pitch_value = angle(path, "pitch", s.pitch, s.pitch_deg)?.unwrap_or(Scalar::Exact(0.0));
    let pitch_value = pitch(&join(path, "pitch"), pitch_value)?;
    let limits = build_limits(&join(path, "limits"), &required(path, "limits", kind, s.limits)?)?;
    let dt = positive(&join(path, "dt"), s.dt.unwrap_or(dt))?;
    let state = SensedState { position, speed: speed.interval(), yaw: yaw.interval(), pitch: pitch_value.interval() };
    let mover = RandomMover { state, limits, dt };
    mover.validate().map_err(|e| core_error(path, e))?;
    Ok(mover)
}

fn vec3(a: [f64; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}
