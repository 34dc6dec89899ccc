//! The allocation-free part of the C ABI on raw bytes: the workspace's set-up, the decision
//! (with and without a cost callback, which may return anything or call the library back),
//! the results it leaves in the workspace, the inclusion tests and the helpers around them.

use crate::raw::{c_str, status_of, trace, Errors, Input, Raw, Twist};
use core::ffi::c_void;
use core::mem::{offset_of, size_of};
use intervade_c::*;
use intervade_status::*;

/// The workspace's secondaries: a decision on more is refused (`INTERVADE_STATUS_CAPACITY`).
pub const MAX_SECONDARIES: usize = 8;
/// Most waypoints behind a raw `intervade_waypoints` whose pointer is set to a real array
/// (a longer `len` gets NULL: the array must be as long as `len` says).
pub const MAX_POINTS: usize = 16;
/// Most paving boxes a decision tests here (`config.paving_max_boxes` within its bound is
/// reduced modulo this plus one, so an input stays well under the 1 s timeout).
pub const MAX_PAVING_BOXES: usize = 1024;

/// One input of the allocation-free part (after the three header bytes).
pub fn run(inp: &mut Input, errors: &mut Errors) {
    let fill = errors.fill();
    let (_memory, ws, max_boxes) = workspace(inp, errors);

    // The structs of a decision, raw; pointer members only set (a real array, NULL, misaligned).
    let agent = inp.one::<intervade_agent>();
    let preferred = inp.one::<intervade_command>();
    let mut config = inp.one::<intervade_config>();
    bound_work(&mut config);
    let len = usize::from(inp.byte());
    let given = len.min(MAX_SECONDARIES);
    let size = size_of::<intervade_secondary>();
    let mut secondaries = Raw::new(size, len.max(1), 0);
    secondaries.fill_from(inp.take(given * size));
    let (_points, bad_points) = fix_waypoints(inp, &mut secondaries, given);

    // The decision.
    let cost_mode = inp.byte() % 5;
    let mut cost = CostData::new(cost_mode, inp.f64(), ws);
    let twist = Twist::from_byte(inp.byte());
    let mut out = Raw::of::<intervade_decision>(fill);
    let (a, p, s, c) = (agent.arg(twist, 0), preferred.arg(twist, 1), secondaries.arg(twist, 2), config.arg(twist, 3));
    let w = twist.apply(ws.cast_const(), 4).cast_mut();
    let d = out.arg_mut(twist, 5);
    let e = errors.ptr();
    let (what, status) = match cost_mode {
        0 => ("intervade_decide", intervade_decide(a, p, s, len, c, w, d, e)),
        1 => (
            "intervade_decide_with_cost (NULL cost)",
            intervade_decide_with_cost(a, p, s, len, c, w, None, core::ptr::null_mut(), d, e),
        ),
        _ => {
            let user = (&mut cost as *mut CostData).cast::<c_void>();
            ("intervade_decide_with_cost", intervade_decide_with_cost(a, p, s, len, c, w, Some(cost_fn), user, d, e))
        }
    };
    let required: &[usize] = if len > 0 { &[0, 1, 2, 3, 4, 5] } else { &[0, 1, 3, 4, 5] };
    let refused = twist.hits(required) || len > MAX_SECONDARIES || bad_points[..given].iter().any(|&b| b);
    let decided = errors.check_twisted(what, status, refused) == INTERVADE_STATUS_OK;
    cost.verify();
    let decision = decided.then(|| {
        // SAFETY: written by the library (a valid `intervade_decision`).
        let d = unsafe { *out.ptr::<intervade_decision>() };
        check_decision(&d, &config, max_boxes);
        d
    });

    // What the decision left in the workspace: every secondary's result (pieces included),
    // then one index, in range or not.
    if let Some(d) = &decision {
        for j in 0..len {
            let r = workspace_result(errors, ws, j, fill)
                .unwrap_or_else(|| panic!("intervade_workspace_result {j} of {len}"));
            check_result(&r, j, d, &config);
        }
    }
    let index = usize::from(inp.byte()) % (len + 2);
    let r = workspace_result(errors, ws, index, fill);
    assert_eq!(r.is_some(), decision.is_some() && index < len, "intervade_workspace_result {index} of {len}");
    let free_boxes = decision.map_or(0, |d| d.free_boxes);
    let index = usize::from(inp.byte()) % (free_boxes + 2);
    let mut b = Raw::of::<intervade_command_box>(fill);
    let e = errors.ptr();
    let st = errors.check("intervade_workspace_free_box", intervade_workspace_free_box(ws, index, b.mut_ptr(), e));
    if index < free_boxes {
        assert_eq!(st, INTERVADE_STATUS_OK, "intervade_workspace_free_box {index} of {free_boxes}");
        // SAFETY: written by the library (doubles).
        let b = unsafe { *b.ptr::<intervade_command_box>() };
        let u = decision.map(|d| d.admissible).unwrap_or_default();
        assert!(inside(&b, &u), "free box {b:?} outside U {u:?}");
    } else {
        assert_eq!(st, INTERVADE_STATUS_OUT_OF_RANGE, "intervade_workspace_free_box {index} of {free_boxes}");
    }

    // The inclusion tests: the agent, a raw command box, the first secondary, the config.
    let commands = inp.one::<intervade_command_box>();
    let twist = Twist::from_byte(inp.byte());
    let mut t = Raw::of::<intervade_inclusion>(fill);
    let st = intervade_test_box_secondary(
        agent.arg(twist, 0),
        commands.arg(twist, 1),
        secondaries.arg(twist, 2),
        config.arg(twist, 3),
        t.arg_mut(twist, 4),
        errors.ptr(),
    );
    let refused = twist.hits(&[0, 1, 2, 3, 4]) || bad_points[0];
    inclusion(errors.check_twisted("intervade_test_box_secondary", st, refused), &t);
    let sectors = inp.raw(size_of::<intervade_sector>(), 2);
    let twist = Twist::from_byte(inp.byte());
    let primary = twist.apply(sectors.at::<intervade_sector>(0), 0);
    let secondary = twist.apply(sectors.at::<intervade_sector>(1), 1);
    let mut t = Raw::of::<intervade_inclusion>(fill);
    let st = intervade_test_sector_sector(primary, secondary, t.arg_mut(twist, 2), errors.ptr());
    inclusion(errors.check_twisted("intervade_test_sector_sector", st, twist.hits(&[0, 1, 2])), &t);

    // The helpers of a decision loop.
    let dt = inp.f64();
    admissible(errors, &agent, dt, Twist::from_byte(inp.byte()), None);
    if let Some(d) = &decision {
        // The decision's U is the one of its agent and dt.
        let dt: f64 = config.read(offset_of!(intervade_config, dt));
        admissible(errors, &agent, dt, Twist::default(), Some(&d.admissible));
    }
    let twist = Twist::from_byte(inp.byte());
    let mut v = Raw::of::<intervade_vec3>(fill);
    let st = intervade_command_velocity(preferred.arg(twist, 0), v.arg_mut(twist, 1), errors.ptr());
    if errors.check_twisted("intervade_command_velocity", st, twist.hits(&[0, 1])) == INTERVADE_STATUS_OK {
        // SAFETY: written by the library (doubles).
        let v = unsafe { *v.ptr::<intervade_vec3>() };
        assert!(v.x.is_finite() && v.y.is_finite() && v.z.is_finite(), "intervade_command_velocity: {v:?}");
    }
    let (from, goal, speed_max, dt) = (inp.vec3(), inp.vec3(), inp.f64(), inp.f64());
    let twist = Twist::from_byte(inp.byte());
    let mut c = Raw::of::<intervade_command>(fill);
    let st = intervade_command_toward(from, goal, speed_max, dt, c.arg_mut(twist, 0), errors.ptr());
    if errors.check_twisted("intervade_command_toward", st, twist.on(0)) == INTERVADE_STATUS_OK {
        // SAFETY: written by the library (doubles).
        let c = unsafe { *c.ptr::<intervade_command>() };
        assert!(finite_command(&c), "intervade_command_toward: {c:?}");
        // Up to speed_max, within rounding (also for a subnormal way to the goal since
        // `Command::toward` scales it up: `toward_a_subnormal_distance_keeps_the_speed_limit`),
        // with an absolute slack below the least normal double for a subnormal speed_max.
        let most = speed_max * (1.0 + 1e-12) + f64::MIN_POSITIVE;
        assert!(
            c.speed >= 0.0 && c.speed <= most,
            "intervade_command_toward({from:?}, {goal:?}, {speed_max:e}, {dt:e}): {c:?}"
        );
    }

    // Functions of plain numbers.
    let (n, b) = (inp.u64() as usize, inp.u64() as usize);
    let size = intervade_workspace_size(n, b);
    let expected = if n <= INTERVADE_MAX_SECONDARIES && b <= INTERVADE_MAX_BOXES {
        INTERVADE_WORKSPACE_HEADER_BYTES
            + n * INTERVADE_WORKSPACE_BYTES_PER_SECONDARY
            + b * INTERVADE_WORKSPACE_BYTES_PER_BOX
    } else {
        0
    };
    assert_eq!(size, expected, "intervade_workspace_size({n}, {b})");
    let code = inp.i32();
    let name = c_str(intervade_status_name(code), "intervade_status_name");
    let known = usize::try_from(code).ok().and_then(|k| intervade_status::ALL.get(k));
    assert_eq!(name, known.map_or("INTERVADE_STATUS_UNKNOWN", |s| s.name().to_str().unwrap()));
    let name = c_str(intervade_inclusion_name(code), "intervade_inclusion_name");
    assert_eq!(name, ["0", "1", "[0,1]"].get(usize::try_from(code).unwrap_or(9)).copied().unwrap_or("?"));
    c_str(intervade_version(), "intervade_version");
}

/// A workspace for [`MAX_SECONDARIES`] secondaries and `16·byte` boxes, after one set-up that
/// must fail when the input says so (a byte from 0xE0: one wrong argument).
fn workspace(inp: &mut Input, errors: &mut Errors) -> (Vec<u128>, *mut intervade_workspace, usize) {
    let max_boxes = usize::from(inp.byte()) * 16;
    let size = intervade_workspace_size(MAX_SECONDARIES, max_boxes);
    let mut memory = vec![0u128; size.div_ceil(16) + 1];
    let base = memory.as_mut_ptr().cast::<c_void>();
    let mut out = Raw::of::<*mut intervade_workspace>(errors.fill());
    let wrong = inp.byte();
    if wrong >= 0xE0 {
        let (mut m, mut s, mut n, mut o) = (base, size, MAX_SECONDARIES, out.mut_ptr::<*mut intervade_workspace>());
        let expected = match wrong % 6 {
            0 => {
                s -= 1;
                INTERVADE_STATUS_CAPACITY
            }
            1 => {
                m = core::ptr::null_mut();
                INTERVADE_STATUS_NULL_POINTER
            }
            2 => {
                m = m.cast::<u8>().wrapping_add(8).cast();
                INTERVADE_STATUS_MISALIGNED
            }
            3 => {
                o = core::ptr::null_mut();
                INTERVADE_STATUS_NULL_POINTER
            }
            4 => {
                n = INTERVADE_MAX_SECONDARIES + 1;
                INTERVADE_STATUS_INVALID_ARGUMENT
            }
            _ => {
                o = o.cast::<u8>().wrapping_add(1).cast();
                INTERVADE_STATUS_MISALIGNED
            }
        };
        let e = errors.ptr();
        let st = errors.check("intervade_workspace_init (wrong)", intervade_workspace_init(m, s, n, max_boxes, o, e));
        assert_eq!(st, expected, "intervade_workspace_init, case {}", wrong % 6);
    }
    let st = intervade_workspace_init(base, size, MAX_SECONDARIES, max_boxes, out.mut_ptr(), errors.ptr());
    assert_eq!(errors.check("intervade_workspace_init", st), INTERVADE_STATUS_OK);
    let ws: *mut intervade_workspace = out.read(0);
    assert_eq!(ws.cast::<c_void>(), base, "the handle is the memory");
    (memory, ws, max_boxes)
}

/// Keeps the decision's work bounded: `paving_max_boxes` within its bound, reduced modulo
/// `MAX_PAVING_BOXES + 1` (beyond the bound it stays, for the error). The other counts are
/// bounded by the ABI itself (steps 64, grid 16, slices 32) and stay as they are.
fn bound_work(config: &mut Raw) {
    let at = offset_of!(intervade_config, paving_max_boxes);
    let n: usize = config.read(at);
    if n <= INTERVADE_MAX_BOXES {
        config.write(at, n % (MAX_PAVING_BOXES + 1));
    }
}

/// The one exception to raw bytes: the `points` member of each waypoints secondary among the
/// first `given` is set, by a byte of the input, to an array of `len` raw waypoints (when
/// `len <= MAX_POINTS`), to that array plus one byte (misaligned), or to NULL. Returns the
/// arrays (to keep alive) and, per secondary, whether its pointer must be refused (NULL or
/// misaligned with `len > 0`).
fn fix_waypoints(inp: &mut Input, secondaries: &mut Raw, given: usize) -> (Vec<Raw>, [bool; MAX_SECONDARIES + 1]) {
    let size = size_of::<intervade_secondary>();
    let points_at = offset_of!(intervade_secondary, data) + offset_of!(intervade_waypoints, points);
    let len_at = offset_of!(intervade_secondary, data) + offset_of!(intervade_waypoints, len);
    let (mut arrays, mut bad) = (Vec::new(), [false; MAX_SECONDARIES + 1]);
    for (k, bad) in bad.iter_mut().enumerate().take(given) {
        let kind: u32 = secondaries.read(k * size + offset_of!(intervade_secondary, kind));
        if kind != intervade_secondary_kind::INTERVADE_SECONDARY_WAYPOINTS as u32 {
            continue;
        }
        let len: usize = secondaries.read(k * size + len_at);
        let choice = inp.byte();
        let p: *const intervade_waypoint = if len <= MAX_POINTS && choice < 0xF0 {
            let array = inp.raw(size_of::<intervade_waypoint>(), len);
            let p = if choice < 0xE0 { array.ptr() } else { array.ptr::<u8>().wrapping_add(1).cast() };
            *bad = choice >= 0xE0 && len > 0;
            arrays.push(array);
            p
        } else {
            *bad = len > 0;
            core::ptr::null()
        };
        secondaries.write(k * size + points_at, p);
    }
    (arrays, bad)
}

/// What a cost callback does (`cost_mode` 2, 3, 4): a cost from the command and a raw
/// weight; the raw weight itself (NaN, infinities); or a call back into the library on the
/// workspace in use, which must be refused with `INTERVADE_STATUS_BUSY`.
struct CostData {
    mode: u8,
    weight: f64,
    ws: *mut intervade_workspace,
    calls: usize,
    failure: Option<String>,
}

impl CostData {
    fn new(mode: u8, weight: f64, ws: *mut intervade_workspace) -> Self {
        Self { mode, weight, ws, calls: 0, failure: None }
    }

    fn verify(&self) {
        if trace() && self.mode >= 2 {
            eprintln!("c_abi: cost callback (mode {}): {} calls", self.mode, self.calls);
        }
        if let Some(f) = &self.failure {
            panic!("cost callback: {f}");
        }
    }
}

unsafe extern "C" fn cost_fn(command: *const intervade_command, user: *mut c_void) -> f64 {
    // SAFETY: `user` is the `CostData` of the call in progress, which only this callback uses.
    let data = unsafe { &mut *user.cast::<CostData>() };
    data.calls += 1;
    if command.is_null() || !command.is_aligned() {
        data.failure = Some(format!("command pointer {command:?}"));
        return 0.0;
    }
    // SAFETY: non-NULL, aligned, a candidate command of the library (doubles).
    let c = unsafe { *command };
    if !finite_command(&c) {
        data.failure = Some(format!("a candidate that is not finite: {c:?}"));
    }
    match data.mode {
        2 => data.weight * c.speed - c.yaw * c.pitch,
        3 => data.weight,
        _ => {
            if data.calls <= 4 {
                let st = reentrant(data.ws);
                if st != INTERVADE_STATUS_BUSY {
                    data.failure = Some(format!("a call on the workspace in use returned {st:?}, not BUSY"));
                }
            }
            c.speed
        }
    }
}

/// `intervade_decide` with valid inputs on `ws`, from inside a cost callback on it.
fn reentrant(ws: *mut intervade_workspace) -> intervade_status {
    let mut config = core::mem::MaybeUninit::<intervade_config>::uninit();
    assert_eq!(intervade_config_default(config.as_mut_ptr(), core::ptr::null_mut()), INTERVADE_STATUS_OK);
    let limits = intervade_limits {
        speed_min: 0.0,
        speed_max: 2.0,
        accel_max: 4.0,
        yaw_rate_max: 1.5,
        pitch_rate_max: 0.5,
        pitch_max: 0.5,
    };
    let state = intervade_agent_state { position: intervade_vec3::default(), speed: 1.0, yaw: 0.0, pitch: 0.0 };
    let agent = intervade_agent { state, limits, radius: 0.5 };
    let preferred = intervade_command { speed: 1.0, yaw: 0.0, pitch: 0.0 };
    let mut d = core::mem::MaybeUninit::<intervade_decision>::uninit();
    let mut e = core::mem::MaybeUninit::<intervade_error>::uninit();
    let st =
        intervade_decide(&agent, &preferred, core::ptr::null(), 0, config.as_ptr(), ws, d.as_mut_ptr(), e.as_mut_ptr());
    // SAFETY: the library wrote the error struct (its status first).
    let written = unsafe { core::ptr::addr_of!((*e.as_ptr()).status).cast::<i32>().read() };
    status_of(written, "intervade_decide (re-entrant)");
    st
}

/// Checks a successful decision: finite numbers, the command inside the admissible box `U`,
/// flags that agree.
fn check_decision(d: &intervade_decision, config: &Raw, max_boxes: usize) {
    let u = &d.admissible;
    let dims = [u.speed, u.yaw, u.pitch];
    assert!(dims.iter().all(|i| i.lo.is_finite() && i.hi.is_finite() && i.lo <= i.hi), "U {u:?}");
    assert!(finite_command(&d.command), "decision {d:?}");
    let c = &d.command;
    let inside_u = [c.speed, c.yaw, c.pitch].iter().zip(dims).all(|(&x, i)| i.lo <= x && x <= i.hi);
    assert!(inside_u, "the command {c:?} lies outside U {u:?}");
    assert!(!(d.proved_free && d.fallback_used), "proved free and a fallback: {d:?}");
    assert!(!d.preferred_free || d.proved_free, "preferred free but not proved free: {d:?}");
    let method: u32 = config.read(offset_of!(intervade_config, method));
    let paving = method == intervade_method::INTERVADE_METHOD_PAVING as u32;
    assert!(!d.has_paving || paving, "paving counts for method {method}: {d:?}");
    assert!(d.free_boxes <= max_boxes, "{} free boxes in a workspace of {max_boxes}", d.free_boxes);
    if d.has_paving {
        assert_eq!(d.paving.free, d.free_boxes, "paving counts {d:?}");
    }
}

fn admissible(errors: &mut Errors, agent: &Raw, dt: f64, twist: Twist, expected: Option<&intervade_command_box>) {
    let mut u = Raw::of::<intervade_command_box>(errors.fill());
    let st = intervade_admissible(agent.arg(twist, 0), dt, u.arg_mut(twist, 1), errors.ptr());
    let st = errors.check_twisted("intervade_admissible", st, twist.hits(&[0, 1]));
    if expected.is_some() {
        assert_eq!(st, INTERVADE_STATUS_OK, "intervade_admissible with the decision's agent and dt");
    }
    if st == INTERVADE_STATUS_OK {
        // SAFETY: written by the library (doubles).
        let u = unsafe { *u.ptr::<intervade_command_box>() };
        let dims = [u.speed, u.yaw, u.pitch];
        assert!(
            dims.iter().all(|i| i.lo.is_finite() && i.hi.is_finite() && i.lo <= i.hi),
            "intervade_admissible {u:?}"
        );
        if let Some(e) = expected {
            assert_eq!(&u, e, "intervade_admissible and the decision's U");
        }
    }
}

/// `intervade_workspace_result(ws, index)`: the result if the call succeeded, else `None`
/// (`INTERVADE_STATUS_OUT_OF_RANGE`, the only other outcome on a valid workspace).
fn workspace_result(errors: &mut Errors, ws: *mut intervade_workspace, index: usize, fill: u8) -> Option<Raw> {
    let mut r = Raw::of::<intervade_secondary_result>(fill);
    let e = errors.ptr();
    let st = errors.check("intervade_workspace_result", intervade_workspace_result(ws, index, r.mut_ptr(), e));
    if st != INTERVADE_STATUS_OK {
        assert_eq!(st, INTERVADE_STATUS_OUT_OF_RANGE, "intervade_workspace_result {index}");
        return None;
    }
    let test: i32 = r.read(offset_of!(intervade_secondary_result, test));
    let has_box: u8 = r.read(offset_of!(intervade_secondary_result, has_collision_box));
    assert!((0..=2).contains(&test) && has_box <= 1, "intervade_workspace_result: test {test}, box {has_box}");
    Some(r)
}

/// Secondary `j`'s result of decision `d` holds together: at most `INTERVADE_MAX_PIECES`
/// pieces, set exactly when its collision box is, each inside that box and `U`; a command
/// proved free (not by the fast path, which reports all of `U` as the box) lies in none of
/// them, unless bisect's refinement (`config.refine`) tested it alone.
fn check_result(r: &Raw, j: usize, d: &intervade_decision, config: &Raw) {
    // SAFETY: written by the library (`has_collision_box` checked to be 0 or 1 above).
    let r = unsafe { *r.ptr::<intervade_secondary_result>() };
    let n = r.piece_count;
    assert!(n <= INTERVADE_MAX_PIECES, "secondary {j}: {n} pieces");
    assert_eq!(r.has_collision_box, n > 0, "secondary {j}: a collision box iff pieces ({n})");
    let u = &d.admissible;
    if r.has_collision_box {
        assert!(inside(&r.collision_box, u), "secondary {j}: collision box {:?} outside U {u:?}", r.collision_box);
    }
    let method: u32 = config.read(offset_of!(intervade_config, method));
    let refine: u32 = config.read(offset_of!(intervade_config, refine));
    let refined = refine == 1 && method == intervade_method::INTERVADE_METHOD_BISECT as u32;
    let c = &d.command;
    for p in &r.pieces[..n] {
        assert!(inside(p, &r.collision_box), "secondary {j}: piece {p:?} outside its box {:?}", r.collision_box);
        let holds =
            [(c.speed, p.speed), (c.yaw, p.yaw), (c.pitch, p.pitch)].iter().all(|(x, i)| i.lo <= *x && *x <= i.hi);
        assert!(
            !(d.proved_free && !d.preferred_free && !refined && holds),
            "secondary {j}: proved-free command {c:?} in the piece {p:?}"
        );
    }
}

/// A successful inclusion test wrote a defined `intervade_inclusion`.
fn inclusion(st: intervade_status, out: &Raw) {
    if st == INTERVADE_STATUS_OK {
        let v: i32 = out.read(0);
        assert!((0..=2).contains(&v), "inclusion value {v}");
    }
}

fn finite_command(c: &intervade_command) -> bool {
    c.speed.is_finite() && c.yaw.is_finite() && c.pitch.is_finite()
}

fn inside(b: &intervade_command_box, u: &intervade_command_box) -> bool {
    [(b.speed, u.speed), (b.yaw, u.yaw), (b.pitch, u.pitch)]
        .iter()
        .all(|(b, u)| u.lo <= b.lo && b.lo <= b.hi && b.hi <= u.hi)
}
