//! The caller-provided workspace: every buffer of a decision, in memory the caller owns.
//!
//! The caller asks `intervade_workspace_size(max_secondaries, max_boxes)` for the byte
//! count (or computes it at compile time with `INTERVADE_WORKSPACE_SIZE(n, b)` from the
//! header), provides that many bytes aligned to `INTERVADE_WORKSPACE_ALIGN` (static,
//! stack or heap: its choice), and calls `intervade_workspace_init` once. The library
//! never allocates; the memory is the caller's to free after the last call.
//!
//! Layout (private, may change between versions): a header, then per secondary a slot for
//! its converted description, its prepared reachable sets and its result, then the
//! paving's free boxes and working queue, each region aligned to 16 bytes.

use crate::decision::intervade_secondary_result;
use crate::error::{intervade_error, Failure};
use crate::model::intervade_command_box;
use crate::status::intervade_status;
use core::ffi::c_void;
use core::marker::PhantomData;
use core::mem::{align_of, size_of};
use intervade_core::decide::{Buffers, SecondaryResult};
use intervade_core::secondary::Prepared;
use intervade_core::{Command, CommandBox, Secondary};

/// Alignment (bytes) the workspace memory must have.
pub const INTERVADE_WORKSPACE_ALIGN: usize = 16;
/// Fixed part of `INTERVADE_WORKSPACE_SIZE`: the header and region padding (bytes).
pub const INTERVADE_WORKSPACE_HEADER_BYTES: usize = 128;
/// Bytes per secondary of capacity.
pub const INTERVADE_WORKSPACE_BYTES_PER_SECONDARY: usize = 2048;
/// Bytes per paving box of capacity (a free box and a queue slot).
pub const INTERVADE_WORKSPACE_BYTES_PER_BOX: usize = 96;

/// Opaque handle to an initialised workspace (it is the caller's memory).
/// One decision at a time per workspace: do not share one between threads without a lock.
pub struct intervade_workspace {
    _opaque: [u8; 0],
}

const MAGIC: u64 = u64::from_le_bytes(*b"ivadews1");

/// Start of the caller's memory.
#[repr(C)]
struct Header {
    magic: u64,
    size: usize,
    max_secondaries: usize,
    max_boxes: usize,
    /// Valid results of the last decision (its number of secondaries; 0 after a failure).
    last_secondaries: usize,
    /// Valid free boxes of the last decision.
    last_free_boxes: usize,
}

/// Byte offsets of the regions.
#[derive(Clone, Copy)]
struct Layout {
    secondaries: usize,
    prepared: usize,
    results: usize,
    free: usize,
    stack: usize,
    end: usize,
}

const fn align_up(x: usize) -> usize {
    (x + (INTERVADE_WORKSPACE_ALIGN - 1)) & !(INTERVADE_WORKSPACE_ALIGN - 1)
}

const SECONDARY: usize = size_of::<Secondary<'static>>();
const PREPARED: usize = size_of::<Option<Prepared<'static>>>();
const RESULT: usize = size_of::<SecondaryResult>();
const BOX: usize = size_of::<CommandBox>();

// The documented constants bound the real layout: for every (n, b), layout(n, b).end is
// at most HEADER + n·(SECONDARY + PREPARED + RESULT) + 2·b·BOX + 4·15 (one padding per
// region), which these assertions keep within the documented size. A change of the core's
// types that breaks them fails the build here; then raise the constants (and regenerate
// the header).
const _: () = {
    assert!(align_up(size_of::<Header>()) + 4 * (INTERVADE_WORKSPACE_ALIGN - 1) <= INTERVADE_WORKSPACE_HEADER_BYTES);
    assert!(SECONDARY + PREPARED + RESULT <= INTERVADE_WORKSPACE_BYTES_PER_SECONDARY);
    assert!(2 * BOX <= INTERVADE_WORKSPACE_BYTES_PER_BOX);
    assert!(align_of::<Header>() <= INTERVADE_WORKSPACE_ALIGN);
    assert!(align_of::<Secondary<'static>>() <= INTERVADE_WORKSPACE_ALIGN);
    assert!(align_of::<Option<Prepared<'static>>>() <= INTERVADE_WORKSPACE_ALIGN);
    assert!(align_of::<SecondaryResult>() <= INTERVADE_WORKSPACE_ALIGN);
    assert!(align_of::<CommandBox>() <= INTERVADE_WORKSPACE_ALIGN);
};

/// The documented size, or `None` on overflow.
fn size_for(max_secondaries: usize, max_boxes: usize) -> Option<usize> {
    max_secondaries
        .checked_mul(INTERVADE_WORKSPACE_BYTES_PER_SECONDARY)?
        .checked_add(max_boxes.checked_mul(INTERVADE_WORKSPACE_BYTES_PER_BOX)?)?
        .checked_add(INTERVADE_WORKSPACE_HEADER_BYTES)
}

/// The regions for the capacities (only called once `size_for` did not overflow, which
/// bounds every sum below).
fn layout(max_secondaries: usize, max_boxes: usize) -> Layout {
    let secondaries = align_up(size_of::<Header>());
    let prepared = align_up(secondaries + max_secondaries * SECONDARY);
    let results = align_up(prepared + max_secondaries * PREPARED);
    let free = align_up(results + max_secondaries * RESULT);
    let stack = align_up(free + max_boxes * BOX);
    Layout { secondaries, prepared, results, free, stack, end: stack + max_boxes * BOX }
}

/// Bytes of workspace for up to `max_secondaries` secondaries and `max_boxes` paving boxes:
/// `INTERVADE_WORKSPACE_HEADER_BYTES + max_secondaries * INTERVADE_WORKSPACE_BYTES_PER_SECONDARY
/// + max_boxes * INTERVADE_WORKSPACE_BYTES_PER_BOX` (the macro `INTERVADE_WORKSPACE_SIZE`).
/// 0 if that overflows `size_t`. `max_boxes` may be 0 unless the paving method is used.
#[no_mangle]
pub extern "C" fn intervade_workspace_size(max_secondaries: usize, max_boxes: usize) -> usize {
    std::panic::catch_unwind(|| size_for(max_secondaries, max_boxes).unwrap_or(0)).unwrap_or(0)
}

/// Sets up `size` bytes at `memory` (aligned to `INTERVADE_WORKSPACE_ALIGN`, at least
/// `intervade_workspace_size(max_secondaries, max_boxes)`) as a workspace, and writes its
/// handle (the same address) into `*out`. The memory must stay valid, and untouched by the
/// caller, for as long as the handle is used.
#[no_mangle]
pub extern "C" fn intervade_workspace_init(
    memory: *mut c_void,
    size: usize,
    max_secondaries: usize,
    max_boxes: usize,
    out: *mut *mut intervade_workspace,
    error: *mut intervade_error,
) -> intervade_status {
    crate::guard::guard(error, || {
        crate::ptr::check_out(out, "out")?;
        let base = memory.cast::<u8>();
        if base.is_null() {
            return Err(Failure::new(intervade_status::INTERVADE_STATUS_NULL_POINTER, "memory", "must not be NULL"));
        }
        if (base as usize) % INTERVADE_WORKSPACE_ALIGN != 0 {
            return Err(Failure::new(
                intervade_status::INTERVADE_STATUS_MISALIGNED,
                "memory",
                "must be aligned to INTERVADE_WORKSPACE_ALIGN (16) bytes",
            ));
        }
        let need = size_for(max_secondaries, max_boxes)
            .ok_or(Failure::capacity("max_secondaries", "workspace size overflows size_t"))?;
        if size < need {
            return Err(Failure::capacity("size", "smaller than intervade_workspace_size(max_secondaries, max_boxes)"));
        }
        let l = layout(max_secondaries, max_boxes);
        debug_assert!(l.end <= need, "the documented size holds the layout");
        let empty = CommandBox::point(Command::new(0.0, 0.0, 0.0));
        // SAFETY: `memory` is non-NULL, 16-aligned and `size >= need >= l.end` bytes writable
        // (API contract); each region is aligned for its type (const assertions above) and
        // lies in [0, l.end). Only `write`s: the old contents are never read.
        unsafe {
            base.cast::<Header>().write(Header {
                magic: MAGIC,
                size,
                max_secondaries,
                max_boxes,
                last_secondaries: 0,
                last_free_boxes: 0,
            });
            for j in 0..max_secondaries {
                base.add(l.prepared).cast::<Option<Prepared>>().add(j).write(None);
                base.add(l.results).cast::<SecondaryResult>().add(j).write(SecondaryResult::default());
            }
            for i in 0..max_boxes {
                base.add(l.free).cast::<CommandBox>().add(i).write(empty);
                base.add(l.stack).cast::<CommandBox>().add(i).write(empty);
            }
        }
        crate::ptr::write(out, "out", memory.cast::<intervade_workspace>())
    })
}

/// An opened workspace: header checked, layout known. Borrows the caller's memory for `'w`.
pub(crate) struct Workspace<'w> {
    base: *mut u8,
    layout: Layout,
    max_secondaries: usize,
    max_boxes: usize,
    _memory: PhantomData<&'w mut u8>,
}

impl<'w> Workspace<'w> {
    /// Checks the handle: non-NULL, aligned, set up by `intervade_workspace_init`.
    pub(crate) fn open(ws: *const intervade_workspace, name: &'static str) -> Result<Self, Failure> {
        let base = ws.cast::<u8>().cast_mut();
        if base.is_null() {
            return Err(Failure::new(intervade_status::INTERVADE_STATUS_NULL_POINTER, name, "must not be NULL"));
        }
        if (base as usize) % INTERVADE_WORKSPACE_ALIGN != 0 {
            return Err(Failure::new(intervade_status::INTERVADE_STATUS_MISALIGNED, name, "is not a workspace handle"));
        }
        // SAFETY: non-NULL and aligned; by the API contract a handle points to at least a
        // header's worth of initialised workspace memory (from `intervade_workspace_init`).
        let h = unsafe { &*base.cast::<Header>() };
        let fits = size_for(h.max_secondaries, h.max_boxes).is_some_and(|need| need <= h.size);
        if h.magic != MAGIC || !fits {
            return Err(Failure::new(
                intervade_status::INTERVADE_STATUS_BAD_WORKSPACE,
                name,
                "was not set up by intervade_workspace_init, or was overwritten",
            ));
        }
        let (max_secondaries, max_boxes) = (h.max_secondaries, h.max_boxes);
        Ok(Self { base, layout: layout(max_secondaries, max_boxes), max_secondaries, max_boxes, _memory: PhantomData })
    }

    pub(crate) fn max_secondaries(&self) -> usize {
        self.max_secondaries
    }

    pub(crate) fn max_boxes(&self) -> usize {
        self.max_boxes
    }

    fn header(&mut self) -> &mut Header {
        // SAFETY: checked by `open`; `&mut self` makes this the only live reference to it.
        unsafe { &mut *self.base.cast::<Header>() }
    }

    /// Records how many results and free boxes of the last decision are valid.
    pub(crate) fn set_last(&mut self, secondaries: usize, free_boxes: usize) {
        let h = self.header();
        h.last_secondaries = secondaries;
        h.last_free_boxes = free_boxes;
    }

    /// Converts `descriptions` into the secondaries region and hands out the core's
    /// buffers. Both borrow `self`, so nothing else touches the memory meanwhile.
    pub(crate) fn split<'a, 's>(
        &'a mut self,
        descriptions: &'s [crate::secondary::intervade_secondary],
    ) -> Result<(&'a [Secondary<'s>], Buffers<'a, 's>), Failure> {
        let n = descriptions.len();
        assert!(n <= self.max_secondaries, "caller checks the capacity");
        let l = self.layout;
        // SAFETY: regions lie inside the caller's memory (`open` checked the size), are
        // aligned for their types and pairwise disjoint (see `layout`). The secondaries and
        // the prepared slots [0, n) are (re)written with `write` before any reference to
        // them exists, so stale contents (whose borrowed waypoints may have died) are never
        // read; results and boxes hold valid plain data since `intervade_workspace_init`.
        unsafe {
            let secondaries = self.base.add(l.secondaries).cast::<Secondary<'s>>();
            for (j, d) in descriptions.iter().enumerate() {
                secondaries.add(j).write(d.as_core(j)?);
            }
            let prepared = self.base.add(l.prepared).cast::<Option<Prepared<'s>>>();
            for j in 0..n {
                prepared.add(j).write(None);
            }
            let boxes = |offset: usize| core::slice::from_raw_parts_mut(self.base.add(offset).cast(), self.max_boxes);
            let buffers = Buffers {
                prepared: core::slice::from_raw_parts_mut(prepared, n),
                results: core::slice::from_raw_parts_mut(self.base.add(l.results).cast(), n),
                free: boxes(l.free),
                stack: boxes(l.stack),
            };
            Ok((core::slice::from_raw_parts(secondaries, n), buffers))
        }
    }

    fn result(&self, j: usize) -> SecondaryResult {
        // SAFETY: j < max_secondaries (callers check); initialised since init.
        unsafe { *self.base.add(self.layout.results).cast::<SecondaryResult>().add(j) }
    }

    fn free_box(&self, i: usize) -> CommandBox {
        // SAFETY: i < max_boxes (callers check); initialised since init.
        unsafe { *self.base.add(self.layout.free).cast::<CommandBox>().add(i) }
    }

    fn last(&self) -> (usize, usize) {
        // SAFETY: checked by `open`.
        let h = unsafe { &*self.base.cast::<Header>() };
        (h.last_secondaries.min(self.max_secondaries), h.last_free_boxes.min(self.max_boxes))
    }
}

/// The result for secondary `index` (`0 <= index < secondaries_len`) of the last successful
/// `intervade_decide` on this workspace.
#[no_mangle]
pub extern "C" fn intervade_workspace_result(
    workspace: *const intervade_workspace,
    index: usize,
    out: *mut intervade_secondary_result,
    error: *mut intervade_error,
) -> intervade_status {
    crate::guard::guard(error, || {
        let ws = Workspace::open(workspace, "workspace")?;
        if index >= ws.last().0 {
            return Err(Failure::new(
                intervade_status::INTERVADE_STATUS_OUT_OF_RANGE,
                "index",
                "not below the last decision's number of secondaries",
            ));
        }
        crate::ptr::write(out, "out", (&ws.result(index)).into())
    })
}

/// Proved-free box `index` (`0 <= index < decision.free_boxes`) of the last successful
/// paving decision on this workspace.
#[no_mangle]
pub extern "C" fn intervade_workspace_free_box(
    workspace: *const intervade_workspace,
    index: usize,
    out: *mut intervade_command_box,
    error: *mut intervade_error,
) -> intervade_status {
    crate::guard::guard(error, || {
        let ws = Workspace::open(workspace, "workspace")?;
        if index >= ws.last().1 {
            return Err(Failure::new(
                intervade_status::INTERVADE_STATUS_OUT_OF_RANGE,
                "index",
                "not below the last decision's free_boxes",
            ));
        }
        crate::ptr::write(out, "out", ws.free_box(index).into())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_documented_size_holds_the_layout() {
        for n in [0, 1, 2, 7, 64, 1000] {
            for b in [0, 1, 3, 256, 4096] {
                assert!(layout(n, b).end <= size_for(n, b).unwrap(), "n = {n}, b = {b}");
            }
        }
        assert_eq!(intervade_workspace_size(usize::MAX, 1), 0, "overflow is 0");
    }

    #[test]
    fn sizes() {
        eprintln!("secondary {SECONDARY} prepared {PREPARED} result {RESULT} box {BOX} header {}", size_of::<Header>());
    }
}
