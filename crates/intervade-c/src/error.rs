//! Errors at the boundary: a status, the offending field and the reason.

use crate::status::intervade_status;
use core::ffi::c_char;

/// Capacity of `intervade_error.field`, NUL included (longer paths are cut).
pub const INTERVADE_ERROR_FIELD_LEN: usize = 96;
/// Capacity of `intervade_error.reason`, NUL included (longer reasons are cut).
pub const INTERVADE_ERROR_REASON_LEN: usize = 160;

/// Details of a failed call, written when the caller passes a non-NULL pointer.
/// On success `status` is `INTERVADE_STATUS_OK` and both strings are empty.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct intervade_error {
    /// The call's status (the same as its return value).
    pub status: intervade_status,
    /// The rejected field as a dotted path, e.g. `"secondaries[1].sensed.speed"` or
    /// `"agent.limits.speed_max"`; the parameter's name for a NULL pointer. NUL-terminated.
    pub field: [c_char; INTERVADE_ERROR_FIELD_LEN],
    /// Why, e.g. `"must be finite (not NaN or infinite)"`. NUL-terminated.
    pub reason: [c_char; INTERVADE_ERROR_REASON_LEN],
}

/// A failure inside the crate: static strings, formatted into `intervade_error` at the end.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Failure {
    pub(crate) status: intervade_status,
    /// Prefix of the path: a parameter name, with an element index if `index` is set.
    pub(crate) prefix: &'static str,
    pub(crate) index: Option<usize>,
    /// Field below the prefix (may be empty).
    pub(crate) field: &'static str,
    pub(crate) reason: &'static str,
}

impl Failure {
    pub(crate) const fn new(status: intervade_status, field: &'static str, reason: &'static str) -> Self {
        Self { status, prefix: "", index: None, field, reason }
    }

    pub(crate) const fn invalid(field: &'static str, reason: &'static str) -> Self {
        Self::new(intervade_status::INTERVADE_STATUS_INVALID_ARGUMENT, field, reason)
    }

    pub(crate) const fn capacity(field: &'static str, reason: &'static str) -> Self {
        Self::new(intervade_status::INTERVADE_STATUS_CAPACITY, field, reason)
    }

    /// A core error under the parameter `prefix`: `agent` + `state.speed` → `agent.state.speed`.
    pub(crate) fn core(prefix: &'static str, e: intervade_core::Error) -> Self {
        Self { prefix, ..Self::invalid(e.field, e.reason) }
    }

    /// A core error about the `agent` parameter: the core names its fields `state.*`,
    /// `limits.*` and `agent.radius`; all end up under `agent.`.
    pub(crate) fn agent(e: intervade_core::Error) -> Self {
        Self::core(if e.field.starts_with("agent.") { "" } else { "agent" }, e)
    }

    /// A core error about element `index` of the array parameter `prefix`.
    pub(crate) fn element(prefix: &'static str, index: usize, e: intervade_core::Error) -> Self {
        Self { prefix, index: Some(index), ..Self::invalid(e.field, e.reason) }
    }

    /// Writes the failure into `out`.
    pub(crate) fn write_to(&self, out: &mut intervade_error) {
        out.status = self.status;
        let mut field = Text::new(&mut out.field);
        field.push(self.prefix);
        if let Some(i) = self.index {
            field.push("[");
            field.push_usize(i);
            field.push("]");
        }
        if !self.prefix.is_empty() && !self.field.is_empty() {
            field.push(".");
        }
        field.push(self.field);
        Text::new(&mut out.reason).push(self.reason);
    }
}

/// Clears `out` for a successful call.
pub(crate) fn write_ok(out: &mut intervade_error) {
    out.status = intervade_status::INTERVADE_STATUS_OK;
    out.field[0] = 0;
    out.reason[0] = 0;
}

/// A NUL-terminated string being written into a fixed buffer, cut to fit (no allocation).
struct Text<'a> {
    buf: &'a mut [c_char],
    len: usize,
}

impl<'a> Text<'a> {
    fn new(buf: &'a mut [c_char]) -> Self {
        buf[0] = 0;
        Self { buf, len: 0 }
    }

    fn push(&mut self, s: &str) {
        for &b in s.as_bytes() {
            // Keep one byte for the NUL; the core's strings are ASCII, so no char is split.
            if self.len + 1 >= self.buf.len() {
                break;
            }
            self.buf[self.len] = b as c_char;
            self.len += 1;
        }
        self.buf[self.len] = 0;
    }

    fn push_usize(&mut self, mut n: usize) {
        let mut digits = [0u8; 20];
        let mut i = digits.len();
        loop {
            i -= 1;
            digits[i] = b'0' + (n % 10) as u8;
            n /= 10;
            if n == 0 {
                break;
            }
        }
        // Digits are ASCII.
        self.push(core::str::from_utf8(&digits[i..]).unwrap_or("?"));
    }
}
