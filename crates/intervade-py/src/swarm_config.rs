//! The swarm's settings (`intervade_swarm::SwarmConfig`) from a dict of its serde fields, and
//! the conversions shared by the swarm's classes (targets, waypoints, errors).

use crate::convert::{items, name_of, number, vec3};
use crate::errors::{invalid, wrong_type};
use crate::json::{to_json, to_py};
use crate::model::PyCommand;
use intervade::{Command, Vec3};
use intervade_swarm::{SwarmConfig, SwarmError, Target, TimedPoint};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::de::DeserializeOwned;
use serde::Serialize;
use serde_json::Value;

/// The swarm's error as an `IntervadeError`.
pub fn swarm_err(e: SwarmError) -> PyErr {
    invalid(&e.field, &e.reason)
}

/// Deep merge of JSON objects: `changes` into `base`.
pub fn merge(base: &mut Value, changes: Value) {
    match (base, changes) {
        (Value::Object(b), Value::Object(c)) => {
            for (k, v) in c {
                match b.get_mut(&k) {
                    Some(slot) if slot.is_object() && v.is_object() => merge(slot, v),
                    _ => {
                        b.insert(k, v);
                    }
                }
            }
        }
        (b, c) => *b = c,
    }
}

/// A serde value from JSON, errors naming the field under `prefix` (`config.interval.grid`):
/// a wrong type is a `TypeError`, anything else an `IntervadeError`. A list where the value's
/// own form has a dict is a wrong type too: serde's derived structs also read a sequence by
/// field order (`limits=[0, 2, 1, 1, 0.5, 0.5]`), which would be accepted silently.
pub fn from_value<T: DeserializeOwned + Serialize>(value: Value, prefix: &str) -> PyResult<T> {
    let given = value.clone();
    let out: T = serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        let field = if path == "." { prefix.to_string() } else { format!("{prefix}.{path}") };
        let reason = e.into_inner().to_string();
        if reason.starts_with("invalid type") {
            PyTypeError::new_err(format!("{field}: {reason}"))
        } else {
            invalid(&field, &reason)
        }
    })?;
    if let Some(field) = serde_json::to_value(&out).ok().and_then(|own| list_for_dict(&given, &own, prefix)) {
        return Err(PyTypeError::new_err(format!(
            "{field}: invalid type: sequence, expected a dict of named fields (not a list read by field order)"
        )));
    }
    Ok(out)
}

/// The first field (dotted path under `path`) where `given` has a list and `own`, the same
/// value's serde form, a dict.
fn list_for_dict(given: &Value, own: &Value, path: &str) -> Option<String> {
    match (given, own) {
        (Value::Array(_), Value::Object(_)) => Some(path.to_string()),
        (Value::Object(g), Value::Object(o)) => {
            g.iter().find_map(|(k, v)| o.get(k).and_then(|w| list_for_dict(v, w, &format!("{path}.{k}"))))
        }
        (Value::Array(g), Value::Array(o)) => {
            g.iter().zip(o).enumerate().find_map(|(i, (v, w))| list_for_dict(v, w, &format!("{path}[{i}]")))
        }
        _ => None,
    }
}

/// A `SwarmConfig` from JSON: the swarm's own schema and checks.
fn swarm_config(mut value: Value) -> PyResult<SwarmConfig> {
    // `potential_field` is accepted for the serde name `potential-field`, as in `SimConfig`.
    if let Some(Value::String(m)) = value.get_mut("method") {
        *m = m.replace('_', "-");
    }
    let config: SwarmConfig = from_value(value, "config")?;
    config.validate().map_err(swarm_err)?;
    Ok(config)
}

/// Settings of a swarm (and of a `Robot`), keyword arguments with the serde names of
/// `intervade_swarm::SwarmConfig`: dt, horizon, margin, method ("seed", "bisect", "paving",
/// "orca", "potential-field", "straight"), strategy, seed, max_rounds, undecided ("yield",
/// "random"), max_neighbours, sensing_range, and the tables interval={steps, eps,
/// max_boxes, grid, fallback, time_slices, buffer, refine, anticipation, preference,
/// continuation, execution={delay, speed, heading, position, position_rate}}, potential={range, gain}, orca={time_horizon, max_neighbours,
/// perturbation} as dicts (missing keys keep their defaults). Unknown names are rejected.
#[pyclass(name = "SwarmConfig", module = "intervade", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PySwarmConfig(pub SwarmConfig);

#[pymethods]
impl PySwarmConfig {
    #[new]
    #[pyo3(signature = (**fields))]
    fn new(fields: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let value = match fields {
            Some(d) => to_json(d.as_any(), "config")?,
            None => Value::Object(Default::default()),
        };
        swarm_config(value).map(Self)
    }

    /// Step (s): each command is held this long.
    #[getter]
    fn dt(&self) -> f64 {
        self.0.dt
    }
    /// Look-ahead of the interval methods (s), >= dt.
    #[getter]
    fn horizon(&self) -> f64 {
        self.0.horizon
    }
    /// Extra distance added to the sum of radii by the interval methods (m).
    #[getter]
    fn margin(&self) -> f64 {
        self.0.margin
    }
    /// Method of the agents.
    #[getter]
    fn method(&self) -> &'static str {
        self.0.method.name()
    }
    /// Choice among proved-free commands (interval methods).
    #[getter]
    fn strategy(&self) -> String {
        name_of(&self.0.strategy)
    }
    /// Seed of the priorities and of ORCA's perturbation.
    #[getter]
    fn seed(&self) -> u64 {
        self.0.seed
    }
    /// Cap on priority rounds of the cooperative protocol per decision.
    #[getter]
    fn max_rounds(&self) -> usize {
        self.0.max_rounds
    }
    /// How a decider models cooperative neighbours that decide after it: "yield" or "random".
    #[getter]
    fn undecided(&self) -> String {
        name_of(&self.0.undecided)
    }
    /// Most neighbours (movers) given to one decision.
    #[getter]
    fn max_neighbours(&self) -> usize {
        self.0.max_neighbours
    }
    /// Movers this close (m) are seen even beyond the interaction range.
    #[getter]
    fn sensing_range(&self) -> f64 {
        self.0.sensing_range
    }
    /// Interval-method parameters as a dict.
    #[getter]
    fn interval<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::to_value(self.0.interval).unwrap_or_default())
    }
    /// Potential-field parameters as a dict.
    #[getter]
    fn potential<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::to_value(self.0.potential).unwrap_or_default())
    }
    /// ORCA parameters as a dict.
    #[getter]
    fn orca<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::to_value(self.0.orca).unwrap_or_default())
    }

    /// Every setting as a dict (the keyword arguments of `SwarmConfig`).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &serde_json::to_value(self.0).unwrap_or_default())
    }

    /// A copy with some settings changed; nested dicts (interval, potential, orca) are
    /// merged key by key.
    #[pyo3(signature = (**changes))]
    fn replace(&self, changes: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut value = serde_json::to_value(self.0).unwrap_or_default();
        if let Some(c) = changes {
            merge(&mut value, to_json(c.as_any(), "config")?);
        }
        swarm_config(value).map(Self)
    }

    fn __repr__(&self) -> String {
        format!("SwarmConfig({})", serde_json::to_string(&self.0).unwrap_or_default())
    }
}

/// The settings given (or the defaults).
pub fn config_arg(config: Option<PyRef<'_, PySwarmConfig>>) -> SwarmConfig {
    config.map_or_else(SwarmConfig::default, |c| c.0)
}

/// A command: a `Command` or 3 numbers (speed, yaw, pitch).
pub fn command_arg(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<Command> {
    if let Ok(c) = obj.cast::<PyCommand>() {
        return Ok(c.get().0);
    }
    let v = items(obj, 3, field, "a Command or 3 numbers (speed, yaw, pitch)")?;
    let (s, y, p) = (number(&v[0], field)?, number(&v[1], field)?, number(&v[2], field)?);
    Command::checked(s, y, p).map_err(|e| invalid(field, e.reason))
}

/// The target of `goal`, `preferred_velocity` or `preferred_command` (at most one); none: a
/// zero preferred velocity (RVO2's default: brake and hold still).
pub fn target_arg(
    goal: Option<&Bound<'_, PyAny>>,
    velocity: Option<&Bound<'_, PyAny>>,
    command: Option<&Bound<'_, PyAny>>,
) -> PyResult<Target> {
    match (goal, velocity, command) {
        (None, None, None) => Ok(Target::Velocity(Vec3::ZERO)),
        (Some(g), None, None) => Ok(Target::Goal(vec3(g, "goal")?)),
        (None, Some(v), None) => Ok(Target::Velocity(vec3(v, "preferred_velocity")?)),
        (None, None, Some(c)) => Ok(Target::Command(command_arg(c, "preferred_command")?)),
        _ => Err(invalid("target", "give at most one of goal, preferred_velocity, preferred_command")),
    }
}

/// Timed waypoints `[(t, (x, y, z)), ...]` (absolute times, s).
pub fn timed_points(points: &Bound<'_, PyAny>, field: &str) -> PyResult<Vec<TimedPoint>> {
    let iter = points.try_iter().map_err(|_| wrong_type(field, "a sequence of (t, (x, y, z))", points))?;
    let mut out = Vec::new();
    for (i, p) in iter.enumerate() {
        let at = format!("{field}[{i}]");
        let pair = items(&p?, 2, &at, "a pair (t, (x, y, z))")?;
        let t = number(&pair[0], &format!("{at}.t"))?;
        out.push(TimedPoint { t, position: vec3(&pair[1], &format!("{at}.position"))? });
    }
    Ok(out)
}

/// An id: a non-negative int.
pub fn id_arg(id: i64, field: &str) -> PyResult<u64> {
    u64::try_from(id).map_err(|_| invalid(field, "must be non-negative"))
}
