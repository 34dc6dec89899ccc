//! A declared execution error (`intervade::ExecutionError`) as a Python dict: keys `delay`,
//! `speed`, `heading`, `position`, `position_rate` (floats, each absent key 0).

use crate::errors::invalid;
use intervade::ExecutionError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The keys, in the order of the fields.
const KEYS: [&str; 5] = ["delay", "speed", "heading", "position", "position_rate"];

/// The bound a dict gives (None: zero). An unknown key or a value that is not a number is
/// an error naming `field.<key>`; the values are checked by the core's `validate`.
pub fn from_dict(field: &str, d: Option<&Bound<'_, PyDict>>) -> PyResult<ExecutionError> {
    let mut values = [0.0; 5];
    for (k, v) in d.iter().flat_map(|d| d.iter()) {
        let key: String = k.extract().map_err(|_| invalid(field, "keys must be strings"))?;
        let Some(i) = KEYS.iter().position(|&n| n == key) else {
            return Err(invalid(
                &format!("{field}.{key}"),
                "unknown key (expected delay, speed, heading, position, position_rate)",
            ));
        };
        values[i] = v.extract().map_err(|_| invalid(&format!("{field}.{key}"), "must be a number"))?;
    }
    let [delay, speed, heading, position, position_rate] = values;
    Ok(ExecutionError { delay, speed, heading, position, position_rate })
}

/// The dict of a bound (every key).
pub fn to_dict<'py>(py: Python<'py>, e: &ExecutionError) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let values = [e.delay, e.speed, e.heading, e.position, e.position_rate];
    for (k, v) in KEYS.into_iter().zip(values) {
        d.set_item(k, v)?;
    }
    Ok(d)
}
