//! A scenario file from arbitrary text, then a few simulation steps: an error naming the
//! field, or a run; never a panic, a hang or an allocation beyond the input's worth.
#![no_main]

use intervade_sim::Scenario;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(mut scenario) = Scenario::parse("fuzz.toml", text) else { return };
    // Big swarms are the benchmarks' business: a few steps of a small one exercise every path.
    if scenario.agents.len() > 64 {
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
