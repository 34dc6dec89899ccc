//! `intervade-node`: one robot of a fleet as a process over Zenoh. It connects, waits for the
//! fleet's start, then hears, decides on its own clock once per step, sends, moves its body,
//! until the fleet says stop (or its time limit); then writes its log as JSON.

use clap::Parser;
use intervade_node::wall_clock::{sleep_until, unix_seconds};
use intervade_node::{open_session, Faulty, FleetRun, NodeError, RobotNode, Swap, ZenohLink};
use zenoh::Wait;

#[derive(Parser)]
#[command(about = "One intervade robot as a process over Zenoh")]
struct Args {
    /// The fleet's name (its Zenoh keys: intervade/<fleet>/...).
    #[arg(long)]
    fleet: String,
    /// This robot's id (0-based).
    #[arg(long)]
    id: usize,
    /// Zenoh endpoints to connect to (a router's or a peer's), e.g. tcp/127.0.0.1:7447.
    #[arg(long, required = true)]
    connect: Vec<String>,
    /// Zenoh mode: peer or client.
    #[arg(long, default_value = "peer")]
    mode: String,
    /// The swap (JSON of intervade_node::Swap).
    #[arg(long)]
    swap: String,
    /// The run's faults, clock offsets and seed (JSON of intervade_node::FleetRun).
    #[arg(long)]
    run: String,
    /// The fleet's start: true time 0 (Unix seconds).
    #[arg(long)]
    epoch: f64,
    /// Where to write robot-<id>.json.
    #[arg(long)]
    out: std::path::PathBuf,
}

fn main() {
    if let Err(e) = run(Args::parse()) {
        eprintln!("intervade-node: {e}");
        std::process::exit(1);
    }
}

fn parse<T: serde::de::DeserializeOwned>(field: &str, text: &str) -> Result<T, NodeError> {
    serde_json::from_str(text).map_err(|e| NodeError::new(field, e))
}

fn run(args: Args) -> Result<(), NodeError> {
    let swap: Swap = parse("--swap", &args.swap)?;
    let fleet_run: FleetRun = parse("--run", &args.run)?;
    let (settings, phase) = fleet_run.node(&swap, args.id);
    // A peer listens on a port of its own on the loopback, where the others it learns of by
    // gossip connect to it directly.
    let listen = if args.mode == "peer" { vec!["tcp/127.0.0.1:0".to_string()] } else { Vec::new() };
    let session = open_session(&args.mode, &args.connect, &listen)?;
    let stop = session
        .declare_subscriber(format!("intervade/{}/stop", args.fleet))
        .wait()
        .map_err(|e| NodeError::new("zenoh.subscriber", e))?;
    let link = ZenohLink::new(session.clone(), &args.fleet, args.id as u64)?;
    let link = Faulty::new(link, fleet_run.faults, fleet_run.seed.wrapping_add(1000 + args.id as u64))?;
    let mut node = RobotNode::new(swap.robot(args.id)?, swap.robots, swap.start(args.id), 0.0, link, settings)?;
    let epoch = args.epoch;
    sleep_until(epoch, 0.0, f64::INFINITY);
    node.announce(0.0)?;
    // Its clock's ticks: phase + k·dt; true time = clock − own offset.
    let mut tick = swap.dt + phase;
    let mut late = 0u64;
    loop {
        let t = unix_seconds() - epoch;
        if stop.try_recv().ok().flatten().is_some() || t > fleet_run.time_limit {
            break;
        }
        node.hear(t)?;
        if node.clock(t) >= tick {
            node.decide(t)?;
            tick += swap.dt;
            while tick <= node.clock(t) {
                tick += swap.dt;
                late += 1;
            }
        }
        let next = (tick - settings.own_offset).min(node.next_delivery().unwrap_or(f64::INFINITY));
        sleep_until(epoch, next, 0.002);
    }
    let mut log = node.log();
    log.late_ticks = late;
    let path = args.out.join(format!("robot-{}.json", args.id));
    let text = serde_json::to_string(&log).map_err(|e| NodeError::new("log", e))?;
    std::fs::write(&path, text).map_err(|e| NodeError::new(path.display().to_string(), e))?;
    session.close().wait().map_err(|e| NodeError::new("zenoh.close", e))
}
