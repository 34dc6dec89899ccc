//! Python values → the core's types, with errors that name the field.
//!
//! Numbers are anything `float()` accepts (NumPy scalars included); vectors are any
//! iterable of 3 numbers (tuple, list, NumPy array); intervals are an [`PyInterval`], a
//! number (a point) or a pair `(lo, hi)`.

use crate::errors::{invalid, wrong_type};
use crate::model::PyInterval;
use intervade::{IBox3, Interval, Vec3};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyFrozenSet, PySet, PyString};

/// A float, or a `TypeError` naming `field`.
pub fn number(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<f64> {
    if obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(wrong_type(field, "a number", obj));
    }
    obj.extract::<f64>().map_err(|_| wrong_type(field, "a number", obj))
}

/// The items of an iterable of exactly `n` items (not a string).
pub fn items<'py>(obj: &Bound<'py, PyAny>, n: usize, field: &str, what: &str) -> PyResult<Vec<Bound<'py, PyAny>>> {
    let unordered =
        obj.is_instance_of::<PyDict>() || obj.is_instance_of::<PySet>() || obj.is_instance_of::<PyFrozenSet>();
    if unordered || obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(wrong_type(field, what, obj));
    }
    let iter = obj.try_iter().map_err(|_| wrong_type(field, what, obj))?;
    let mut out = Vec::with_capacity(n);
    for item in iter {
        out.push(item?);
        if out.len() > n {
            break;
        }
    }
    if out.len() != n {
        let got = if out.len() > n { format!("more than {n}") } else { out.len().to_string() };
        return Err(invalid(field, &format!("must have {n} items ({what}), got {got}")));
    }
    Ok(out)
}

/// A point or vector `(x, y, z)`; finiteness is left to the core's checks.
pub fn vec3(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<Vec3> {
    let v = items(obj, 3, field, "a sequence of 3 numbers (x, y, z)")?;
    let c = |i: usize| number(&v[i], field);
    Ok(Vec3::new(c(0)?, c(1)?, c(2)?))
}

/// An interval: an `Interval`, a number (a point) or a pair `(lo, hi)`; checked finite and
/// non-empty.
pub fn interval(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<Interval> {
    if let Ok(i) = obj.cast::<PyInterval>() {
        return Ok(i.get().0);
    }
    if let Ok(x) = obj.extract::<f64>() {
        return checked_interval(x, x, field);
    }
    let what = "an Interval, a number or a pair (lo, hi)";
    if obj.try_iter().is_err() {
        return Err(wrong_type(field, what, obj));
    }
    let v = items(obj, 2, field, what)?;
    checked_interval(number(&v[0], field)?, number(&v[1], field)?, field)
}

/// `[lo, hi]` if finite and non-empty, with the core's wording otherwise.
pub fn checked_interval(lo: f64, hi: f64, field: &str) -> PyResult<Interval> {
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(invalid(field, "bounds must be finite (not NaN or infinite)"));
    }
    Interval::new(lo, hi).ok_or_else(|| invalid(field, "is empty (lo > hi)"))
}

/// A box: 3 intervals (each an `Interval`, a number or a pair), e.g. a position known within
/// sensing bounds, or a plain point `(x, y, z)`.
pub fn interval_box(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<IBox3> {
    let v = items(obj, 3, field, "3 intervals or numbers (x, y, z)")?;
    let axis = |i: usize, name: &str| interval(&v[i], &format!("{field}.{name}"));
    Ok(IBox3::new(axis(0, "x")?, axis(1, "y")?, axis(2, "z")?))
}

/// `(x, y, z)` as a Python tuple.
pub fn tuple3(v: Vec3) -> (f64, f64, f64) {
    (v.x, v.y, v.z)
}

/// A name from the serde spelling of an enum (`goal_directed`, `potential-field`), with an
/// error listing what is accepted.
pub fn parse_name<T: serde::de::DeserializeOwned>(field: &str, name: &str, accepted: &str) -> PyResult<T> {
    serde_json::from_value(serde_json::Value::String(name.to_string()))
        .map_err(|_| invalid(field, &format!("unknown value `{name}` (expected one of: {accepted})")))
}

/// The serde spelling of an enum value.
pub fn name_of<T: serde::Serialize>(value: &T) -> String {
    match serde_json::to_value(value) {
        Ok(serde_json::Value::String(s)) => s,
        other => format!("{other:?}"),
    }
}
