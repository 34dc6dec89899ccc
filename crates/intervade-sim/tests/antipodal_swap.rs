//! Dense antipodal swaps, the hardest case of the cooperative protocol: every robot crosses
//! the centre at once. With ORCA's proposals and per-pair margins, holonomic robots (horizon
//! one step) and limited vehicles (braking continuation) all arrive, without a collision and
//! without a single empty free set: braking stays provable (`docs/swarm.md`).

use intervade_sim::{Metrics, Scenario};

fn run(text: &str, steps: usize) -> Metrics {
    let s = Scenario::parse("swap.toml", text).unwrap_or_else(|e| panic!("{e}"));
    s.simulation().unwrap().run(steps).unwrap()
}

fn check(m: &Metrics) {
    assert_eq!(m.collisions, 0, "{m:#?}");
    assert_eq!(m.empty_free_set_steps, 0, "braking must stay provable: {m:#?}");
    assert_eq!(m.reached, m.agents, "{m:#?}");
    let ratio = m.min_separation_ratio.expect("robots met");
    assert!(ratio < 1.1, "the swap must be dense: {m:#?}");
}

const LAYOUT: &str = "[layout]\nkind = \"sphere\"\ncount = 60\nradius = 12.0\n";

#[test]
fn holonomic_swap_arrives_with_one_step_proofs() {
    let text = format!(
        "name = \"swap\"\n[config]\nhorizon = 0.125\nseed = 3\ngoal_tolerance = 1.5\n\
         [agents]\nradius = 1.5\nspeed_max = 2.0\nholonomic = true\n{LAYOUT}"
    );
    check(&run(&text, 600));
}

#[test]
fn limited_swap_arrives_with_braking_proofs() {
    let text = format!(
        "name = \"swap\"\n[config]\nhorizon = 2.25\nseed = 3\ngoal_tolerance = 1.5\n\
         [config.interval]\ncontinuation = \"brake\"\n\
         [agents]\nradius = 1.5\nspeed_max = 2.0\naccel_max = 1.0\nyaw_rate_max = 1.0\n\
         pitch_rate_max = 0.5\npitch_max = 1.0471975511965976\n{LAYOUT}"
    );
    check(&run(&text, 800));
}
