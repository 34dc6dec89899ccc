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
    /// Why; with `numbers`, `{bound}` and `{value}` in it are replaced by them.
    pub(crate) reason: &'static str,
    /// `(bound, value)` of a count beyond its bound (or below a capacity), for the reason.
    pub(crate) numbers: Option<(usize, usize)>,
}

impl Failure {
    pub(crate) const fn new(status: intervade_status, field: &'static str, reason: &'static str) -> Self {
        Self { status, prefix: "", index: None, field, reason, numbers: None }
    }

    /// The same failure with `bound` and `value` written into its reason (`{bound}`,
    /// `{value}`).
    pub(crate) const fn with_numbers(self, bound: usize, value: usize) -> Self {
        Self { numbers: Some((bound, value)), ..self }
    }

    /// `INTERVADE_STATUS_INVALID_ARGUMENT` on `field` if `value > bound`, `reason` a template
    /// such as "must be at most {bound} (INTERVADE_MAX_BOXES), not {value}".
    pub(crate) fn at_most(field: &'static str, value: usize, bound: usize, reason: &'static str) -> Result<(), Self> {
        if value <= bound {
            return Ok(());
        }
        Err(Self::invalid(field, reason).with_numbers(bound, value))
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

    /// The same failure with a leading `head` (the core's name of its type, such as
    /// `sector.` or `command_box.`) dropped from its field: the C parameter names it.
    pub(crate) fn without(self, head: &str) -> Self {
        match self.field.strip_prefix(head) {
            Some(rest) => Self { field: rest, ..self },
            None => self,
        }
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

    /// Writes the failure into `*out`.
    ///
    /// # Safety
    /// `out` is non-NULL, aligned and writable (its old contents, whatever they are, are
    /// never read: only written, field by field, through raw pointers).
    pub(crate) unsafe fn write_to(&self, out: *mut intervade_error) {
        // SAFETY: by the caller; `addr_of_mut!` makes no reference to the old contents.
        let (status, field, reason) = unsafe {
            (
                core::ptr::addr_of_mut!((*out).status),
                Text::new(core::ptr::addr_of_mut!((*out).field).cast(), INTERVADE_ERROR_FIELD_LEN),
                Text::new(core::ptr::addr_of_mut!((*out).reason).cast(), INTERVADE_ERROR_REASON_LEN),
            )
        };
        // SAFETY: as above.
        unsafe { status.write(self.status) };
        let mut field = field;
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
        let mut reason = reason;
        match self.numbers {
            None => reason.push(self.reason),
            Some((bound, value)) => reason.push_template(self.reason, bound, value),
        }
    }
}

/// Clears `*out` for a successful call.
///
/// # Safety
/// As [`Failure::write_to`].
pub(crate) unsafe fn write_ok(out: *mut intervade_error) {
    // SAFETY: by the caller; only writes, through raw pointers.
    unsafe {
        core::ptr::addr_of_mut!((*out).status).write(intervade_status::INTERVADE_STATUS_OK);
        Text::new(core::ptr::addr_of_mut!((*out).field).cast(), INTERVADE_ERROR_FIELD_LEN);
        Text::new(core::ptr::addr_of_mut!((*out).reason).cast(), INTERVADE_ERROR_REASON_LEN);
    }
}

/// A NUL-terminated string being written into the caller's fixed buffer, cut to fit (no
/// allocation). Only writes: the old contents may be anything, even uninitialised.
pub(crate) struct Text {
    buf: *mut c_char,
    cap: usize,
    len: usize,
}

impl Text {
    /// # Safety
    /// `buf` points to `cap >= 1` writable `c_char`s, for as long as the `Text` is used.
    pub(crate) unsafe fn new(buf: *mut c_char, cap: usize) -> Self {
        // SAFETY: by the caller, `cap >= 1`.
        unsafe { buf.write(0) };
        Self { buf, cap, len: 0 }
    }

    fn put(&mut self, at: usize, b: c_char) {
        debug_assert!(at < self.cap);
        // SAFETY: `at < cap` (callers keep `len + 1 < cap` before writing a byte, and the
        // NUL at `len < cap`), within the buffer `new` was given.
        unsafe { self.buf.add(at).write(b) };
    }

    /// Appends the bytes of `s` that fit, keeping the NUL; cut at a character boundary.
    pub(crate) fn push(&mut self, s: &str) {
        let room = self.cap - 1 - self.len;
        let mut end = s.len().min(room);
        while !s.is_char_boundary(end) {
            end -= 1;
        }
        for &b in &s.as_bytes()[..end] {
            self.put(self.len, b as c_char);
            self.len += 1;
        }
        self.put(self.len, 0);
    }

    /// `template` with `{bound}` and `{value}` replaced by the numbers.
    fn push_template(&mut self, template: &str, bound: usize, value: usize) {
        let mut rest = template;
        while let Some(open) = rest.find('{') {
            self.push(&rest[..open]);
            let after = &rest[open..];
            if let Some(tail) = after.strip_prefix("{bound}") {
                self.push_usize(bound);
                rest = tail;
            } else if let Some(tail) = after.strip_prefix("{value}") {
                self.push_usize(value);
                rest = tail;
            } else {
                self.push("{");
                rest = &after[1..];
            }
        }
        self.push(rest);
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
