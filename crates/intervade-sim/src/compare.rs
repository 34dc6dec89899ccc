//! Comparisons, once for the CLI (`intervade compare`) and Python (`intervade.compare`): the
//! same scenario and seed run with each of several methods, each method once, in order.

use crate::{MethodKind, Metrics, Scenario, ScenarioError, Simulation};

/// The methods compared when none are named: the sound interval method against the three
/// baselines (the README's first command).
pub const DEFAULT_COMPARE_METHODS: &[MethodKind] =
    &[MethodKind::Bisect, MethodKind::Orca, MethodKind::PotentialField, MethodKind::Straight];

/// What a comparison changes in the scenario besides the method.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CompareOptions {
    /// Step budget of every run (`None`: the scenario's).
    pub max_steps: Option<usize>,
    /// Whether every position of every step is recorded (trajectories and figures).
    pub record_trajectories: bool,
}

/// One run of a comparison.
pub struct CompareRun {
    /// The method of the controlled agents.
    pub method: MethodKind,
    /// The simulation after the run (agents, series, trajectories).
    pub simulation: Simulation,
    /// Its metrics.
    pub metrics: Metrics,
}

/// `methods` in order, each once (a repeated method runs once, where it first appears).
pub fn distinct_methods(methods: &[MethodKind]) -> Vec<MethodKind> {
    let mut out: Vec<MethodKind> = Vec::with_capacity(methods.len());
    for &m in methods {
        if !out.contains(&m) {
            out.push(m);
        }
    }
    out
}

/// The scenario as `method` runs it in a comparison: same agents, settings and seed.
pub fn compare_scenario(scenario: &Scenario, method: MethodKind, options: CompareOptions) -> Scenario {
    let mut s = scenario.clone();
    s.config.method = method;
    s.config.record_trajectories = options.record_trajectories;
    if let Some(n) = options.max_steps {
        s.max_steps = n;
    }
    s
}

/// The hook form: `run(method, scenario)` is called for each of the distinct `methods` in
/// order, with the scenario of [`compare_scenario`]; it builds and runs the simulation as it
/// likes (a progress bar, per-run files) and returns what it keeps. Stops at the first error.
pub fn compare_with<R, E>(
    scenario: &Scenario,
    methods: &[MethodKind],
    options: CompareOptions,
    mut run: impl FnMut(MethodKind, &Scenario) -> Result<R, E>,
) -> Result<Vec<R>, E> {
    distinct_methods(methods).into_iter().map(|m| run(m, &compare_scenario(scenario, m, options))).collect()
}

/// Runs the scenario with each of the distinct `methods` in order (each run stops once every
/// cooperative agent has arrived, or after its step budget).
pub fn compare(
    scenario: &Scenario,
    methods: &[MethodKind],
    options: CompareOptions,
) -> Result<Vec<CompareRun>, ScenarioError> {
    compare_with(scenario, methods, options, |method, s| {
        let mut simulation = s.simulation()?;
        let metrics = simulation.run(s.max_steps).map_err(|e| ScenarioError::from_sim(&s.file, e))?;
        Ok(CompareRun { method, simulation, metrics })
    })
}

#[cfg(test)]
mod tests {
    use super::{compare, compare_with, CompareOptions, DEFAULT_COMPARE_METHODS};
    use crate::{MethodKind, Scenario};

    const TINY: &str = r#"
name = "tiny"
[config]
seed = 3
[layout]
kind = "circle"
count = 3
radius = 4.0
"#;

    #[test]
    fn each_method_once_in_order_with_the_same_seed() {
        let s = Scenario::parse("tiny.toml", TINY).unwrap();
        let methods = [MethodKind::Bisect, MethodKind::Straight, MethodKind::Bisect, MethodKind::Orca];
        let options = CompareOptions { max_steps: Some(30), record_trajectories: false };
        let runs = compare(&s, &methods, options).unwrap();
        let names: Vec<&str> = runs.iter().map(|r| r.metrics.method.as_str()).collect();
        assert_eq!(names, ["bisect", "straight", "orca"]);
        for r in &runs {
            assert_eq!(r.simulation.config().seed, 3);
            assert_eq!(r.simulation.config().method, r.method);
            assert!(r.metrics.steps <= 30);
            assert_eq!((r.metrics.scenario.as_str(), r.metrics.agents), ("tiny", 3));
        }
        assert_eq!(runs[0].metrics.guarantee_violations, 0);
        // The same run alone gives the same metrics (timings aside).
        let alone = compare(&s, &[MethodKind::Orca], options).unwrap();
        assert_eq!(alone[0].metrics.without_timings(), runs[2].metrics.without_timings());
    }

    #[test]
    fn the_hook_sees_each_scenario_and_stops_at_an_error() {
        let s = Scenario::parse("tiny.toml", TINY).unwrap();
        let options = CompareOptions { max_steps: Some(7), record_trajectories: true };
        let seen = compare_with(&s, DEFAULT_COMPARE_METHODS, options, |m, sc| {
            Ok::<_, ()>((m, sc.config.method, sc.max_steps, sc.config.record_trajectories))
        })
        .unwrap();
        assert_eq!(seen.len(), DEFAULT_COMPARE_METHODS.len());
        assert!(seen.iter().zip(DEFAULT_COMPARE_METHODS).all(|(x, &m)| *x == (m, m, 7, true)));
        let mut calls = 0;
        let stopped = compare_with(&s, DEFAULT_COMPARE_METHODS, options, |m, _| {
            calls += 1;
            if m == MethodKind::Orca {
                Err("orca")
            } else {
                Ok(m)
            }
        });
        assert_eq!((stopped, calls), (Err("orca"), 2));
    }

    #[test]
    fn default_methods() {
        let names: Vec<&str> = DEFAULT_COMPARE_METHODS.iter().map(|m| m.name()).collect();
        assert_eq!(names, ["bisect", "orca", "potential-field", "straight"]);
    }
}
