//! Upper bounds of every count the ABI accepts (issue 10, item 5): a value beyond its bound is
//! `INTERVADE_STATUS_INVALID_ARGUMENT` naming the field, the bound and the value (e.g.
//! `config.paving_max_boxes`: "must be at most 1048576 (INTERVADE_MAX_BOXES), not
//! 1000000000"), before anything is allocated or looped over.

/// Most secondaries of a workspace (`max_secondaries` of `intervade_workspace_init` and
/// `intervade_workspace_size`), and most elements of the swarm part's arrays (`messages_len`,
/// `movers_len`, `obstacles_len`, `capacity`) and neighbour counts (`config.max_neighbours`,
/// `config.orca.max_neighbours`).
pub const INTERVADE_MAX_SECONDARIES: usize = 65_536;

/// Most paving boxes: a workspace's `max_boxes`, `intervade_config.paving_max_boxes` and the
/// swarm's `config.interval.max_boxes` (the swarm allocates that many boxes per decision).
pub const INTERVADE_MAX_BOXES: usize = 1 << 20;
// A literal for cbindgen's header, held to the core's bound here.
const _: () = assert!(INTERVADE_MAX_BOXES == intervade_core::decide::MAX_BOXES);

/// Most waypoints of one mover (`intervade_waypoints.len`, the `len` of
/// `intervade_swarm_add_waypoints_mover`).
pub const INTERVADE_MAX_WAYPOINTS: usize = 1 << 20;

/// Most priority rounds of one swarm decision (`intervade_swarm_config.max_rounds`).
pub const INTERVADE_MAX_ROUNDS: usize = 1 << 20;
