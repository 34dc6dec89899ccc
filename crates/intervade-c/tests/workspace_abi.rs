//! One workspace, one call at a time, enforced (issue 10, item 1): a cost callback that
//! calls back into the library on the workspace of the call in progress, or a second thread
//! on a workspace in use, is refused with `INTERVADE_STATUS_BUSY` naming `workspace`, and the
//! call in progress decides exactly as it would alone (never a false proof). Also: what the
//! caller may have scribbled over a workspace is reported, never read as Rust values.
//!
//! Small problems (one or two secondaries, few bisections): these tests run under Miri too
//! (`scripts/miri.sh`), which checks the workspace split and the busy flag for undefined
//! behaviour and data races.

// Calling the C ABI as C does: raw pointers, callbacks and uninitialised outputs.
#![allow(unsafe_code)]

use core::ffi::c_void;
use core::ptr::null_mut;
use intervade_c::*;
use intervade_status::*;

// --- Helpers -------------------------------------------------------------------------------

fn new_error() -> intervade_error {
    intervade_error { status: INTERVADE_STATUS_OK, field: [0; 96], reason: [0; 160] }
}

fn text(buf: &[core::ffi::c_char]) -> String {
    let bytes: Vec<u8> = buf.iter().take_while(|&&c| c != 0).map(|&c| c as u8).collect();
    String::from_utf8(bytes).unwrap()
}

fn iv(lo: f64, hi: f64) -> intervade_interval {
    intervade_interval { lo, hi }
}

fn pt(x: f64) -> intervade_interval {
    iv(x, x)
}

fn limits() -> intervade_limits {
    intervade_limits {
        speed_min: 0.0,
        speed_max: 2.0,
        accel_max: 4.0,
        yaw_rate_max: 1.5,
        pitch_rate_max: 0.0,
        pitch_max: 0.0,
    }
}

fn agent() -> intervade_agent {
    intervade_agent {
        state: intervade_agent_state { position: intervade_vec3::default(), speed: 1.0, yaw: 0.0, pitch: 0.0 },
        limits: limits(),
        radius: 0.5,
    }
}

fn sphere(x: f64, y: f64, radius: f64) -> intervade_secondary {
    intervade_secondary {
        kind: intervade_secondary_kind::INTERVADE_SECONDARY_SPHERE as u32,
        radius,
        data: intervade_secondary_data { sphere: intervade_sphere { center: intervade_vec3 { x, y, z: 0.0 } } },
    }
}

/// A random mover at `(x, y)` heading `yaw` at 1 m/s, with the robot's limits.
fn mover(x: f64, y: f64, yaw: f64) -> intervade_secondary {
    let state = intervade_sensed_state {
        position: intervade_ibox3 { x: pt(x), y: pt(y), z: pt(0.0) },
        speed: pt(1.0),
        yaw: pt(yaw),
        pitch: pt(0.0),
    };
    intervade_secondary {
        kind: intervade_secondary_kind::INTERVADE_SECONDARY_RANDOM as u32,
        radius: 0.3,
        data: intervade_secondary_data { random: intervade_random_mover { state, limits: limits(), dt: 0.125 } },
    }
}

/// The default settings, made cheap enough for Miri: bisect with 3 steps, grid 3, 4 slices.
fn config() -> intervade_config {
    let mut c = core::mem::MaybeUninit::uninit();
    assert_eq!(intervade_config_default(c.as_mut_ptr(), null_mut()), INTERVADE_STATUS_OK);
    // SAFETY: written by intervade_config_default (status OK).
    let mut c = unsafe { c.assume_init() };
    c.horizon = 0.5;
    c.steps = [3; 3];
    c.grid = 3;
    c.max_slices = 4;
    c
}

/// Caller-provided workspace memory (16-byte aligned, zeroed).
struct Memory {
    bytes: Vec<u128>,
    ws: *mut intervade_workspace,
}

fn workspace(max_secondaries: usize, max_boxes: usize) -> Memory {
    let size = intervade_workspace_size(max_secondaries, max_boxes);
    let mut bytes = vec![0u128; size.div_ceil(16)];
    let mut ws = null_mut();
    let mut e = new_error();
    let st = intervade_workspace_init(bytes.as_mut_ptr().cast(), size, max_secondaries, max_boxes, &mut ws, &mut e);
    assert_eq!(st, INTERVADE_STATUS_OK, "{} {}", text(&e.field), text(&e.reason));
    Memory { bytes, ws }
}

/// The robot at the origin heading +x at 1 m/s, a pillar ahead (straight on collides), a
/// mover off to the side; the preferred command is full speed straight ahead.
fn blocked() -> ([intervade_secondary; 2], intervade_command) {
    ([sphere(1.2, 0.0, 0.3), mover(-1.0, 2.5, 0.0)], intervade_command { speed: 2.0, yaw: 0.0, pitch: 0.0 })
}

/// Prefers fast and straight ahead: into the pillar, so that any candidate wrongly taken
/// as free wins.
fn into_the_pillar(c: &intervade_command) -> f64 {
    -c.speed + 4.0 * c.yaw.abs()
}

extern "C" fn plain_cost(c: *const intervade_command, _: *mut c_void) -> f64 {
    // SAFETY: the library passes a valid command for the duration of the call.
    into_the_pillar(unsafe { &*c })
}

/// The decision of `blocked()` on a fresh workspace with `plain_cost`, nobody else around.
fn reference() -> intervade_decision {
    let m = workspace(2, 0);
    let (around, preferred) = blocked();
    let mut d = core::mem::MaybeUninit::uninit();
    let mut e = new_error();
    let st = intervade_decide_with_cost(
        &agent(),
        &preferred,
        around.as_ptr(),
        2,
        &config(),
        m.ws,
        Some(plain_cost),
        null_mut(),
        d.as_mut_ptr(),
        &mut e,
    );
    assert_eq!(st, INTERVADE_STATUS_OK, "{} {}", text(&e.field), text(&e.reason));
    // SAFETY: written by intervade_decide_with_cost (status OK).
    unsafe { d.assume_init() }
}

/// A proved-free decision's command passes the sound interval test against every
/// secondary (a false proof would not).
fn confirm(d: &intervade_decision, around: &[intervade_secondary]) {
    assert!(d.proved_free, "the scene has proved-free commands");
    let c = d.command;
    let point = intervade_command_box { speed: pt(c.speed), yaw: pt(c.yaw), pitch: pt(c.pitch) };
    for (j, s) in around.iter().enumerate() {
        let mut t = intervade_inclusion::INTERVADE_INCLUSION_UNDECIDED;
        assert_eq!(
            intervade_test_box_secondary(&agent(), &point, s, &config(), &mut t, null_mut()),
            INTERVADE_STATUS_OK
        );
        assert_eq!(t, intervade_inclusion::INTERVADE_INCLUSION_FREE, "secondary {j}: {c:?} is not free");
    }
}

// --- Re-entrancy ---------------------------------------------------------------------------

/// What the re-entrant callback does on its first call, and what it saw.
struct Reenter {
    ws: *mut intervade_workspace,
    calls: usize,
    decide: Option<(intervade_status, String, String)>,
    result: Option<intervade_status>,
    init: Option<intervade_status>,
    memory: *mut c_void,
    size: usize,
}

extern "C" fn reentrant_cost(c: *const intervade_command, user_data: *mut c_void) -> f64 {
    // SAFETY: `user_data` is the test's `Reenter`, alive for the call; `c` is valid.
    let (r, c) = unsafe { (&mut *user_data.cast::<Reenter>(), &*c) };
    r.calls += 1;
    if r.calls == 1 {
        // Decide something else on the same workspace: nobody near, all of U free. Before
        // the fix this rewrote the results the outer call was iterating over, and the outer
        // call then took commands into the pillar as proved free.
        let far = [sphere(100.0, 100.0, 0.3)];
        let preferred = intervade_command { speed: 2.0, yaw: 0.0, pitch: 0.0 };
        let mut d = core::mem::MaybeUninit::uninit();
        let mut e = new_error();
        let st = intervade_decide(&agent(), &preferred, far.as_ptr(), 1, &config(), r.ws, d.as_mut_ptr(), &mut e);
        r.decide = Some((st, text(&e.field), text(&e.reason)));
        let mut out = core::mem::MaybeUninit::uninit();
        r.result = Some(intervade_workspace_result(r.ws, 0, out.as_mut_ptr(), null_mut()));
        let mut ws = null_mut();
        r.init = Some(intervade_workspace_init(r.memory, r.size, 2, 0, &mut ws, null_mut()));
    }
    into_the_pillar(c)
}

#[test]
fn a_cost_callback_deciding_on_its_own_workspace_is_refused() {
    let m = workspace(2, 0);
    let size = intervade_workspace_size(2, 0);
    let (around, preferred) = blocked();
    let mut r = Reenter { ws: m.ws, calls: 0, decide: None, result: None, init: None, memory: m.ws.cast(), size };
    let mut d = core::mem::MaybeUninit::uninit();
    let mut e = new_error();
    let st = intervade_decide_with_cost(
        &agent(),
        &preferred,
        around.as_ptr(),
        2,
        &config(),
        m.ws,
        Some(reentrant_cost),
        (&mut r as *mut Reenter).cast(),
        d.as_mut_ptr(),
        &mut e,
    );
    assert_eq!(st, INTERVADE_STATUS_OK, "{} {}", text(&e.field), text(&e.reason));
    // SAFETY: written by intervade_decide_with_cost (status OK).
    let d = unsafe { d.assume_init() };
    assert!(r.calls > 0, "the callback ran");
    let (st, field, reason) = r.decide.clone().expect("the callback tried the inner call");
    assert_eq!((st, field.as_str()), (INTERVADE_STATUS_BUSY, "workspace"), "{reason}");
    assert!(reason.contains("in use"), "{reason}");
    assert_eq!(r.result, Some(INTERVADE_STATUS_BUSY), "reading a result of the workspace in use");
    assert_eq!(r.init, Some(INTERVADE_STATUS_BUSY), "re-initialising the workspace in use");
    // The outer call decided as it does with nobody calling back, and its proof holds.
    assert_eq!(d, reference());
    confirm(&d, &around);
    // The workspace is free again, and holds the outer call's results.
    let mut out = core::mem::MaybeUninit::uninit();
    assert_eq!(intervade_workspace_result(m.ws, 1, out.as_mut_ptr(), null_mut()), INTERVADE_STATUS_OK);
    let mut d2 = core::mem::MaybeUninit::uninit();
    let st = intervade_decide(&agent(), &preferred, around.as_ptr(), 2, &config(), m.ws, d2.as_mut_ptr(), null_mut());
    assert_eq!(st, INTERVADE_STATUS_OK);
}

// --- Threads -------------------------------------------------------------------------------

#[derive(Clone, Copy)]
struct SendPtr(*mut intervade_workspace);
// SAFETY (of the test's sharing): the library's busy flag is what is under test; every
// access goes through the ABI.
unsafe impl Send for SendPtr {}
unsafe impl Sync for SendPtr {}

impl SendPtr {
    /// The pointer (a method, so that closures capture the whole `SendPtr`).
    fn get(self) -> *mut intervade_workspace {
        self.0
    }
}

/// While the first call is in progress (inside its cost callback), a second thread calls
/// `intervade_decide`, `intervade_workspace_result` and `intervade_workspace_init` on the
/// same workspace and waits for them: deterministic, no timing involved.
struct Blocker {
    ws: SendPtr,
    size: usize,
    calls: usize,
    seen: Option<[intervade_status; 3]>,
    field: String,
}

extern "C" fn blocking_cost(c: *const intervade_command, user_data: *mut c_void) -> f64 {
    // SAFETY: `user_data` is the test's `Blocker`, alive for the call; `c` is valid.
    let (b, c) = unsafe { (&mut *user_data.cast::<Blocker>(), &*c) };
    b.calls += 1;
    if b.calls == 1 {
        let (ws, size) = (b.ws, b.size);
        let (seen, field) = std::thread::scope(|s| {
            s.spawn(move || {
                let ws = ws.get();
                let (around, preferred) = blocked();
                let mut d = core::mem::MaybeUninit::uninit();
                let mut e = new_error();
                let decide =
                    intervade_decide(&agent(), &preferred, around.as_ptr(), 2, &config(), ws, d.as_mut_ptr(), &mut e);
                let mut out = core::mem::MaybeUninit::uninit();
                let result = intervade_workspace_result(ws, 0, out.as_mut_ptr(), null_mut());
                let mut h = null_mut();
                let init = intervade_workspace_init(ws.cast(), size, 2, 0, &mut h, null_mut());
                ([decide, result, init], text(&e.field))
            })
            .join()
            .unwrap()
        });
        b.seen = Some(seen);
        b.field = field;
    }
    into_the_pillar(c)
}

#[test]
fn a_second_thread_on_a_workspace_in_use_is_refused() {
    let m = workspace(2, 0);
    let (around, preferred) = blocked();
    let mut b =
        Blocker { ws: SendPtr(m.ws), size: intervade_workspace_size(2, 0), calls: 0, seen: None, field: String::new() };
    let mut d = core::mem::MaybeUninit::uninit();
    let st = intervade_decide_with_cost(
        &agent(),
        &preferred,
        around.as_ptr(),
        2,
        &config(),
        m.ws,
        Some(blocking_cost),
        (&mut b as *mut Blocker).cast(),
        d.as_mut_ptr(),
        null_mut(),
    );
    assert_eq!(st, INTERVADE_STATUS_OK);
    assert_eq!(b.seen, Some([INTERVADE_STATUS_BUSY; 3]), "every call of the other thread is refused");
    assert_eq!(b.field, "workspace");
    // SAFETY: written by intervade_decide_with_cost (status OK).
    let d = unsafe { d.assume_init() };
    assert_eq!(d, reference());
    confirm(&d, &around);
}

/// Two threads hammer one workspace: every call is served or refused as busy, and every
/// served decision is the one a lone call makes (no torn workspace). Miri checks the
/// accesses for data races.
#[test]
fn two_threads_on_one_workspace_are_served_or_refused_never_torn() {
    let m = workspace(2, 0);
    let want = reference();
    let rounds = if cfg!(miri) { 2 } else { 200 };
    let ws = SendPtr(m.ws);
    let (served, busy) = std::thread::scope(|s| {
        let worker = || {
            let (mut served, mut busy) = (0, 0);
            for _ in 0..rounds {
                let (around, preferred) = blocked();
                let mut d = core::mem::MaybeUninit::uninit();
                let mut e = new_error();
                let st = intervade_decide_with_cost(
                    &agent(),
                    &preferred,
                    around.as_ptr(),
                    2,
                    &config(),
                    ws.get(),
                    Some(plain_cost),
                    null_mut(),
                    d.as_mut_ptr(),
                    &mut e,
                );
                match st {
                    INTERVADE_STATUS_OK => {
                        // SAFETY: written by the call (status OK).
                        assert_eq!(unsafe { d.assume_init() }, want);
                        served += 1;
                    }
                    INTERVADE_STATUS_BUSY => {
                        assert_eq!(text(&e.field), "workspace");
                        busy += 1;
                    }
                    other => panic!("{other:?}: {} {}", text(&e.field), text(&e.reason)),
                }
            }
            (served, busy)
        };
        let a = s.spawn(worker);
        let b = s.spawn(worker);
        let (a, b) = (a.join().unwrap(), b.join().unwrap());
        (a.0 + b.0, a.1 + b.1)
    });
    println!("{served} served, {busy} refused as busy");
    assert_eq!(served + busy, 2 * rounds);
    // The contract: every call is served (with the reference answer) or refused as busy,
    // never torn. How many of each depends on the scheduler; at least the first call is served.
    assert!(served >= 1, "a call is served whenever no other is in progress");
}

// --- Scribbled workspaces ------------------------------------------------------------------

/// Bytes the caller wrote over its workspace memory (against the contract) are reported or
/// overwritten, never read as Rust values: the header is checked (magic and a seal over the
/// capacities), the regions a decision uses are rewritten before it reads them, and the
/// results are kept as plain integers, checked when read.
#[test]
fn a_scribbled_workspace_is_reported_never_read_as_rust_values() {
    let patterns: &[u8] = &[0x00, 0x01, 0x02, 0xFF, 0x5A];
    let (around, preferred) = blocked();
    for &p in patterns {
        // The whole memory: not a workspace.
        let m = workspace(2, 4);
        let bytes = m.bytes.len() * 16;
        // SAFETY: the test's own buffer, `bytes` long.
        unsafe { core::ptr::write_bytes(m.ws.cast::<u8>(), p, bytes) };
        let mut d = core::mem::MaybeUninit::uninit();
        let mut e = new_error();
        let st = intervade_decide(&agent(), &preferred, around.as_ptr(), 2, &config(), m.ws, d.as_mut_ptr(), &mut e);
        assert_eq!((st, text(&e.field).as_str()), (INTERVADE_STATUS_BAD_WORKSPACE, "workspace"), "pattern {p:#x}");
        let mut out = core::mem::MaybeUninit::uninit();
        assert_eq!(intervade_workspace_result(m.ws, 0, out.as_mut_ptr(), null_mut()), INTERVADE_STATUS_BAD_WORKSPACE);
        let mut b = core::mem::MaybeUninit::uninit();
        assert_eq!(intervade_workspace_free_box(m.ws, 0, b.as_mut_ptr(), null_mut()), INTERVADE_STATUS_BAD_WORKSPACE);

        // Everything but the header, before and after a decision: decisions are unaffected,
        // results are either the decision's or reported as overwritten.
        let m = workspace(2, 4);
        // The header lies within the first INTERVADE_WORKSPACE_HEADER_BYTES.
        let header = INTERVADE_WORKSPACE_HEADER_BYTES;
        let scribble = |m: &Memory| {
            // SAFETY: the test's own buffer; its first `header` bytes are kept.
            unsafe {
                let base = m.ws.cast::<u8>();
                core::ptr::write_bytes(base.add(header), p, intervade_workspace_size(2, 4) - header);
            }
        };
        scribble(&m);
        let st = intervade_decide(&agent(), &preferred, around.as_ptr(), 2, &config(), m.ws, d.as_mut_ptr(), &mut e);
        assert_eq!(st, INTERVADE_STATUS_OK, "pattern {p:#x}: {} {}", text(&e.field), text(&e.reason));
        scribble(&m);
        for j in 0..2 {
            let mut out = core::mem::MaybeUninit::<intervade_secondary_result>::uninit();
            let st = intervade_workspace_result(m.ws, j, out.as_mut_ptr(), &mut e);
            assert!(
                st == INTERVADE_STATUS_OK || (st == INTERVADE_STATUS_BAD_WORKSPACE && text(&e.field) == "workspace"),
                "pattern {p:#x}: {st:?}"
            );
        }
    }
}
