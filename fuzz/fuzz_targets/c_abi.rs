//! The C ABI (`crates/intervade-c`) on raw bytes (issue 10: "the C ABI, raw bytes into every
//! struct"), as a careless or hostile C caller could call it. Every struct an entry point
//! reads gets raw fuzzer bytes, copied into a 16-byte aligned buffer of its `size_of` and
//! handed over as a pointer, never built as a Rust value (a Rust `bool` or enum from bad bytes
//! would be UB, as in `crates/intervade-c/tests/raw_bytes.rs`, which does the same with fixed
//! patterns). The one exception: a pointer member (`intervade_waypoints.points`) is set to a
//! real array, to NULL or to a misaligned address (the header's contract: valid or NULL; a
//! misaligned one must be refused). Pointer parameters are made NULL or misaligned by the
//! input too (a byte from 0xE0 per call), and the error pointer is NULL or misaligned for a
//! whole input (its third byte from 0xF0).
//!
//! Every call must return (no crash, no hang, no sanitizer report), and its status must be
//! a defined code other than `INTERVADE_STATUS_PANIC` (a panic the ABI caught: a bug, so a
//! fuzz failure here); the error struct holds the same status, and two NUL-terminated strings,
//! empty on success, a field and a reason on failure. Successful calls are checked as well: a
//! decision's command is finite and lies in its admissible box, the results and free boxes it
//! leaves in the workspace are readable exactly up to their counts and lie in that box, the
//! swarm's decisions are one per agent by increasing id, their secondaries are ids it was
//! given, messages carry the robot's id.
//!
//! The input: byte 0 picks the part (`% 3`), byte 1 the fill of every output and error buffer,
//! byte 2 the error pointer; then the structs of that part in the order it reads them, with a
//! byte before each array for its length and one per call for its pointer parameters.
//! - 0, the allocation-free part (`c_abi/plain.rs`): `intervade_workspace_init` (one wrong
//!   set-up first, when asked), `intervade_decide` or `intervade_decide_with_cost` (a cost
//!   from the command, a raw constant such as NaN, or a call back on the same workspace, which
//!   must be `INTERVADE_STATUS_BUSY`) on an agent, a preferred command, a config and up to 255
//!   secondaries (more than the workspace's 8 must fail: `INTERVADE_STATUS_CAPACITY`);
//!   `intervade_workspace_result`, `intervade_workspace_free_box`,
//!   `intervade_test_box_secondary`, `intervade_test_sector_sector`, `intervade_admissible`,
//!   `intervade_command_velocity`, `intervade_command_toward`, `intervade_workspace_size`,
//!   `intervade_status_name`, `intervade_inclusion_name`, `intervade_version`,
//!   `intervade_config_default`.
//! - 1, the swarm façade (`c_abi/swarm.rs`): `intervade_holonomic_limits`,
//!   `intervade_swarm_config_default`, `intervade_swarm_new` on raw settings (a handle or an
//!   error), up to 8 agents and 5 movers or obstacles of every kind, up to 3 steps of updates
//!   (state, goal, preferred velocity, mover motions, removal) and `intervade_swarm_decide`,
//!   every decision and its secondaries read back, `intervade_swarm_free`.
//! - 2, the robot (`c_abi/swarm.rs`): `intervade_robot_new` on raw settings,
//!   `intervade_robot_set_target`, `intervade_robot_announce`, then up to 3 steps of
//!   `intervade_robot_waiting_for` and `intervade_robot_decide` on up to 8 raw messages (its
//!   own among them, if the input says so), 5 movers and 5 obstacles, the decision's
//!   secondaries read back, `intervade_robot_free`.
//!
//! Work is bounded so that an input stays well under the 1 s timeout of `scripts/fuzz.sh`
//! under AddressSanitizer: the counts above, and the settings' work counts that are within
//! their bounds (paving boxes; for the swarm also bisections, grid and time slices) reduced
//! modulo small values before a decision (a count beyond its bound is kept, for the error);
//! the raw settings, unreduced, go to the constructor first.
//!
//! Seeds (`fuzz/seeds/c_abi/`): `zeros-*` and `ff-*` are 2048 bytes of 0x00 or 0xFF after the
//! part's byte (for the plain part, all of them); `valid-*` are built from valid structs in
//! the order the target reads them (`c_abi/seeds.rs`), written by the target itself:
//! `C_ABI_WRITE_SEEDS=fuzz/seeds/c_abi cargo +nightly fuzz run c_abi -- -runs=0`
//! (`C_ABI_WRITE_HEAVY=<dir>` writes the heaviest inputs of the bounds, to time them).
#![no_main]

#[path = "c_abi/plain.rs"]
mod plain;
#[path = "c_abi/raw.rs"]
mod raw;
#[path = "c_abi/seeds.rs"]
mod seeds;
#[path = "c_abi/swarm.rs"]
mod swarm;

use libfuzzer_sys::fuzz_target;
use raw::{Errors, Input};

fuzz_target!(init: seeds::write_if_asked(), |data: &[u8]| {
    let mut inp = Input(data);
    let part = inp.byte() % 3;
    let (fill, error_mode) = (inp.byte(), inp.byte());
    let mut errors = Errors::new(fill, error_mode);
    match part {
        0 => plain::run(&mut inp, &mut errors),
        1 => swarm::facade(&mut inp, &mut errors),
        _ => swarm::robot(&mut inp, &mut errors),
    }
});
