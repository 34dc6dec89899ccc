//! The standard `obstacles` scenario (bisect, seed 1, 800 steps): no contact, and few steps
//! in the fallback. With bisect's pieces and the fallback that kept the most room from the
//! neighbours' worst cases, a robot squeezed between a box and two robots ran into the box
//! and then braked against it for the rest of the run (1 contact, 707 fallback steps, against
//! 0 and 55 with one box per secondary); the fallback now keeps off obstacles first and, in
//! contact, turns as the strategy wants (`intervade/src/decide/fallback.rs`). Python twin:
//! `test_obstacles_scenario_without_contact_and_few_fallbacks` in `test_sim.py`.

use intervade_sim::Scenario;

#[test]
fn obstacles_scenario_without_contact_and_few_fallbacks() {
    let s = Scenario::load("obstacles").unwrap();
    let mut sim = s.simulation().unwrap();
    let m = sim.run(800).unwrap();
    assert_eq!(m.collisions, 0, "{m:#?}");
    assert_eq!(m.guarantee_violations, 0, "{m:#?}");
    assert!(m.empty_free_set_steps <= 60, "{m:#?}");
}
