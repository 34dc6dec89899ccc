//! Comparisons and their table: conversions around the simulator's `compare_with` and
//! `metrics_table` (the runs, their order and defaults, the columns and cells are the
//! simulator's, as for `intervade compare`). Python's `intervade.compare` and
//! `intervade.metrics_table` (python/intervade/_simulate.py) wrap `_compare` and
//! `_metrics_table` into `SimResult`s.

use crate::errors::{sim as sim_err, wrong_type};
use crate::json::to_json;
use crate::sim::{PyMetrics, PyScenario};
use intervade_sim::{compare_with, CompareOptions, MethodKind, Metrics, DEFAULT_COMPARE_METHODS};
use pyo3::prelude::*;

/// One run: method name, `Simulation` (after the run) and `Metrics`.
type Run<'py> = (String, Bound<'py, PyAny>, Bound<'py, PyAny>);

/// A method from its name (`potential_field` is accepted for `potential-field`).
fn method(name: &str, i: usize) -> PyResult<MethodKind> {
    name.replace('_', "-").parse::<MethodKind>().map_err(|mut e| {
        e.field = format!("methods[{i}]");
        sim_err(e)
    })
}

/// Runs `scenario` with each method (names; None: the simulator's default comparison,
/// bisect, orca, potential-field and straight), each once in the order given, on the
/// scenario's seed and settings, for at most `steps` steps each (None: the scenario's
/// budget). Returns [(method, Simulation, Metrics)] in that order.
#[pyfunction]
#[pyo3(name = "_compare", signature = (scenario, methods=None, *, steps=None, record_trajectories=true))]
pub fn compare<'py>(
    py: Python<'py>,
    scenario: PyRef<'py, PyScenario>,
    methods: Option<Vec<String>>,
    steps: Option<usize>,
    record_trajectories: bool,
) -> PyResult<Vec<Run<'py>>> {
    let methods = match methods {
        Some(names) => names.iter().enumerate().map(|(i, n)| method(n, i)).collect::<PyResult<Vec<_>>>()?,
        None => DEFAULT_COMPARE_METHODS.to_vec(),
    };
    let options = CompareOptions { max_steps: steps, record_trajectories };
    compare_with(&scenario.0, &methods, options, |m, s| {
        // Built and run as `Scenario.simulation()` and `Simulation.run` do (GIL released).
        let simulation = Bound::new(py, PyScenario(s.clone()))?.call_method0("simulation")?;
        let metrics = simulation.call_method1("run", (s.max_steps,))?;
        Ok((m.name().to_string(), simulation, metrics))
    })
}

/// The table of several runs' `Metrics`, one row each in order, with the columns of
/// `intervade compare`: Markdown, or aligned plain text if `markdown` is False.
#[pyfunction]
#[pyo3(name = "_metrics_table", signature = (rows, *, markdown=true))]
pub fn metrics_table(rows: Vec<Bound<'_, PyAny>>, markdown: bool) -> PyResult<String> {
    let mut metrics: Vec<Metrics> = Vec::with_capacity(rows.len());
    for (i, r) in rows.iter().enumerate() {
        let field = format!("rows[{i}]");
        let m = r.cast::<PyMetrics>().map_err(|_| wrong_type(&field, "a Metrics", r))?;
        let value = to_json(&m.call_method0("to_dict")?, &field)?;
        metrics.push(serde_json::from_value(value).map_err(|e| wrong_type(&format!("{field}: {e}"), "a Metrics", r))?);
    }
    let table = intervade_sim::metrics_table(&metrics);
    Ok(if markdown { table.markdown() } else { table.render() })
}
