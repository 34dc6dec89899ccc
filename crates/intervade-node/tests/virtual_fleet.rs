//! The asynchronous protocol in virtual time: 30 robots swap on a sphere, each deciding on
//! its own clock at its own phase, over links with latency, jitter, loss and clock offsets.
//! A late or lost message never breaks a proof (0 guarantee violations); a lying robot does.

use intervade_node::{run_virtual, Faults, FleetRun, Swap};

fn run(latency: f64, loss: f64, clock_offset: f64, seed: u64) -> intervade_node::FleetOutcome {
    let faults = Faults { latency, jitter: latency / 4.0, loss };
    let run = FleetRun { faults, clock_offset, seed, ..FleetRun::default() };
    let (out, _) = run_virtual(&Swap::default(), &run).unwrap();
    println!("latency {latency} loss {loss} offset {clock_offset} seed {seed}: {out:?}");
    out
}

#[test]
fn late_lost_and_offset_messages_never_break_a_proof() {
    for (latency, loss, offset, seed) in [(0.0, 0.0, 0.0, 1), (0.05, 0.1, 0.02, 2), (0.2, 0.3, 0.02, 3)] {
        let out = run(latency, loss, offset, seed);
        assert_eq!(out.violations, 0, "{out:?}");
        assert_eq!(out.collisions, 0, "{out:?}");
        assert_eq!((out.at_fault_contacts, out.not_at_fault_contacts), (0, 0), "{out:?}");
        assert_eq!(out.reached, 30, "{out:?}");
    }
}

#[test]
fn a_robot_that_lies_about_its_command_is_caught_by_the_accounting() {
    // Robot 0 says it stays parked at its start but flies straight to its antipode: through
    // the crowd, where the others' proofs took it at its word.
    let run = FleetRun { liar: Some(0), time_limit: 40.0, ..FleetRun::default() };
    let (out, _) = run_virtual(&Swap::default(), &run).unwrap();
    println!("liar: {out:?}");
    assert!(out.collisions > 0, "{out:?}");
    assert!(out.violations > 0, "{out:?}");
    // Two verdicts an episode: the liar at fault; those it drove into were at rest or moved
    // under proofs it broke.
    assert_eq!((out.at_fault_contacts, out.not_at_fault_contacts), (out.collisions, out.collisions), "{out:?}");
}

#[test]
fn the_synchronous_simulator_runs_the_same_swap() {
    let m = intervade_node::run_synchronous(&Swap::default(), 0.01, 2000).unwrap();
    println!("synchronous: reached {} makespan {} collisions {}", m.reached, m.makespan_s, m.collisions);
    assert_eq!((m.collisions, m.guarantee_violations, m.reached), (0, 0, 30));
}
