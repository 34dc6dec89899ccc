//! Runs a scenario with a method and prints the metrics as JSON, plus the slowest step.
//!
//! `cargo run --release -p intervade-sim --example run -- sphere bisect [max_steps]`
use intervade_sim::{MethodKind, Scenario};

fn main() -> Result<(), Box<dyn core::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let name = args.get(1).map_or("table1", String::as_str);
    let mut scenario = Scenario::load(name)?;
    if let Some(m) = args.get(2) {
        scenario.config.method = m.parse::<MethodKind>()?;
    }
    let steps = args.get(3).map_or(Ok(scenario.max_steps), |s| s.parse())?;
    let mut sim = scenario.simulation()?;
    // Progress on stderr every 100 steps (long runs: sphere, swarm-10k).
    while sim.steps_done() < steps && !sim.all_reached() {
        let r = sim.step()?;
        if r.step % 100 == 99 {
            let m = sim.metrics();
            eprintln!(
                "step {} reached {} collisions {} fallbacks {} wall {:.1} s",
                r.step + 1,
                m.reached,
                m.collisions,
                m.empty_free_set_steps,
                m.wall_time_s
            );
        }
    }
    let metrics = sim.metrics();
    println!("{}", serde_json::to_string_pretty(&metrics)?);
    let walls = &sim.series().wall_time_s;
    let worst = walls.iter().copied().fold(0.0, f64::max);
    let mean = walls.iter().sum::<f64>() / walls.len().max(1) as f64;
    eprintln!("step wall time: mean {mean:.4} s, max {worst:.4} s, dt {} s", sim.config().dt);
    Ok(())
}
