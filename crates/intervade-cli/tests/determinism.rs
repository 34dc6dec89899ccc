//! The same scenario and seed give byte-identical `metrics.json` (timing fields aside),
//! `trajectories.csv` and `replay.jsonl.gz`, run after run and for 1 and 2 threads (issue 10,
//! "What must show"):
//! the release binary, run as a user runs it, on small scenarios written here. One of them
//! starts agents at one point with one velocity (ORCA's degenerate case, item 6).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_intervade");

/// Runs per thread count and case.
const RUNS: usize = 10;
const THREADS: [&str; 2] = ["1", "2"];

/// The fields of `metrics.json` measured with a clock (`Metrics::without_timings` zeroes the
/// same three): left out of the comparison, and only they.
const TIMING_FIELDS: [&str; 9] = intervade_sim::Metrics::TIMING_FIELDS;
/// The clock columns of `series.csv`, likewise.
const TIMING_COLUMNS: [&str; 2] = ["mean_decision_us", "wall_time_s"];

/// 36 agents of the swarm generator, with sensing noise, a delay, random and predictable
/// movers, a sphere and a box: every random stream of the simulator is drawn from.
const MIXED: &str = r#"
name = "det-mixed"
steps = 300
[config]
dt = 0.125
horizon = 0.25
seed = 42
[config.noise]
position = 0.05
velocity = 0.05
delay_steps = 1
[agents]
radius = 0.5
speed_max = 2.0
holonomic = true
[layout]
kind = "swarm"
count = 36
density = 0.02
seed = 9
[mix]
random_fraction = 0.15
predictable_fraction = 0.1
[[obstacle]]
kind = "sphere"
center = [0.0, 0.0, 0.0]
radius = 1.0
[[obstacle]]
kind = "aabb"
min = [3.0, 3.0, -1.0]
max = [4.0, 5.0, 1.0]
"#;

/// Pairs in contact at the start of [`coincident`]: 16 agents at one point, 8 at another.
const COINCIDENT_PAIRS: usize = 16 * 15 / 2 + 8 * 7 / 2;

/// 24 cooperative agents at rest that start at two points (16 and 8 at each), bound for
/// points spread on spheres around them (a Fibonacci lattice, so no two goals coincide).
fn coincident() -> String {
    let mut s = String::from(
        "name = \"det-coincident\"\nsteps = 300\n[config]\ndt = 0.125\nhorizon = 0.25\nseed = 5\n\
         [agents]\nradius = 0.5\nspeed_max = 2.0\nholonomic = true\n",
    );
    for (centre, count, reach) in [(0.0, 16, 10.0), (20.0, 8, 6.0)] {
        for k in 0..count {
            let z = 1.0 - (2 * k + 1) as f64 / f64::from(count);
            let (r, phi) = ((1.0 - z * z).sqrt(), k as f64 * 2.399_963_229_728_653);
            let goal = [centre + reach * r * phi.cos(), reach * r * phi.sin(), reach * z];
            let _ = write!(
                s,
                "[[agent]]\nkind = \"cooperative\"\nposition = [{centre:?}, 0.0, 0.0]\ngoal = [{:?}, {:?}, {:?}]\n",
                goal[0], goal[1], goal[2]
            );
        }
    }
    s
}

/// A fresh directory for one case.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("intervade-cli-determinism").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("cannot create {}: {e}", dir.display()));
    dir
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

/// `metrics.json` without the lines of [`TIMING_FIELDS`] (pretty JSON: one field a line),
/// otherwise byte for byte.
fn metrics_without_timings(text: &str) -> String {
    let timing = |line: &str| TIMING_FIELDS.iter().any(|f| line.trim_start().starts_with(&format!("\"{f}\":")));
    let dropped = text.lines().filter(|l| timing(l)).count();
    assert_eq!(dropped, TIMING_FIELDS.len(), "metrics.json should have each timing field once:\n{text}");
    text.lines().filter(|l| !timing(l)).map(|l| format!("{l}\n")).collect()
}

/// `series.csv` without the columns of [`TIMING_COLUMNS`].
fn series_without_timings(text: &str) -> String {
    let header: Vec<&str> = text.lines().next().unwrap_or_default().split(',').collect();
    let drop: Vec<usize> = TIMING_COLUMNS
        .iter()
        .map(|c| header.iter().position(|h| h == c).unwrap_or_else(|| panic!("series.csv lacks {c}: {header:?}")))
        .collect();
    text.lines()
        .map(|l| {
            let kept: Vec<&str> = l.split(',').enumerate().filter(|(k, _)| !drop.contains(k)).map(|(_, x)| x).collect();
            kept.join(",") + "\n"
        })
        .collect()
}

/// What one run wrote that must not change: metrics (timings aside), trajectories, series
/// (timings aside), the replay file (compressed: it holds no clock).
#[derive(PartialEq)]
struct Outputs {
    metrics: String,
    trajectories: String,
    series: String,
    replay: Vec<u8>,
}

fn simulate(scenario: &Path, method: &str, threads: &str, out: &Path) -> Outputs {
    let o = Command::new(BIN)
        .arg("simulate")
        .arg(scenario)
        .args(["--method", method, "--out"])
        .arg(out)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {BIN}: {e}"));
    assert!(o.status.success(), "simulate {method} failed: {}", String::from_utf8_lossy(&o.stderr));
    let outputs = Outputs {
        metrics: metrics_without_timings(&read(&out.join("metrics.json"))),
        trajectories: read(&out.join("trajectories.csv")),
        series: series_without_timings(&read(&out.join("series.csv"))),
        replay: std::fs::read(out.join("replay.jsonl.gz")).unwrap_or_else(|e| panic!("no replay.jsonl.gz: {e}")),
    };
    let _ = std::fs::remove_dir_all(out);
    outputs
}

/// Runs `scenario` with `method` [`RUNS`] times for each thread count, and compares every
/// run with the first; returns the first run's metrics (as JSON).
fn same_every_time(name: &str, scenario: &str, method: &str) -> serde_json::Value {
    let dir = scratch(&format!("{name}-{method}"));
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, scenario).unwrap_or_else(|e| panic!("cannot write {}: {e}", file.display()));
    let mut first: Option<Outputs> = None;
    for run in 0..RUNS {
        for threads in THREADS {
            let got = simulate(&file, method, threads, &dir.join(format!("run{run}-t{threads}")));
            let Some(want) = &first else {
                first = Some(got);
                continue;
            };
            let at = format!("{name}/{method}, run {run} with {threads} thread(s)");
            assert_eq!(got.metrics, want.metrics, "{at}: metrics.json differs from the first run");
            assert!(got.trajectories == want.trajectories, "{at}: trajectories.csv differs from the first run");
            assert_eq!(got.series, want.series, "{at}: series.csv differs from the first run");
            assert!(got.replay == want.replay, "{at}: replay.jsonl.gz differs from the first run");
        }
    }
    let first = first.unwrap_or_else(|| unreachable!("RUNS > 0"));
    serde_json::from_str(&first.metrics).unwrap_or_else(|e| panic!("metrics.json is not JSON ({e})"))
}

fn count(m: &serde_json::Value, field: &str) -> u64 {
    m[field].as_u64().unwrap_or_else(|| panic!("{field} missing in {m}"))
}

#[test]
fn mixed_bisect_is_byte_identical() {
    let m = same_every_time("mixed", MIXED, "bisect");
    assert!(count(&m, "steps") > 100 && count(&m, "rounds_max") > 1, "{m}");
    assert_eq!(count(&m, "guarantee_violations"), 0, "{m}");
}

#[test]
fn mixed_orca_is_byte_identical() {
    let m = same_every_time("mixed", MIXED, "orca");
    assert!(count(&m, "steps") > 20, "{m}");
}

#[test]
fn coincident_bisect_is_byte_identical() {
    let m = same_every_time("coincident", &coincident(), "bisect");
    // Every pair of a cluster starts in contact, and they all get away to their goals.
    assert!(count(&m, "collisions") >= COINCIDENT_PAIRS as u64, "{m}");
    assert_eq!(count(&m, "reached"), 24, "{m}");
}

#[test]
fn coincident_orca_is_byte_identical() {
    let m = same_every_time("coincident", &coincident(), "orca");
    assert!(count(&m, "collisions") >= COINCIDENT_PAIRS as u64, "{m}");
    assert_eq!(count(&m, "reached"), 24, "{m}");
}
