//! The swarm part of the C ABI on raw bytes (feature `swarm`): the façade's handle (settings,
//! agents, movers, obstacles, updates, up to three decisions and every decision read back)
//! and the per-robot handle (settings, target, its message, whom it waits for, up to three
//! decisions on raw messages, movers and obstacles).

use crate::raw::{Errors, Input, Raw, Twist};
use core::mem::{offset_of, size_of};
use intervade_c::swarm::*;
use intervade_c::*;
use intervade_status::*;

/// Most agents, movers (façade), messages and movers and obstacles (robot) of one input, and
/// most decisions: keeps an input well under the 1 s timeout.
pub const MAX_AGENTS: u8 = 8;
pub const MAX_MOVERS: u8 = 5;
pub const MAX_STEPS: u8 = 3;
/// Most waypoints of a waypoints mover.
const MAX_POINTS: u8 = 4;
/// Most secondaries read back per decision (`*_decision_against`), past the last one included.
const MAX_AGAINST: usize = 24;

/// The settings' work counts a decision gets at most (`bound_work`): bisections per
/// dimension, grid, time slices, paving boxes. With them, 8 agents packed among 4 random
/// movers, the most-clearance strategy and 3 decisions take about 0.3 s under
/// AddressSanitizer on a loaded 2-core machine (`C_ABI_WRITE_HEAVY`, see `seeds.rs`).
pub const MAX_STEPS_PER_DIM: usize = 4;
pub const MAX_GRID: usize = 3;
pub const MAX_TIME_SLICES: usize = 8;
pub const MAX_BOXES: usize = 64;

/// Reduces the raw settings' work counts that are within their bounds modulo one more than
/// the `MAX_*` above (a count beyond its bound stays, for the error). Whether anything changed.
fn bound_work(config: &mut Raw) -> bool {
    let mut changed = false;
    let mut reduce = |at: usize, bound: usize, keep: usize| {
        let n: usize = config.read(at);
        if n > keep && n <= bound {
            config.write(at, n % (keep + 1));
            changed = true;
        }
    };
    for d in 0..3 {
        reduce(offset_of!(intervade_swarm_config, interval.steps) + d * size_of::<usize>(), 64, MAX_STEPS_PER_DIM);
    }
    reduce(offset_of!(intervade_swarm_config, interval.grid), 16, MAX_GRID);
    reduce(offset_of!(intervade_swarm_config, interval.time_slices), 32, MAX_TIME_SLICES);
    reduce(offset_of!(intervade_swarm_config, interval.max_boxes), INTERVADE_MAX_BOXES, MAX_BOXES);
    changed
}

/// The ids of the façade's live members, and the last one it gave.
#[derive(Default)]
struct Ids {
    agents: Vec<u64>,
    others: Vec<u64>,
    last: Option<u64>,
}

impl Ids {
    /// A new id of the façade: never seen, greater than every earlier one.
    fn added(&mut self, id: u64, agent: bool, what: &str) {
        assert!(self.last.is_none_or(|l| id > l), "{what}: id {id} after {:?}", self.last);
        self.last = Some(id);
        if agent { &mut self.agents } else { &mut self.others }.push(id);
    }

    /// The id byte `b` picks: a known one, or one never given.
    fn pick(&self, b: u8) -> u64 {
        let all = self.agents.len() + self.others.len();
        match usize::from(b) % (all + 1) {
            k if k < self.agents.len() => self.agents[k],
            k if k < all => self.others[k - self.agents.len()],
            _ => self.last.map_or(0, |l| l.saturating_add(1 + u64::from(b))),
        }
    }

    fn remove(&mut self, id: u64) {
        self.agents.retain(|&a| a != id);
        self.others.retain(|&a| a != id);
    }

    fn live(&self, id: u64) -> bool {
        self.agents.contains(&id) || self.others.contains(&id)
    }
}

/// A successful decision of an agent: finite, its secondaries read back one by one.
fn check_agent_decision(
    what: &str,
    d: &intervade_agent_decision,
    errors: &mut Errors,
    against: impl Fn(usize, *mut u64, *mut i32, *mut intervade_error) -> intervade_status,
    known: impl Fn(u64) -> bool,
) {
    let c = &d.command;
    assert!(c.speed.is_finite() && c.yaw.is_finite() && c.pitch.is_finite(), "{what}: {d:?}");
    for k in 0..=d.against_count.min(MAX_AGAINST) {
        let (mut id, mut model) = (Raw::of::<u64>(errors.fill()), Raw::of::<i32>(errors.fill()));
        let e = errors.ptr();
        let st = errors.check(what, against(k, id.mut_ptr(), model.mut_ptr(), e));
        if k < d.against_count {
            assert_eq!(st, INTERVADE_STATUS_OK, "{what}: secondary {k} of {}", d.against_count);
            let (id, model): (u64, i32) = (id.read(0), model.read(0));
            assert!((0..=7).contains(&model), "{what}: secondary {k}: model {model}");
            assert!(known(id), "{what}: secondary {k} is {id}, which it was not given");
        } else {
            assert_eq!(st, INTERVADE_STATUS_OUT_OF_RANGE, "{what}: secondary {k} of {}", d.against_count);
        }
    }
}

/// A swarm from the raw settings (a handle or an error), freed; then one from the same
/// settings with their work bounded, returned (NULL if they are refused).
fn settings(inp: &mut Input, errors: &mut Errors, robot: Option<(u64, f64, &Raw, &Raw)>) -> *mut core::ffi::c_void {
    let fill = errors.fill();
    let mut config = inp.one::<intervade_swarm_config>();
    let twist = Twist::from_byte(inp.byte());
    let mut make = |config: &Raw, twist: Twist| {
        let mut status = Raw::of::<intervade_status>(fill);
        let e = errors.ptr();
        match robot {
            None => {
                let s = intervade_swarm_new(config.arg(twist, 0), status.arg_mut(twist, 1), e);
                errors.check_new("intervade_swarm_new", s, &status, twist.on(1), twist.on(0));
                s.cast()
            }
            Some((id, radius, limits, target)) => {
                let (l, t, c) = (limits.arg(twist, 0), target.arg(twist, 1), config.arg(twist, 2));
                let r = intervade_robot_new(id, radius, l, t, c, status.arg_mut(twist, 3), e);
                errors.check_new("intervade_robot_new", r, &status, twist.on(3), twist.hits(&[0, 1, 2]));
                r.cast()
            }
        }
    };
    let first = make(&config, twist);
    if !bound_work(&mut config) && !twist.hits(&[0, 1, 2, 3]) {
        return first;
    }
    match robot {
        None => intervade_swarm_free(first.cast()),
        Some(_) => intervade_robot_free(first.cast()),
    }
    make(&config, Twist::default())
}

// --- The façade ---------------------------------------------------------------------------------

/// One input of the façade part (after the three header bytes).
pub fn facade(inp: &mut Input, errors: &mut Errors) {
    let fill = errors.fill();
    let (speed_max, dt) = (inp.f64(), inp.f64());
    let mut l = Raw::of::<intervade_limits>(fill);
    let e = errors.ptr();
    if errors.check("intervade_holonomic_limits", intervade_holonomic_limits(speed_max, dt, l.mut_ptr(), e))
        == INTERVADE_STATUS_OK
    {
        // SAFETY: written by the library (doubles).
        let l = unsafe { *l.ptr::<intervade_limits>() };
        let all = [l.speed_min, l.speed_max, l.accel_max, l.yaw_rate_max, l.pitch_rate_max, l.pitch_max];
        assert!(all.iter().all(|x| x.is_finite()), "intervade_holonomic_limits({speed_max}, {dt}): {l:?}");
    }
    let twist = Twist::from_byte(inp.byte());
    let mut d = Raw::of::<intervade_swarm_config>(fill);
    let e = errors.ptr();
    let st = intervade_swarm_config_default(d.arg_mut(twist, 0), e);
    errors.check_twisted("intervade_swarm_config_default", st, twist.on(0));

    let s = settings(inp, errors, None).cast::<intervade_swarm>();
    if s.is_null() {
        let mut count = Raw::of::<usize>(fill);
        let e = errors.ptr();
        let st = errors
            .check("intervade_swarm_decision_count (NULL)", intervade_swarm_decision_count(s, count.mut_ptr(), e));
        assert_eq!(st, INTERVADE_STATUS_NULL_POINTER);
        return;
    }
    let mut ids = Ids::default();
    for _ in 0..inp.byte() % (MAX_AGENTS + 1) {
        let radius = inp.f64();
        let (limits, state, target) =
            (inp.one::<intervade_limits>(), inp.one::<intervade_measured>(), inp.one::<intervade_target>());
        let twist = Twist::from_byte(inp.byte());
        let mut id = Raw::of::<u64>(fill);
        let (h, l, m, t) =
            (twist.apply(s, 0).cast_mut(), limits.arg(twist, 1), state.arg(twist, 2), target.arg(twist, 3));
        let e = errors.ptr();
        let st = intervade_swarm_add_agent(h, radius, l, m, t, id.arg_mut(twist, 4), e);
        if errors.check_twisted("intervade_swarm_add_agent", st, twist.hits(&[0, 1, 2, 3, 4])) == INTERVADE_STATUS_OK {
            ids.added(id.read(0), true, "intervade_swarm_add_agent");
        }
    }
    for _ in 0..inp.byte() % (MAX_MOVERS + 1) {
        add_mover(inp, errors, s, &mut ids);
    }
    // The agents and all the live ids of the last successful decision (what the handle's
    // decisions are about): set by a success, cleared by a failure on the handle, kept by a
    // call refused before it reached the handle.
    let (mut decided_agents, mut decided_live) = (Vec::new(), Vec::new());
    for _ in 0..inp.byte() % (MAX_STEPS + 1) {
        update(inp, errors, s, &mut ids);
        let now = inp.f64();
        let twist = Twist::from_byte(inp.byte());
        let mut rounds = Raw::of::<usize>(fill);
        let e = errors.ptr();
        let st = intervade_swarm_decide(twist.apply(s, 0).cast_mut(), now, rounds.arg_mut(twist, 1), e);
        // `rounds_out` may be NULL, not misaligned.
        let refused = twist.on(0) || (twist.on(1) && !rounds.arg_mut::<usize>(twist, 1).is_null());
        let decided = errors.check_twisted("intervade_swarm_decide", st, refused) == INTERVADE_STATUS_OK;
        if decided {
            decided_agents.clone_from(&ids.agents);
            decided_live = ids.agents.iter().chain(&ids.others).copied().collect();
        } else if !refused {
            (decided_agents, decided_live) = (Vec::new(), Vec::new());
        }
        let mut count = Raw::of::<usize>(fill);
        let e = errors.ptr();
        let st = errors.check("intervade_swarm_decision_count", intervade_swarm_decision_count(s, count.mut_ptr(), e));
        assert_eq!(st, INTERVADE_STATUS_OK);
        let n: usize = count.read(0);
        assert_eq!(n, decided_agents.len(), "intervade_swarm_decision_count (decided: {decided}, refused: {refused})");
        // Every decision, by increasing agent id, then one past the last.
        for (i, agent) in decided_agents.iter().map(Some).enumerate().chain([(n, None)]) {
            let mut out = Raw::of::<intervade_agent_decision>(fill);
            let e = errors.ptr();
            let st = errors.check("intervade_swarm_decision", intervade_swarm_decision(s, i, out.mut_ptr(), e));
            let Some(&agent) = agent else {
                assert_eq!(st, INTERVADE_STATUS_OUT_OF_RANGE, "intervade_swarm_decision {i} of {n}");
                continue;
            };
            assert_eq!(st, INTERVADE_STATUS_OK, "intervade_swarm_decision {i} of {n}");
            // SAFETY: written by the library (a valid `intervade_agent_decision`).
            let d = unsafe { *out.ptr::<intervade_agent_decision>() };
            assert_eq!(d.id, agent, "decision {i}: by increasing agent id");
            let against = |k, id, model, e| intervade_swarm_decision_against(s, i, k, id, model, e);
            check_agent_decision("intervade_swarm_decision_against", &d, errors, against, |id| {
                id != d.id && decided_live.contains(&id)
            });
        }
    }
    intervade_swarm_free(s);
}

/// Adds a mover or an obstacle of a kind the input picks, from raw structs.
fn add_mover(inp: &mut Input, errors: &mut Errors, s: *mut intervade_swarm, ids: &mut Ids) {
    let fill = errors.fill();
    let (kind, radius) = (inp.byte() % 5, inp.f64());
    let twist = Twist::from_byte(inp.byte());
    let h = twist.apply(s, 0).cast_mut();
    let mut id = Raw::of::<u64>(fill);
    let e = errors.ptr();
    let (what, st, refused) = match kind {
        0 => {
            let (limits, state) = (inp.one::<intervade_limits>(), inp.one::<intervade_measured>());
            let (l, m) = (limits.arg(twist, 1), state.arg(twist, 2));
            let st = intervade_swarm_add_random_mover(h, radius, l, m, id.arg_mut(twist, 3), e);
            ("intervade_swarm_add_random_mover", st, twist.hits(&[0, 1, 2, 3]))
        }
        1 => {
            let (time, position, velocity) = (inp.f64(), inp.one::<intervade_ibox3>(), inp.one::<intervade_ibox3>());
            let (p, v) = (position.arg(twist, 1), velocity.arg(twist, 2));
            let st = intervade_swarm_add_constant_velocity_mover(h, radius, time, p, v, id.arg_mut(twist, 3), e);
            ("intervade_swarm_add_constant_velocity_mover", st, twist.hits(&[0, 1, 2, 3]))
        }
        2 => {
            let len = usize::from(inp.byte() % (MAX_POINTS + 1));
            let points = inp.raw(size_of::<intervade_waypoint>(), len);
            let tolerance = inp.f64();
            let p = points.arg(twist, 1);
            let st = intervade_swarm_add_waypoints_mover(h, radius, p, len, tolerance, id.arg_mut(twist, 2), e);
            let required: &[usize] = if len > 0 { &[0, 1, 2] } else { &[0, 2] };
            ("intervade_swarm_add_waypoints_mover", st, twist.hits(required))
        }
        3 => {
            let center = inp.vec3();
            let st = intervade_swarm_add_sphere(h, center, radius, id.arg_mut(twist, 1), e);
            ("intervade_swarm_add_sphere", st, twist.hits(&[0, 1]))
        }
        _ => {
            let (min, max) = (inp.vec3(), inp.vec3());
            (
                "intervade_swarm_add_box",
                intervade_swarm_add_box(h, min, max, id.arg_mut(twist, 1), e),
                twist.hits(&[0, 1]),
            )
        }
    };
    if errors.check_twisted(what, st, refused) == INTERVADE_STATUS_OK {
        ids.added(id.read(0), false, what);
    }
}

/// The updates of one step the input picks (bit by bit), each on an id it picks.
fn update(inp: &mut Input, errors: &mut Errors, s: *mut intervade_swarm, ids: &mut Ids) {
    let ops = inp.byte();
    for op in 0..6 {
        if ops & (1 << op) == 0 {
            continue;
        }
        let id = ids.pick(inp.byte());
        let twist = Twist::from_byte(inp.byte());
        let h = twist.apply(s, 0).cast_mut();
        let e = errors.ptr();
        let (what, st, refused) = match op {
            0 => {
                let state = inp.one::<intervade_measured>();
                let st = intervade_swarm_set_state(h, id, state.arg(twist, 1), e);
                ("intervade_swarm_set_state", st, twist.hits(&[0, 1]))
            }
            1 => ("intervade_swarm_set_goal", intervade_swarm_set_goal(h, id, inp.vec3(), e), twist.on(0)),
            2 => {
                let st = intervade_swarm_set_preferred_velocity(h, id, inp.vec3(), e);
                ("intervade_swarm_set_preferred_velocity", st, twist.on(0))
            }
            3 => {
                let (limits, state) = (inp.one::<intervade_limits>(), inp.one::<intervade_measured>());
                let st = intervade_swarm_set_random_mover(h, id, limits.arg(twist, 1), state.arg(twist, 2), e);
                ("intervade_swarm_set_random_mover", st, twist.hits(&[0, 1, 2]))
            }
            4 => {
                let (time, position, velocity) =
                    (inp.f64(), inp.one::<intervade_ibox3>(), inp.one::<intervade_ibox3>());
                let (p, v) = (position.arg(twist, 1), velocity.arg(twist, 2));
                let st = intervade_swarm_set_constant_velocity_mover(h, id, time, p, v, e);
                ("intervade_swarm_set_constant_velocity_mover", st, twist.hits(&[0, 1, 2]))
            }
            _ => ("intervade_swarm_remove", intervade_swarm_remove(h, id, e), twist.on(0)),
        };
        let st = errors.check_twisted(what, st, refused);
        if op == 5 && st == INTERVADE_STATUS_OK {
            assert!(ids.live(id), "intervade_swarm_remove of {id}, which is not in the swarm");
            ids.remove(id);
        }
    }
}

// --- The robot ------------------------------------------------------------------------------------

/// One input of the robot part (after the three header bytes).
pub fn robot(inp: &mut Input, errors: &mut Errors) {
    let fill = errors.fill();
    let (id, radius) = (inp.u64(), inp.f64());
    let (limits, target) = (inp.one::<intervade_limits>(), inp.one::<intervade_target>());
    let r = settings(inp, errors, Some((id, radius, &limits, &target))).cast::<intervade_robot>();
    if r.is_null() {
        let e = errors.ptr();
        let st = intervade_robot_set_target(r, target.ptr(), e);
        assert_ne!(errors.check("intervade_robot_set_target (NULL)", st), INTERVADE_STATUS_OK);
        return;
    }
    let target = inp.one::<intervade_target>();
    let twist = Twist::from_byte(inp.byte());
    let e = errors.ptr();
    let st = intervade_robot_set_target(twist.apply(r, 0).cast_mut(), target.arg(twist, 1), e);
    errors.check_twisted("intervade_robot_set_target", st, twist.hits(&[0, 1]));

    let own = inp.one::<intervade_measured>();
    let twist = Twist::from_byte(inp.byte());
    let mut announced = Raw::of::<intervade_message>(fill);
    let e = errors.ptr();
    let st = intervade_robot_announce(twist.apply(r, 0), own.arg(twist, 1), announced.arg_mut(twist, 2), e);
    if errors.check_twisted("intervade_robot_announce", st, twist.hits(&[0, 1, 2])) == INTERVADE_STATUS_OK {
        check_message("intervade_robot_announce", &announced, id, 0);
    }

    let message_size = size_of::<intervade_message>();
    let nm = usize::from(inp.byte() % (MAX_AGENTS + 1));
    let mut messages = inp.raw(message_size, nm);
    let nv = usize::from(inp.byte() % (MAX_MOVERS + 1));
    let movers = inp.raw(size_of::<intervade_mover>(), nv);
    let no = usize::from(inp.byte() % (MAX_MOVERS + 1));
    let obstacles = inp.raw(size_of::<intervade_obstacle>(), no);
    let ids_of = |raw: &Raw, size: usize, n: usize| (0..n).map(|k| raw.read::<u64>(k * size)).collect::<Vec<_>>();
    let (mover_ids, obstacle_ids) =
        (ids_of(&movers, size_of::<intervade_mover>(), nv), ids_of(&obstacles, size_of::<intervade_obstacle>(), no));
    let mut decided = false;
    for _ in 0..1 + inp.byte() % MAX_STEPS {
        // The robot's own last message (announced or decided) may replace the first one.
        if nm > 0 && inp.byte() % 2 == 1 {
            messages.fill_from(&announced.bytes()[..message_size]);
        }
        let message_ids = ids_of(&messages, message_size, nm);
        let now = inp.f64();
        let capacity = usize::from(inp.byte() % (MAX_AGENTS + 1));
        let mut waiting = Raw::new(size_of::<u64>(), capacity, fill);
        let mut count = Raw::of::<usize>(fill);
        let twist = Twist::from_byte(inp.byte());
        let (o, m, v, b) = (own.arg(twist, 1), messages.arg(twist, 2), movers.arg(twist, 3), obstacles.arg(twist, 4));
        let e = errors.ptr();
        let st = intervade_robot_waiting_for(
            twist.apply(r, 0),
            o,
            m,
            nm,
            v,
            nv,
            b,
            no,
            now,
            waiting.arg_mut(twist, 5),
            capacity,
            count.arg_mut(twist, 6),
            e,
        );
        let need =
            required(&[(0, true), (1, true), (2, nm > 0), (3, nv > 0), (4, no > 0), (5, capacity > 0), (6, true)]);
        let st = errors.check_twisted("intervade_robot_waiting_for", st, twist.hits(&need));
        let n: usize = count.read(0);
        if st == INTERVADE_STATUS_OK {
            assert!(n <= capacity, "intervade_robot_waiting_for: {n} ids in {capacity}");
            for k in 0..n {
                let w: u64 = waiting.read(k * 8);
                assert!(message_ids.contains(&w), "intervade_robot_waiting_for: {w}, which sent no message");
            }
        } else if st == INTERVADE_STATUS_CAPACITY && !twist.hits(&need) {
            assert!(n > capacity, "intervade_robot_waiting_for: CAPACITY with {n} ids in {capacity}");
        }

        let twist = Twist::from_byte(inp.byte());
        let mut out = Raw::of::<intervade_agent_decision>(fill);
        let mut sent = Raw::of::<intervade_message>(fill);
        let (o, m, v, b) = (own.arg(twist, 1), messages.arg(twist, 2), movers.arg(twist, 3), obstacles.arg(twist, 4));
        let e = errors.ptr();
        let (d, msg) = (out.arg_mut(twist, 5), sent.arg_mut(twist, 6));
        let st = intervade_robot_decide(twist.apply(r, 0).cast_mut(), o, m, nm, v, nv, b, no, now, d, msg, e);
        let need = required(&[(0, true), (1, true), (2, nm > 0), (3, nv > 0), (4, no > 0), (5, true), (6, true)]);
        if errors.check_twisted("intervade_robot_decide", st, twist.hits(&need)) == INTERVADE_STATUS_OK {
            // SAFETY: written by the library (a valid `intervade_agent_decision`).
            let d = unsafe { *out.ptr::<intervade_agent_decision>() };
            assert_eq!(d.id, id, "intervade_robot_decide: the decision of {id}");
            check_message("intervade_robot_decide", &sent, id, 1);
            let against = |k, id, model, e| intervade_robot_decision_against(r, k, id, model, e);
            check_agent_decision("intervade_robot_decision_against", &d, errors, against, |id| {
                message_ids.contains(&id) || mover_ids.contains(&id) || obstacle_ids.contains(&id)
            });
            announced = sent;
            decided = true;
        } else {
            // A failure after the inputs were read clears the last decision, one before keeps it.
            let (mut i, mut model) = (Raw::of::<u64>(fill), Raw::of::<i32>(fill));
            let e = errors.ptr();
            let st = intervade_robot_decision_against(r, 0, i.mut_ptr(), model.mut_ptr(), e);
            let st = errors.check("intervade_robot_decision_against (after a failure)", st);
            let expected: &[intervade_status] = if decided {
                &[INTERVADE_STATUS_OK, INTERVADE_STATUS_OUT_OF_RANGE]
            } else {
                &[INTERVADE_STATUS_OUT_OF_RANGE]
            };
            assert!(expected.contains(&st), "intervade_robot_decision_against after a failed decision: {st:?}");
        }
    }
    intervade_robot_free(r);
}

/// The parameter indices that are required (`(index, required)` pairs).
fn required(params: &[(usize, bool)]) -> Vec<usize> {
    params.iter().filter(|(_, r)| *r).map(|(i, _)| *i).collect()
}

/// A message the robot wrote: its id, `has_command` as said, a defined continuation.
fn check_message(what: &str, m: &Raw, id: u64, has_command: i32) {
    let sender: u64 = m.read(offset_of!(intervade_message, id));
    let has: i32 = m.read(offset_of!(intervade_message, has_command));
    let continuation: i32 = m.read(offset_of!(intervade_message, continuation));
    assert_eq!((sender, has), (id, has_command), "{what}: message id and has_command");
    assert!((0..=1).contains(&continuation), "{what}: continuation {continuation}");
    // SAFETY: plain data written by the library (doubles and integers).
    let m = unsafe { *m.ptr::<intervade_message>() };
    let c = &m.command;
    assert!(c.speed.is_finite() && c.yaw.is_finite() && c.pitch.is_finite(), "{what}: {m:?}");
}
