//! Running a scenario and writing what a run shows: metrics, trajectories, series, replay,
//! figures.

mod outputs;
mod progress;

pub use outputs::{
    decision_time_figure, decision_time_series, ensure_dir, min_separation_figure, min_separation_series,
    record_replay, write_json, write_run_outputs,
};
pub use progress::run_with_progress;
