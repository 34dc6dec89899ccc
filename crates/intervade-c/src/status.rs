//! Integer status codes of every entry point, and their names.

use core::ffi::c_char;

/// What an entry point returns. `0` is success; anything else is an error, with the field
/// and reason in the optional `intervade_error`.
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum intervade_status {
    /// Success.
    INTERVADE_STATUS_OK = 0,
    /// A required pointer was NULL (the field names the parameter).
    INTERVADE_STATUS_NULL_POINTER = 1,
    /// A pointer was not aligned for its type (workspace memory: `INTERVADE_WORKSPACE_ALIGN`).
    INTERVADE_STATUS_MISALIGNED = 2,
    /// An input was rejected: NaN, out of range, unknown enum value, ... (see the field).
    INTERVADE_STATUS_INVALID_ARGUMENT = 3,
    /// A caller-provided buffer is too small, or more secondaries than the workspace holds.
    INTERVADE_STATUS_CAPACITY = 4,
    /// The workspace was not set up by `intervade_workspace_init` (or was overwritten).
    INTERVADE_STATUS_BAD_WORKSPACE = 5,
    /// An index past the valid entries of the last decision.
    INTERVADE_STATUS_OUT_OF_RANGE = 6,
    /// A panic inside the library (a bug): caught at the boundary, nothing was unwound into C.
    INTERVADE_STATUS_PANIC = 7,
    /// The workspace or handle is in use by another call (a re-entrant call from a cost
    /// callback, or another thread): one call at a time each. Nothing was done; retry once
    /// the other call has returned, or give each thread its own.
    INTERVADE_STATUS_BUSY = 8,
}

impl intervade_status {
    /// Every status, by code.
    pub const ALL: [intervade_status; 9] = [
        Self::INTERVADE_STATUS_OK,
        Self::INTERVADE_STATUS_NULL_POINTER,
        Self::INTERVADE_STATUS_MISALIGNED,
        Self::INTERVADE_STATUS_INVALID_ARGUMENT,
        Self::INTERVADE_STATUS_CAPACITY,
        Self::INTERVADE_STATUS_BAD_WORKSPACE,
        Self::INTERVADE_STATUS_OUT_OF_RANGE,
        Self::INTERVADE_STATUS_PANIC,
        Self::INTERVADE_STATUS_BUSY,
    ];

    /// The name as spelled in C, NUL-terminated.
    pub const fn name(self) -> &'static core::ffi::CStr {
        match self {
            Self::INTERVADE_STATUS_OK => c"INTERVADE_STATUS_OK",
            Self::INTERVADE_STATUS_NULL_POINTER => c"INTERVADE_STATUS_NULL_POINTER",
            Self::INTERVADE_STATUS_MISALIGNED => c"INTERVADE_STATUS_MISALIGNED",
            Self::INTERVADE_STATUS_INVALID_ARGUMENT => c"INTERVADE_STATUS_INVALID_ARGUMENT",
            Self::INTERVADE_STATUS_CAPACITY => c"INTERVADE_STATUS_CAPACITY",
            Self::INTERVADE_STATUS_BAD_WORKSPACE => c"INTERVADE_STATUS_BAD_WORKSPACE",
            Self::INTERVADE_STATUS_OUT_OF_RANGE => c"INTERVADE_STATUS_OUT_OF_RANGE",
            Self::INTERVADE_STATUS_PANIC => c"INTERVADE_STATUS_PANIC",
            Self::INTERVADE_STATUS_BUSY => c"INTERVADE_STATUS_BUSY",
        }
    }
}

/// The name of a status code (e.g. `"INTERVADE_STATUS_CAPACITY"`), a static NUL-terminated
/// string; `"INTERVADE_STATUS_UNKNOWN"` for a code that is none of them. Never NULL.
#[no_mangle]
pub extern "C" fn intervade_status_name(code: i32) -> *const c_char {
    let name = std::panic::catch_unwind(|| {
        intervade_status::ALL.iter().find(|s| **s as i32 == code).map_or(c"INTERVADE_STATUS_UNKNOWN", |s| s.name())
    });
    name.unwrap_or(c"INTERVADE_STATUS_UNKNOWN").as_ptr()
}

/// The library version (`"0.1.0"`), a static NUL-terminated string.
#[no_mangle]
pub extern "C" fn intervade_version() -> *const c_char {
    const VERSION: &core::ffi::CStr =
        match core::ffi::CStr::from_bytes_with_nul(concat!(env!("CARGO_PKG_VERSION"), "\0").as_bytes()) {
            Ok(v) => v,
            Err(_) => c"unknown",
        };
    VERSION.as_ptr()
}
