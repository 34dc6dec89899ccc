//! Robots as processes over a real Zenoh session: `intervade-fleet` starts a router and 30
//! `intervade-node` peer processes on the loopback, injects latency, jitter, loss and clock
//! offsets, stops them and accounts for the run. The bounded slice of `scripts/fleet.sh`.

use std::process::Command;

fn fleet(args: &[&str], out: &std::path::Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_intervade-fleet"))
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .expect("intervade-fleet runs")
}

#[test]
fn thirty_robot_processes_swap_over_zenoh_with_late_lost_and_offset_messages() {
    let out = std::env::temp_dir().join(format!("intervade-zenoh-fleet-{}", std::process::id()));
    let run = fleet(&["--robots", "30", "--latency", "0.05", "--loss", "0.1", "--clock-offset", "0.02"], &out);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{stderr}");
    let report: serde_json::Value = serde_json::from_slice(&run.stdout).expect("the report is JSON");
    let o = &report["outcome"];
    println!("{o}");
    assert_eq!(o["robots"], 30);
    assert_eq!(o["collisions"], 0, "{o}");
    assert_eq!(o["violations"], 0, "{o}");
    assert_eq!(o["reached"], 30, "{o}");
    // Every node decided and sent about once a step (8 a second), and the injector lost about
    // a tenth of what it received from the wire.
    let rate = o["messages_per_robot_second"].as_f64().unwrap();
    assert!((6.0..=8.5).contains(&rate), "{o}");
    let loss = o["loss_seen"].as_f64().unwrap();
    assert!((0.07..=0.13).contains(&loss), "{o}");
    assert!(o["decisions"].as_u64().unwrap() > 30 * 100, "{o}");
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn bad_fleet_settings_are_refused_before_any_process_starts() {
    let out = std::env::temp_dir().join(format!("intervade-zenoh-bad-{}", std::process::id()));
    for (args, field) in [
        (vec!["--loss", "1.5"], "faults.loss"),
        (vec!["--latency=-0.1"], "faults.latency"),
        (vec!["--clock-offset", "0.2"], "node.clock_offset"),
        (vec!["--clock-offset", "NaN"], "node.clock_offset"),
        (vec!["--liar", "30"], "run.liar"),
        (vec!["--time-limit", "0"], "run.time_limit"),
    ] {
        let run = fleet(&[&["--robots", "30"], &args[..]].concat(), &out);
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert!(!run.status.success(), "{args:?} was accepted");
        assert!(stderr.contains(field), "{args:?}: {stderr}");
        assert!(!out.join("robot-0.log").exists(), "{args:?}: a node was started");
    }
}
