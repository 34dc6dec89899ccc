//! What a decision step costs, by phase (`Outcome::cpu`): non-negative CPU seconds of the
//! process, and some spent deciding over a few steps of two agents swapping.

use intervade::Vec3;
use intervade_swarm::{holonomic, Measured, Swarm, SwarmConfig, Target};

#[test]
fn each_phase_reports_its_cpu_time() {
    let mut swarm = Swarm::new(SwarmConfig::default()).unwrap();
    let limits = holonomic(2.0, 0.125);
    let at = |x: f64| Measured::exact(0.0, &intervade::AgentState::new(Vec3::new(x, 0.0, 0.0), 0.0, 0.0, 0.0).unwrap());
    swarm.add_agent(0.5, limits, at(-5.0), Target::Goal(Vec3::new(5.0, 0.0, 0.0))).unwrap();
    swarm.add_agent(0.5, limits, at(5.0), Target::Goal(Vec3::new(-5.0, 0.0, 0.0))).unwrap();
    let mut decided = 0.0;
    for k in 0..20 {
        let c = swarm.decide(0.125 * f64::from(k)).unwrap().cpu;
        for x in [c.broad_phase_s, c.protocol_s, c.decisions_s] {
            assert!((0.0..1.0).contains(&x), "{c:?}");
        }
        decided += c.decisions_s;
    }
    assert!(decided > 0.0, "20 steps of two agents deciding took no CPU time");
}
