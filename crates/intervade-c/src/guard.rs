//! The wrapper of every fallible entry point: no panic crosses the boundary.

use crate::error::{intervade_error, write_ok, Failure};
use crate::status::intervade_status;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// What a caught panic reports.
pub(crate) const PANIC: Failure =
    Failure::new(intervade_status::INTERVADE_STATUS_PANIC, "", "panic inside intervade (a bug: please report it)");

/// Runs `body` under `catch_unwind`, writes the outcome into `*error` if `error` is
/// usable (non-NULL, aligned) and returns the status.
///
/// `AssertUnwindSafe`: after a panic nothing of the call is used again. The body writes
/// only the caller's outputs and workspace, which the status tells the caller not to
/// trust, and no state is kept between calls.
pub(crate) fn guard(error: *mut intervade_error, body: impl FnOnce() -> Result<(), Failure>) -> intervade_status {
    let outcome = catch_unwind(AssertUnwindSafe(body)).unwrap_or(Err(PANIC));
    let status = match &outcome {
        Ok(()) => intervade_status::INTERVADE_STATUS_OK,
        Err(f) => f.status,
    };
    if !error.is_null() && error.is_aligned() {
        // SAFETY: non-NULL and aligned (checked), writable by the API contract. Its old
        // contents (maybe uninitialised, maybe not a valid `intervade_status`) are never
        // read nor referenced: only written, through raw pointers.
        let written = catch_unwind(AssertUnwindSafe(|| unsafe {
            match &outcome {
                Ok(()) => write_ok(error),
                Err(f) => f.write_to(error),
            }
        }));
        if written.is_err() {
            // SAFETY: as above.
            unsafe { core::ptr::addr_of_mut!((*error).status).write(intervade_status::INTERVADE_STATUS_PANIC) };
        }
    }
    status
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_a_status_and_a_reason() {
        let mut e = core::mem::MaybeUninit::<intervade_error>::zeroed();
        let status = guard(e.as_mut_ptr(), || panic!("test panic"));
        assert_eq!(status, intervade_status::INTERVADE_STATUS_PANIC);
        // SAFETY: zero-initialised plain data, then written by `guard`.
        let e = unsafe { e.assume_init() };
        assert_eq!(e.status, intervade_status::INTERVADE_STATUS_PANIC);
        // SAFETY: `write_to` NUL-terminates the buffer.
        let reason = unsafe { core::ffi::CStr::from_ptr(e.reason.as_ptr()) };
        assert!(reason.to_str().unwrap().starts_with("panic inside intervade"));
    }

    #[test]
    fn a_null_error_pointer_is_ignored() {
        let status = guard(core::ptr::null_mut(), || Err(Failure::invalid("x", "y")));
        assert_eq!(status, intervade_status::INTERVADE_STATUS_INVALID_ARGUMENT);
    }
}
