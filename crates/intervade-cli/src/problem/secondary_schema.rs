//! Secondaries in the JSON problem format: one struct with a `type` and the fields that
//! type uses (any other field is rejected by name, see `secondary_build.rs`).

use super::schema::{CommandInput, LimitsInput};
use crate::input::{objects_only, Scalar, Vec3Input};
use serde::{Deserialize, Serialize};

objects_only!(
    SecondaryInput: "an object (a secondary: type, radius and the fields of its type)",
    WaypointInput: "an object (a waypoint: t, position)",
);

/// The secondary types of the report (docs/design.md §4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SecondaryKind {
    /// Static sphere: `center` (may be a box of uncertainty), `radius`.
    StaticSphere,
    /// Static axis-aligned box: `min`, `max`, optional `radius` (inflation).
    StaticBox,
    /// Known constant velocity: `position`, `velocity` (intervals allowed), `radius`.
    ConstantVelocity,
    /// Timed waypoints: `points` [{t, position}], `tolerance`, `radius`.
    Waypoints,
    /// Anything its limits allow: `position`, `speed`, `yaw`, `pitch` (intervals allowed),
    /// `limits`, `dt`, `radius`.
    Random,
    /// Runs intervade too: as `random`, plus an optional `shared` command and `brakes_after`.
    Cooperative,
}

impl SecondaryKind {
    /// The name used in the file.
    pub fn as_str(self) -> &'static str {
        match self {
            SecondaryKind::StaticSphere => "static_sphere",
            SecondaryKind::StaticBox => "static_box",
            SecondaryKind::ConstantVelocity => "constant_velocity",
            SecondaryKind::Waypoints => "waypoints",
            SecondaryKind::Random => "random",
            SecondaryKind::Cooperative => "cooperative",
        }
    }
}

/// One secondary as written in the file.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct SecondaryInput {
    /// Label in outputs and figures (default `#index`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Which type.
    #[serde(rename = "type")]
    pub kind: SecondaryKind,
    /// Radius (m) added to the primary's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// static_sphere: centre.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center: Option<Vec3Input>,
    /// static_box: lower corner.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<[f64; 3]>,
    /// static_box: upper corner.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<[f64; 3]>,
    /// constant_velocity, random, cooperative: position now.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position: Option<Vec3Input>,
    /// constant_velocity: velocity (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity: Option<Vec3Input>,
    /// waypoints: the timed points.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points: Option<Vec<WaypointInput>>,
    /// waypoints: deviation bound per axis (m). Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// random, cooperative: speed (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<Scalar>,
    /// random, cooperative: yaw (rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw: Option<Scalar>,
    /// random, cooperative: yaw (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_deg: Option<Scalar>,
    /// random, cooperative: pitch (rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch: Option<Scalar>,
    /// random, cooperative: pitch (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch_deg: Option<Scalar>,
    /// random, cooperative: kinematic limits.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits: Option<LimitsInput>,
    /// random, cooperative: its decision step (s). Default `config.dt`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dt: Option<f64>,
    /// cooperative: the command it shared for this step, if it decided already.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shared: Option<CommandInput>,
    /// cooperative: after the `shared` command's step it brakes (the protocol's
    /// contingency) instead of being random. Default false.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub brakes_after: Option<bool>,
}

/// One timed waypoint.
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct WaypointInput {
    /// Time from now (s).
    pub t: f64,
    /// Position at that time (m).
    pub position: [f64; 3],
}
