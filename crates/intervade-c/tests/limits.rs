//! Every count, budget and size the C ABI accepts has an upper bound (issue 10, item 5): a
//! value beyond it is refused before anything is allocated, looped over or read, with an
//! error naming the field, the bound and the value. The bounds are written as numbers here
//! (not the `INTERVADE_MAX_*` constants) so that a change of a bound is a visible change.

// Calling the C ABI as C does: raw pointers and uninitialised outputs.
#![allow(unsafe_code)]

use core::ptr::null_mut;
use intervade_c::*;
use intervade_status::*;

fn new_error() -> intervade_error {
    intervade_error { status: INTERVADE_STATUS_OK, field: [0; 96], reason: [0; 160] }
}

fn text(buf: &[core::ffi::c_char]) -> String {
    let bytes: Vec<u8> = buf.iter().take_while(|&&c| c != 0).map(|&c| c as u8).collect();
    String::from_utf8(bytes).unwrap()
}

/// The call failed with `status` on `field`, its reason naming `bound` and `value`.
#[track_caller]
fn refused(
    st: intervade_status,
    e: &intervade_error,
    status: intervade_status,
    field: &str,
    bound: usize,
    value: usize,
) {
    let (f, r) = (text(&e.field), text(&e.reason));
    assert_eq!((st, f.as_str()), (status, field), "{r}");
    assert!(r.contains(&bound.to_string()) && r.contains(&value.to_string()), "{field}: {r}");
    println!("{field}: {r}");
}

const HUGE: usize = 1_000_000_000;

fn config() -> intervade_config {
    let mut c = core::mem::MaybeUninit::uninit();
    assert_eq!(intervade_config_default(c.as_mut_ptr(), null_mut()), INTERVADE_STATUS_OK);
    // SAFETY: written by intervade_config_default.
    unsafe { c.assume_init() }
}

fn agent() -> intervade_agent {
    let limits = intervade_limits {
        speed_min: 0.0,
        speed_max: 2.0,
        accel_max: 4.0,
        yaw_rate_max: 1.5,
        pitch_rate_max: 0.0,
        pitch_max: 0.0,
    };
    intervade_agent {
        state: intervade_agent_state { position: intervade_vec3::default(), speed: 1.0, yaw: 0.0, pitch: 0.0 },
        limits,
        radius: 0.5,
    }
}

#[test]
fn workspace_capacities_and_sizes_are_bounded() {
    assert_eq!(intervade_workspace_size(65_536, 1 << 20), 128 + 65_536 * 3328 + (1 << 20) * 112);
    assert_eq!(intervade_workspace_size(65_537, 0), 0, "beyond INTERVADE_MAX_SECONDARIES");
    assert_eq!(intervade_workspace_size(0, (1 << 20) + 1), 0, "beyond INTERVADE_MAX_BOXES");
    assert_eq!(intervade_workspace_size(usize::MAX, usize::MAX), 0);
    // A small buffer: the capacities are refused before it is touched.
    let mut memory = vec![0u128; 64];
    let bytes = memory.len() * 16;
    let mut ws = null_mut();
    let mut e = new_error();
    let st = intervade_workspace_init(memory.as_mut_ptr().cast(), bytes, HUGE, 0, &mut ws, &mut e);
    refused(st, &e, INTERVADE_STATUS_INVALID_ARGUMENT, "max_secondaries", 65_536, HUGE);
    let st = intervade_workspace_init(memory.as_mut_ptr().cast(), bytes, 1, HUGE, &mut ws, &mut e);
    refused(st, &e, INTERVADE_STATUS_INVALID_ARGUMENT, "max_boxes", 1 << 20, HUGE);
    let st = intervade_workspace_init(memory.as_mut_ptr().cast(), bytes, usize::MAX, usize::MAX, &mut ws, &mut e);
    refused(st, &e, INTERVADE_STATUS_INVALID_ARGUMENT, "max_secondaries", 65_536, usize::MAX);
    // The size: at least what the capacities need (both numbers in the reason).
    let st = intervade_workspace_init(memory.as_mut_ptr().cast(), bytes, 1, 0, &mut ws, &mut e);
    refused(st, &e, INTERVADE_STATUS_CAPACITY, "size", 128 + 3328, bytes);
}

#[test]
fn the_decision_counts_are_bounded() {
    let size = intervade_workspace_size(1, 4);
    let mut memory = vec![0u128; size.div_ceil(16)];
    let mut ws = null_mut();
    assert_eq!(
        intervade_workspace_init(memory.as_mut_ptr().cast(), size, 1, 4, &mut ws, null_mut()),
        INTERVADE_STATUS_OK
    );
    let preferred = intervade_command { speed: 1.0, yaw: 0.0, pitch: 0.0 };
    let one = [intervade_secondary {
        kind: intervade_secondary_kind::INTERVADE_SECONDARY_SPHERE as u32,
        radius: 0.3,
        data: intervade_secondary_data {
            sphere: intervade_sphere { center: intervade_vec3 { x: 3.0, y: 0.0, z: 0.0 } },
        },
    }];
    let mut d = core::mem::MaybeUninit::uninit();
    let mut e = new_error();
    let decide = |c: &intervade_config, s: *const intervade_secondary, n: usize, e: &mut intervade_error| {
        let mut d = core::mem::MaybeUninit::uninit();
        intervade_decide(&agent(), &preferred, s, n, c, ws, d.as_mut_ptr(), e)
    };
    // More secondaries than the workspace holds: refused before the array is read.
    let st = decide(&config(), one.as_ptr(), HUGE, &mut e);
    refused(st, &e, INTERVADE_STATUS_CAPACITY, "secondaries_len", 1, HUGE);
    // The paving budget.
    let c = intervade_config { method: 2, paving_max_boxes: HUGE, ..config() };
    refused(
        decide(&c, one.as_ptr(), 1, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "config.paving_max_boxes",
        1 << 20,
        HUGE,
    );
    let c = intervade_config { method: 2, paving_max_boxes: usize::MAX, ..config() };
    refused(
        decide(&c, one.as_ptr(), 1, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "config.paving_max_boxes",
        1 << 20,
        usize::MAX,
    );
    let c = intervade_config { method: 2, paving_max_boxes: 1 << 20, ..config() };
    assert_eq!(decide(&c, one.as_ptr(), 1, &mut e), INTERVADE_STATUS_OK, "the bound itself is accepted");
    // Bisections, grid and time slices.
    let c = intervade_config { steps: [8, 8, 65], ..config() };
    refused(decide(&c, one.as_ptr(), 1, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "config.steps[2]", 64, 65);
    let c = intervade_config { grid: HUGE, ..config() };
    refused(decide(&c, one.as_ptr(), 1, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "config.grid", 16, HUGE);
    let c = intervade_config { max_slices: 33, ..config() };
    refused(decide(&c, one.as_ptr(), 1, &mut e), &e, INTERVADE_STATUS_INVALID_ARGUMENT, "config.max_slices", 32, 33);
    // A waypoint array's length: refused before the array is read (one waypoint behind it).
    let w = [intervade_waypoint { t: 0.0, position: intervade_vec3 { x: 3.0, y: 0.0, z: 0.0 } }];
    let patrol = [intervade_secondary {
        kind: intervade_secondary_kind::INTERVADE_SECONDARY_WAYPOINTS as u32,
        radius: 0.3,
        data: intervade_secondary_data {
            waypoints: intervade_waypoints { points: w.as_ptr(), len: HUGE, tolerance: 0.0 },
        },
    }];
    refused(
        decide(&config(), patrol.as_ptr(), 1, &mut e),
        &e,
        INTERVADE_STATUS_INVALID_ARGUMENT,
        "secondaries[0].waypoints.len",
        1 << 20,
        HUGE,
    );
    let st = intervade_decide(&agent(), &preferred, one.as_ptr(), 1, &config(), ws, d.as_mut_ptr(), &mut e);
    assert_eq!(st, INTERVADE_STATUS_OK);
}

#[cfg(feature = "swarm")]
mod swarm {
    use super::*;
    use intervade_c::swarm::*;

    fn default_config() -> intervade_swarm_config {
        let mut c = core::mem::MaybeUninit::uninit();
        assert_eq!(intervade_swarm_config_default(c.as_mut_ptr(), null_mut()), INTERVADE_STATUS_OK);
        // SAFETY: written by intervade_swarm_config_default.
        unsafe { c.assume_init() }
    }

    fn limits() -> intervade_limits {
        let mut l = core::mem::MaybeUninit::uninit();
        assert_eq!(intervade_holonomic_limits(1.0, 0.125, l.as_mut_ptr(), null_mut()), INTERVADE_STATUS_OK);
        // SAFETY: written by intervade_holonomic_limits.
        unsafe { l.assume_init() }
    }

    fn target() -> intervade_target {
        intervade_target { kind: 0, value: intervade_vec3 { x: 3.0, y: 0.0, z: 0.0 } }
    }

    /// A paving budget of 10^9 boxes used to be accepted and then allocated by every robot
    /// decision (two vectors of 10^9 boxes: the process was killed).
    #[test]
    fn the_swarm_settings_counts_are_bounded() {
        let d = default_config();
        let paving = intervade_swarm_config {
            method: intervade_swarm_method::INTERVADE_SWARM_METHOD_PAVING as i32,
            interval: intervade_swarm_interval_params { max_boxes: HUGE, ..d.interval },
            ..d
        };
        let cases = [
            (paving, "config.interval.max_boxes", 1 << 20),
            (intervade_swarm_config { max_neighbours: HUGE, ..d }, "config.max_neighbours", 65_536),
            (
                intervade_swarm_config { orca: intervade_swarm_orca_params { max_neighbours: HUGE, ..d.orca }, ..d },
                "config.orca.max_neighbours",
                65_536,
            ),
            (intervade_swarm_config { max_rounds: HUGE, ..d }, "config.max_rounds", 1 << 20),
        ];
        for (c, field, bound) in cases {
            let mut e = new_error();
            let mut st = INTERVADE_STATUS_OK;
            let s = intervade_swarm_new(&c, &mut st, &mut e);
            assert!(s.is_null());
            refused(st, &e, INTERVADE_STATUS_INVALID_ARGUMENT, field, bound, HUGE);
            let r = intervade_robot_new(1, 0.3, &limits(), &target(), &c, &mut st, &mut e);
            assert!(r.is_null());
            refused(st, &e, INTERVADE_STATUS_INVALID_ARGUMENT, field, bound, HUGE);
        }
    }

    #[test]
    fn the_swarm_array_lengths_are_bounded() {
        let mut e = new_error();
        let s = intervade_swarm_new(&default_config(), null_mut(), null_mut());
        let w = [intervade_waypoint { t: 0.0, position: intervade_vec3::default() }];
        let mut id = 0;
        // One waypoint behind the pointer: the length is refused before the array is read.
        let st = intervade_swarm_add_waypoints_mover(s, 0.3, w.as_ptr(), HUGE, 0.0, &mut id, &mut e);
        refused(st, &e, INTERVADE_STATUS_INVALID_ARGUMENT, "len", 1 << 20, HUGE);
        intervade_swarm_free(s);

        let r = intervade_robot_new(1, 0.3, &limits(), &target(), &default_config(), null_mut(), null_mut());
        let own = intervade_measured::default();
        let m = [intervade_message::default()];
        let mv = [intervade_mover::default()];
        let ob = [intervade_obstacle::default()];
        let (mut ids, mut count) = ([0u64; 1], 0usize);
        let mut d = core::mem::MaybeUninit::uninit();
        let mut msg = core::mem::MaybeUninit::uninit();
        for (field, (nm, nv, no)) in
            [("messages_len", (HUGE, 0, 0)), ("movers_len", (0, HUGE, 0)), ("obstacles_len", (0, 0, HUGE))]
        {
            let st = intervade_robot_waiting_for(
                r,
                &own,
                m.as_ptr(),
                nm,
                mv.as_ptr(),
                nv,
                ob.as_ptr(),
                no,
                0.0,
                ids.as_mut_ptr(),
                1,
                &mut count,
                &mut e,
            );
            refused(st, &e, INTERVADE_STATUS_INVALID_ARGUMENT, field, 65_536, HUGE);
            let st = intervade_robot_decide(
                r,
                &own,
                m.as_ptr(),
                nm,
                mv.as_ptr(),
                nv,
                ob.as_ptr(),
                no,
                0.0,
                d.as_mut_ptr(),
                msg.as_mut_ptr(),
                &mut e,
            );
            refused(st, &e, INTERVADE_STATUS_INVALID_ARGUMENT, field, 65_536, HUGE);
        }
        let st = intervade_robot_waiting_for(
            r,
            &own,
            m.as_ptr(),
            0,
            mv.as_ptr(),
            0,
            ob.as_ptr(),
            0,
            0.0,
            ids.as_mut_ptr(),
            HUGE,
            &mut count,
            &mut e,
        );
        refused(st, &e, INTERVADE_STATUS_INVALID_ARGUMENT, "capacity", 65_536, HUGE);
        intervade_robot_free(r);
    }
}
