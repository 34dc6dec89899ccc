//! Set-membership localisation (`intervade_swarm::Localiser`) for robots that decide on
//! board: a handle per robot holding its last position estimate; each new measurement is
//! intersected with where that estimate and the command executed since put it.

use super::config::intervade_swarm_config;
use super::error::{guard, guard_new, Fail};
use super::handles::{self, Handle};
use super::state::intervade_measured;
use crate::error::intervade_error;
use crate::model::intervade_command;
use crate::status::intervade_status;
use intervade_swarm::Localiser;

/// Opaque handle to one robot's position estimate from step to step (`Localiser`): its
/// step `dt`, its declared execution error, its last estimate and the command recorded
/// since. Made by `intervade_localiser_new`, freed by `intervade_localiser_free`. One call
/// at a time per handle (a concurrent call fails).
pub struct intervade_localiser {
    _opaque: [u8; 0],
}

const TAG: u64 = u64::from_le_bytes(*b"ivlocal1");

// A handle may be used from any thread (one call at a time): what it holds must be `Send`.
const _: fn() = || {
    fn send<T: Send>() {}
    send::<Localiser>();
};

fn with<R>(
    localiser: *const intervade_localiser,
    f: impl FnOnce(&mut Localiser) -> Result<R, Fail>,
) -> Result<R, Fail> {
    handles::with(localiser.cast::<Handle<Localiser>>(), TAG, "localiser", "intervade_localiser", f)
}

/// A localiser for a robot deciding with the settings `*config` (their `dt` and
/// `interval.execution`, the declared execution error; the whole config is checked: an
/// error names `config.<field>`). It knows nothing yet: its first estimate is the first
/// measurement. Returns NULL on failure; `*status` (if non-NULL) receives the status and
/// `*error` (if non-NULL) the details. Free it with `intervade_localiser_free`.
#[no_mangle]
pub extern "C" fn intervade_localiser_new(
    config: *const intervade_swarm_config,
    status: *mut intervade_status,
    error: *mut intervade_error,
) -> *mut intervade_localiser {
    guard_new(status, error, || {
        let config = crate::ptr::read(config, "config")?.to_rust()?;
        let localiser = Localiser::of(&config)?;
        Ok(handles::make(TAG, localiser).cast::<intervade_localiser>())
    })
}

/// Frees a localiser made by `intervade_localiser_new`. NULL: nothing. The pointer must not
/// be used afterwards. A handle in use by a call (another thread) is not freed.
#[no_mangle]
pub extern "C" fn intervade_localiser_free(localiser: *mut intervade_localiser) {
    handles::free(localiser.cast::<Handle<Localiser>>(), TAG);
}

/// The robot's estimate at `measured->time` into `*out`: the measured position box
/// intersected with the prediction of the last estimate under the command recorded by
/// `intervade_localiser_executes`, when that command covers the time since (at most `dt`);
/// `*measured` itself otherwise (the first call, no command recorded, a late measurement,
/// or a measurement disjoint from the prediction). Only the position is contracted. The
/// estimate becomes the last one and the recorded command is cleared. Errors name
/// `measured.time`, `measured.sensed.position.x`, ...; on failure nothing changes.
#[no_mangle]
pub extern "C" fn intervade_localiser_localise(
    localiser: *mut intervade_localiser,
    measured: *const intervade_measured,
    out: *mut intervade_measured,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        let measured = crate::ptr::read(measured, "measured")?.to_rust();
        crate::ptr::check_out(out, "out")?;
        let estimate = with(localiser, |l| Ok(intervade_measured::from_rust(&l.localise(measured)?)))?;
        Ok(crate::ptr::write(out, "out", estimate)?)
    })
}

/// Records that from the last estimate on the robot executes `*command` for one step (the
/// command it decided at the estimate's time). Errors name `command.speed`, `command.yaw`,
/// `command.pitch`; on failure nothing changes.
#[no_mangle]
pub extern "C" fn intervade_localiser_executes(
    localiser: *mut intervade_localiser,
    command: *const intervade_command,
    error: *mut intervade_error,
) -> intervade_status {
    guard(error, || {
        let command = crate::ptr::read(command, "command")?.into();
        with(localiser, |l| Ok(l.executes(command)?))
    })
}
