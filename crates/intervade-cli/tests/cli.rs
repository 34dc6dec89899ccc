//! End-to-end tests of the `intervade` binary: every command, every bad-input case.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_intervade");
const CRATE: &str = env!("CARGO_MANIFEST_DIR");

fn data(name: &str) -> PathBuf {
    Path::new(CRATE).join("data").join(name)
}

fn run(args: &[&str]) -> Output {
    match Command::new(BIN).args(args).output() {
        Ok(o) => o,
        Err(e) => panic!("cannot run {BIN}: {e}"),
    }
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn ok(args: &[&str]) -> String {
    let o = run(args);
    assert!(o.status.success(), "{args:?} failed ({:?}): {}", o.status.code(), stderr(&o));
    stdout(&o)
}

/// The lines of a replay file (docs/replay.md), each parsed.
fn replay_lines(path: &Path) -> Vec<Value> {
    use std::io::BufRead;
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    std::io::BufReader::new(flate2::read::GzDecoder::new(file))
        .lines()
        .map(|l| json(&l.unwrap_or_else(|e| panic!("{}: {e}", path.display()))))
        .collect()
}

fn json(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

/// A fresh directory for one test's outputs.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("intervade-cli-tests").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("cannot create {}: {e}", dir.display()));
    dir
}

/// Asserts exit code 2 and that stderr names every one of `parts`.
fn bad_input(args: &[&str], parts: &[&str]) {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?} should exit 2; stderr: {err}");
    for p in parts {
        assert!(err.contains(p), "{args:?}: stderr lacks {p:?}: {err}");
    }
}

// ---------------------------------------------------------------- table1

#[test]
fn table1_json_equals_the_vectors() {
    let out = json(&ok(&["table1", "--json"]));
    let vectors = json(&std::fs::read_to_string(data("table1.json")).unwrap_or_default());
    let rows = out.as_array().unwrap_or_else(|| panic!("not a list: {out}"));
    let cases = vectors["cases"].as_array().unwrap_or_else(|| panic!("vectors have no cases"));
    assert_eq!(rows.len(), cases.len());
    for (row, case) in rows.iter().zip(cases) {
        let interval = &row["interval_result"];
        assert!(["1", "[0,1]", "0"].contains(&interval.as_str().unwrap_or("")), "interval_result {interval}");
        let mut row = row.clone();
        if let Some(m) = row.as_object_mut() {
            m.remove("interval_result");
        }
        assert_eq!(numbers_as_f64(&row), numbers_as_f64(case), "computed row differs from the report's");
    }
}

#[test]
fn table1_text_lists_every_case() {
    let out = ok(&["table1"]);
    for case in ["1 ", "2 ", "3 "] {
        assert!(out.lines().any(|l| l.starts_with(case)), "case {case} missing:\n{out}");
    }
    assert!(out.contains("geometric") && out.contains("interval"), "{out}");
}

/// The same value with every number as an `f64` (so that `0` equals `0.0`).
fn numbers_as_f64(v: &Value) -> Value {
    match v {
        Value::Number(n) => n.as_f64().map_or(Value::Null, Value::from),
        Value::Array(a) => Value::Array(a.iter().map(numbers_as_f64).collect()),
        Value::Object(m) => Value::Object(m.iter().map(|(k, x)| (k.clone(), numbers_as_f64(x))).collect()),
        other => other.clone(),
    }
}

// ---------------------------------------------------------------- free

/// The fenced ```json block that follows `marker` in docs/cli.md.
fn doc_block(marker: &str) -> Value {
    let doc = std::fs::read_to_string(Path::new(CRATE).join("../../docs/cli.md")).unwrap_or_default();
    let after = doc.split(marker).nth(1).unwrap_or_else(|| panic!("docs/cli.md lacks {marker}"));
    let body = after.split("```json").nth(1).and_then(|b| b.split("```").next()).unwrap_or("");
    json(body)
}

fn keys(v: &Value) -> Vec<String> {
    let mut k: Vec<String> = v.as_object().map(|m| m.keys().cloned().collect()).unwrap_or_default();
    k.sort();
    k
}

/// The defaults of the `config` table in docs/cli.md are the core's (`Config::default()`,
/// `Method::DEFAULT_*`), which the CLI takes for any field left out.
#[test]
fn documented_config_defaults_are_the_cores() {
    use intervade::{Config, Method};
    let doc = std::fs::read_to_string(Path::new(CRATE).join("../../docs/cli.md")).unwrap_or_default();
    let c = Config::default();
    assert_eq!(c.method, Method::bisect());
    let [r, y, p] = Method::DEFAULT_STEPS;
    for row in [
        format!("| `dt` | {} |", c.dt),
        format!("| `margin` | {} |", c.margin),
        format!("(steps default `[{r}, {y}, {p}]`"),
        format!(
            r#"{{"kind": "paving", "eps": {}, "max_boxes": {}}}` (those are the defaults"#,
            Method::DEFAULT_EPS,
            Method::DEFAULT_MAX_BOXES
        ),
        format!(
            "| `time_slices` | {} | time slices per inclusion test, 1..={} |",
            c.time.max_slices,
            intervade::inclusion::MAX_SLICES
        ),
        format!("| `grid` | {} |", c.grid),
        format!("| `refine` | `{}` |", c.refine),
    ] {
        assert!(doc.contains(&row), "docs/cli.md's config table lacks {row:?}");
    }
}

#[test]
fn documented_example_is_the_shipped_file() {
    let file = json(&std::fs::read_to_string(data("example_problem.json")).unwrap_or_default());
    assert_eq!(
        doc_block("<!-- example-problem -->"),
        file,
        "docs/cli.md's example differs from data/example_problem.json"
    );
}

fn within(x: f64, r: &Value) -> bool {
    let (lo, hi) = (r[0].as_f64().unwrap_or(f64::NAN), r[1].as_f64().unwrap_or(f64::NAN));
    lo <= x && x <= hi
}

fn inside(b: &Value, outer: &Value) -> bool {
    ["speed", "yaw", "pitch"].iter().all(|d| {
        let (lo, hi) = (b[d][0].as_f64().unwrap_or(f64::NAN), b[d][1].as_f64().unwrap_or(f64::NAN));
        within(lo, &outer[d]) && within(hi, &outer[d])
    })
}

/// Asserts that the pieces of each secondary lie in its collision box J and in U, and that
/// the chosen command of a `free --json` output lies in U and outside every piece (the free
/// set is U minus them), except (with `refine`) a piece of a secondary it is checked free
/// of alone.
fn assert_chosen_outside_the_boxes(out: &Value, refine: bool) {
    let c = &out["command"];
    let (speed, yaw, pitch) =
        (c["speed"].as_f64().unwrap_or(f64::NAN), c["yaw"].as_f64().unwrap_or(0.0), c["pitch"].as_f64().unwrap_or(0.0));
    let u = &out["admissible"];
    assert!(within(speed, &u["speed"]) && within(yaw, &u["yaw"]) && within(pitch, &u["pitch"]), "{c} not in U {u}");
    for s in out["secondaries"].as_array().into_iter().flatten() {
        let (j, pieces) = (&s["collision_box"], s["pieces"].as_array().cloned().unwrap_or_default());
        assert_eq!(j.is_null(), pieces.is_empty(), "{s}");
        assert!(pieces.len() <= 4, "{s}");
        for p in &pieces {
            assert!(inside(p, j) && inside(p, u), "piece {p} of {} not inside J {j} and U {u}", s["name"]);
            let hit = within(speed, &p["speed"]) && within(yaw, &p["yaw"]) && within(pitch, &p["pitch"]);
            let refined = refine && s["check"] == "1";
            assert!(!hit || refined, "chosen command {c} lies in a piece of {} (refine {refine})", s["name"]);
        }
    }
}

#[test]
fn free_on_the_documented_example() {
    let example = data("example_problem.json");
    let out = json(&ok(&["free", example.to_str().unwrap_or(""), "--json"]));
    let documented = doc_block("<!-- example-output -->");
    assert_eq!(keys(&out), keys(&documented), "top-level keys differ from docs/cli.md");
    assert_eq!(keys(&out["secondaries"][0]), keys(&documented["secondaries"][0]));
    assert_eq!(keys(&out["command"]), keys(&documented["command"]));
    let secondaries = out["secondaries"].as_array().cloned().unwrap_or_default();
    assert_eq!(secondaries.len(), 6);
    for s in &secondaries {
        assert!(["1", "[0,1]", "0"].contains(&s["test"].as_str().unwrap_or("")), "test {}", s["test"]);
    }
    assert!(out["tests"].as_u64().unwrap_or(0) > 0);
    assert_eq!(out["fallback_used"], Value::Bool(false), "the example has free commands");
    assert_eq!(out["proved_free"], Value::Bool(true));
    // The chosen command lies in U and outside every collision box (bisect: U minus J is
    // proved), or inside one only if the refinement (`config.refine`, on in the example)
    // proved it free of that secondary on its own...
    let problem = json(&std::fs::read_to_string(&example).unwrap_or_default());
    let refine = problem["config"]["refine"].as_bool().unwrap_or(true);
    assert_chosen_outside_the_boxes(&out, refine);
    // ... and the interval test of the command alone proves it free against each secondary.
    for s in &secondaries {
        assert_eq!(s["check"], "1", "chosen command not proved free against {}", s["name"]);
    }
    assert_eq!(out["check_all_free"], Value::Bool(true));
}

#[test]
fn free_text_output_and_figure() {
    let dir = scratch("free_figure");
    let png = dir.join("decision.png");
    let example = data("example_problem.json");
    let out = ok(&["free", example.to_str().unwrap_or(""), "--figure", png.to_str().unwrap_or("")]);
    assert!(out.contains("chosen command") && out.contains("walker"), "{out}");
    let bytes = std::fs::read(&png).unwrap_or_default();
    assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "not a PNG: {}", png.display());
}

#[test]
fn free_with_paving_and_seed() {
    let dir = scratch("free_methods");
    let mut problem = json(&std::fs::read_to_string(data("example_problem.json")).unwrap_or_default());
    for method in
        [serde_json::json!({"kind": "paving", "eps": 0.05, "max_boxes": 512}), serde_json::json!({"kind": "seed"})]
    {
        problem["config"]["method"] = method.clone();
        let file = dir.join("p.json");
        std::fs::write(&file, problem.to_string()).unwrap_or_default();
        let out = json(&ok(&["free", file.to_str().unwrap_or(""), "--json"]));
        assert_eq!(out["method"], method["kind"]);
        let representation = if method["kind"] == "paving" { "paving" } else { "admissible_minus_collision_boxes" };
        assert_eq!(out["free_set"]["representation"], representation);
    }
}

/// A primary that can turn about, a rock behind it: the rock's collision set is two regions,
/// one at each end of U's yaw, whose hull J is all of U's yaw. `free` reports it in 2 to 4
/// pieces inside J (JSON and text), leaves straight ahead (inside J, in no piece) free, and
/// draws them.
#[test]
fn free_reports_the_pieces_of_a_split_collision_set() {
    let file = broken("split_pieces", |p| {
        p["primary"]["limits"]["yaw_rate_max_deg"] = serde_json::json!(1400.0);
        p["secondaries"] = serde_json::json!([
            { "name": "behind", "type": "static_sphere", "center": [-1.0, 0.0, 0.0], "radius": 0.3 }
        ]);
        p["config"]["method"] = serde_json::json!({ "kind": "bisect" });
        p["config"]["refine"] = serde_json::json!(false);
    });
    let name = file.to_str().unwrap_or("");
    let out = json(&ok(&["free", name, "--json"]));
    let s = &out["secondaries"][0];
    let pieces = s["pieces"].as_array().cloned().unwrap_or_default();
    assert!((2..=4).contains(&pieces.len()), "{s}");
    assert_eq!(s["collision_box"]["yaw"], out["admissible"]["yaw"], "J spans U's yaw: {s}");
    assert_chosen_outside_the_boxes(&out, false);
    let ahead = |p: &Value| within(0.0, &p["yaw"]);
    assert!(within(0.0, &s["collision_box"]["yaw"]) && !pieces.iter().any(ahead), "{s}");
    let text = ok(&["free", name]);
    assert!(text.contains("pieces of 0 behind:"), "{text}");
    assert_eq!(text.lines().filter(|l| l.starts_with("  [")).count(), pieces.len(), "{text}");
    let png = scratch("split_pieces_figure").join("decision.png");
    ok(&["free", name, "--figure", png.to_str().unwrap_or("")]);
    assert!(std::fs::read(&png).unwrap_or_default().starts_with(b"\x89PNG\r\n\x1a\n"), "no PNG at {}", png.display());
}

/// The example with one change, written to a file of this test's directory.
fn broken(test: &str, change: impl FnOnce(&mut Value)) -> PathBuf {
    let mut problem = json(&std::fs::read_to_string(data("example_problem.json")).unwrap_or_default());
    change(&mut problem);
    let file = scratch(test).join("problem.json");
    std::fs::write(&file, serde_json::to_string_pretty(&problem).unwrap_or_default()).unwrap_or_default();
    file
}

fn free_rejects(test: &str, change: impl FnOnce(&mut Value), parts: &[&str]) {
    let file = broken(test, change);
    let name = file.to_str().unwrap_or("");
    let mut all = vec![name];
    all.extend_from_slice(parts);
    bad_input(&["free", name], &all);
}

#[test]
fn free_rejects_an_unknown_field() {
    free_rejects(
        "unknown_field",
        |p| p["secondaries"][2]["colour"] = "red".into(),
        &["secondaries[2].colour", "unknown field"],
    );
    free_rejects("unknown_top", |p| p["extra"] = 1.into(), &["extra", "unknown field"]);
    free_rejects(
        "unused_field",
        |p| p["secondaries"][0]["velocity"] = serde_json::json!([0, 0, 0]),
        &["secondaries[0].velocity", "does not apply"],
    );
}

#[test]
fn free_rejects_a_wrong_type() {
    free_rejects("wrong_type", |p| p["primary"]["radius"] = "big".into(), &["primary.radius", "invalid type"]);
    free_rejects(
        "wrong_interval",
        |p| p["secondaries"][2]["position"][0] = serde_json::json!([2.0, 1.0]),
        &["secondaries[2].position[0]", "empty"],
    );
}

#[test]
fn free_rejects_nan() {
    free_rejects(
        "nan_string",
        |p| p["primary"]["limits"]["speed_max"] = "NaN".into(),
        &["primary.limits.speed_max", "invalid type"],
    );
    free_rejects(
        "nan_interval",
        |p| p["secondaries"][4]["speed"] = "NaN".into(),
        &["secondaries[4].speed", "invalid type"],
    );
}

#[test]
fn free_rejects_a_negative_radius() {
    free_rejects("negative_radius", |p| p["primary"]["radius"] = (-0.3).into(), &["primary.radius", "non-negative"]);
    free_rejects(
        "negative_secondary_radius",
        |p| p["secondaries"][1]["radius"] = (-0.1).into(),
        &["secondaries[1].radius", "non-negative"],
    );
}

#[test]
fn free_rejects_an_unknown_method() {
    free_rejects(
        "unknown_method",
        |p| p["config"]["method"] = serde_json::json!({"kind": "rrt"}),
        &["config.method.kind", "rrt"],
    );
    free_rejects("unknown_strategy", |p| p["config"]["strategy"] = "slowest".into(), &["config.strategy", "slowest"]);
}

#[test]
fn free_rejects_an_unknown_continuation() {
    free_rejects(
        "unknown_continuation",
        |p| p["config"]["continuation"] = "coast".into(),
        &["config.continuation", "unknown variant", "coast", "hold", "brake"],
    );
    free_rejects(
        "wrong_type_continuation",
        |p| p["config"]["continuation"] = 1.into(),
        &["config.continuation", "invalid type"],
    );
}

#[test]
fn free_rejects_a_wrong_type_of_refine() {
    free_rejects("wrong_type_refine", |p| p["config"]["refine"] = "yes".into(), &["config.refine", "invalid type"]);
    free_rejects("number_refine", |p| p["config"]["refine"] = 1.into(), &["config.refine", "invalid type"]);
}

#[test]
fn free_rejects_a_bad_brakes_after() {
    free_rejects(
        "wrong_type_brakes_after",
        |p| p["secondaries"][5]["brakes_after"] = "true".into(),
        &["secondaries[5].brakes_after", "invalid type"],
    );
    // Only the cooperative type has it.
    free_rejects(
        "brakes_after_on_random",
        |p| p["secondaries"][4]["brakes_after"] = true.into(),
        &["secondaries[4].brakes_after", "does not apply", "random"],
    );
}

/// `free --json` on the example with `change` applied.
fn free_json(test: &str, change: impl FnOnce(&mut Value)) -> Value {
    let file = broken(test, change);
    json(&ok(&["free", file.to_str().unwrap_or(""), "--json"]))
}

#[test]
fn free_accepts_continuation_refine_and_brakes_after() {
    // The example states the defaults; leaving them out changes nothing.
    let defaults = free_json("defaults_left_out", |p| {
        if let Some(c) = p["config"].as_object_mut() {
            c.remove("continuation");
            c.remove("refine");
        }
        if let Some(s) = p["secondaries"][5].as_object_mut() {
            s.remove("brakes_after");
        }
    });
    let example = json(&ok(&["free", data("example_problem.json").to_str().unwrap_or(""), "--json"]));
    for k in ["tests", "command", "secondaries", "proved_free"] {
        assert_eq!(defaults[k], example[k], "{k} differs with the defaults left out");
    }
    // Every new value is accepted; the decision is a command, proved or flagged.
    let braking = free_json("brake_no_refine", |p| {
        p["config"]["continuation"] = "brake".into();
        p["config"]["refine"] = false.into();
        p["secondaries"][5]["brakes_after"] = true.into();
    });
    assert!(braking["command"]["speed"].as_f64().is_some(), "{braking}");
    assert_ne!(braking["proved_free"], braking["fallback_used"], "neither proved nor flagged: {braking}");
    // Refinement only adds tests (of candidates inside collision boxes); without it the
    // chosen command is outside every collision box.
    for continuation in ["hold", "brake"] {
        let with = |refine: bool| {
            free_json(&format!("refine_{refine}_{continuation}"), |p| {
                p["config"]["continuation"] = continuation.into();
                p["config"]["refine"] = refine.into();
            })
        };
        let (refined, plain) = (with(true), with(false));
        assert_chosen_outside_the_boxes(&plain, false);
        assert_chosen_outside_the_boxes(&refined, true);
        let tests = |v: &Value| v["tests"].as_u64().unwrap_or(0);
        let (t_refined, t_plain) = (tests(&refined), tests(&plain));
        assert!(t_plain > 0 && t_refined >= t_plain, "{continuation}: refine {t_refined} tests, without {t_plain}");
    }
}

#[test]
fn free_rejects_out_of_range_settings() {
    free_rejects("short_horizon", |p| p["config"]["horizon"] = 0.01.into(), &["config.horizon", "at least"]);
    free_rejects(
        "both_goal_and_preferred",
        |p| p["preferred"] = serde_json::json!({"speed": 1.0}),
        &["goal", "not both"],
    );
}

#[test]
fn free_rejects_a_missing_file_and_bad_json() {
    bad_input(&["free", "no/such/problem.json"], &["no/such/problem.json", "cannot read"]);
    let file = scratch("bad_json").join("p.json");
    std::fs::write(&file, "{\"primary\": {").unwrap_or_default();
    bad_input(&["free", file.to_str().unwrap_or("")], &["p.json", "invalid JSON"]);
}

// ---------------------------------------------------------------- simulate, compare

#[test]
fn simulate_writes_its_files() {
    let dir = scratch("simulate");
    let out = ok(&[
        "simulate",
        "circle-2d",
        "--agents",
        "3",
        "--steps",
        "8",
        "--seed",
        "5",
        "--out",
        dir.to_str().unwrap_or(""),
    ]);
    assert!(out.contains("circle-2d"), "{out}");
    for f in [
        "metrics.json",
        "trajectories.csv",
        "series.csv",
        "replay.jsonl.gz",
        "paths_top.png",
        "paths_side.png",
        "min_separation.png",
        "decision_time.png",
    ] {
        assert!(dir.join(f).is_file(), "{f} not written");
    }
    let metrics = json(&std::fs::read_to_string(dir.join("metrics.json")).unwrap_or_default());
    for k in METRIC_KEYS {
        assert!(metrics.get(k).is_some(), "metrics.json lacks {k}");
    }
    assert_eq!(metrics["method"], "bisect");
    assert_eq!(metrics["agents"], 3);
    let csv = std::fs::read_to_string(dir.join("trajectories.csv")).unwrap_or_default();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("step,agent,x,y,z"));
    let steps = metrics["steps"].as_u64().unwrap_or(0) as usize;
    assert_eq!(lines.count(), 3 * (steps + 1), "one row per agent per step, start included");
    let replay = replay_lines(&dir.join("replay.jsonl.gz"));
    assert_eq!(
        (replay[0]["format"].as_str(), replay[0]["method"].as_str()),
        (Some("intervade-replay"), Some("bisect"))
    );
    assert_eq!(replay.len(), steps + 1, "a header, then one line per step");
}

#[test]
fn simulate_json_and_method_override() {
    let dir = scratch("simulate_json");
    let out = json(&ok(&[
        "simulate",
        "circle-2d",
        "--agents",
        "2",
        "--steps",
        "4",
        "--method",
        "straight",
        "--json",
        "--out",
        dir.to_str().unwrap_or(""),
    ]));
    assert_eq!(out["method"], "straight");
}

const METRIC_KEYS: [&str; 19] = [
    "method",
    "scenario",
    "agents",
    "steps",
    "collisions",
    "guarantee_violations",
    "at_fault_contacts",
    "not_at_fault_contacts",
    "min_separation_ratio",
    "reached_fraction",
    "makespan_s",
    "path_ratio",
    "empty_free_set_steps",
    "us_per_agent_step_median",
    "us_per_agent_step_p99",
    "wall_time_s",
    "cpu_us_per_agent_step",
    "cpu_us_decisions",
    "cpu_us_accounting",
];

#[test]
fn compare_json_has_one_row_per_method() {
    let out = json(&ok(&[
        "compare",
        "circle-2d",
        "--methods",
        "bisect,orca,potential-field,straight",
        "--agents",
        "3",
        "--steps",
        "6",
        "--seed",
        "2",
        "--json",
    ]));
    let rows = out.as_array().cloned().unwrap_or_default();
    let methods: Vec<&str> = rows.iter().filter_map(|r| r["method"].as_str()).collect();
    assert_eq!(methods, ["bisect", "orca", "potential-field", "straight"]);
    for r in &rows {
        for k in METRIC_KEYS {
            assert!(r.get(k).is_some(), "row lacks {k}: {r}");
        }
        assert_eq!(r["agents"], 3);
    }
}

#[test]
fn compare_runs_the_simulators_default_methods() {
    let out = json(&ok(&["compare", "circle-2d", "--agents", "2", "--steps", "2", "--json"]));
    let methods: Vec<&str> = out.as_array().into_iter().flatten().filter_map(|r| r["method"].as_str()).collect();
    assert_eq!(methods, ["bisect", "orca", "potential-field", "straight"]);
}

#[test]
fn agents_resizes_generated_and_listed_scenarios() {
    let dir = scratch("agents");
    let out = dir.to_str().unwrap_or("");
    let agents = |name: &str, n: &str| {
        let m = json(&ok(&["simulate", name, "--agents", n, "--steps", "1", "--json", "--out", out]));
        m["agents"].as_u64()
    };
    // A generated layout: 5 agents in 2 flows (3 a flow, the last one cut).
    assert_eq!(agents("crossing", "5"), Some(5));
    // Obstacles are kept; only moving agents count.
    assert_eq!(agents("obstacles", "2"), Some(2));
    // A layout without a count (Table 1's six agents): the first ones are kept.
    assert_eq!(agents("table1", "2"), Some(2));
    assert_eq!(agents("table1", "50"), Some(6));
    bad_input(&["simulate", "circle-2d", "--agents", "0", "--out", out], &["--agents", "at least 1"]);
    bad_input(&["simulate", "obstacles", "--agents", "500", "--out", out], &["layout.width", "too small"]);
}

#[test]
fn compare_out_writes_combined_and_per_method_files() {
    let dir = scratch("compare");
    let out = ok(&[
        "compare",
        "circle-2d",
        "--methods",
        "bisect,straight",
        "--agents",
        "3",
        "--steps",
        "6",
        "--out",
        dir.to_str().unwrap_or(""),
    ]);
    assert!(out.contains("bisect") && out.contains("straight") && out.contains("collisions"), "{out}");
    for f in ["compare.json", "compare.md", "compare_min_separation.png", "compare_decision_time.png"] {
        assert!(dir.join(f).is_file(), "{f} not written");
    }
    for m in ["bisect", "straight"] {
        assert!(
            dir.join(m).join("metrics.json").is_file() && dir.join(m).join("paths_top.png").is_file(),
            "{m}/ incomplete"
        );
        let replay = replay_lines(&dir.join(m).join("replay.jsonl.gz"));
        assert_eq!(replay[0]["method"].as_str(), Some(m), "{m}/replay.jsonl.gz is another run's");
    }
    let rows = json(&std::fs::read_to_string(dir.join("compare.json")).unwrap_or_default());
    assert_eq!(rows.as_array().map(Vec::len), Some(2));
    let md = std::fs::read_to_string(dir.join("compare.md")).unwrap_or_default();
    assert!(md.contains("| method |") && md.contains("| straight |"), "{md}");
}

#[test]
fn simulate_and_compare_reject_bad_input() {
    let dir = scratch("bad_scenarios");
    let out = dir.to_str().unwrap_or("");
    bad_input(&["simulate", "circle-2d", "--method", "rrt", "--out", out], &["--method", "rrt"]);
    bad_input(&["compare", "circle-2d", "--methods", "bisect,rrt"], &["--methods", "rrt"]);
    bad_input(&["simulate", "circle-2d", "--strategy", "slowest", "--out", out], &["--strategy", "slowest"]);
    bad_input(&["simulate", "no/such/scenario.toml", "--out", out], &["no/such/scenario.toml", "cannot read"]);
    let negative = dir.join("negative.toml");
    std::fs::write(
        &negative,
        "name = \"neg\"\n[agents]\nradius = -1.0\n[layout]\nkind = \"circle\"\ncount = 4\nradius = 10.0\n",
    )
    .unwrap_or_default();
    bad_input(
        &["simulate", negative.to_str().unwrap_or(""), "--out", out],
        &["negative.toml", "agents.radius", "non-negative"],
    );
    let unknown = dir.join("unknown.toml");
    std::fs::write(&unknown, "name = \"u\"\ncolour = 3\n").unwrap_or_default();
    bad_input(&["compare", unknown.to_str().unwrap_or("")], &["unknown.toml", "colour"]);
    let nan = dir.join("nan.toml");
    std::fs::write(
        &nan,
        "name = \"n\"\n[agents]\nradius = nan\n[layout]\nkind = \"circle\"\ncount = 4\nradius = 10.0\n",
    )
    .unwrap_or_default();
    bad_input(&["simulate", nan.to_str().unwrap_or(""), "--out", out], &["nan.toml", "agents.radius"]);
    let wrong_type = dir.join("wrong_type.toml");
    std::fs::write(&wrong_type, "name = \"w\"\n[agents]\nradius = \"big\"\n").unwrap_or_default();
    bad_input(&["simulate", wrong_type.to_str().unwrap_or(""), "--out", out], &["wrong_type.toml", "radius"]);
}

/// The metrics of one bisect run of a small `crossing` (whose default holds) with `extra`
/// flags, and stderr.
fn crossing_bisect(extra: &[&str]) -> (Value, String) {
    let mut args = vec!["compare", "crossing", "--agents", "20", "--steps", "140", "--methods", "bisect", "--json"];
    args.extend_from_slice(extra);
    let o = run(&args);
    assert!(o.status.success(), "{args:?} failed ({:?}): {}", o.status.code(), stderr(&o));
    let rows = json(&stdout(&o));
    (rows[0].clone(), stderr(&o))
}

/// What a run decided (no timings).
fn decided(m: &Value) -> Vec<Value> {
    ["collisions", "min_separation_ratio", "empty_free_set_steps", "reached"].iter().map(|k| m[*k].clone()).collect()
}

#[test]
fn continuation_and_horizon_override_the_scenario() {
    let (default, quiet) = crossing_bisect(&[]);
    assert!(!quiet.contains("lifted"), "{quiet}");
    // Passive safety lifts the scenario's 0.5 s to 2·dt + speed_max/accel_max = 1.25 s.
    let (stop, said) = crossing_bisect(&["--continuation", "stop"]);
    assert!(said.contains("horizon lifted from 0.5 s to 1.25"), "{said}");
    assert_ne!(decided(&stop), decided(&default), "stop decides otherwise than hold");
    // The lifted horizon, given by hand, is the same run, without the notice.
    let (by_hand, quiet) = crossing_bisect(&["--continuation", "stop", "--horizon", "1.2500000000000007"]);
    assert!(!quiet.contains("lifted"), "{quiet}");
    assert_eq!(decided(&by_hand), decided(&stop));
    let (longer, _) = crossing_bisect(&["--horizon", "1.25"]);
    assert_ne!(decided(&longer), decided(&default), "--horizon is applied");
    let (brake, quiet) = crossing_bisect(&["--continuation", "brake"]);
    assert!(!quiet.contains("lifted"), "{quiet}");
    assert_ne!(decided(&brake), decided(&default), "brake decides otherwise than hold");
}

#[test]
fn continuation_and_horizon_reject_bad_values() {
    let base = ["compare", "pedestrians", "--agents", "4", "--steps", "2", "--methods", "bisect"];
    let with = |extra: &[&'static str]| base.iter().chain(extra).copied().collect::<Vec<&str>>();
    bad_input(&with(&["--continuation", "coast"]), &["--continuation", "coast", "hold, brake, stop"]);
    bad_input(&with(&["--horizon", "abc"]), &["--horizon", "abc"]);
    bad_input(&with(&["--horizon", "nan"]), &["--horizon", "finite"]);
    bad_input(&with(&["--horizon", "0.05"]), &["--horizon"]);
    bad_input(&with(&["--continuation", "stop", "--horizon", "0.6"]), &["--horizon", "longest stop", "1.125"]);
    // `pedestrians` is passive-safe by default: its stop needs the horizon and the fallback too.
    bad_input(&with(&["--horizon", "0.6"]), &["--horizon", "longest stop", "1.125"]);
    bad_input(&with(&["--fallback", "hover"]), &["--fallback", "hover", "max_clearance, brake"]);
    bad_input(&with(&["--fallback", "max_clearance"]), &["--fallback", "brake", "stop"]);
    ok(&with(&["--continuation", "hold", "--horizon", "0.5", "--fallback", "max-clearance"]));
    let dir = scratch("continuation_needs_rest");
    let moving = dir.join("moving.toml");
    let text = "name = \"m\"\n[agents]\nspeed_min = 0.5\n[layout]\nkind = \"circle\"\ncount = 4\nradius = 10.0\n";
    std::fs::write(&moving, text).unwrap_or_default();
    bad_input(
        &["compare", moving.to_str().unwrap_or(""), "--continuation", "stop", "--steps", "2"],
        &["--continuation", "speed_min 0.5"],
    );
}

// ---------------------------------------------------------------- hardening (issue 10)

/// A change to the example problem.
type Change = fn(&mut Value);

/// Runs the binary, killing it after `secs` seconds: a hang fails the test instead of
/// stalling the run. `None` when it had to be killed.
fn run_within(args: &[&str], secs: u64) -> Option<Output> {
    use std::process::Stdio;
    let mut child = Command::new(BIN)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot run {BIN}: {e}"));
    let start = std::time::Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(_)) => return child.wait_with_output().ok(),
            Ok(None) if start.elapsed().as_secs() < secs => std::thread::sleep(std::time::Duration::from_millis(20)),
            _ => {
                let _ = child.kill();
                let _ = child.wait();
                return None;
            }
        }
    }
}

#[test]
fn free_rejects_trailing_garbage() {
    let dir = scratch("trailing_garbage");
    let text = std::fs::read_to_string(data("example_problem.json")).unwrap_or_default();
    for (name, tail) in [("garbage.json", " garbage"), ("second.json", "\n{}"), ("comma.json", ",")] {
        let file = dir.join(name);
        std::fs::write(&file, format!("{text}{tail}")).unwrap_or_default();
        bad_input(&["free", file.to_str().unwrap_or("")], &[name, "invalid JSON", "trailing"]);
    }
    // Trailing white space is not garbage.
    let file = dir.join("spaces.json");
    std::fs::write(&file, format!("{text}\n\n  \t\n")).unwrap_or_default();
    ok(&["free", file.to_str().unwrap_or(""), "--json"]);
}

/// serde reads a struct from a sequence by field order; the problem format has named
/// fields only, so an array where an object is expected is rejected at its path.
#[test]
fn free_rejects_an_array_where_an_object_is_expected() {
    use serde_json::json as j;
    let cases: [(&str, Change, &str); 9] = [
        (
            "seq_primary",
            |p| {
                p["primary"] = j!([[0.0, 0.0, 0.0], 1.0, null, 0.0, null, null, 0.3,
                    {"speed_max": 2.0, "accel_max": 4.0, "yaw_rate_max_deg": 120.0}])
            },
            "primary",
        ),
        ("seq_limits", |p| p["primary"]["limits"] = j!([0.0, 2.0, 4.0, 2.0]), "primary.limits"),
        ("seq_config", |p| p["config"] = j!([0.125]), "config"),
        ("seq_method", |p| p["config"]["method"] = j!(["bisect", [8, 8, 8]]), "config.method"),
        (
            "seq_secondary",
            |p| p["secondaries"][0] = j!([null, "static_sphere", 0.2, [1.1, 0.1, 0.0]]),
            "secondaries[0]",
        ),
        ("seq_waypoint", |p| p["secondaries"][3]["points"][0] = j!([0.0, [1.8, 1.2, 0.0]]), "secondaries[3].points[0]"),
        ("seq_shared", |p| p["secondaries"][5]["shared"] = j!([1.0, 2.6]), "secondaries[5].shared"),
        (
            "seq_preferred",
            |p| {
                p.as_object_mut().map(|m| m.remove("goal"));
                p["preferred"] = j!([1.0, 0.0]);
            },
            "preferred",
        ),
        ("seq_top", |p| *p = j!([p.clone()]), ""),
    ];
    for (test, change, field) in cases {
        free_rejects(test, change, &[field, "invalid type: sequence", "expected"]);
    }
}

#[test]
fn free_rejects_max_boxes_beyond_the_bound() {
    for (test, value) in
        [("max_boxes_u64", u64::MAX), ("max_boxes_1e9", 1_000_000_000), ("max_boxes_2_20_1", (1 << 20) + 1)]
    {
        free_rejects(
            test,
            |p| p["config"]["method"] = serde_json::json!({"kind": "paving", "max_boxes": value}),
            &["config.method.max_boxes", "1048576", &value.to_string()],
        );
    }
}

#[test]
fn free_rejects_a_yaw_beyond_the_bound() {
    free_rejects("yaw_1e300", |p| p["primary"]["yaw_deg"] = 1e300.into(), &["primary.yaw_deg", "2^20", "1e300"]);
    free_rejects(
        "yaw_rad",
        |p| {
            p["primary"].as_object_mut().map(|m| m.remove("yaw_deg"));
            p["primary"]["yaw"] = (-2e6).into();
        },
        &["primary.yaw", "2^20", "-2000000"],
    );
    free_rejects(
        "secondary_yaw",
        |p| p["secondaries"][4]["yaw_deg"] = serde_json::json!([0.0, 1e300]),
        &["secondaries[4].yaw_deg", "2^20"],
    );
    free_rejects(
        "shared_yaw",
        |p| p["secondaries"][5]["shared"]["yaw_deg"] = 1e300.into(),
        &["secondaries[5].shared.yaw_deg", "2^20"],
    );
    free_rejects(
        "preferred_yaw",
        |p| {
            p.as_object_mut().map(|m| m.remove("goal"));
            p["preferred"] = serde_json::json!({"speed": 1.0, "yaw": 1e300});
        },
        &["preferred.yaw", "2^20"],
    );
}

/// `|goal − from|²` overflows beyond ~1e154 m: the preferred speed must stay `speed_max`.
#[test]
fn free_toward_a_far_goal_keeps_the_speed() {
    for (test, goal) in [("goal_1e200", [1e200, 0.0, 0.0]), ("goal_max", [1.7e308, -1.7e308, 1.7e308])] {
        let out = free_json(test, |p| p["goal"] = serde_json::json!(goal));
        assert_eq!(out["preferred"]["speed"], 2.0, "{test}: {}", out["preferred"]);
    }
}

/// `free --figure` on extreme values: a clear error (exit 2, naming `--figure`) or a
/// figure, never a panic (exit 101) or a hang.
#[test]
fn free_figure_never_panics_or_hangs() {
    use serde_json::json as j;
    let refused: [(&str, Change); 8] = [
        ("fig_radius", |p| p["primary"]["radius"] = 1e308.into()),
        ("fig_secondary_radius", |p| p["secondaries"][0]["radius"] = 1e308.into()),
        ("fig_tolerance", |p| p["secondaries"][3]["tolerance"] = 1e308.into()),
        ("fig_width", |p| p["secondaries"][4]["position"][0] = j!([-1e308, 1e308])),
        ("fig_position", |p| p["primary"]["position"] = j!([1.7e308, 0.0, 0.0])),
        ("fig_position_neg", |p| p["primary"]["position"] = j!([-1.7e308, -1.7e308, 0.0])),
        ("fig_center", |p| p["secondaries"][0]["center"] = j!([1.7e308, 0.0, 0.0])),
        ("fig_speed", |p| {
            p["primary"]["limits"]["speed_max"] = 1e300.into();
            p["primary"]["limits"]["accel_max"] = 1e300.into();
        }),
    ];
    let drawn: [(&str, Change); 6] = [
        ("fig_speed_limit", |p| p["primary"]["limits"]["speed_max"] = 1e300.into()),
        ("fig_far_goal", |p| p["goal"] = j!([1e300, 0.0, 0.0])),
        ("fig_far_position", |p| p["primary"]["position"] = j!([1e6, -1e6, 0.0])),
        ("fig_far_secondary", |p| p["secondaries"][0]["center"] = j!([1e8, 0.0, 0.0])),
        ("fig_tiny_radius", |p| p["primary"]["radius"] = 1e-300.into()),
        ("fig_fast_preferred", |p| {
            p.as_object_mut().map(|m| m.remove("goal"));
            p["preferred"] = j!({"speed": 1e6});
        }),
    ];
    let check = |test: &str, change: Change, refuse: bool| {
        let file = broken(test, change);
        let png = file.with_extension("png");
        let args = ["free", file.to_str().unwrap_or(""), "--figure", png.to_str().unwrap_or("")];
        let o = run_within(&args, 60).unwrap_or_else(|| panic!("{test}: still running after 60 s"));
        let err = stderr(&o);
        if refuse {
            assert_eq!(o.status.code(), Some(2), "{test}: {err}");
            assert!(err.contains("--figure") && err.contains("1e9"), "{test}: {err}");
        } else {
            assert!(o.status.success(), "{test}: {err}");
            assert!(png.exists(), "{test}: no figure");
        }
    };
    for (test, change) in refused {
        check(test, change, true);
    }
    for (test, change) in drawn {
        check(test, change, false);
    }
}

/// Huge counts on the command line: a clear error naming the option and the bound, never
/// an allocation failure or an endless run.
#[test]
fn simulate_rejects_huge_counts() {
    let dir = scratch("huge_counts");
    let out = dir.to_str().unwrap_or("");
    let max = u64::MAX.to_string();
    bad_input(&["simulate", "circle-2d", "--steps", &max, "--out", out], &["--steps", "10000000", &max]);
    bad_input(&["compare", "circle-2d", "--steps", &max], &["--steps", "10000000"]);
    bad_input(&["simulate", "circle-2d", "--steps", "0", "--out", out], &["--steps"]);
    for n in [max.as_str(), "1000000000"] {
        let o = run_within(&["simulate", "circle-2d", "--agents", n, "--out", out], 60).expect("finishes");
        assert_eq!(o.status.code(), Some(2), "--agents {n}: {}", stderr(&o));
        assert!(stderr(&o).contains("agents") && stderr(&o).contains("1000000"), "{}", stderr(&o));
    }
}

/// A run whose paths reach far beyond what a figure can show (an obstacle at 1.7e308 m)
/// gets a clear error naming the figure (exit 2), after its data files; never a hang.
#[test]
fn simulate_figures_refuse_extreme_extents() {
    let dir = scratch("far_scenario");
    let toml = dir.join("far.toml");
    std::fs::write(
        &toml,
        "name = \"far\"\nsteps = 3\n[agents]\nradius = 0.5\nspeed_max = 2.0\naccel_max = 2.0\nyaw_rate_max = 2.0\n\
         [[agent]]\nkind = \"cooperative\"\nposition = [0.0, 0.0, 0.0]\ngoal = [10.0, 0.0, 0.0]\n\
         [[obstacle]]\nkind = \"sphere\"\ncenter = [1.7e308, 0.0, 0.0]\nradius = 1.0\n",
    )
    .unwrap_or_default();
    let out = dir.join("out");
    let args = ["simulate", toml.to_str().unwrap_or(""), "--out", out.to_str().unwrap_or("")];
    let o = run_within(&args, 60).expect("simulate still running after 60 s");
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("paths_top.png") && err.contains("1e9"), "{err}");
    assert!(out.join("metrics.json").exists() && out.join("trajectories.csv").exists());
}

// ---------------------------------------------------------------- bench

/// `bench` runs each thread count and method beside the ORCA crate's own loop, one row each,
/// with the CPU per agent-step by phase and its ratio to the reference of the same threads.
#[test]
fn bench_reports_each_run_beside_the_reference() {
    let args = ["bench", "sphere", "--agents", "40", "--steps", "30", "--methods", "bisect,orca", "--threads", "1,2"];
    let rows = json(&ok(&[&args[..], &["--json"]].concat()));
    let rows = rows.as_array().expect("a list of rows");
    assert_eq!(rows.len(), 6, "per thread count: the reference, bisect, orca: {rows:#?}");
    for chunk in rows.chunks(3) {
        let reference = &chunk[0];
        assert_eq!(reference["method"], "orca-crate");
        assert_eq!(reference["vs_reference"], 1.0);
        let base = reference["cpu_us_per_agent_step"].as_f64().unwrap();
        assert!(base > 0.0, "{reference}");
        for (row, method) in chunk[1..].iter().zip(["bisect", "orca"]) {
            assert_eq!(row["method"], method);
            assert_eq!((row["agents"].as_u64(), row["steps"].as_u64()), (Some(40), Some(30)), "{row}");
            assert_eq!(row["threads"], reference["threads"]);
            let cpu = row["cpu_us_per_agent_step"].as_f64().unwrap();
            let parts: f64 = ["cpu_us_broad_phase", "cpu_us_protocol", "cpu_us_decisions", "cpu_us_simulator"]
                .iter()
                .map(|k| row[k].as_f64().unwrap())
                .sum();
            assert!(cpu > 0.0 && (cpu - parts).abs() <= 1e-6 * cpu, "{row}");
            assert!((row["vs_reference"].as_f64().unwrap() - cpu / base).abs() <= 1e-9 * cpu / base, "{row}");
            // The wall time of a step against sphere's dt (0.125 s), and the peak memory.
            let per_step = row["wall_ms_per_step"].as_f64().unwrap();
            assert!(
                per_step > 0.0 && (row["wall_per_dt"].as_f64().unwrap() - per_step / 125.0).abs() <= 1e-12,
                "{row}"
            );
            assert!(row["peak_mb"].as_f64().unwrap() > 1.0, "{row}");
        }
    }
    // Two sizes: the growth of the CPU per step is fitted for each method and thread count.
    let text = ok(&["bench", "sphere", "--agents", "20,40", "--steps", "5", "--methods", "orca"]);
    for line in ["growth: orca-crate, 1 thread(s): CPU per step ∝ N^", "growth: orca, 1 thread(s)", "(N = 20..40)"] {
        assert!(text.contains(line), "{line}: {text}");
    }
    let dir = scratch("bench");
    let out = dir.to_str().unwrap();
    let text = ok(&["bench", "sphere", "--agents", "20", "--steps", "5", "--out", out]);
    assert!(text.contains("orca-crate") && text.contains("× orca-crate"), "{text}");
    let md = std::fs::read_to_string(dir.join("bench.md")).unwrap();
    assert!(md.contains("| agents | threads | method |"), "{md}");
    assert_eq!(json(&std::fs::read_to_string(dir.join("bench.json")).unwrap()).as_array().map(Vec::len), Some(3));
}

#[test]
fn bench_refuses_bad_settings_by_name() {
    bad_input(&["bench", "sphere", "--steps", "2", "--threads", "0"], &["--threads", "1..=1024"]);
    bad_input(&["bench", "sphere", "--steps", "2", "--methods", "nope"], &["--methods"]);
    bad_input(&["bench", "sphere", "--steps", "2", "--agents", "0"], &["--agents"]);
    // The reference runs cooperative agents only; without it, any scenario runs.
    bad_input(&["bench", "intruders", "--steps", "2"], &["agents[", "cooperative agents only"]);
    let text = ok(&["bench", "intruders", "--steps", "2", "--no-reference", "--methods", "orca"]);
    assert!(text.contains("orca") && !text.contains("orca-crate  "), "{text}");
}
