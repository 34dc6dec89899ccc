//! Opaque handles made and freed by the library (`intervade_swarm`, `intervade_robot`,
//! `intervade_localiser`).
//!
//! A handle is a `Box` handed to C as a pointer. Each carries:
//! - a tag, so a pointer to something else (or to a freed handle whose memory was not
//!   reused yet) is reported instead of used: best effort, not a guarantee;
//! - a busy flag, taken (atomically) for the length of every call: a second call on the same
//!   handle while one runs, e.g. from another thread, fails with `INTERVADE_STATUS_BUSY`
//!   naming the handle instead of racing on it. A handle is `Send` (it may move between
//!   threads), not shareable concurrently;
//! - a poison flag, set when a call panicked: the handle's state may be half-updated, so
//!   every later call fails with `INTERVADE_STATUS_PANIC`; only freeing it is allowed.

use super::error::Fail;
use crate::status::intervade_status;
use core::cell::UnsafeCell;
use core::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// What a handle's pointer points to. `repr(C)` with the tag first: the tag of any handle,
/// whatever its `T`, is read at the same place, before the rest is trusted.
#[repr(C)]
pub(crate) struct Handle<T> {
    tag: AtomicU64,
    busy: AtomicBool,
    poisoned: AtomicBool,
    value: UnsafeCell<T>,
}

/// The tag of a freed handle.
const FREED: u64 = 0;

/// Releases the busy flag at the end of a call, and poisons the handle if the call panicked.
struct Release<'a, T>(&'a Handle<T>);

impl<T> Drop for Release<'_, T> {
    fn drop(&mut self) {
        if std::thread::panicking() {
            self.0.poisoned.store(true, Ordering::Release);
        }
        self.0.busy.store(false, Ordering::Release);
    }
}

/// A new handle on the heap, as the pointer given to C.
pub(crate) fn make<T>(tag: u64, value: T) -> *mut Handle<T> {
    Box::into_raw(Box::new(Handle {
        tag: AtomicU64::new(tag),
        busy: AtomicBool::new(false),
        poisoned: AtomicBool::new(false),
        value: UnsafeCell::new(value),
    }))
}

/// Runs `f` on the value behind the handle `p` (named `name` in errors), holding the busy
/// flag for the call.
pub(crate) fn with<T, R>(
    p: *const Handle<T>,
    tag: u64,
    name: &str,
    type_name: &str,
    f: impl FnOnce(&mut T) -> Result<R, Fail>,
) -> Result<R, Fail> {
    if p.is_null() {
        return Err(Fail::new(intervade_status::INTERVADE_STATUS_NULL_POINTER, name, "must not be NULL"));
    }
    if !p.is_aligned() {
        return Err(Fail::new(intervade_status::INTERVADE_STATUS_MISALIGNED, name, "is not aligned for its type"));
    }
    if !is_tagged(p, tag) {
        return Err(Fail::invalid(name, format!("is not a live {type_name} (freed, or not made by {type_name}_new)")));
    }
    // SAFETY: non-NULL and aligned (checked); a live handle of this type (its tag, checked;
    // by the API contract it was made by `make` and is not freed). Only atomics and the
    // `UnsafeCell` are reached through this shared reference, so concurrent calls on one
    // handle do not alias mutably.
    let h = unsafe { &*p };
    if h.busy.compare_exchange(false, true, Ordering::Acquire, Ordering::Relaxed).is_err() {
        return Err(Fail::new(
            intervade_status::INTERVADE_STATUS_BUSY,
            name,
            "is in use by another call: a handle serves one call at a time (do not share it between threads without a lock)",
        ));
    }
    let _release = Release(h);
    if h.poisoned.load(Ordering::Acquire) {
        return Err(Fail::new(
            intervade_status::INTERVADE_STATUS_PANIC,
            name,
            "an earlier call on this handle panicked (a bug: please report it); free the handle",
        ));
    }
    // SAFETY: the busy flag is ours until `_release` drops (acquired above), so this is the
    // only reference to the value for the call.
    f(unsafe { &mut *h.value.get() })
}

/// Whether the handle `p` (non-NULL, aligned) carries `tag`. Only its first field is read,
/// at offset 0 in every `Handle<_>` (`repr(C)`): a live handle of another type is
/// recognised as such without being read as this one.
fn is_tagged<T>(p: *const Handle<T>, tag: u64) -> bool {
    // SAFETY: non-NULL and aligned for `Handle<T>`, hence for its first field, an
    // `AtomicU64` at offset 0; by the API contract `p` points to a live handle (of some
    // type), all of which start with that field.
    unsafe { &*p.cast::<AtomicU64>() }.load(Ordering::Acquire) == tag
}

/// Frees the handle `p` (NULL: nothing). A handle that is not live (wrong tag) or is in
/// use by a call is left alone: freeing it then would be a use after free.
pub(crate) fn free<T>(p: *mut Handle<T>, tag: u64) {
    if p.is_null() || !p.is_aligned() {
        return;
    }
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        if !is_tagged(p, tag) {
            return;
        }
        // SAFETY: as in `with`.
        let h = unsafe { &*p };
        if h.busy.compare_exchange(false, true, Ordering::Acquire, Ordering::Relaxed).is_err() {
            return;
        }
        h.tag.store(FREED, Ordering::Release);
        // SAFETY: made by `make` (`Box::into_raw`), live (tag checked) and unused (busy flag
        // taken): the caller gives up the pointer with this call.
        drop(unsafe { Box::from_raw(p) });
    }));
}

#[cfg(test)]
mod tests {
    use super::*;

    const TAG: u64 = 0x1234;

    #[test]
    fn a_second_call_during_a_call_is_refused() {
        let p = make(TAG, 5_i32);
        let inner = with(p, TAG, "h", "thing", |_| with(p, TAG, "h", "thing", |v| Ok(*v)));
        let e = inner.unwrap_err();
        assert_eq!((e.status, e.field.as_str()), (intervade_status::INTERVADE_STATUS_BUSY, "h"));
        assert_eq!(with(p, TAG, "h", "thing", |v| Ok(*v)), Ok(5));
        free(p, TAG);
    }

    #[test]
    fn a_panic_poisons_the_handle() {
        let p = make(TAG, 5_i32);
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            with(p, TAG, "h", "thing", |_| -> Result<(), Fail> { panic!("test") })
        }));
        assert!(r.is_err());
        let e = with(p, TAG, "h", "thing", |v| Ok(*v)).unwrap_err();
        assert_eq!(e.status, intervade_status::INTERVADE_STATUS_PANIC);
        free(p, TAG);
    }

    #[test]
    fn a_wrong_tag_is_refused() {
        let p = make(TAG, 5_i32);
        let e = with(p, TAG + 1, "h", "thing", |v| Ok(*v)).unwrap_err();
        assert_eq!(e.status, intervade_status::INTERVADE_STATUS_INVALID_ARGUMENT);
        free(p, TAG + 1); // not freed: wrong tag
        free(p, TAG);
    }
}
