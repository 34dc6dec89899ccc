//! Raw memory for the C ABI target: the fuzz input read as struct bytes, 16-byte aligned
//! buffers that are never built as Rust values (a Rust `bool` or enum from bad bytes would be
//! UB), pointer parameters made NULL or misaligned, and the check of every call's status and
//! error struct.

use core::ffi::c_char;
use core::mem::{offset_of, size_of};
use intervade_c::*;
use intervade_status::*;

// --- The input ------------------------------------------------------------------------------

/// The fuzz input, consumed front to back; past its end every byte reads as 0 (so a short
/// input leaves the last structs memset to zero).
pub struct Input<'a>(pub &'a [u8]);

impl Input<'_> {
    pub fn byte(&mut self) -> u8 {
        let (b, rest) = self.0.split_first().map_or((0, &[][..]), |(b, r)| (*b, r));
        self.0 = rest;
        b
    }

    /// The next `n` bytes (fewer at the end of the input).
    pub fn take(&mut self, n: usize) -> &[u8] {
        let (head, rest) = self.0.split_at(n.min(self.0.len()));
        self.0 = rest;
        head
    }

    /// `count` structs of `size` bytes each, raw from the input.
    pub fn raw(&mut self, size: usize, count: usize) -> Raw {
        let mut r = Raw::new(size, count, 0);
        r.fill_from(self.take(size * count));
        r
    }

    /// One `T` of raw bytes.
    pub fn one<T>(&mut self) -> Raw {
        self.raw(size_of::<T>(), 1)
    }

    /// Any 8 bytes as an f64 (NaN, infinities, subnormals included).
    pub fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.array())
    }

    pub fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.array())
    }

    pub fn i32(&mut self) -> i32 {
        i32::from_le_bytes(self.array())
    }

    fn array<const N: usize>(&mut self) -> [u8; N] {
        let mut b = [0u8; N];
        b.iter_mut().for_each(|x| *x = self.byte());
        b
    }

    /// A by-value struct of doubles only (`intervade_vec3`): any bytes are one.
    pub fn vec3(&mut self) -> intervade_vec3 {
        intervade_vec3 { x: self.f64(), y: self.f64(), z: self.f64() }
    }
}

// --- Raw buffers ------------------------------------------------------------------------------

/// Spare bytes after every buffer: a pointer misaligned by one byte still points inside it.
const SPARE: usize = 16;

/// `count` structs of `size` bytes each in 16-byte aligned memory, plus [`SPARE`] bytes.
pub struct Raw {
    words: Vec<u128>,
    bytes: usize,
}

impl Raw {
    /// Filled with `fill`.
    pub fn new(size: usize, count: usize, fill: u8) -> Self {
        let bytes = (size * count).max(1);
        let mut r = Self { words: vec![0u128; (bytes + SPARE).div_ceil(16)], bytes };
        // SAFETY: within the buffer.
        unsafe { core::ptr::write_bytes(r.mut_ptr::<u8>(), fill, bytes + SPARE) };
        r
    }

    pub fn of<T>(fill: u8) -> Self {
        Self::new(size_of::<T>(), 1, fill)
    }

    /// Copies `src` (at most the buffer's size) to its start.
    pub fn fill_from(&mut self, src: &[u8]) {
        let n = src.len().min(self.bytes);
        // SAFETY: n bytes within both.
        unsafe { core::ptr::copy_nonoverlapping(src.as_ptr(), self.mut_ptr::<u8>(), n) };
    }

    pub fn ptr<T>(&self) -> *const T {
        self.words.as_ptr().cast()
    }

    pub fn mut_ptr<T>(&mut self) -> *mut T {
        self.words.as_mut_ptr().cast()
    }

    /// Element `k` of an array of `T`.
    pub fn at<T>(&self, k: usize) -> *const T {
        assert!((k + 1) * size_of::<T>() <= self.bytes.max(size_of::<T>()));
        self.ptr::<T>().wrapping_add(k)
    }

    /// The parameter `index` of a call, as `twist` makes it: this buffer, NULL, or this buffer
    /// plus one byte (misaligned for every type the ABI reads).
    pub fn arg<T>(&self, twist: Twist, index: usize) -> *const T {
        twist.apply(self.ptr::<T>(), index)
    }

    pub fn arg_mut<T>(&mut self, twist: Twist, index: usize) -> *mut T {
        twist.apply(self.mut_ptr::<T>().cast_const(), index).cast_mut()
    }

    /// The `T` at byte `at` (plain data only: integers, doubles).
    pub fn read<T: Copy>(&self, at: usize) -> T {
        assert!(at + size_of::<T>() <= self.bytes + SPARE);
        // SAFETY: within the buffer (checked); callers read integer and double types only.
        unsafe { self.ptr::<u8>().add(at).cast::<T>().read_unaligned() }
    }

    pub fn write<T>(&mut self, at: usize, value: T) {
        assert!(at + size_of::<T>() <= self.bytes + SPARE);
        // SAFETY: within the buffer (checked).
        unsafe { self.mut_ptr::<u8>().add(at).cast::<T>().write_unaligned(value) }
    }

    /// The buffer's bytes, spare included.
    pub fn bytes(&self) -> &[u8] {
        // SAFETY: the initialised buffer.
        unsafe { core::slice::from_raw_parts(self.ptr::<u8>(), self.bytes + SPARE) }
    }
}

/// What a call does to one of its pointer parameters, from one byte of the input: nothing
/// (bytes below 0xE0), or parameter `b & 7` made NULL (`b & 8 == 0`) or misaligned by one byte.
#[derive(Clone, Copy, Debug, Default)]
pub struct Twist(Option<(usize, bool)>);

impl Twist {
    pub fn from_byte(b: u8) -> Self {
        Self((b >= 0xE0).then_some((usize::from(b & 7), b & 8 != 0)))
    }

    pub fn apply<T>(self, p: *const T, index: usize) -> *const T {
        match self.0 {
            Some((i, false)) if i == index => core::ptr::null(),
            Some((i, true)) if i == index => p.cast::<u8>().wrapping_add(1).cast(),
            _ => p,
        }
    }

    /// Whether one of the parameters `required` (which the call must refuse NULL or
    /// misaligned) was twisted: the call must then fail.
    pub fn hits(self, required: &[usize]) -> bool {
        self.0.is_some_and(|(i, _)| required.contains(&i))
    }

    /// Whether parameter `index` was twisted.
    pub fn on(self, index: usize) -> bool {
        self.hits(&[index])
    }
}

// --- The check of every call ------------------------------------------------------------------

/// Where a call's `intervade_error` goes (from a byte of the input, for the whole input): a
/// buffer holding `fill` (most bytes), NULL, or a misaligned pointer into such a buffer, which
/// the library must leave untouched.
pub struct Errors {
    fill: u8,
    mode: u8,
    buf: Raw,
}

impl Errors {
    pub fn new(fill: u8, mode: u8) -> Self {
        Self { fill, mode: if mode < 0xF0 { 0 } else { 1 + mode % 2 }, buf: Raw::of::<intervade_error>(fill) }
    }

    pub fn fill(&self) -> u8 {
        self.fill
    }

    /// The error pointer of the next call (its buffer refilled).
    pub fn ptr(&mut self) -> *mut intervade_error {
        self.buf = Raw::of::<intervade_error>(self.fill);
        match self.mode {
            0 => self.buf.mut_ptr(),
            1 => core::ptr::null_mut(),
            _ => self.buf.mut_ptr::<u8>().wrapping_add(1).cast(),
        }
    }

    /// Checks the call that got the last `ptr()`: no panic, a defined status, the error
    /// struct holding the same status and NUL-terminated strings, empty on success and both
    /// non-empty on failure (a misaligned error pointer: nothing written). Returns `status`.
    #[track_caller]
    pub fn check(&self, what: &str, status: intervade_status) -> intervade_status {
        let code = status as i32;
        if trace() {
            let field = match self.mode {
                0 => text(&self.buf, offset_of!(intervade_error, field), INTERVADE_ERROR_FIELD_LEN, what),
                _ => String::new(),
            };
            eprintln!("c_abi: {what}: {status:?} {field}");
        }
        assert!((0..=8).contains(&code), "{what}: undefined status {code}");
        match self.mode {
            0 => {
                let e = &self.buf;
                let written: i32 = e.read(offset_of!(intervade_error, status));
                let field = text(e, offset_of!(intervade_error, field), INTERVADE_ERROR_FIELD_LEN, what);
                let reason = text(e, offset_of!(intervade_error, reason), INTERVADE_ERROR_REASON_LEN, what);
                if status == INTERVADE_STATUS_PANIC {
                    panic!("{what}: INTERVADE_STATUS_PANIC (a panic inside the library): field {field:?}: {reason}");
                }
                assert_eq!(written, code, "{what}: the error struct holds status {written}, the call returned {code}");
                if status == INTERVADE_STATUS_OK {
                    assert!(field.is_empty() && reason.is_empty(), "{what}: OK with {field:?}: {reason:?}");
                } else {
                    assert!(!field.is_empty(), "{what}: {status:?} names no field (reason {reason:?})");
                    assert!(!reason.is_empty(), "{what}: {status:?} on {field:?} gives no reason");
                }
            }
            1 => assert_ne!(status, INTERVADE_STATUS_PANIC, "{what}: INTERVADE_STATUS_PANIC (error pointer NULL)"),
            _ => {
                assert_ne!(status, INTERVADE_STATUS_PANIC, "{what}: INTERVADE_STATUS_PANIC (error pointer misaligned)");
                assert!(
                    self.buf.bytes().iter().all(|&b| b == self.fill),
                    "{what}: the library wrote through a misaligned error pointer"
                );
            }
        }
        status
    }

    /// `check`, then: a call one of whose required pointers was NULL or misaligned failed.
    #[track_caller]
    pub fn check_twisted(&self, what: &str, status: intervade_status, refused: bool) -> intervade_status {
        self.check(what, status);
        if refused {
            assert_ne!(status, INTERVADE_STATUS_OK, "{what}: OK with a NULL or misaligned required pointer");
        }
        status
    }

    /// As `check` for a constructor (`made` its handle) whose status out-parameter is the
    /// raw `status_out` (`status_twisted`: it was passed NULL or misaligned, so the library
    /// must not have written it). Returns whether a handle was made.
    #[track_caller]
    pub fn check_new<T>(
        &self,
        what: &str,
        made: *mut T,
        status_out: &Raw,
        status_twisted: bool,
        refused: bool,
    ) -> bool {
        let status = if status_twisted {
            let untouched = status_out.bytes().iter().all(|&b| b == self.fill);
            assert!(untouched, "{what}: the library wrote through a NULL or misaligned status pointer");
            if self.mode != 0 {
                // Neither the status nor the error struct to check against.
                assert!(!(refused && !made.is_null()), "{what}: a handle with a NULL or misaligned required pointer");
                return !made.is_null();
            }
            status_of(self.buf.read(offset_of!(intervade_error, status)), what)
        } else {
            status_of(status_out.read(0), what)
        };
        self.check_twisted(what, status, refused);
        assert_eq!(made.is_null(), status != INTERVADE_STATUS_OK, "{what}: handle {made:?} with {status:?}");
        !made.is_null()
    }
}

/// Whether `C_ABI_TRACE` is set: every call and its status (and field) go to stderr, to
/// read what a reproducer does (`C_ABI_TRACE=1 fuzz/target/*/release/c_abi <file>`).
pub fn trace() -> bool {
    static TRACE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *TRACE.get_or_init(|| std::env::var_os("C_ABI_TRACE").is_some())
}

/// The NUL-terminated string at byte `at` of `e`, within `cap` bytes.
fn text(e: &Raw, at: usize, cap: usize, what: &str) -> String {
    let bytes = &e.bytes()[at..at + cap];
    let end = bytes.iter().position(|&b| b == 0).unwrap_or_else(|| panic!("{what}: error text not NUL-terminated"));
    String::from_utf8_lossy(&bytes[..end]).into_owned()
}

/// A library string (`intervade_status_name`, ...): non-NULL, NUL-terminated, printable.
pub fn c_str(p: *const c_char, what: &str) -> String {
    assert!(!p.is_null(), "{what}: NULL");
    // SAFETY: the library returns static NUL-terminated strings.
    let s = unsafe { core::ffi::CStr::from_ptr(p) }.to_str().unwrap_or_else(|_| panic!("{what}: not UTF-8"));
    assert!(!s.is_empty() && s.bytes().all(|b| b.is_ascii_graphic()), "{what}: {s:?}");
    s.to_string()
}

/// The status `code` of `intervade_status`, read from raw memory, checked.
pub fn status_of(code: i32, what: &str) -> intervade_status {
    *intervade_status::ALL.get(usize::try_from(code).unwrap_or(usize::MAX)).unwrap_or_else(|| {
        panic!("{what}: undefined status {code}");
    })
}
