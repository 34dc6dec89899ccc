//! The replay file (docs/replay.md), read back with serde_json and flate2 alone: its header,
//! one line per step, positions as the simulator's trajectories within the rounding, a
//! contact event for every collision the metrics count, and the proved and fallback flags
//! of the decisions. Twin: python/tests/test_replay.py.

mod common;

use flate2::read::GzDecoder;
use intervade::Vec3;
use intervade_sim::{holonomic, AgentSpec, MethodKind, Scenario, SimConfig, Simulation, REPLAY_FORMAT, REPLAY_VERSION};
use serde_json::Value;
use std::io::{BufRead, BufReader};
use std::path::PathBuf;

/// A fresh path for a test's replay file.
fn replay_path(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("intervade-replay-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(format!("{test}.jsonl.gz"))
}

/// The header and the step lines of a replay file.
fn read(path: &PathBuf) -> (Value, Vec<Value>) {
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = BufReader::new(GzDecoder::new(file)).lines().map(|l| serde_json::from_str(&l.unwrap()).unwrap());
    let header = lines.next().expect("a header line");
    (header, lines.collect())
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn integers(v: &Value) -> Vec<i64> {
    v.as_array().unwrap().iter().map(|x| x.as_i64().unwrap()).collect()
}

/// Two robots driven head-on by `straight` (so they collide), a mover at constant velocity,
/// a sphere and a box.
fn head_on() -> Simulation {
    let config = SimConfig { method: MethodKind::Straight, ..SimConfig::default() };
    let mut sim = Simulation::new(config).unwrap();
    let limits = holonomic(2.0, 0.125);
    let (left, right) = (Vec3::new(-5.0, 0.0, 0.0), Vec3::new(5.0, 0.0, 0.0));
    sim.add_agent(AgentSpec::cooperative(left, right, 0.5, limits)).unwrap();
    sim.add_agent(AgentSpec::cooperative(right, left, 0.5, limits)).unwrap();
    sim.add_agent(AgentSpec::sphere(Vec3::new(0.0, -4.0, 0.0), 1.0)).unwrap();
    sim.add_agent(AgentSpec::constant_velocity(Vec3::new(-6.0, 6.0, 0.0), Vec3::new(1.0, 0.0, 0.5), 0.25)).unwrap();
    sim.add_agent(AgentSpec::aabb(Vec3::new(3.0, 3.0, -1.0), Vec3::new(4.0, 4.0, 1.0))).unwrap();
    sim.set_scenario_name("head-on");
    sim
}

#[test]
fn a_head_on_collision_is_in_the_replay_as_the_simulator_saw_it() {
    let path = replay_path("head_on");
    let mut sim = head_on();
    sim.record_replay(&path).unwrap();
    let metrics = sim.run(60).unwrap();
    assert_eq!(sim.finish_replay().unwrap(), Some(path.clone()));
    assert!(metrics.collisions >= 1, "straight drives them into each other: {metrics:#?}");

    let (header, steps) = read(&path);
    assert_eq!(
        (header["format"].as_str(), header["version"].as_u64()),
        (Some(REPLAY_FORMAT), Some(REPLAY_VERSION.into()))
    );
    assert_eq!((header["scenario"].as_str(), header["method"].as_str()), (Some("head-on"), Some("straight")));
    assert_eq!((header["dt"].as_f64(), header["interval_method"].as_bool()), (Some(0.125), Some(false)));
    let movers = header["agents"].as_array().unwrap();
    let ids: Vec<i64> = movers.iter().map(|a| a["id"].as_i64().unwrap()).collect();
    let kinds: Vec<&str> = movers.iter().map(|a| a["kind"].as_str().unwrap()).collect();
    assert_eq!((ids, kinds), (vec![0, 1, 3], vec!["cooperative", "cooperative", "constant_velocity"]));
    assert_eq!((numbers(&movers[0]["goal"]), &movers[2]["goal"]), (vec![5.0, 0.0, 0.0], &Value::Null));
    assert_eq!(movers[2]["radius"].as_f64(), Some(0.25));
    let obstacles = header["obstacles"].as_array().unwrap();
    assert_eq!(obstacles[0]["shape"], "sphere");
    assert_eq!((obstacles[0]["id"].as_i64(), numbers(&obstacles[0]["center"])), (Some(2), vec![0.0, -4.0, 0.0]));
    assert_eq!((obstacles[1]["shape"].as_str(), obstacles[1]["id"].as_i64()), (Some("aabb"), Some(4)));
    assert_eq!(numbers(&obstacles[1]["max"]), vec![4.0, 4.0, 1.0]);

    assert_eq!(steps.len(), metrics.steps, "one line per step");
    let trajectories = sim.trajectories();
    let mut new_contacts = 0;
    let mut at_fault = 0;
    for (k, line) in steps.iter().enumerate() {
        assert_eq!(line["step"].as_u64(), Some(k as u64 + 1));
        assert!((line["t"].as_f64().unwrap() - (k + 1) as f64 * 0.125).abs() < 1e-12);
        let position = numbers(&line["position"]);
        assert_eq!(position.len(), 9);
        for (column, &id) in [0, 1, 3].iter().enumerate() {
            let truth = trajectories[id][k + 1];
            for (axis, x) in [truth.x, truth.y, truth.z].into_iter().enumerate() {
                let written = position[3 * column + axis];
                assert!((written - x).abs() <= 0.0005 + 1e-12, "step {}: agent {id}: {written} for {x}", k + 1);
            }
        }
        // Not an interval method: nothing proved; the robots decide and never fall back,
        // the scripted mover does not decide.
        assert_eq!(integers(&line["proved"]), vec![-1, -1, -1]);
        assert_eq!(integers(&line["fallback"]), vec![0, 0, -1]);
        let closest = integers(&line["closest"]);
        let ratio = numbers(&line["closest_ratio"]);
        for event in line["events"].as_array().unwrap() {
            assert_eq!(event["kind"], "contact", "no violation without a proof: {event}");
            let pair = integers(&event["agents"]);
            assert_eq!(pair, vec![0, 1]);
            assert_eq!((closest[0], closest[1]), (1, 0), "each is the other's closest in contact");
            assert!(ratio[0] < 1.0 && ratio[1] < 1.0, "in contact, the ratio is below 1: {ratio:?}");
            if event["new"] == true {
                new_contacts += 1;
                at_fault += event["at_fault"].as_array().unwrap().len();
            }
        }
    }
    assert_eq!((new_contacts, at_fault), (metrics.collisions, metrics.at_fault_contacts));
    let _ = std::fs::remove_file(&path);
}

#[test]
fn proved_and_fallback_flags_are_the_decisions() {
    // A crowd that jams, so that some decisions fall back (tests/faults.rs's circle).
    let text =
        format!("name = \"jam\"\nsteps = 80\n[config]\nhorizon = 1.5\nseed = 11\n{}", common::planar_circle(20, 6.0));
    let mut sim = Scenario::parse("jam.toml", &text).unwrap().simulation().unwrap();
    let path = replay_path("flags");
    sim.record_replay(&path).unwrap();
    let mut expected = Vec::new();
    for _ in 0..80 {
        let report = sim.step().unwrap();
        let proved: Vec<i64> = sim.agents().iter().map(|a| i64::from(a.last_proved_free)).collect();
        expected.push((proved, report.fallbacks));
    }
    let metrics = sim.metrics();
    sim.finish_replay().unwrap();
    let (header, steps) = read(&path);
    assert_eq!(header["interval_method"].as_bool(), Some(true));
    assert_eq!(steps.len(), 80);
    let mut fallback_events = 0;
    for (line, (proved, fallbacks)) in steps.iter().zip(&expected) {
        assert_eq!(&integers(&line["proved"]), proved);
        let fallback = integers(&line["fallback"]);
        assert_eq!(fallback.iter().filter(|&&f| f == 1).count(), *fallbacks);
        assert!(proved.iter().zip(&fallback).all(|(&p, &f)| p + f <= 1), "a fallback is never proved free");
        for event in line["events"].as_array().unwrap() {
            if event["kind"] == "fallback" {
                let agents = integers(&event["agents"]);
                assert!(agents.iter().all(|&i| fallback[i as usize] == 1));
                fallback_events += agents.len();
            }
        }
    }
    assert!(metrics.empty_free_set_steps > 0, "the crowd jams: {metrics:#?}");
    assert_eq!(fallback_events, metrics.empty_free_set_steps);
    let _ = std::fs::remove_file(&path);
}

#[test]
fn a_replay_is_asked_for_once_before_the_first_step_and_costs_nothing_unasked() {
    let mut sim = head_on();
    assert_eq!(sim.finish_replay().unwrap(), None, "nothing recorded unless asked");
    let missing = std::env::temp_dir().join("intervade-no-such-dir").join("replay.jsonl.gz");
    let e = sim.record_replay(&missing).unwrap_err();
    assert_eq!(e.field, "replay");
    assert!(e.reason.contains("intervade-no-such-dir"), "{e}");
    let path = replay_path("once");
    sim.record_replay(&path).unwrap();
    let e = sim.record_replay(&path).unwrap_err();
    assert!(e.reason.contains("already recorded"), "{e}");
    sim.step().unwrap();
    let mut late = head_on();
    late.step().unwrap();
    let e = late.record_replay(replay_path("late")).unwrap_err();
    assert_eq!((e.field.as_str(), e.reason.as_str()), ("replay", "must be asked for before the first step"));
    // Finished before any step: the header alone.
    let path_empty = replay_path("empty");
    let mut empty = head_on();
    empty.record_replay(&path_empty).unwrap();
    empty.finish_replay().unwrap();
    let (header, steps) = read(&path_empty);
    assert_eq!((header["agents"].as_array().map(Vec::len), steps.len()), (Some(3), 0));
    drop(sim);
    for p in [path, path_empty] {
        let _ = std::fs::remove_file(p);
    }
}
