//! The seeds of `fuzz/seeds/c_abi/` (and, for checking the time bound, the heaviest inputs
//! the target's bounds allow), written by the target itself on request:
//!
//!   C_ABI_WRITE_SEEDS=fuzz/seeds/c_abi cargo +nightly fuzz run c_abi -- -runs=0
//!   C_ABI_WRITE_HEAVY=/tmp/heavy cargo +nightly fuzz run c_abi -- -runs=0
//!
//! The valid seeds are the inputs the target reads, built from valid structs in the order it
//! reads them; a struct's bytes are written field by field into zeroed memory, so its padding
//! is zero (never read from a Rust value, where it is uninitialised).

use core::mem::{size_of, MaybeUninit};
use intervade_c::swarm::*;
use intervade_c::*;
use intervade_status::*;
use std::path::Path;

/// The bytes of a `$t` whose fields (paths such as `interval.steps`) are written one by one
/// into zeroed memory: every byte, padding included, is initialised.
macro_rules! fields {
    ($t:ty { $($($f:ident).+ : $v:expr),* $(,)? }) => {{
        let mut m = MaybeUninit::<$t>::zeroed();
        let p = m.as_mut_ptr();
        // SAFETY: writes of fields (union members included: plain data) into zeroed memory.
        unsafe {
            $( core::ptr::addr_of_mut!((*p).$($f).+).write($v); )*
            core::slice::from_raw_parts(p.cast::<u8>(), size_of::<$t>()).to_vec()
        }
    }};
}

/// The bytes of a struct of doubles and 64-bit integers only (no padding).
fn plain<T: Copy>(v: &T) -> Vec<u8> {
    // SAFETY: callers pass padding-free structs of f64/u64/usize fields: every byte initialised.
    unsafe { core::slice::from_raw_parts((v as *const T).cast::<u8>(), size_of::<T>()) }.to_vec()
}

/// An input being built, in the order the target reads it.
#[derive(Default)]
struct Out(Vec<u8>);

impl Out {
    fn byte(&mut self, b: u8) -> &mut Self {
        self.0.push(b);
        self
    }
    fn f64(&mut self, x: f64) -> &mut Self {
        self.0.extend(x.to_le_bytes());
        self
    }
    fn u64(&mut self, x: u64) -> &mut Self {
        self.0.extend(x.to_le_bytes());
        self
    }
    fn i32(&mut self, x: i32) -> &mut Self {
        self.0.extend(x.to_le_bytes());
        self
    }
    fn vec3(&mut self, x: f64, y: f64, z: f64) -> &mut Self {
        self.f64(x).f64(y).f64(z)
    }
    fn bytes(&mut self, b: Vec<u8>) -> &mut Self {
        self.0.extend(b);
        self
    }
}

// --- Valid structs -------------------------------------------------------------------------------

fn pt(x: f64) -> intervade_interval {
    intervade_interval { lo: x, hi: x }
}

fn around(x: f64, w: f64) -> intervade_interval {
    intervade_interval { lo: x - w, hi: x + w }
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

fn holonomic() -> intervade_limits {
    let mut l = MaybeUninit::uninit();
    assert_eq!(intervade_holonomic_limits(1.0, 0.125, l.as_mut_ptr(), core::ptr::null_mut()), INTERVADE_STATUS_OK);
    // SAFETY: written by the library.
    unsafe { l.assume_init() }
}

fn agent() -> intervade_agent {
    let state = intervade_agent_state { position: intervade_vec3::default(), speed: 1.0, yaw: 0.0, pitch: 0.0 };
    intervade_agent { state, limits: limits(), radius: 0.5 }
}

fn sensed(x: f64, y: f64, noise: f64) -> intervade_sensed_state {
    intervade_sensed_state {
        position: intervade_ibox3 { x: around(x, noise), y: around(y, noise), z: pt(0.0) },
        speed: around(1.0, noise.min(1.0)),
        yaw: around(3.0, noise),
        pitch: pt(0.0),
    }
}

fn config(method: intervade_method, strategy: intervade_strategy, heavy: bool) -> Vec<u8> {
    let mut c = MaybeUninit::uninit();
    assert_eq!(intervade_config_default(c.as_mut_ptr(), core::ptr::null_mut()), INTERVADE_STATUS_OK);
    // SAFETY: written by the library (integers and doubles).
    let d = unsafe { c.assume_init() };
    let heavy_counts = (64, 16, 32, crate::plain::MAX_PAVING_BOXES, 1e-9);
    let (steps, grid, slices, boxes, eps) = if heavy { heavy_counts } else { (3, 3, 4, 64, 0.05) };
    fields!(intervade_config {
        dt: d.dt,
        horizon: if heavy { 1.0 } else { d.horizon },
        margin: d.margin,
        method: method as u32,
        steps: [steps; 3],
        paving_eps: eps,
        paving_max_boxes: boxes,
        strategy: strategy as u32,
        fallback: d.fallback,
        max_slices: slices,
        grid: grid,
        continuation: d.continuation,
        refine: 1,
    })
}

/// A secondary of each kind in turn (`k % 6`); a waypoints one's array comes after them all.
fn secondary(k: usize, x: f64, y: f64, noise: f64) -> Vec<u8> {
    let mover = intervade_random_mover { state: sensed(x, y, noise), limits: limits(), dt: 0.125 };
    let center = intervade_vec3 { x, y, z: 0.0 };
    let kind = |k: intervade_secondary_kind| k as u32;
    use intervade_secondary_kind::*;
    match k % 6 {
        0 => fields!(intervade_secondary {
            kind: kind(INTERVADE_SECONDARY_SPHERE),
            radius: 0.3,
            data.sphere: intervade_sphere { center },
        }),
        1 => fields!(intervade_secondary { kind: kind(INTERVADE_SECONDARY_RANDOM), radius: 0.3, data.random: mover }),
        2 => fields!(intervade_secondary {
            kind: kind(INTERVADE_SECONDARY_WAYPOINTS),
            radius: 0.3,
            data.waypoints: intervade_waypoints { points: core::ptr::null(), len: 2, tolerance: 0.1 },
        }),
        3 => {
            let b = |v: f64, w: f64| intervade_ibox3 { x: around(v, w), y: around(v, w), z: pt(0.0) };
            let cv = intervade_constant_velocity {
                position: intervade_ibox3 { x: around(x, noise), ..b(y, noise) },
                velocity: b(-0.5, 0.1),
            };
            fields!(intervade_secondary { kind: kind(INTERVADE_SECONDARY_CONSTANT_VELOCITY), radius: 0.3, data.constant_velocity: cv })
        }
        4 => {
            let shared = intervade_command { speed: 1.0, yaw: 3.0, pitch: 0.0 };
            let c = intervade_cooperative { mover, has_shared: 1, brakes_after: 0, shared };
            fields!(intervade_secondary { kind: kind(INTERVADE_SECONDARY_COOPERATIVE), radius: 0.3, data.cooperative: c })
        }
        _ => {
            let aabb = intervade_aabb { min: center, max: intervade_vec3 { x: x + 0.5, y: y + 0.5, z: 1.0 } };
            fields!(intervade_secondary { kind: kind(INTERVADE_SECONDARY_AABB), radius: 0.0, data.aabb: aabb })
        }
    }
}

/// The allocation-free part: a workspace, a decision on `n` secondaries of every kind, then
/// the calls around it.
fn plain_part(method: intervade_method, strategy: intervade_strategy, cost_mode: u8, n: usize, heavy: bool) -> Vec<u8> {
    let mut o = Out::default();
    o.byte(0).byte(0xAA).byte(0); // mode, fill, error pointer normal
    o.byte(if heavy { 255 } else { 16 }).byte(0); // max boxes / 16, no wrong set-up
    o.bytes(plain(&agent())).bytes(plain(&intervade_command { speed: 2.0, yaw: 0.0, pitch: 0.0 }));
    o.bytes(config(method, strategy, heavy));
    o.byte(n as u8);
    let noise = if heavy { 0.5 } else { 0.0 };
    for k in 0..n {
        let a = k as f64 * core::f64::consts::TAU / n as f64;
        o.bytes(secondary(k, 1.2 * a.cos(), 1.2 * a.sin(), noise));
    }
    for _ in (0..n).filter(|k| k % 6 == 2) {
        o.byte(0); // a real array of the 2 waypoints
        o.bytes(plain(&intervade_waypoint { t: 0.0, position: intervade_vec3 { x: 2.0, y: 1.0, z: 0.0 } }));
        o.bytes(plain(&intervade_waypoint { t: 1.0, position: intervade_vec3 { x: 0.0, y: 1.0, z: 0.0 } }));
    }
    o.byte(cost_mode).f64(1.0).byte(0); // cost, its weight, no twist
    o.byte(1).byte(0); // result 1, free box 0
    let u = intervade_command_box { speed: around(1.0, 0.5), yaw: around(0.0, 0.2), pitch: pt(0.0) };
    o.bytes(plain(&u)).byte(0);
    let sector = |x: f64| intervade_sector {
        origin: intervade_vec3 { x, y: 0.0, z: 0.0 },
        range: intervade_interval { lo: 0.5, hi: 1.0 },
        yaw: intervade_interval { lo: 0.0, hi: 1.0 },
        pitch: pt(0.0),
    };
    o.bytes(plain(&sector(0.0))).bytes(plain(&sector(1.0))).byte(0);
    o.f64(0.125).byte(0).byte(0); // admissible dt, its twist, the velocity's twist
    o.vec3(0.0, 0.0, 0.0).vec3(3.0, 1.0, 0.0).f64(2.0).f64(0.125).byte(0);
    o.u64(8).u64(16).i32(3);
    o.0
}

/// Settings of a swarm (and robot): the default, work as in `heavy` (the target's bounds) or
/// cheap, with `method`.
fn swarm_config(method: intervade_swarm_method, strategy: i32, heavy: bool) -> Vec<u8> {
    let mut c = MaybeUninit::uninit();
    assert_eq!(intervade_swarm_config_default(c.as_mut_ptr(), core::ptr::null_mut()), INTERVADE_STATUS_OK);
    // SAFETY: written by the library (integers and doubles).
    let d: intervade_swarm_config = unsafe { c.assume_init() };
    let i = &d.interval;
    use crate::swarm::{MAX_BOXES, MAX_GRID, MAX_STEPS_PER_DIM, MAX_TIME_SLICES};
    let (steps, grid, slices, boxes) =
        if heavy { (MAX_STEPS_PER_DIM, MAX_GRID, MAX_TIME_SLICES, MAX_BOXES) } else { (3, 3, 4, 32) };
    fields!(intervade_swarm_config {
        dt: d.dt,
        horizon: if heavy { 1.0 } else { d.horizon },
        margin: d.margin,
        method: method as i32,
        strategy: strategy,
        interval.steps: [steps; 3],
        interval.eps: if heavy { 1e-9 } else { i.eps },
        interval.max_boxes: boxes,
        interval.grid: grid,
        interval.fallback: i.fallback,
        interval.time_slices: slices,
        interval.buffer: i.buffer,
        interval.refine: 1,
        interval.anticipation: i.anticipation,
        interval.preference: i.preference,
        interval.continuation: i.continuation,
        potential: d.potential,
        orca: d.orca,
        seed: d.seed,
        max_rounds: d.max_rounds,
        undecided: d.undecided,
        max_neighbours: d.max_neighbours,
        sensing_range: d.sensing_range,
    })
}

fn measured(x: f64, y: f64, noise: f64) -> intervade_measured {
    intervade_measured {
        time: 0.0,
        state: intervade_sensed_state { speed: pt(0.0), yaw: pt(0.0), ..sensed(x, y, noise) },
    }
}

fn target(x: f64, y: f64) -> Vec<u8> {
    fields!(intervade_target {
        kind: intervade_target_kind::INTERVADE_TARGET_GOAL as i32,
        value: intervade_vec3 { x, y, z: 0.0 }
    })
}

fn ibox(x: f64, y: f64, w: f64) -> intervade_ibox3 {
    intervade_ibox3 { x: around(x, w), y: around(y, w), z: pt(0.0) }
}

/// The façade: `agents` on a circle swapping sides, a mover or obstacle of each kind, three
/// steps with updates.
fn facade_part(method: intervade_swarm_method, agents: usize, heavy: bool) -> Vec<u8> {
    let mut o = Out::default();
    o.byte(1).byte(0xAA).byte(0);
    o.f64(1.0).f64(0.125).byte(0); // holonomic limits, the default settings' twist
    o.bytes(swarm_config(method, if heavy { 3 } else { 0 }, heavy)).byte(0);
    let (noise, r) = if heavy { (0.3, 0.8) } else { (0.0, 2.0) };
    o.byte(agents as u8);
    for k in 0..agents {
        let a = k as f64 * core::f64::consts::TAU / agents as f64;
        o.f64(0.3).bytes(plain(&holonomic())).bytes(plain(&measured(r * a.cos(), r * a.sin(), noise)));
        o.bytes(target(-r * a.cos(), -r * a.sin())).byte(0);
    }
    o.byte(if heavy { 4 } else { 5 } as u8);
    let movers: &[u8] = if heavy { &[0, 0, 0, 0] } else { &[0, 1, 2, 3, 4] };
    for (k, &kind) in movers.iter().enumerate() {
        o.byte(kind).f64(0.3).byte(0);
        let (x, y) = (0.5 * k as f64 - 1.0, if heavy { 0.0 } else { 1.0 });
        match kind {
            0 => o.bytes(plain(&limits())).bytes(plain(&measured(x, y, noise))),
            1 => o.f64(0.0).bytes(plain(&ibox(x, y, 0.1))).bytes(plain(&ibox(0.5, 0.0, 0.1))),
            2 => o
                .byte(2)
                .bytes(plain(&intervade_waypoint { t: 0.0, position: intervade_vec3 { x, y, z: 0.0 } }))
                .bytes(plain(&intervade_waypoint { t: 2.0, position: intervade_vec3 { x: -x, y, z: 0.0 } }))
                .f64(0.1),
            3 => o.vec3(x, -y, 0.0),
            _ => o.vec3(x, -y - 0.5, 0.0).vec3(x + 0.3, -y - 0.2, 0.5),
        };
    }
    o.byte(3); // steps
    for step in 0..3u8 {
        let ops: u8 = [0, 0b0001_1111, 0b0010_0000][usize::from(step)];
        o.byte(ops);
        for op in 0..6 {
            if ops & (1 << op) == 0 {
                continue;
            }
            // An agent for the agents' updates, a mover for the movers' ones and the removal.
            let pick = if op >= 3 { agents as u8 } else { 0 };
            o.byte(pick).byte(0);
            match op {
                0 => o.bytes(plain(&measured(r, 0.0, noise))),
                1 | 2 => o.vec3(-r, 0.1, 0.0),
                3 => o.bytes(plain(&limits())).bytes(plain(&measured(-1.0, 1.0, noise))),
                4 => o.f64(0.0).bytes(plain(&ibox(-1.0, 1.0, 0.1))).bytes(plain(&ibox(0.5, 0.0, 0.1))),
                _ => &mut o,
            };
        }
        o.f64(0.0).byte(0); // now (every state is measured at 0), no twist
    }
    o.0
}

fn message(id: u64, x: f64, y: f64, command: bool, noise: f64) -> Vec<u8> {
    fields!(intervade_message {
        id: id,
        priority: id * 7,
        radius: 0.3,
        limits: holonomic(),
        state: measured(x, y, noise),
        has_command: i32::from(command),
        command: intervade_command { speed: if command { 0.5 } else { 0.0 }, yaw: 3.0, pitch: 0.0 },
        continuation: 0,
    })
}

/// The robot: its settings and target, its message, `n` messages, movers and obstacles,
/// three decisions.
fn robot_part(method: intervade_swarm_method, n: usize, heavy: bool) -> Vec<u8> {
    let mut o = Out::default();
    o.byte(2).byte(0xAA).byte(0);
    o.u64(7).f64(0.3).bytes(plain(&holonomic())).bytes(target(3.0, 0.0));
    o.bytes(swarm_config(method, if heavy { 3 } else { 0 }, heavy)).byte(0);
    o.bytes(target(3.0, 0.5)).byte(0);
    let noise = if heavy { 0.3 } else { 0.0 };
    o.bytes(plain(&measured(0.0, 0.0, noise))).byte(0);
    let ring = |k: usize, r: f64| {
        let a = k as f64 * core::f64::consts::TAU / n as f64;
        (r * a.cos(), r * a.sin())
    };
    o.byte(n as u8);
    for k in 0..n {
        let (x, y) = ring(k, 1.0);
        o.bytes(message(8 + k as u64, x, y, k % 2 == 1, noise));
    }
    o.byte(n.min(4) as u8);
    for k in 0..n.min(4) {
        let (x, y) = ring(k, 1.5);
        let m = intervade_mover { id: 100 + k as u64, radius: 0.2, limits: limits(), state: measured(x, y, noise) };
        o.bytes(plain(&m));
    }
    o.byte(n.min(4) as u8);
    for k in 0..n.min(4) {
        let (x, y) = ring(k, 2.0);
        let c = intervade_vec3 { x, y, z: 0.0 };
        let max = intervade_vec3 { x: x + 0.2, y: y + 0.2, z: 0.5 };
        o.bytes(fields!(intervade_obstacle {
            id: 200 + k as u64,
            kind: (k % 2) as i32,
            radius: 0.2,
            center: c,
            min: c,
            max: max
        }));
    }
    o.byte(2); // three steps
    for step in 0..3 {
        // Its own message among the others from the second step.
        o.byte(u8::from(step > 0)).f64(0.0).byte(4).byte(0).byte(0);
    }
    o.0
}

/// Every seed: zeros and 0xFF (each part), and valid inputs of each part.
fn seeds() -> Vec<(String, Vec<u8>)> {
    use intervade_method::*;
    use intervade_strategy::*;
    use intervade_swarm_method::*;
    let mut s = vec![
        ("zeros-plain".to_string(), vec![0u8; 2048]),
        ("ff-plain".to_string(), vec![0xFF; 2048]),
        ("zeros-swarm".to_string(), [&[1u8][..], &[0; 2047]].concat()),
        ("ff-swarm".to_string(), [&[0xFDu8][..], &[0xFF; 2047]].concat()),
        ("zeros-robot".to_string(), [&[2u8][..], &[0; 2047]].concat()),
        ("ff-robot".to_string(), [&[0xFEu8][..], &[0xFF; 2047]].concat()),
    ];
    s.push((
        "valid-plain-bisect".into(),
        plain_part(INTERVADE_METHOD_BISECT, INTERVADE_STRATEGY_GOAL_DIRECTED, 0, 6, false),
    ));
    s.push((
        "valid-plain-paving-cost".into(),
        plain_part(INTERVADE_METHOD_PAVING, INTERVADE_STRATEGY_GOAL_DIRECTED, 2, 4, false),
    ));
    s.push((
        "valid-plain-seed-reentrant".into(),
        plain_part(INTERVADE_METHOD_SEED, INTERVADE_STRATEGY_FASTEST, 4, 3, false),
    ));
    s.push(("valid-swarm".into(), facade_part(INTERVADE_SWARM_METHOD_BISECT, 4, false)));
    s.push(("valid-swarm-orca".into(), facade_part(INTERVADE_SWARM_METHOD_ORCA, 3, false)));
    s.push(("valid-robot".into(), robot_part(INTERVADE_SWARM_METHOD_BISECT, 3, false)));
    s
}

/// The heaviest inputs within the target's bounds, to time against the 1 s timeout.
fn heavy() -> Vec<(String, Vec<u8>)> {
    use intervade_method::*;
    use intervade_strategy::*;
    use intervade_swarm_method::*;
    let mut s = Vec::new();
    for (name, m) in
        [("bisect", INTERVADE_METHOD_BISECT), ("seed", INTERVADE_METHOD_SEED), ("paving", INTERVADE_METHOD_PAVING)]
    {
        for (sname, st) in
            [("goal", INTERVADE_STRATEGY_GOAL_DIRECTED), ("clearance", INTERVADE_STRATEGY_MOST_CLEARANCE)]
        {
            s.push((format!("heavy-plain-{name}-{sname}"), plain_part(m, st, 0, 8, true)));
        }
        s.push((format!("heavy-plain-{name}-cost"), plain_part(m, INTERVADE_STRATEGY_GOAL_DIRECTED, 2, 8, true)));
    }
    for (name, m) in [
        ("bisect", INTERVADE_SWARM_METHOD_BISECT),
        ("paving", INTERVADE_SWARM_METHOD_PAVING),
        ("orca", INTERVADE_SWARM_METHOD_ORCA),
    ] {
        s.push((format!("heavy-swarm-{name}"), facade_part(m, 8, true)));
        s.push((format!("heavy-robot-{name}"), robot_part(m, 8, true)));
    }
    s
}

fn write(dir: &Path, files: Vec<(String, Vec<u8>)>) {
    std::fs::create_dir_all(dir).expect("seed directory");
    for (name, bytes) in files {
        std::fs::write(dir.join(&name), &bytes).expect("seed file");
        eprintln!("c_abi: wrote {} ({} bytes)", dir.join(&name).display(), bytes.len());
    }
}

/// Writes the seeds into `$C_ABI_WRITE_SEEDS`, the heavy inputs into `$C_ABI_WRITE_HEAVY`
/// (each if set), before the fuzzer starts.
pub fn write_if_asked() {
    if let Some(dir) = std::env::var_os("C_ABI_WRITE_SEEDS") {
        write(Path::new(&dir), seeds());
    }
    if let Some(dir) = std::env::var_os("C_ABI_WRITE_HEAVY") {
        write(Path::new(&dir), heavy());
    }
}
