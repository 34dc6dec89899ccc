//! The wire format (`codec.rs`): a message goes through unchanged, with the sender's declared
//! execution error (`Message::execution`; absent, an older or an exact sender's, it reads as
//! zero), and a payload that is not one is refused with the field named (twin:
//! `python/tests/test_node.py`).

use intervade::{AgentState, ExecutionError, Vec3};
use intervade_node::{decode, encode, Swap};
use intervade_swarm::{holonomic, Measured, Robot, SwarmConfig, Target};

fn announce(id: usize, stamp: f64) -> intervade_swarm::Message {
    let state = AgentState { position: Vec3::new(id as f64, 0.0, 0.0), speed: 0.0, yaw: 0.0, pitch: 0.0 };
    Swap { robots: 4, ..Swap::default() }.robot(id).unwrap().announce(&Measured::exact(stamp, &state))
}

#[test]
fn a_message_goes_through_the_wire_unchanged() {
    let m = announce(3, 2.0);
    assert_eq!(decode(&encode(&m)).unwrap(), m);
}

#[test]
fn a_payload_that_is_not_a_message_names_what_is_wrong() {
    let m = announce(3, 2.0);
    let mut value = serde_json::to_value(m).unwrap();
    value.as_object_mut().unwrap().remove("priority");
    let e = decode(&serde_json::to_vec(&value).unwrap()).unwrap_err();
    assert!(e.to_string().starts_with("message: ") && e.to_string().contains("priority"), "{e}");
    let mut payload = encode(&m);
    payload.extend_from_slice(b" {}");
    assert!(decode(&payload).unwrap_err().to_string().starts_with("message: "));
    // A radius that parses but is not one.
    let text = String::from_utf8(encode(&m)).unwrap().replace("\"radius\":0.4", "\"radius\":-0.4");
    assert_ne!(text.as_bytes(), encode(&m));
    assert!(decode(text.as_bytes()).unwrap_err().to_string().contains("radius"));
}

fn announce_declaring(execution: ExecutionError) -> intervade_swarm::Message {
    let mut config = SwarmConfig::default();
    config.interval.execution = execution;
    let robot = Robot::new(3, 0.5, holonomic(2.0, config.dt), Target::Goal(Vec3::new(5.0, 0.0, 0.0)), config).unwrap();
    robot.announce(&Measured::exact(2.0, &AgentState::new(Vec3::ZERO, 0.0, 0.0, 0.0).unwrap()))
}

#[test]
fn the_execution_error_goes_through_the_wire_and_its_absence_reads_as_zero() {
    let bound = ExecutionError { delay: 0.05, speed: 0.2, heading: 0.1, position: 0.03, position_rate: 0.1 };
    let m = announce_declaring(bound);
    assert_eq!(decode(&encode(&m)).unwrap(), m);
    let exact = announce_declaring(ExecutionError::ZERO);
    let payload = encode(&exact);
    assert!(!String::from_utf8_lossy(&payload).contains("execution"));
    assert_eq!(decode(&payload).unwrap().execution, ExecutionError::ZERO);
    let mut bad = m;
    bad.execution.delay = -1.0;
    let e = decode(&encode(&bad)).unwrap_err().to_string();
    assert!(e.contains("message.execution.delay"), "{e}");
}
