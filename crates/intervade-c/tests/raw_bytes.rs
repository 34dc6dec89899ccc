//! Raw bytes in every C struct the ABI reads (issue 10, item 2): each struct of each entry
//! point is filled with `0x00`, `0x01`, `0x02`, `0xFF` and random bytes (what a `memset`, an
//! uninitialised struct or a corrupted message holds) while the other inputs are valid. The
//! call never crashes, never panics, never reads a Rust `bool` or enum out of C memory (Miri
//! checks that: `scripts/miri.sh`), and returns either `INTERVADE_STATUS_OK` or an error
//! naming a field. The error struct is filled with the same bytes before each call (the
//! library only writes it).
//!
//! The structs are never built as Rust values by this test: they are bytes in an aligned
//! buffer, handed to the ABI as a pointer, as C does. The one exception to "any bytes": a
//! pointer member (`intervade_waypoints.points`) must be valid or NULL (the header's
//! contract), so when the bytes select `INTERVADE_SECONDARY_WAYPOINTS` it is set to NULL.

// Calling the C ABI as C does: raw pointers and raw bytes.
#![allow(unsafe_code)]

use core::mem::{offset_of, size_of};
use core::ptr::null_mut;
use intervade_c::*;
use intervade_status::*;

// --- Raw memory ----------------------------------------------------------------------------

/// What a struct's bytes are filled with.
#[derive(Clone, Copy, Debug)]
enum Fill {
    Byte(u8),
    Random(u64),
}

/// The fills of each struct: the four byte patterns, then random bytes.
fn fills() -> Vec<Fill> {
    let random = if cfg!(miri) { 2 } else { 48 };
    let mut f: Vec<Fill> = [0x00, 0x01, 0x02, 0xFF].into_iter().map(Fill::Byte).collect();
    f.extend((0..random).map(|k| Fill::Random(0x9E37_79B9_7F4A_7C15 ^ (k + 1))));
    f
}

/// `count` structs of `size` bytes each, filled, in 16-byte aligned memory (never built as
/// Rust values).
struct Raw {
    words: Vec<u128>,
}

impl Raw {
    fn new(size: usize, count: usize, fill: Fill) -> Self {
        let bytes = (size * count).max(1);
        let mut words = vec![0u128; bytes.div_ceil(16)];
        let p = words.as_mut_ptr().cast::<u8>();
        match fill {
            // SAFETY: within the buffer.
            Fill::Byte(b) => unsafe { core::ptr::write_bytes(p, b, bytes) },
            Fill::Random(mut s) => {
                for i in 0..bytes {
                    s ^= s >> 12;
                    s ^= s << 25;
                    s ^= s >> 27;
                    // SAFETY: i < bytes, within the buffer.
                    unsafe { p.add(i).write((s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 56) as u8) };
                }
            }
        }
        Self { words }
    }

    fn of<T>(fill: Fill) -> Self {
        Self::new(size_of::<T>(), 1, fill)
    }

    fn ptr<T>(&self) -> *const T {
        self.words.as_ptr().cast()
    }

    fn mut_ptr<T>(&mut self) -> *mut T {
        self.words.as_mut_ptr().cast()
    }

    /// The little-endian u32 at byte `at`.
    fn u32_at(&self, at: usize) -> u32 {
        // SAFETY: callers read within the buffer; any bytes are a u32.
        unsafe { self.ptr::<u8>().add(at).cast::<u32>().read_unaligned() }
    }

    fn write_at<T>(&mut self, at: usize, value: T) {
        // SAFETY: callers write within the buffer.
        unsafe { self.mut_ptr::<u8>().add(at).cast::<T>().write_unaligned(value) }
    }
}

/// `count` secondaries of raw bytes; a waypoints kind gets a NULL array (see the top).
fn raw_secondaries(count: usize, fill: Fill) -> Raw {
    let size = size_of::<intervade_secondary>();
    let mut r = Raw::new(size, count, fill);
    for k in 0..count {
        if r.u32_at(k * size + offset_of!(intervade_secondary, kind))
            == intervade_secondary_kind::INTERVADE_SECONDARY_WAYPOINTS as u32
        {
            let at = k * size + offset_of!(intervade_secondary, data) + offset_of!(intervade_waypoints, points);
            r.write_at(at, core::ptr::null::<intervade_waypoint>());
        }
    }
    r
}

/// The outcome of one call, read from the raw error buffer the library wrote.
#[derive(Default)]
struct Tally {
    ok: usize,
    errors: std::collections::BTreeMap<String, usize>,
}

impl Tally {
    /// Checks one call: a known status, no panic, an error names a field (and agrees with
    /// the return value).
    #[track_caller]
    fn judge(&mut self, what: &str, fill: Fill, status: intervade_status, error: &Raw) {
        let code = status as i32;
        assert!((0..=8).contains(&code), "{what} {fill:?}: unknown status {code}");
        // SAFETY: the library wrote the error struct (status, then NUL-terminated strings).
        let (written, field, reason) = unsafe {
            let e = error.ptr::<intervade_error>();
            let status = core::ptr::addr_of!((*e).status).cast::<i32>().read();
            let text = |p: *const core::ffi::c_char| core::ffi::CStr::from_ptr(p).to_string_lossy().into_owned();
            (status, text(core::ptr::addr_of!((*e).field).cast()), text(core::ptr::addr_of!((*e).reason).cast()))
        };
        assert_eq!(written, code, "{what} {fill:?}: the error struct holds the returned status");
        assert_ne!(status, INTERVADE_STATUS_PANIC, "{what} {fill:?}: {field}: {reason}");
        if status == INTERVADE_STATUS_OK {
            self.ok += 1;
        } else {
            assert!(!field.is_empty() && !reason.is_empty(), "{what} {fill:?}: {status:?} names no field");
            *self.errors.entry(field).or_default() += 1;
        }
    }

    fn report(&self, what: &str) {
        println!("{what}: {} ok, errors by field {:?}", self.ok, self.errors);
    }
}

// --- Valid inputs ----------------------------------------------------------------------------

fn pt(x: f64) -> intervade_interval {
    intervade_interval { lo: x, hi: x }
}

fn limits() -> intervade_limits {
    intervade_limits {
        speed_min: 0.0,
        speed_max: 2.0,
        accel_max: 4.0,
        yaw_rate_max: 1.5,
        pitch_rate_max: 0.5,
        pitch_max: 0.5,
    }
}

fn agent() -> intervade_agent {
    intervade_agent {
        state: intervade_agent_state { position: intervade_vec3::default(), speed: 1.0, yaw: 0.0, pitch: 0.0 },
        limits: limits(),
        radius: 0.5,
    }
}

fn secondaries() -> [intervade_secondary; 2] {
    let sphere = intervade_secondary {
        kind: intervade_secondary_kind::INTERVADE_SECONDARY_SPHERE as u32,
        radius: 0.3,
        data: intervade_secondary_data {
            sphere: intervade_sphere { center: intervade_vec3 { x: 1.5, y: 0.0, z: 0.0 } },
        },
    };
    let state = intervade_sensed_state {
        position: intervade_ibox3 { x: pt(-1.0), y: pt(2.0), z: pt(0.0) },
        speed: pt(1.0),
        yaw: pt(0.0),
        pitch: pt(0.0),
    };
    let random = intervade_secondary {
        kind: intervade_secondary_kind::INTERVADE_SECONDARY_RANDOM as u32,
        radius: 0.3,
        data: intervade_secondary_data { random: intervade_random_mover { state, limits: limits(), dt: 0.125 } },
    };
    [sphere, random]
}

fn config() -> intervade_config {
    let mut c = core::mem::MaybeUninit::uninit();
    assert_eq!(intervade_config_default(c.as_mut_ptr(), null_mut()), INTERVADE_STATUS_OK);
    // SAFETY: written by intervade_config_default.
    let mut c = unsafe { c.assume_init() };
    c.steps = [3; 3];
    c.grid = 3;
    c.max_slices = 4;
    c
}

/// Workspace memory for 2 secondaries and 16 boxes, set up.
fn workspace() -> (Vec<u128>, *mut intervade_workspace) {
    let size = intervade_workspace_size(2, 16);
    let mut memory = vec![0u128; size.div_ceil(16)];
    let mut ws = null_mut();
    let st = intervade_workspace_init(memory.as_mut_ptr().cast(), size, 2, 16, &mut ws, null_mut());
    assert_eq!(st, INTERVADE_STATUS_OK);
    (memory, ws)
}

// --- The allocation-free part ----------------------------------------------------------------

/// `intervade_config.refine` is an integer checked on entry: 2 (or any byte but 0 and 1) is
/// an error naming it, never a Rust `bool` (which segfaulted, issue 10 item 2).
#[test]
fn a_refine_of_2_names_config_refine() {
    let (_memory, ws) = workspace();
    let preferred = intervade_command { speed: 2.0, yaw: 0.0, pitch: 0.0 };
    let around = secondaries();
    for refine in [2u8, 0xFF, 0x80] {
        let mut c = Raw::of::<intervade_config>(Fill::Byte(0));
        c.write_at(0, config());
        c.write_at(offset_of!(intervade_config, refine), refine);
        let mut e = Raw::of::<intervade_error>(Fill::Byte(0xFF));
        let mut d = core::mem::MaybeUninit::uninit();
        let st = intervade_decide(&agent(), &preferred, around.as_ptr(), 2, c.ptr(), ws, d.as_mut_ptr(), e.mut_ptr());
        // SAFETY: written by the library.
        let e = unsafe { *e.ptr::<intervade_error>() };
        let field = unsafe { core::ffi::CStr::from_ptr(e.field.as_ptr()) }.to_str().unwrap().to_string();
        assert_eq!((st, field.as_str()), (INTERVADE_STATUS_INVALID_ARGUMENT, "config.refine"), "refine byte {refine}");
        let mut t = core::mem::MaybeUninit::uninit();
        let u = intervade_command_box { speed: pt(1.0), yaw: pt(0.0), pitch: pt(0.0) };
        let st = intervade_test_box_secondary(&agent(), &u, &around[0], c.ptr(), t.as_mut_ptr(), null_mut());
        assert_eq!(st, INTERVADE_STATUS_INVALID_ARGUMENT, "intervade_test_box_secondary, refine byte {refine}");
    }
}

#[test]
fn raw_bytes_into_every_struct_of_the_allocation_free_part() {
    let (_memory, ws) = workspace();
    let (a, around, c) = (agent(), secondaries(), config());
    let preferred = intervade_command { speed: 2.0, yaw: 0.0, pitch: 0.0 };
    let u = intervade_command_box {
        speed: intervade_interval { lo: 0.5, hi: 1.5 },
        yaw: intervade_interval { lo: -0.2, hi: 0.2 },
        pitch: pt(0.0),
    };
    let mut t = Tally::default();
    for fill in fills() {
        let decide = |t: &mut Tally, what: &str, a: *const _, p: *const _, s: *const _, c: *const _| {
            let mut e = Raw::of::<intervade_error>(fill);
            let mut d = Raw::of::<intervade_decision>(fill);
            let st = intervade_decide(a, p, s, 2, c, ws, d.mut_ptr(), e.mut_ptr());
            t.judge(what, fill, st, &e);
        };
        let ra = Raw::of::<intervade_agent>(fill);
        decide(&mut t, "intervade_decide agent", ra.ptr(), &preferred, around.as_ptr(), &c);
        let rp = Raw::of::<intervade_command>(fill);
        decide(&mut t, "intervade_decide preferred", &a, rp.ptr(), around.as_ptr(), &c);
        let rs = raw_secondaries(2, fill);
        decide(&mut t, "intervade_decide secondaries", &a, &preferred, rs.ptr(), &c);
        let rc = Raw::of::<intervade_config>(fill);
        decide(&mut t, "intervade_decide config", &a, &preferred, around.as_ptr(), rc.ptr());

        let test_box = |t: &mut Tally, what: &str, a: *const _, b: *const _, s: *const _, c: *const _| {
            let mut e = Raw::of::<intervade_error>(fill);
            let mut out = Raw::of::<intervade_inclusion>(fill);
            t.judge(what, fill, intervade_test_box_secondary(a, b, s, c, out.mut_ptr(), e.mut_ptr()), &e);
        };
        test_box(&mut t, "intervade_test_box_secondary agent", ra.ptr(), &u, &around[0], &c);
        let rb = Raw::of::<intervade_command_box>(fill);
        test_box(&mut t, "intervade_test_box_secondary commands", &a, rb.ptr(), &around[1], &c);
        let rs1 = raw_secondaries(1, fill);
        test_box(&mut t, "intervade_test_box_secondary secondary", &a, &u, rs1.ptr(), &c);
        test_box(&mut t, "intervade_test_box_secondary config", &a, &u, &around[1], rc.ptr());

        let sector = intervade_sector {
            origin: intervade_vec3::default(),
            range: intervade_interval { lo: 0.5, hi: 1.0 },
            yaw: intervade_interval { lo: 0.0, hi: 1.0 },
            pitch: pt(0.0),
        };
        let rsec = Raw::of::<intervade_sector>(fill);
        for (what, p, s) in [
            ("intervade_test_sector_sector primary", rsec.ptr(), &sector as *const _),
            ("intervade_test_sector_sector secondary", &sector as *const _, rsec.ptr()),
        ] {
            let mut e = Raw::of::<intervade_error>(fill);
            let mut out = Raw::of::<intervade_inclusion>(fill);
            t.judge(what, fill, intervade_test_sector_sector(p, s, out.mut_ptr(), e.mut_ptr()), &e);
        }

        let mut e = Raw::of::<intervade_error>(fill);
        let mut out = Raw::of::<intervade_command_box>(fill);
        t.judge(
            "intervade_admissible agent",
            fill,
            intervade_admissible(ra.ptr(), 0.125, out.mut_ptr(), e.mut_ptr()),
            &e,
        );
        let mut out = Raw::of::<intervade_vec3>(fill);
        t.judge(
            "intervade_command_velocity",
            fill,
            intervade_command_velocity(rp.ptr(), out.mut_ptr(), e.mut_ptr()),
            &e,
        );
        // By value: the doubles of a raw vec3 (any bytes are doubles).
        let rv = Raw::new(size_of::<intervade_vec3>(), 2, fill);
        // SAFETY: two vec3 of doubles, any bytes valid.
        let (from, goal) = unsafe { (*rv.ptr::<intervade_vec3>(), *rv.ptr::<intervade_vec3>().add(1)) };
        let mut out = Raw::of::<intervade_command>(fill);
        let st = intervade_command_toward(from, goal, from.x, goal.y, out.mut_ptr(), e.mut_ptr());
        t.judge("intervade_command_toward", fill, st, &e);

        // The workspace results after a decision whose inputs were raw: valid or reported.
        let mut out = Raw::of::<intervade_secondary_result>(fill);
        let st = intervade_workspace_result(ws, 0, out.mut_ptr(), e.mut_ptr());
        assert!(st == INTERVADE_STATUS_OK || st == INTERVADE_STATUS_OUT_OF_RANGE, "{st:?}");
    }
    t.report("allocation-free part");
    assert!(t.ok > 0 && !t.errors.is_empty());
}

// --- The swarm part ----------------------------------------------------------------------------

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

    fn measured(x: f64, y: f64) -> intervade_measured {
        intervade_measured {
            time: 0.0,
            state: intervade_sensed_state {
                position: intervade_ibox3 { x: pt(x), y: pt(y), z: pt(0.0) },
                speed: pt(0.0),
                yaw: pt(0.0),
                pitch: pt(0.0),
            },
        }
    }

    fn target() -> intervade_target {
        intervade_target {
            kind: intervade_target_kind::INTERVADE_TARGET_GOAL as i32,
            value: intervade_vec3 { x: 3.0, y: 0.0, z: 0.0 },
        }
    }

    fn holonomic() -> intervade_limits {
        let mut l = core::mem::MaybeUninit::uninit();
        assert_eq!(intervade_holonomic_limits(1.0, 0.125, l.as_mut_ptr(), null_mut()), INTERVADE_STATUS_OK);
        // SAFETY: written by intervade_holonomic_limits.
        unsafe { l.assume_init() }
    }

    /// The default settings, made cheap enough for Miri (the robot decides whenever the raw
    /// bytes pass the checks): 2 bisections per dimension, grid 2, 4 time slices.
    fn cheap_config() -> intervade_swarm_config {
        let mut c = default_config();
        c.interval.steps = [2; 3];
        c.interval.grid = 2;
        c.interval.time_slices = 4;
        c
    }

    #[test]
    fn raw_bytes_into_every_struct_of_the_swarm_part() {
        let config = cheap_config();
        let (limits, own, target) = (holonomic(), measured(0.0, 0.0), target());
        let mut t = Tally::default();
        for fill in fills() {
            let mut e = Raw::of::<intervade_error>(fill);
            let mut status = Raw::of::<intervade_status>(fill);
            // Constructors.
            let rc = Raw::of::<intervade_swarm_config>(fill);
            let s = intervade_swarm_new(rc.ptr(), status.mut_ptr(), e.mut_ptr());
            // SAFETY: written by the library.
            t.judge("intervade_swarm_new config", fill, unsafe { *status.ptr() }, &e);
            intervade_swarm_free(s);
            let rl = Raw::of::<intervade_limits>(fill);
            let rt = Raw::of::<intervade_target>(fill);
            for (what, l, tg, c) in [
                ("intervade_robot_new limits", rl.ptr(), &target as *const _, &config as *const _),
                ("intervade_robot_new target", &limits, rt.ptr(), &config),
                ("intervade_robot_new config", &limits, &target, rc.ptr()),
            ] {
                let r = intervade_robot_new(7, 0.3, l, tg, c, status.mut_ptr(), e.mut_ptr());
                // SAFETY: written by the library.
                t.judge(what, fill, unsafe { *status.ptr() }, &e);
                intervade_robot_free(r);
            }

            // The façade's inputs.
            let s = intervade_swarm_new(&config, null_mut(), null_mut());
            assert!(!s.is_null());
            let mut id = 0u64;
            let rm = Raw::of::<intervade_measured>(fill);
            for (what, l, m, tg) in [
                ("intervade_swarm_add_agent limits", rl.ptr(), &own as *const _, &target as *const _),
                ("intervade_swarm_add_agent state", &limits, rm.ptr(), &target),
                ("intervade_swarm_add_agent target", &limits, &own, rt.ptr()),
            ] {
                t.judge(what, fill, intervade_swarm_add_agent(s, 0.3, l, m, tg, &mut id, e.mut_ptr()), &e);
            }
            let st = intervade_swarm_add_random_mover(s, 0.3, rl.ptr(), &own, &mut id, e.mut_ptr());
            t.judge("intervade_swarm_add_random_mover limits", fill, st, &e);
            let st = intervade_swarm_add_random_mover(s, 0.3, &limits, rm.ptr(), &mut id, e.mut_ptr());
            t.judge("intervade_swarm_add_random_mover state", fill, st, &e);
            let rb = Raw::of::<intervade_ibox3>(fill);
            let zero = intervade_ibox3::default();
            let st = intervade_swarm_add_constant_velocity_mover(s, 0.3, 0.0, rb.ptr(), &zero, &mut id, e.mut_ptr());
            t.judge("intervade_swarm_add_constant_velocity_mover position", fill, st, &e);
            let st = intervade_swarm_add_constant_velocity_mover(s, 0.3, 0.0, &zero, rb.ptr(), &mut id, e.mut_ptr());
            t.judge("intervade_swarm_add_constant_velocity_mover velocity", fill, st, &e);
            let rw = Raw::new(size_of::<intervade_waypoint>(), 3, fill);
            let st = intervade_swarm_add_waypoints_mover(s, 0.3, rw.ptr(), 3, 0.1, &mut id, e.mut_ptr());
            t.judge("intervade_swarm_add_waypoints_mover points", fill, st, &e);
            let mut agent = 0u64;
            assert_eq!(
                intervade_swarm_add_agent(s, 0.3, &limits, &own, &target, &mut agent, null_mut()),
                INTERVADE_STATUS_OK
            );
            t.judge(
                "intervade_swarm_set_state state",
                fill,
                intervade_swarm_set_state(s, agent, rm.ptr(), e.mut_ptr()),
                &e,
            );
            let st = intervade_swarm_set_random_mover(s, agent, rl.ptr(), rm.ptr(), e.mut_ptr());
            t.judge("intervade_swarm_set_random_mover", fill, st, &e);
            intervade_swarm_free(s);

            // The robot's inputs.
            let r = intervade_robot_new(7, 0.3, &limits, &target, &config, null_mut(), null_mut());
            assert!(!r.is_null());
            t.judge(
                "intervade_robot_set_target target",
                fill,
                intervade_robot_set_target(r, rt.ptr(), e.mut_ptr()),
                &e,
            );
            let mut m = Raw::of::<intervade_message>(fill);
            t.judge(
                "intervade_robot_announce own",
                fill,
                intervade_robot_announce(r, rm.ptr(), m.mut_ptr(), e.mut_ptr()),
                &e,
            );
            let rmsg = Raw::new(size_of::<intervade_message>(), 2, fill);
            let rmov = Raw::new(size_of::<intervade_mover>(), 2, fill);
            let robs = Raw::new(size_of::<intervade_obstacle>(), 2, fill);
            type Arrays =
                (*const intervade_message, usize, *const intervade_mover, usize, *const intervade_obstacle, usize);
            let none: Arrays = (core::ptr::null(), 0, core::ptr::null(), 0, core::ptr::null(), 0);
            for (what, o, (ms, nm, mv, nv, ob, no)) in [
                ("own", rm.ptr(), none),
                ("messages", &own as *const _, (rmsg.ptr(), 2, none.2, 0, none.4, 0)),
                ("movers", &own, (none.0, 0, rmov.ptr(), 2, none.4, 0)),
                ("obstacles", &own, (none.0, 0, none.2, 0, robs.ptr(), 2)),
            ] {
                let mut ids = [0u64; 4];
                let mut count = 0usize;
                let st = intervade_robot_waiting_for(
                    r,
                    o,
                    ms,
                    nm,
                    mv,
                    nv,
                    ob,
                    no,
                    0.0,
                    ids.as_mut_ptr(),
                    4,
                    &mut count,
                    e.mut_ptr(),
                );
                t.judge(&format!("intervade_robot_waiting_for {what}"), fill, st, &e);
                let mut d = Raw::of::<intervade_agent_decision>(fill);
                let st =
                    intervade_robot_decide(r, o, ms, nm, mv, nv, ob, no, 0.0, d.mut_ptr(), m.mut_ptr(), e.mut_ptr());
                t.judge(&format!("intervade_robot_decide {what}"), fill, st, &e);
            }
            intervade_robot_free(r);
        }
        t.report("swarm part");
        assert!(t.ok > 0 && !t.errors.is_empty());
    }

    /// The swarm part's structs that the cheap calls read, under Miri too: the settings
    /// (every code and flag an `int32_t`), a target, a message.
    #[test]
    fn raw_bytes_into_the_swarm_settings_target_and_message() {
        let mut t = Tally::default();
        for fill in fills() {
            let mut e = Raw::of::<intervade_error>(fill);
            let mut status = Raw::of::<intervade_status>(fill);
            let rc = Raw::of::<intervade_swarm_config>(fill);
            let s = intervade_swarm_new(rc.ptr(), status.mut_ptr(), e.mut_ptr());
            // SAFETY: written by the library.
            t.judge("intervade_swarm_new config", fill, unsafe { *status.ptr() }, &e);
            intervade_swarm_free(s);
            let rt = Raw::of::<intervade_target>(fill);
            let r =
                intervade_robot_new(1, 0.3, &holonomic(), rt.ptr(), &default_config(), status.mut_ptr(), e.mut_ptr());
            // SAFETY: written by the library.
            t.judge("intervade_robot_new target", fill, unsafe { *status.ptr() }, &e);
            intervade_robot_free(r);
        }
        t.report("swarm settings and target");
    }
}
