//! A scenario file from arbitrary text, then a few simulation steps: an error naming the
//! field, or a run; never a panic, a hang or an allocation beyond the input's worth.
#![no_main]

use intervade_sim::Scenario;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(mut scenario) = Scenario::parse("fuzz.toml", text) else { return };
    // Big swarms and long horizons are the benchmarks' business (a decision's work grows with
    // the horizon's steps: a random mover's reach is step-wise): a few steps of a small swarm
    // with a short horizon exercise every path within the 1 s an input may take under
    // AddressSanitizer. A 20 s horizon over 12 agents took 0.17 s without it, over 1 s with.
    let horizon_steps = (scenario.config.horizon / scenario.config.dt).ceil();
    if scenario.agents.len() > 64 || !(scenario.agents.len() as f64 * horizon_steps <= 64.0 * 8.0) {
        return;
    }
    scenario.config.record_trajectories = false;
    let Ok(mut sim) = scenario.simulation() else { return };
    for _ in 0..3 {
        if sim.step().is_err() {
            return;
        }
    }
});
