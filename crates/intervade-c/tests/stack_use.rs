//! Worst-case stack use of a decision, measured by stack painting on the host
//! (`docs/embedded.md`): a thread runs on a stack we allocate and fill with a pattern
//! (`pthread_attr_setstack`), makes the decision, and after `join` the bytes still holding
//! the pattern are the ones never touched. The thread's own start-up (and glibc's thread
//! descriptor and TLS, which it keeps at the top of a caller-provided stack) is measured
//! with an empty body and subtracted.
//!
//! Run with `--nocapture` to see the figures: `cargo test -p intervade-c --release --test
//! stack_use -- --nocapture`. The workspaces live outside the measured stack: their RAM is
//! `size_of::<Workspace<N, B>>()`, printed too.

// A thread on our own stack needs the pthread calls (and the C ABI's out-parameters).
#![allow(unsafe_code)]

use intervade_core::secondary::{ConstantVelocity, Cooperative, RandomMover, SensedState, Waypoint, Waypoints};
use intervade_core::{
    decide, Agent, AgentState, Command, Config, Continuation, ExecutionError, Fallback, IBox3, Limits, Method, Motion,
    Secondary, Strategy, Vec3, Workspace,
};

const STACK: usize = 1 << 20;
const PATTERN: u8 = 0xA5;

/// Bytes of a painted `STACK`-byte stack that `body` touched (start-up included).
fn painted(body: &mut dyn FnMut()) -> usize {
    let page = 4096;
    let mut memory = vec![PATTERN; STACK + page];
    let start = memory.as_mut_ptr().align_offset(page);
    let stack = &mut memory[start..start + STACK];

    extern "C" fn run(arg: *mut libc::c_void) -> *mut libc::c_void {
        // SAFETY: `arg` is the `&mut &mut dyn FnMut()` below, alive until `pthread_join` returns.
        let body = unsafe { &mut *arg.cast::<&mut dyn FnMut()>() };
        body();
        core::ptr::null_mut()
    }

    let mut body: &mut dyn FnMut() = body;
    // SAFETY: plain pthread calls on a stack we own, which outlives the thread (joined
    // before `memory` is dropped or read).
    unsafe {
        let mut attr: libc::pthread_attr_t = core::mem::zeroed();
        assert_eq!(libc::pthread_attr_init(&mut attr), 0);
        assert_eq!(libc::pthread_attr_setstack(&mut attr, stack.as_mut_ptr().cast(), STACK), 0);
        let mut thread: libc::pthread_t = core::mem::zeroed();
        let arg = (&mut body as *mut &mut dyn FnMut()).cast::<libc::c_void>();
        assert_eq!(libc::pthread_create(&mut thread, &attr, run, arg), 0);
        assert_eq!(libc::pthread_join(thread, core::ptr::null_mut()), 0);
        libc::pthread_attr_destroy(&mut attr);
    }
    // The stack grows down: untouched bytes are at the low end.
    let untouched = stack.iter().take_while(|&&b| b == PATTERN).count();
    STACK - untouched
}

fn limits() -> Limits {
    Limits::new(0.0, 2.0, 4.0, 1.5, 0.5, 0.5).unwrap()
}

/// Eight neighbours of every type, the first undecided everywhere (the deepest searches).
fn neighbours(path: &[Waypoint]) -> Vec<Secondary<'_>> {
    let near = AgentState::new(Vec3::new(1.7, 0.0, 0.0), 1.0, core::f64::consts::PI, 0.0).unwrap();
    let mover = RandomMover { state: SensedState::exact(&near), limits: limits(), dt: 0.125 };
    let cv = |p: Vec3, r: f64| ConstantVelocity {
        position: IBox3::centered(p, r),
        velocity: IBox3::centered(Vec3::ZERO, 0.2),
    };
    vec![
        Secondary::new(Motion::ConstantVelocity(cv(Vec3::ZERO, 50.0)), 0.5).unwrap(),
        Secondary::random(near, limits(), 0.125, 0.5).unwrap(),
        Secondary::new(
            Motion::Cooperative(Cooperative {
                mover,
                shared: Some(Command::new(1.0, 2.5, 0.0)),
                brakes_after: true,
                execution: ExecutionError::ZERO,
            }),
            0.5,
        )
        .unwrap(),
        Secondary::new(
            Motion::Cooperative(Cooperative {
                mover,
                shared: None,
                brakes_after: false,
                execution: ExecutionError::ZERO,
            }),
            0.5,
        )
        .unwrap(),
        Secondary::new(Motion::Waypoints(Waypoints::new(path, 0.05).unwrap()), 0.4).unwrap(),
        Secondary::new(Motion::ConstantVelocity(cv(Vec3::new(0.8, -0.8, 0.0), 0.3)), 0.4).unwrap(),
        Secondary::sphere(Vec3::new(0.6, 1.0, 0.0), 0.3).unwrap(),
        Secondary::aabb(Vec3::new(0.5, -0.6, -1.0), Vec3::new(1.0, -0.3, 1.0)).unwrap(),
    ]
}

fn configs() -> Vec<Config> {
    let mut out = Vec::new();
    for method in [
        Method::Seed { steps: [64, 64, 64] },
        Method::Bisect { steps: [64, 64, 64] },
        Method::Paving { eps: 1e-6, max_boxes: 256 },
    ] {
        for strategy in [Strategy::GoalDirected, Strategy::MostClearance] {
            for fallback in [Fallback::MaxClearance, Fallback::Brake] {
                for continuation in [Continuation::Hold, Continuation::Brake, Continuation::Stop] {
                    if continuation == Continuation::Stop && fallback != Fallback::Brake {
                        continue;
                    }
                    let time = intervade_core::inclusion::TimeBisection { max_slices: 32 };
                    // Stop's horizon holds the longest stop: 0.125 + 2/4 = 0.625 s.
                    let (grid, horizon) = (16, if continuation == Continuation::Stop { 0.75 } else { 0.5 });
                    out.push(Config {
                        method,
                        strategy,
                        fallback,
                        continuation,
                        time,
                        grid,
                        horizon,
                        ..Config::default()
                    });
                }
            }
        }
    }
    out
}

#[test]
#[cfg_attr(
    miri,
    ignore = "FFI into libc (pthread_attr_setstack: a thread on a caller-provided stack), which Miri cannot call"
)]
fn worst_case_stack_of_a_decision() {
    let baseline = painted(&mut || {});
    let path = [
        Waypoint { t: 0.0, position: Vec3::new(-1.0, 1.0, 0.0) },
        Waypoint { t: 0.2, position: Vec3::new(0.5, 0.2, 0.0) },
        Waypoint { t: 0.4, position: Vec3::new(1.0, -1.0, 0.0) },
    ];
    let all = neighbours(&path);
    // All eight (nothing is free: fallbacks), and two that leave free commands (paving,
    // candidates and strategies run in full).
    let scenes = [&all[..], &all[1..2], &all[6..7]];
    let agent = Agent::new(AgentState::new(Vec3::ZERO, 1.0, 0.0, 0.0).unwrap(), limits(), 0.5).unwrap();
    let preferred = Command::new(2.0, 0.0, 0.0);
    let mut worst = (0, String::new());
    for (config, around) in configs().into_iter().flat_map(|c| scenes.map(move |s| (c, s))) {
        let mut ws = Box::new(Workspace::<8, 256>::new());
        let mut tests = 0;
        let mut fallback = false;
        let used = painted(&mut || {
            let d = decide(&agent, &preferred, around, &config, ws.buffers()).unwrap();
            tests = std::hint::black_box(d.tests);
            fallback = d.fallback.is_some();
        });
        let own = used - baseline;
        println!(
            "stack {own:>6} B  n {}  tests {tests:>6}  fallback used {fallback:5}  {:?} {:?} {:?} {:?}",
            around.len(),
            config.method,
            config.strategy,
            config.fallback,
            config.continuation
        );
        if own > worst.0 {
            let what =
                format!("{:?} {:?} {:?} {:?}", config.method, config.strategy, config.fallback, config.continuation);
            worst = (own, what);
        }
    }
    println!("worst decision stack: {} B ({}); thread start-up baseline {baseline} B", worst.0, worst.1);
    println!(
        "size_of Workspace<8, 0> = {} B, Workspace<8, 256> = {} B, per secondary {} B, per box {} B",
        size_of::<Workspace<8, 0>>(),
        size_of::<Workspace<8, 256>>(),
        size_of::<Workspace<1, 0>>() - size_of::<Workspace<0, 0>>(),
        size_of::<Workspace<0, 1>>() - size_of::<Workspace<0, 0>>(),
    );
    // Loose guard (debug builds use far more than release): the painting never ran out.
    assert!(worst.0 < STACK / 2, "decision used {} B of a {} B painted stack", worst.0, STACK);
}

#[test]
#[cfg_attr(
    miri,
    ignore = "FFI into libc (pthread_attr_setstack: a thread on a caller-provided stack), which Miri cannot call"
)]
fn worst_case_stack_through_the_c_abi() {
    use intervade_c::*;
    let baseline = painted(&mut || {});
    let size = intervade_workspace_size(8, 256);
    // u128 for the 16-byte alignment the workspace needs.
    let mut memory = vec![0u128; size.div_ceil(16)];
    let mut ws = core::ptr::null_mut();
    let status = intervade_workspace_init(memory.as_mut_ptr().cast(), size, 8, 256, &mut ws, core::ptr::null_mut());
    assert_eq!(status, intervade_status::INTERVADE_STATUS_OK);
    let agent = intervade_agent {
        state: intervade_agent_state { position: intervade_vec3::default(), speed: 1.0, yaw: 0.0, pitch: 0.0 },
        limits: intervade_limits {
            speed_min: 0.0,
            speed_max: 2.0,
            accel_max: 4.0,
            yaw_rate_max: 1.5,
            pitch_rate_max: 0.5,
            pitch_max: 0.5,
        },
        radius: 0.5,
    };
    let everywhere = intervade_secondary {
        kind: intervade_secondary_kind::INTERVADE_SECONDARY_CONSTANT_VELOCITY as u32,
        radius: 0.5,
        data: intervade_secondary_data {
            constant_velocity: intervade_constant_velocity {
                position: intervade_ibox3 {
                    x: intervade_interval { lo: -50.0, hi: 50.0 },
                    y: intervade_interval { lo: -50.0, hi: 50.0 },
                    z: intervade_interval { lo: -50.0, hi: 50.0 },
                },
                velocity: intervade_ibox3::default(),
            },
        },
    };
    let around = [everywhere; 8];
    let preferred = intervade_command { speed: 2.0, yaw: 0.0, pitch: 0.0 };
    let mut worst = 0;
    for method in 0..3u32 {
        let mut config = core::mem::MaybeUninit::uninit();
        intervade_config_default(config.as_mut_ptr(), core::ptr::null_mut());
        // SAFETY: written by intervade_config_default.
        let mut config = unsafe { config.assume_init() };
        config.method = method;
        config.steps = [64; 3];
        config.paving_eps = 1e-6;
        config.paving_max_boxes = 256;
        config.max_slices = 32;
        config.grid = 16;
        config.strategy = 3;
        let used = painted(&mut || {
            let mut d = core::mem::MaybeUninit::uninit();
            let mut e = core::mem::MaybeUninit::uninit();
            let status =
                intervade_decide(&agent, &preferred, around.as_ptr(), 8, &config, ws, d.as_mut_ptr(), e.as_mut_ptr());
            assert_eq!(status, intervade_status::INTERVADE_STATUS_OK);
        }) - baseline;
        println!("C ABI stack {used:>6} B  method {method}");
        worst = worst.max(used);
    }
    println!("worst intervade_decide stack: {worst} B");
    assert!(worst < STACK / 2);
}
