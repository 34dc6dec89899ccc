//! `intervade-fleet`: a swap of robot processes over Zenoh on this machine. It starts a Zenoh
//! router, one `intervade-node` process per robot (peers that connect to the router and find
//! each other), watches their messages until everyone is home or the time limit, says stop,
//! collects every node's log and accounts for the run in continuous time. `--virtual` runs the
//! same nodes in one process in virtual time; `--synchronous` the same swap in the simulator.

use clap::Parser;
use intervade_node::wall_clock::unix_seconds;
use intervade_node::{
    account, decode, open_session, run_synchronous, run_virtual, Faults, FleetRun, NodeError, NodeLog, Swap,
};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::Duration;
use zenoh::Wait;

#[derive(Parser)]
#[command(about = "A swap of intervade robot processes over Zenoh, with injected faults")]
struct Args {
    /// Robots.
    #[arg(long, default_value_t = 30)]
    robots: usize,
    /// Latency added to every message (s).
    #[arg(long, default_value_t = 0.0)]
    latency: f64,
    /// Further uniform delay up to this (s); default a quarter of the latency.
    #[arg(long)]
    jitter: Option<f64>,
    /// Probability that a message is lost.
    #[arg(long, default_value_t = 0.0)]
    loss: f64,
    /// Bound on any two clocks' difference (s); each node's offset is drawn within ±half.
    #[arg(long, default_value_t = 0.0)]
    clock_offset: f64,
    /// A robot that lies about its command (the negative control).
    #[arg(long)]
    liar: Option<usize>,
    /// Stop after this long (s).
    #[arg(long, default_value_t = 120.0)]
    time_limit: f64,
    /// Seed of phases, offsets, noise and faults.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Zenoh mode of the nodes: peer (they connect to each other too) or client (through the router).
    #[arg(long, default_value = "peer")]
    mode: String,
    /// Where the logs and outcome.json go.
    #[arg(long, default_value = "target/fleet")]
    out: PathBuf,
    /// Run every node in this process in virtual time (the in-memory transport, the same
    /// faults) instead of one process per robot over Zenoh.
    #[arg(long, conflicts_with = "synchronous")]
    r#virtual: bool,
    /// Run the same swap in the synchronous simulator instead (every message at once).
    #[arg(long)]
    synchronous: bool,
}

fn main() {
    match run(Args::parse()) {
        Ok(()) => {}
        Err(e) => {
            eprintln!("intervade-fleet: {e}");
            std::process::exit(1);
        }
    }
}

fn run(args: Args) -> Result<(), NodeError> {
    let swap = Swap { robots: args.robots, ..Swap::default() };
    let faults = Faults { latency: args.latency, jitter: args.jitter.unwrap_or(args.latency / 4.0), loss: args.loss };
    let fleet_run = FleetRun {
        faults,
        clock_offset: args.clock_offset,
        liar: args.liar,
        time_limit: args.time_limit,
        seed: args.seed,
        ..FleetRun::default()
    };
    // Checked here first, so that a bad flag fails before any process starts.
    fleet_run.validate(&swap)?;
    if args.synchronous {
        let m = run_synchronous(&swap, fleet_run.position_noise, 4000)?;
        return print_report(&args, serde_json::json!({ "swap": swap, "transport": "synchronous", "metrics": m }));
    }
    if args.r#virtual {
        let (outcome, _) = run_virtual(&swap, &fleet_run)?;
        let report = serde_json::json!({ "swap": swap, "run": fleet_run, "transport": "virtual", "outcome": outcome });
        return print_report(&args, report);
    }
    std::fs::create_dir_all(&args.out).map_err(|e| NodeError::new("--out", e))?;
    let port = free_port()?;
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let router = open_session("router", &[], std::slice::from_ref(&endpoint))?;
    let fleet = format!("swap{}", std::process::id());
    let watch = router
        .declare_subscriber(intervade_node::robots_key(&fleet, "*"))
        .wait()
        .map_err(|e| NodeError::new("zenoh.subscriber", e))?;
    let epoch = unix_seconds() + 2.0 + 0.05 * swap.robots as f64;
    let mut children = Vec::with_capacity(swap.robots);
    for id in 0..swap.robots {
        children.push(spawn_node(&args, &fleet, id, &endpoint, &to_json(&swap), &to_json(&fleet_run), epoch)?);
    }
    let goals: Vec<_> = (0..swap.robots).map(|i| swap.start(i) * -1.0).collect();
    let mut home = vec![false; swap.robots];
    let stop_at = loop {
        let t = unix_seconds() - epoch;
        for s in watch.drain() {
            if let Ok(m) = decode(&s.payload().to_bytes()) {
                let i = m.id as usize;
                if i < home.len() && m.command.is_some() {
                    // Home by its own measure: its true position, within the noise of the
                    // centre, is within the tolerance of its goal (what the node checks).
                    let off = (m.state.state.position.mid() - goals[i]).norm();
                    home[i] = off <= swap.radius - fleet_run.position_noise;
                }
            }
        }
        if home.iter().all(|&h| h)
            || t > args.time_limit
            || children.iter_mut().any(|c| matches!(c.try_wait(), Ok(Some(_))))
        {
            break t;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    for _ in 0..3 {
        router.put(format!("intervade/{fleet}/stop"), "stop").wait().map_err(|e| NodeError::new("zenoh.put", e))?;
        std::thread::sleep(Duration::from_millis(50));
    }
    let failed = wait_all(&mut children);
    if failed > 0 {
        return Err(NodeError::new(
            "fleet",
            format!("{failed} node process(es) failed: see {}/robot-*.log", args.out.display()),
        ));
    }
    let logs = read_logs(&args.out, swap.robots)?;
    let outcome = account(&logs, 0.0, stop_at, swap.horizon);
    let report = serde_json::json!({ "swap": swap, "run": fleet_run, "transport": "zenoh", "mode": args.mode, "outcome": outcome });
    print_report(&args, report)?;
    router.close().wait().map_err(|e| NodeError::new("zenoh.close", e))
}

/// Prints `report` and writes it to the output folder as outcome.json.
fn print_report(args: &Args, report: serde_json::Value) -> Result<(), NodeError> {
    let text = serde_json::to_string_pretty(&report).map_err(|e| NodeError::new("outcome", e))?;
    std::fs::create_dir_all(&args.out).map_err(|e| NodeError::new("--out", e))?;
    std::fs::write(args.out.join("outcome.json"), &text).map_err(|e| NodeError::new("--out", e))?;
    println!("{text}");
    Ok(())
}

/// JSON of the settings passed to the nodes.
fn to_json<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_string(v).unwrap_or_else(|e| unreachable!("settings always serialise: {e}"))
}

fn free_port() -> Result<u16, NodeError> {
    let l = std::net::TcpListener::bind("127.0.0.1:0").map_err(|e| NodeError::new("port", e))?;
    l.local_addr().map(|a| a.port()).map_err(|e| NodeError::new("port", e))
}

fn spawn_node(
    args: &Args,
    fleet: &str,
    id: usize,
    endpoint: &str,
    swap: &str,
    run: &str,
    epoch: f64,
) -> Result<Child, NodeError> {
    let exe =
        std::env::current_exe().map_err(|e| NodeError::new("intervade-node", e))?.with_file_name("intervade-node");
    let log =
        std::fs::File::create(args.out.join(format!("robot-{id}.log"))).map_err(|e| NodeError::new("--out", e))?;
    let err = log.try_clone().map_err(|e| NodeError::new("--out", e))?;
    Command::new(&exe)
        .args(["--fleet", fleet, "--id", &id.to_string(), "--connect", endpoint, "--mode", &args.mode])
        .args(["--swap", swap, "--run", run, "--epoch", &epoch.to_string()])
        .arg("--out")
        .arg(&args.out)
        .stdout(Stdio::from(log))
        .stderr(Stdio::from(err))
        .spawn()
        .map_err(|e| NodeError::new(exe.display().to_string(), e))
}

/// Waits up to 20 s for every node, then kills the rest; how many failed.
fn wait_all(children: &mut [Child]) -> usize {
    let deadline = unix_seconds() + 20.0;
    let mut failed = 0;
    for c in children.iter_mut() {
        loop {
            match c.try_wait() {
                Ok(Some(status)) => {
                    failed += usize::from(!status.success());
                    break;
                }
                Ok(None) if unix_seconds() < deadline => std::thread::sleep(Duration::from_millis(20)),
                _ => {
                    let _ = c.kill();
                    let _ = c.wait();
                    failed += 1;
                    break;
                }
            }
        }
    }
    failed
}

fn read_logs(dir: &std::path::Path, robots: usize) -> Result<Vec<NodeLog>, NodeError> {
    (0..robots)
        .map(|id| {
            let path = dir.join(format!("robot-{id}.json"));
            let text = std::fs::read_to_string(&path).map_err(|e| NodeError::new(path.display().to_string(), e))?;
            serde_json::from_str(&text).map_err(|e| NodeError::new(path.display().to_string(), e))
        })
        .collect()
}
