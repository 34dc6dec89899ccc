//! Size probe: the smallest program that makes one full intervade decision on a Cortex-M4F.
//!
//! `probe_decide` builds one secondary of every type around an agent, decides with the
//! method chosen at run time (so seed, bisect and paving are all linked) in a
//! `Workspace<8, 0>` on the stack, and returns the chosen speed. No heap: the crate is
//! `no_std`, never names `alloc`, and links without a global allocator
//! (`scripts/test-c.sh` checks the linked image for allocator symbols).
//!
//! With the feature `f32` the probe decides with the single-precision core
//! (`intervade-f32`, `Real = f32`, the Cortex-M4F's hardware precision) instead: its inputs
//! and result are then `f32`.
#![no_std]

// On the host `cargo test --workspace` builds this crate too: std provides the panic
// handler there. On the bare-metal target panics abort (the target's default strategy).
#[cfg(not(target_os = "none"))]
extern crate std;

// The core under test, named `intervade` either way.
#[cfg(feature = "f32")]
use intervade_f32 as intervade;

use intervade::real::{Real, PI};
use intervade::secondary::{ConstantVelocity, Cooperative, RandomMover, SensedState, Waypoint, Waypoints};
use intervade::{
    decide, Agent, AgentState, Command, Config, IBox3, Limits, Method, Motion, Secondary, Vec3, Workspace,
};

/// Inputs of the probe (by value, so no pointer is dereferenced).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct ProbeInput {
    /// Agent position x, y (m).
    pub x: Real,
    /// Agent position y (m).
    pub y: Real,
    /// Agent speed (m/s).
    pub speed: Real,
    /// Agent yaw (rad).
    pub yaw: Real,
    /// 0 seed, 1 bisect, anything else paving.
    pub method: u32,
}

/// RAM of the probe's workspace on the target, readable from the image
/// (`llvm-objdump -s -j .rodata`, or a debugger): `size_of::<Workspace<8, 0>>()`.
#[allow(unsafe_code)]
#[no_mangle]
pub static PROBE_WORKSPACE_8_0_BYTES: usize = core::mem::size_of::<Workspace<'static, 8, 0>>();

/// `size_of::<Workspace<8, 64>>()` on the target (a paving budget of 64 boxes).
#[allow(unsafe_code)]
#[no_mangle]
pub static PROBE_WORKSPACE_8_64_BYTES: usize = core::mem::size_of::<Workspace<'static, 8, 64>>();

/// Chosen speed, or -1 on an input error. `#[no_mangle]` is what the lint flags as unsafe:
/// the symbol name is the probe's interface.
#[allow(unsafe_code)]
#[no_mangle]
pub extern "C" fn probe_decide(input: ProbeInput) -> Real {
    decide_once(input).unwrap_or(-1.0)
}

fn decide_once(input: ProbeInput) -> Result<Real, intervade::Error> {
    let limits = Limits::new(0.0, 2.0, 4.0, 1.5, 0.5, 0.3)?;
    let agent =
        Agent::new(AgentState::new(Vec3::new(input.x, input.y, 0.0), input.speed, input.yaw, 0.0)?, limits, 0.5)?;
    let other = AgentState::new(Vec3::new(input.x + 1.7, input.y, 0.0), 1.0, PI, 0.0)?;
    let mover = RandomMover { state: SensedState::exact(&other), limits, dt: 0.125 };
    let path = [
        Waypoint { t: 0.0, position: Vec3::new(input.x - 2.0, input.y + 2.0, 0.0) },
        Waypoint { t: 1.0, position: Vec3::new(input.x - 2.0, input.y - 2.0, 0.0) },
    ];
    let velocity = IBox3::centered(Vec3::new(0.0, 1.0, 0.0), 0.05);
    let around = [
        Secondary::random(other, limits, 0.125, 0.5)?,
        Secondary::sphere(Vec3::new(input.x + 0.6, input.y + 1.2, 0.0), 0.3)?,
        Secondary::aabb(Vec3::new(input.x + 3.0, input.y + 2.0, -1.0), Vec3::new(input.x + 4.0, input.y + 3.0, 1.0))?,
        Secondary::new(
            Motion::ConstantVelocity(ConstantVelocity {
                position: IBox3::centered(Vec3::new(input.x + 2.0, input.y - 1.5, 0.0), 0.1),
                velocity,
            }),
            0.4,
        )?,
        Secondary::new(Motion::Waypoints(Waypoints::new(&path, 0.05)?), 0.4)?,
        Secondary::new(
            Motion::Cooperative(Cooperative {
                mover,
                shared: Some(Command::new(1.0, 2.0, 0.0)),
                brakes_after: false,
                execution: intervade::ExecutionError::ZERO,
            }),
            0.5,
        )?,
    ];
    let method = match input.method {
        0 => Method::Seed { steps: [10, 10, 10] },
        1 => Method::Bisect { steps: [10, 10, 10] },
        _ => Method::Paving { eps: 0.05, max_boxes: 64 },
    };
    let config = Config { horizon: 0.25, method, ..Config::default() };
    let preferred = Command::toward(agent.state.position, Vec3::new(input.x + 10.0, input.y, 0.0), 2.0, config.dt);
    let mut workspace = Workspace::<8, 0>::new();
    Ok(decide(&agent, &preferred, &around, &config, workspace.buffers())?.command.speed)
}

#[cfg(target_os = "none")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // No unwinding, no output on bare metal: stop here (a debugger sees it).
    loop {
        core::hint::spin_loop();
    }
}
