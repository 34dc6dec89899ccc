//! One decision: a robot heading east, a random mover ahead, a static sphere to the side.
use intervade::{decide, Agent, AgentState, Command, Config, Limits, Secondary, Vec3, Workspace};

fn main() -> Result<(), intervade::Error> {
    let limits = Limits::new(0.0, 2.0, 4.0, 1.5, 0.0, 0.0)?;
    let agent = Agent::new(AgentState::new(Vec3::ZERO, 1.0, 0.0, 0.0)?, limits, 0.5)?;
    let other = AgentState::new(Vec3::new(1.6, 0.0, 0.0), 1.0, core::f64::consts::PI, 0.0)?;
    let secondaries =
        [Secondary::random(other, limits, 0.125, 0.5)?, Secondary::sphere(Vec3::new(0.0, 2.0, 0.0), 0.5)?];
    let config = Config::default();
    let preferred = Command::toward(agent.state.position, Vec3::new(10.0, 0.0, 0.0), 2.0, config.dt);
    let mut ws = Workspace::<8, 0>::new();
    let d = decide(&agent, &preferred, &secondaries, &config, ws.buffers())?;
    println!("{d:#?}");
    for r in &ws.results()[..secondaries.len()] {
        println!("{} {:?}", r.test, r.collision_box);
    }
    Ok(())
}
