//! The wire format (`codec.rs`): a message goes through unchanged, and a payload that is not
//! one is refused with the field named (twin: `python/tests/test_node.py`).

use intervade::AgentState;
use intervade_node::{decode, encode, Swap};
use intervade_swarm::Measured;

fn announce(id: usize, stamp: f64) -> intervade_swarm::Message {
    let state = AgentState { position: intervade::Vec3::new(id as f64, 0.0, 0.0), speed: 0.0, yaw: 0.0, pitch: 0.0 };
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
