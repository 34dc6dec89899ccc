//! Errors: the core's and the simulator's `field: reason` as Python exceptions.
//!
//! Invalid values raise [`IntervadeError`], a `ValueError` with `field` and `reason`
//! attributes (and `file` for scenarios); wrong types raise `TypeError` naming the field.

use pyo3::exceptions::{PyTypeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    intervade,
    IntervadeError,
    PyValueError,
    "An invalid value: a ValueError whose `field` (dotted path, e.g. \"limits.speed_max\") and \
     `reason` (e.g. \"must be non-negative\") attributes say what was rejected and why; `file` is \
     set (else None) for scenario files."
);

pyo3::create_exception!(
    intervade,
    IntervadeWarning,
    PyUserWarning,
    "Something suspect but not invalid, e.g. agents of a scenario that start in contact: a \
     UserWarning issued on load (`Scenario.warnings` lists them too)."
);

/// Issues an [`IntervadeWarning`] (an exception if warnings are errors).
pub fn warn(py: Python<'_>, message: &str) -> PyResult<()> {
    let text = std::ffi::CString::new(message.replace('\0', " ")).unwrap_or_default();
    PyErr::warn(py, &py.get_type::<IntervadeWarning>(), &text, 1)
}

/// An [`IntervadeError`] for `field` with `reason`, located in `file` if any.
pub fn invalid_in(file: Option<&str>, field: &str, reason: &str) -> PyErr {
    let message = match file {
        Some(f) if field.is_empty() => format!("{f}: {reason}"),
        Some(f) => format!("{f}: {field}: {reason}"),
        None => format!("{field}: {reason}"),
    };
    let err = IntervadeError::new_err(message);
    Python::attach(|py| {
        let value = err.value(py);
        // Setting attributes on a fresh exception instance cannot fail in practice; if it
        // did, the message still carries the field and the reason.
        let _ = value.setattr("field", field);
        let _ = value.setattr("reason", reason);
        let _ = value.setattr("file", file);
    });
    err
}

/// An [`IntervadeError`] for `field` with `reason`.
pub fn invalid(field: &str, reason: &str) -> PyErr {
    invalid_in(None, field, reason)
}

/// The core's error.
pub fn core(e: intervade::Error) -> PyErr {
    invalid(e.field, e.reason)
}

/// The simulator's error.
pub fn sim(e: intervade_sim::SimError) -> PyErr {
    invalid(&e.field, &e.reason)
}

/// A scenario's error (file, field, reason).
pub fn scenario(e: intervade_sim::ScenarioError) -> PyErr {
    invalid_in(Some(&e.file), &e.field, &e.reason)
}

/// A `TypeError`: `field` expected `expected`, got an object of type `got`.
pub fn wrong_type(field: &str, expected: &str, got: &Bound<'_, PyAny>) -> PyErr {
    let name = got.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "?".into());
    PyTypeError::new_err(format!("{field}: expected {expected}, got {name}"))
}
