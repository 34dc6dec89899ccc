//! Failures of the swarm part: the same `intervade_status` codes and `intervade_error` as
//! the rest of the ABI, with field paths built at run time (`agents[3].radius`,
//! `messages[1].state.time`), since the swarm names its agents by id.

use crate::error::{intervade_error, Failure, Text, INTERVADE_ERROR_FIELD_LEN, INTERVADE_ERROR_REASON_LEN};
use crate::status::intervade_status;
use intervade_swarm::SwarmError;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// A failure: status, field path and reason.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Fail {
    pub(crate) status: intervade_status,
    pub(crate) field: String,
    pub(crate) reason: String,
}

impl Fail {
    pub(crate) fn new(status: intervade_status, field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self { status, field: field.into(), reason: reason.into() }
    }

    /// `INTERVADE_STATUS_INVALID_ARGUMENT` on `field`.
    pub(crate) fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self::new(intervade_status::INTERVADE_STATUS_INVALID_ARGUMENT, field, reason)
    }

    /// What a caught panic reports.
    pub(crate) fn panic() -> Self {
        Self::new(intervade_status::INTERVADE_STATUS_PANIC, "", "panic inside intervade (a bug: please report it)")
    }

    /// The same failure with its field under `prefix` (`messages[2]` + `radius`).
    pub(crate) fn under(self, prefix: &str) -> Self {
        let field = match (prefix.is_empty(), self.field.is_empty()) {
            (true, _) => self.field,
            (false, true) => prefix.to_string(),
            (false, false) => format!("{prefix}.{}", self.field),
        };
        Self { field, ..self }
    }

    /// The same failure with its leading path component `from` replaced by `to`
    /// (`limits.speed_max` → `out.speed_max`).
    pub(crate) fn renamed(self, from: &str, to: &str) -> Self {
        match self.field.strip_prefix(from) {
            Some(rest) if rest.is_empty() || rest.starts_with('.') => Self { field: format!("{to}{rest}"), ..self },
            _ => self,
        }
    }
}

impl From<Failure> for Fail {
    /// A failure of the crate's pointer and conversion helpers (static strings).
    fn from(f: Failure) -> Self {
        let mut field = f.prefix.to_string();
        if let Some(i) = f.index {
            field.push_str(&format!("[{i}]"));
        }
        if !f.prefix.is_empty() && !f.field.is_empty() {
            field.push('.');
        }
        field.push_str(f.field);
        let reason = match f.numbers {
            None => f.reason.to_string(),
            Some((bound, value)) => {
                f.reason.replace("{bound}", &bound.to_string()).replace("{value}", &value.to_string())
            }
        };
        Self::new(f.status, field, reason)
    }
}

impl From<SwarmError> for Fail {
    /// The swarm's errors are all rejected inputs (an unknown id included): its field path
    /// is kept as is (`agents[3].limits.speed_max`, `config.dt`, `now`).
    fn from(e: SwarmError) -> Self {
        Self::invalid(e.field, e.reason)
    }
}

/// A core error (`limits.speed_max`) under the parameter `prefix`.
pub(crate) fn core(prefix: &str, e: intervade_core::Error) -> Fail {
    Fail::invalid(e.field, e.reason).under(prefix)
}

/// Writes the outcome into `*error` if it is usable (non-NULL, aligned).
fn report(error: *mut intervade_error, outcome: &Result<(), Fail>) {
    if error.is_null() || !error.is_aligned() {
        return;
    }
    // SAFETY: non-NULL and aligned (checked), writable by the API contract. Its old contents
    // (maybe uninitialised, maybe not a valid `intervade_status`) are never read nor
    // referenced: only written, through raw pointers.
    let written = catch_unwind(AssertUnwindSafe(|| unsafe {
        let status = core::ptr::addr_of_mut!((*error).status);
        let mut field = Text::new(core::ptr::addr_of_mut!((*error).field).cast(), INTERVADE_ERROR_FIELD_LEN);
        let mut reason = Text::new(core::ptr::addr_of_mut!((*error).reason).cast(), INTERVADE_ERROR_REASON_LEN);
        match outcome {
            Ok(()) => status.write(intervade_status::INTERVADE_STATUS_OK),
            Err(f) => {
                status.write(f.status);
                field.push(&f.field);
                reason.push(&f.reason);
            }
        }
    }));
    if written.is_err() {
        // SAFETY: as above.
        unsafe { core::ptr::addr_of_mut!((*error).status).write(intervade_status::INTERVADE_STATUS_PANIC) };
    }
}

/// Runs `body` under `catch_unwind`, reports into `*error` and returns the status.
///
/// `AssertUnwindSafe`: a panic inside a handle's call poisons that handle (see
/// `handles.rs`), so nothing it may have left half-updated is used again; the outputs are
/// the caller's, which the status tells it not to trust.
pub(crate) fn guard(error: *mut intervade_error, body: impl FnOnce() -> Result<(), Fail>) -> intervade_status {
    let outcome = catch_unwind(AssertUnwindSafe(body)).unwrap_or_else(|_| Err(Fail::panic()));
    report(error, &outcome);
    match outcome {
        Ok(()) => intervade_status::INTERVADE_STATUS_OK,
        Err(f) => f.status,
    }
}

/// As [`guard`], for a constructor: the pointer it makes (NULL on failure), the status in
/// `*status` (if non-NULL and aligned) and the details in `*error`.
pub(crate) fn guard_new<T>(
    status: *mut intervade_status,
    error: *mut intervade_error,
    body: impl FnOnce() -> Result<*mut T, Fail>,
) -> *mut T {
    let mut made = core::ptr::null_mut();
    let code = guard(error, || {
        made = body()?;
        Ok(())
    });
    if !status.is_null() && status.is_aligned() {
        // SAFETY: non-NULL and aligned (checked), writable by the API contract.
        unsafe { status.write(code) };
    }
    made
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_text_is_cut_and_terminated() {
        use core::ffi::c_char;
        let mut buf = [1 as c_char; 8];
        // SAFETY: 8 writable bytes.
        unsafe { Text::new(buf.as_mut_ptr(), 8) }.push("agents[12345].radius");
        assert_eq!(buf[7], 0);
        // SAFETY: NUL-terminated above.
        let s = unsafe { core::ffi::CStr::from_ptr(buf.as_ptr()) };
        assert_eq!(s.to_str().unwrap(), "agents[");
        let mut buf = [1 as c_char; 4];
        // SAFETY: 3 of the 4 bytes: only "a" fits before the NUL ('é' is 2 bytes).
        unsafe { Text::new(buf.as_mut_ptr(), 3) }.push("aé");
        assert_eq!((buf[0], buf[1]), (b'a' as c_char, 0));
    }

    #[test]
    fn a_panic_is_a_status() {
        let s = guard(core::ptr::null_mut(), || panic!("test panic"));
        assert_eq!(s, intervade_status::INTERVADE_STATUS_PANIC);
    }
}
