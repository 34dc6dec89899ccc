//! The caller-provided workspace: every buffer of a decision, in memory the caller owns.
//!
//! The caller asks `intervade_workspace_size(max_secondaries, max_boxes)` for the byte
//! count (or computes it at compile time with `INTERVADE_WORKSPACE_SIZE(n, b)` from the
//! header), provides that many bytes aligned to `INTERVADE_WORKSPACE_ALIGN` (static,
//! stack or heap: its choice), and calls `intervade_workspace_init` once. The library
//! never allocates; the memory is the caller's to free after the last call.
//!
//! Layout (private, may change between versions): a header (atomics: magic, seal, capacities,
//! busy flag, counts of the last decision), then per secondary a slot for its converted
//! description, its prepared reachable sets, the core's result and the result kept for
//! `intervade_workspace_result` (plain integers), then the paving's free boxes and working
//! queue, each region aligned to 16 bytes.
//!
//! One call at a time: every entry point takes the header's busy flag (compare-and-swap)
//! before touching anything else and releases it on return, so a re-entrant call (from a
//! cost callback) or a concurrent one (another thread) is refused with
//! `INTERVADE_STATUS_BUSY` instead of aliasing the regions the call in progress borrows.

use crate::decision::{intervade_secondary_result, INTERVADE_MAX_PIECES};
use crate::error::{intervade_error, Failure};
use crate::inclusion::intervade_inclusion;
use crate::limits::{INTERVADE_MAX_BOXES, INTERVADE_MAX_SECONDARIES};
use crate::model::intervade_command_box;
use crate::status::intervade_status;
use core::ffi::c_void;
use core::marker::PhantomData;
use core::mem::{align_of, size_of};
use core::sync::atomic::{AtomicUsize, Ordering};
use intervade_core::decide::{Buffers, Pending, SecondaryResult};
use intervade_core::secondary::Prepared;
use intervade_core::{Command, CommandBox, Secondary};

/// Alignment (bytes) the workspace memory must have.
pub const INTERVADE_WORKSPACE_ALIGN: usize = 16;
/// Fixed part of `INTERVADE_WORKSPACE_SIZE`: the header and region padding (bytes).
pub const INTERVADE_WORKSPACE_HEADER_BYTES: usize = 128;
/// Bytes per secondary of capacity.
pub const INTERVADE_WORKSPACE_BYTES_PER_SECONDARY: usize = 3328;
/// Bytes per paving box of capacity (a free box and a queue slot: a box, the secondaries
/// still to test it against, its priority).
pub const INTERVADE_WORKSPACE_BYTES_PER_BOX: usize = 112;

/// Opaque handle to an initialised workspace (it is the caller's memory).
/// One call at a time per workspace, enforced: a call on a workspace in use by another call
/// (a re-entrant call from a cost callback, or another thread) fails with
/// `INTERVADE_STATUS_BUSY` naming `workspace`, and changes nothing.
pub struct intervade_workspace {
    _opaque: [u8; 0],
}

const MAGIC: usize = u64::from_le_bytes(*b"ivadews2") as usize;

/// `busy` of a workspace no call is using, and of one a call holds.
const FREE: usize = 0;
const HELD: usize = 1;

/// Start of the caller's memory. Every field is an atomic integer: any bytes are a valid
/// `Header` (the memory may hold anything before `intervade_workspace_init`), and concurrent
/// calls only ever share it through atomics. `busy` serialises the calls: every entry point
/// takes it (compare-and-swap) before it reads or writes anything else of the workspace,
/// and releases it when it returns.
#[repr(C)]
struct Header {
    magic: AtomicUsize,
    /// `seal(size, max_secondaries, max_boxes)`: a header whose capacities were changed
    /// behind the library's back is refused.
    seal: AtomicUsize,
    size: AtomicUsize,
    max_secondaries: AtomicUsize,
    max_boxes: AtomicUsize,
    busy: AtomicUsize,
    /// Valid results of the last decision (its number of secondaries; 0 after a failure).
    last_secondaries: AtomicUsize,
    /// Valid free boxes of the last decision.
    last_free_boxes: AtomicUsize,
}

/// A check word over the capacities (not cryptographic: it catches accidents, such as a
/// stray write or memory set up for another size).
fn seal(size: usize, max_secondaries: usize, max_boxes: usize) -> usize {
    let mut h = MAGIC;
    for x in [size, max_secondaries, max_boxes] {
        h = (h ^ x).wrapping_mul(0x9E37_79B9_7F4A_7C15_u64 as usize).rotate_left(23);
    }
    h
}

/// The outcome for one secondary as kept in the workspace for `intervade_workspace_result`:
/// plain integers and doubles, valid for any bytes, checked when read.
#[repr(C)]
#[derive(Clone, Copy)]
struct Kept {
    /// An `intervade_inclusion` value.
    test: u32,
    /// 0 or 1.
    has_box: u32,
    collision_box: intervade_command_box,
    /// At most `INTERVADE_MAX_PIECES`.
    piece_count: u32,
    pieces: [intervade_command_box; INTERVADE_MAX_PIECES],
}

/// Byte offsets of the regions.
#[derive(Clone, Copy)]
struct Layout {
    secondaries: usize,
    prepared: usize,
    results: usize,
    kept: usize,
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
const KEPT: usize = size_of::<Kept>();
const BOX: usize = size_of::<CommandBox>();
const SLOT: usize = size_of::<Pending>();
const PAD: usize = INTERVADE_WORKSPACE_ALIGN - 1;

// The documented constants bound the real layout: every region starts aligned, so the
// padding after a region is at most PAD, and none after an empty one. The four paddings
// after the per-secondary regions are there only when n >= 1 (charged to the per-secondary
// bytes), the one between the two box regions only when b >= 1 (charged to the header).
// Hence layout(n, b).end <= HEADER + n·PER_SECONDARY + b·PER_BOX. A change of the core's
// types that breaks these fails the build here; then raise the constants (and regenerate
// the header).
const _: () = {
    assert!(align_up(size_of::<Header>()) + PAD <= INTERVADE_WORKSPACE_HEADER_BYTES);
    assert!(SECONDARY + PREPARED + RESULT + KEPT + 4 * PAD <= INTERVADE_WORKSPACE_BYTES_PER_SECONDARY);
    assert!(BOX + SLOT <= INTERVADE_WORKSPACE_BYTES_PER_BOX);
    assert!(align_of::<Header>() <= INTERVADE_WORKSPACE_ALIGN);
    assert!(align_of::<Secondary<'static>>() <= INTERVADE_WORKSPACE_ALIGN);
    assert!(align_of::<Option<Prepared<'static>>>() <= INTERVADE_WORKSPACE_ALIGN);
    assert!(align_of::<SecondaryResult>() <= INTERVADE_WORKSPACE_ALIGN);
    assert!(align_of::<Kept>() <= INTERVADE_WORKSPACE_ALIGN);
    assert!(align_of::<CommandBox>() <= INTERVADE_WORKSPACE_ALIGN);
    assert!(align_of::<Pending>() <= INTERVADE_WORKSPACE_ALIGN);
};

/// The documented size, or `None` on overflow.
fn size_for(max_secondaries: usize, max_boxes: usize) -> Option<usize> {
    max_secondaries
        .checked_mul(INTERVADE_WORKSPACE_BYTES_PER_SECONDARY)?
        .checked_add(max_boxes.checked_mul(INTERVADE_WORKSPACE_BYTES_PER_BOX)?)?
        .checked_add(INTERVADE_WORKSPACE_HEADER_BYTES)
}

/// The capacities within their bounds.
fn check_capacities(max_secondaries: usize, max_boxes: usize) -> Result<(), Failure> {
    Failure::at_most(
        "max_secondaries",
        max_secondaries,
        INTERVADE_MAX_SECONDARIES,
        "must be at most {bound} (INTERVADE_MAX_SECONDARIES), not {value}",
    )?;
    Failure::at_most(
        "max_boxes",
        max_boxes,
        INTERVADE_MAX_BOXES,
        "must be at most {bound} (INTERVADE_MAX_BOXES), not {value}",
    )
}

/// The regions for the capacities (only called once `size_for` did not overflow, which
/// bounds every sum below).
fn layout(max_secondaries: usize, max_boxes: usize) -> Layout {
    let secondaries = align_up(size_of::<Header>());
    let prepared = align_up(secondaries + max_secondaries * SECONDARY);
    let results = align_up(prepared + max_secondaries * PREPARED);
    let kept = align_up(results + max_secondaries * RESULT);
    let free = align_up(kept + max_secondaries * KEPT);
    let stack = align_up(free + max_boxes * BOX);
    Layout { secondaries, prepared, results, kept, free, stack, end: stack + max_boxes * SLOT }
}

/// Bytes of workspace for up to `max_secondaries` secondaries and `max_boxes` paving boxes:
/// `INTERVADE_WORKSPACE_HEADER_BYTES + max_secondaries * INTERVADE_WORKSPACE_BYTES_PER_SECONDARY +
/// max_boxes * INTERVADE_WORKSPACE_BYTES_PER_BOX` (the macro `INTERVADE_WORKSPACE_SIZE`); 0 if
/// `max_secondaries > INTERVADE_MAX_SECONDARIES` or `max_boxes > INTERVADE_MAX_BOXES` (which
/// `intervade_workspace_init` refuses). `max_boxes` may be 0 unless the paving method is used.
#[no_mangle]
pub extern "C" fn intervade_workspace_size(max_secondaries: usize, max_boxes: usize) -> usize {
    std::panic::catch_unwind(|| {
        check_capacities(max_secondaries, max_boxes)
            .ok()
            .and_then(|()| size_for(max_secondaries, max_boxes))
            .unwrap_or(0)
    })
    .unwrap_or(0)
}

/// Sets up `size` bytes at `memory` (aligned to `INTERVADE_WORKSPACE_ALIGN`, at least
/// `intervade_workspace_size(max_secondaries, max_boxes)`) as a workspace, and writes its
/// handle (the same address) into `*out`. The memory must stay valid, and untouched by the
/// caller, for as long as the handle is used; freeing it is the caller's, after the last
/// call. `max_secondaries <= INTERVADE_MAX_SECONDARIES`, `max_boxes <= INTERVADE_MAX_BOXES`.
/// Memory that already is a workspace in use by a call is refused with
/// `INTERVADE_STATUS_BUSY` (set up again only once that call has returned). Setting up the
/// same fresh memory from two threads at once is not supported.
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
        check_capacities(max_secondaries, max_boxes)?;
        let need = size_for(max_secondaries, max_boxes).unwrap_or(usize::MAX);
        if size < need {
            return Err(Failure::capacity(
                "size",
                "is {value} bytes, less than intervade_workspace_size(max_secondaries, max_boxes) = {bound}",
            )
            .with_numbers(need, size));
        }
        let l = layout(max_secondaries, max_boxes);
        debug_assert!(l.end <= need, "the documented size holds the layout");
        // SAFETY: `memory` is non-NULL, 16-aligned and `size >= need >= l.end` bytes
        // writable (API contract). Every field of `Header` is an atomic integer, valid for
        // whatever bytes the memory holds, and only accessed atomically.
        let h = unsafe { &*base.cast::<Header>() };
        if h.magic.load(Ordering::Acquire) == MAGIC {
            // Already a workspace: take it as any call does, or refuse if a call holds it.
            if h.busy.compare_exchange(FREE, HELD, Ordering::Acquire, Ordering::Relaxed).is_err() {
                return Err(busy("memory"));
            }
        } else {
            h.busy.store(HELD, Ordering::Relaxed);
        }
        let empty = CommandBox::point(Command::new(0.0, 0.0, 0.0));
        let kept = Kept {
            test: 0,
            has_box: 0,
            collision_box: empty.into(),
            piece_count: 0,
            pieces: [empty.into(); INTERVADE_MAX_PIECES],
        };
        // SAFETY: each region is aligned for its type (const assertions above), lies in
        // [size_of::<Header>(), l.end) and is disjoint from the others (see `layout`); no
        // call uses them (`busy` is held). Only `write`s: the old contents are never read.
        unsafe {
            for j in 0..max_secondaries {
                base.add(l.prepared).cast::<Option<Prepared>>().add(j).write(None);
                base.add(l.results).cast::<SecondaryResult>().add(j).write(SecondaryResult::default());
                base.add(l.kept).cast::<Kept>().add(j).write(kept);
            }
            for i in 0..max_boxes {
                base.add(l.free).cast::<CommandBox>().add(i).write(empty);
                base.add(l.stack).cast::<Pending>().add(i).write(Pending::EMPTY);
            }
        }
        h.size.store(size, Ordering::Relaxed);
        h.max_secondaries.store(max_secondaries, Ordering::Relaxed);
        h.max_boxes.store(max_boxes, Ordering::Relaxed);
        h.seal.store(seal(size, max_secondaries, max_boxes), Ordering::Relaxed);
        h.last_secondaries.store(0, Ordering::Relaxed);
        h.last_free_boxes.store(0, Ordering::Relaxed);
        h.magic.store(MAGIC, Ordering::Release);
        h.busy.store(FREE, Ordering::Release);
        crate::ptr::write(out, "out", memory.cast::<intervade_workspace>())
    })
}

/// The failure of a call on a workspace another call holds.
fn busy(name: &'static str) -> Failure {
    Failure::new(
        intervade_status::INTERVADE_STATUS_BUSY,
        name,
        "is in use by another call (a re-entrant call from a callback, or another thread): one call at a time",
    )
}

/// A workspace held by the current call: its header checked, its busy flag taken (released
/// on drop, a panic's unwinding included), its layout known. The busy flag makes it the only
/// `Workspace` of its memory at any time, which is what makes handing out the regions as
/// Rust references (`split`) sound. Borrows the caller's memory for `'w`.
pub(crate) struct Workspace<'w> {
    base: *mut u8,
    layout: Layout,
    max_secondaries: usize,
    max_boxes: usize,
    _memory: PhantomData<&'w mut u8>,
}

impl Drop for Workspace<'_> {
    fn drop(&mut self) {
        self.header().busy.store(FREE, Ordering::Release);
    }
}

impl<'w> Workspace<'w> {
    /// Checks the handle (non-NULL, aligned, set up by `intervade_workspace_init`, header
    /// intact) and takes it for the call: `INTERVADE_STATUS_BUSY` if another call holds it.
    pub(crate) fn open(ws: *const intervade_workspace, name: &'static str) -> Result<Self, Failure> {
        let base = ws.cast::<u8>().cast_mut();
        if base.is_null() {
            return Err(Failure::new(intervade_status::INTERVADE_STATUS_NULL_POINTER, name, "must not be NULL"));
        }
        if (base as usize) % INTERVADE_WORKSPACE_ALIGN != 0 {
            return Err(Failure::new(intervade_status::INTERVADE_STATUS_MISALIGNED, name, "is not a workspace handle"));
        }
        let bad = Failure::new(
            intervade_status::INTERVADE_STATUS_BAD_WORKSPACE,
            name,
            "was not set up by intervade_workspace_init, or was overwritten",
        );
        // SAFETY: non-NULL and aligned; by the API contract a handle points to at least a
        // header's worth of workspace memory. Any bytes are a valid `Header` (atomics only).
        let h = unsafe { &*base.cast::<Header>() };
        if h.magic.load(Ordering::Acquire) != MAGIC {
            return Err(bad);
        }
        match h.busy.compare_exchange(FREE, HELD, Ordering::Acquire, Ordering::Relaxed) {
            Ok(_) => {}
            Err(HELD) => return Err(busy(name)),
            Err(_) => return Err(bad),
        }
        // Held from here: dropping `ws` (also on the error paths below) releases it.
        let mut ws = Self { base, layout: layout(0, 0), max_secondaries: 0, max_boxes: 0, _memory: PhantomData };
        let (size, n, b) = (
            h.size.load(Ordering::Relaxed),
            h.max_secondaries.load(Ordering::Relaxed),
            h.max_boxes.load(Ordering::Relaxed),
        );
        let fits = check_capacities(n, b).is_ok() && size_for(n, b).is_some_and(|need| need <= size);
        if !fits || h.seal.load(Ordering::Relaxed) != seal(size, n, b) {
            return Err(bad);
        }
        (ws.layout, ws.max_secondaries, ws.max_boxes) = (layout(n, b), n, b);
        Ok(ws)
    }

    pub(crate) fn max_secondaries(&self) -> usize {
        self.max_secondaries
    }

    pub(crate) fn max_boxes(&self) -> usize {
        self.max_boxes
    }

    fn header(&self) -> &Header {
        // SAFETY: checked by `open`; atomics only, so a shared reference is fine even while
        // another thread's `open` reads the same header.
        unsafe { &*self.base.cast::<Header>() }
    }

    /// Records how many results and free boxes of the last decision are valid.
    pub(crate) fn set_last(&mut self, secondaries: usize, free_boxes: usize) {
        let h = self.header();
        h.last_secondaries.store(secondaries.min(self.max_secondaries), Ordering::Relaxed);
        h.last_free_boxes.store(free_boxes.min(self.max_boxes), Ordering::Relaxed);
    }

    /// Converts `descriptions` into the secondaries region and hands out the core's
    /// buffers. Both borrow `self`, the call's only `Workspace` of this memory (the busy
    /// flag), so nothing else reads or writes these regions while they are borrowed.
    pub(crate) fn split<'a, 's>(
        &'a mut self,
        descriptions: &'s [crate::secondary::intervade_secondary],
    ) -> Result<(&'a [Secondary<'s>], Buffers<'a, 's>), Failure> {
        let n = descriptions.len();
        assert!(n <= self.max_secondaries, "caller checks the capacity");
        let (l, b) = (self.layout, self.max_boxes);
        // Raw pointers to the regions, all derived from `base` (the caller's pointer, with
        // the provenance of the whole memory), none through a reference to the header.
        // SAFETY: every offset is within the memory (`open` checked the size against the
        // layout of the capacities in the sealed header).
        let (secondaries, prepared, results, free, stack) = unsafe {
            (
                self.base.add(l.secondaries).cast::<Secondary<'s>>(),
                self.base.add(l.prepared).cast::<Option<Prepared<'s>>>(),
                self.base.add(l.results).cast::<SecondaryResult>(),
                self.base.add(l.free).cast::<CommandBox>(),
                self.base.add(l.stack).cast::<Pending>(),
            )
        };
        // First every write, while no reference into the regions exists: the slots [0, n)
        // are (re)written with `write`, so their old contents (stale secondaries whose
        // borrowed waypoints may have died, or whatever the caller scribbled over them) are
        // never read. The boxes and queue slots are plain numbers, valid for any bytes.
        for (j, d) in descriptions.iter().enumerate() {
            let s = d.as_core(j)?;
            // SAFETY: j < n <= max_secondaries slots, aligned, inside the memory (above).
            unsafe { secondaries.add(j).write(s) };
        }
        for j in 0..n {
            // SAFETY: as above.
            unsafe {
                prepared.add(j).write(None);
                results.add(j).write(SecondaryResult::default());
            }
        }
        // Then the references, one per region: the regions are pairwise disjoint (see
        // `layout`), each of its full length, initialised just above (the boxes since
        // `intervade_workspace_init`), and they live no longer than `&'a mut self`.
        // SAFETY: as said.
        unsafe {
            let buffers = Buffers {
                prepared: core::slice::from_raw_parts_mut(prepared, n),
                results: core::slice::from_raw_parts_mut(results, n),
                free: core::slice::from_raw_parts_mut(free, b),
                stack: core::slice::from_raw_parts_mut(stack, b),
            };
            Ok((core::slice::from_raw_parts(secondaries, n), buffers))
        }
    }

    /// Keeps the results of the decision that just ran on `n` secondaries (as plain data,
    /// for `intervade_workspace_result`) and its number of free boxes.
    pub(crate) fn finish(&mut self, n: usize, free_boxes: usize) {
        assert!(n <= self.max_secondaries, "caller checks the capacity");
        for j in 0..n {
            // SAFETY: j < max_secondaries; written by `split` and the core since (plain
            // data, read by value while no reference into the region exists); the kept slot
            // is plain integers and doubles, written whole.
            unsafe {
                let r = *self.base.add(self.layout.results).cast::<SecondaryResult>().add(j);
                let (piece_count, pieces) = crate::decision::pieces_of(&r);
                let kept = Kept {
                    test: crate::inclusion::inclusion_code(r.test) as u32,
                    has_box: u32::from(r.collision_box.is_some()),
                    collision_box: r.collision_box.map(Into::into).unwrap_or_default(),
                    piece_count: piece_count as u32,
                    pieces,
                };
                self.base.add(self.layout.kept).cast::<Kept>().add(j).write(kept);
            }
        }
        self.set_last(n, free_boxes);
    }

    /// The kept result `j` (< max_secondaries), checked: bytes the caller wrote over it are
    /// reported, never read as a Rust enum or bool.
    fn result(&self, j: usize) -> Result<intervade_secondary_result, Failure> {
        // SAFETY: j < max_secondaries (callers check); any bytes are a valid `Kept`.
        let k = unsafe { *self.base.add(self.layout.kept).cast::<Kept>().add(j) };
        let test = match k.test {
            0 => intervade_inclusion::INTERVADE_INCLUSION_COLLIDING,
            1 => intervade_inclusion::INTERVADE_INCLUSION_FREE,
            2 => intervade_inclusion::INTERVADE_INCLUSION_UNDECIDED,
            _ => return Err(overwritten()),
        };
        let has_collision_box = match k.has_box {
            0 => false,
            1 => true,
            _ => return Err(overwritten()),
        };
        let piece_count = k.piece_count as usize;
        if piece_count > INTERVADE_MAX_PIECES {
            return Err(overwritten());
        }
        Ok(intervade_secondary_result {
            test,
            has_collision_box,
            collision_box: k.collision_box,
            piece_count,
            pieces: k.pieces,
        })
    }

    fn free_box(&self, i: usize) -> CommandBox {
        // SAFETY: i < max_boxes (callers check); plain doubles, valid for any bytes.
        unsafe { *self.base.add(self.layout.free).cast::<CommandBox>().add(i) }
    }

    fn last(&self) -> (usize, usize) {
        let h = self.header();
        (
            h.last_secondaries.load(Ordering::Relaxed).min(self.max_secondaries),
            h.last_free_boxes.load(Ordering::Relaxed).min(self.max_boxes),
        )
    }
}

/// A kept result that is no value the library writes.
fn overwritten() -> Failure {
    Failure::new(
        intervade_status::INTERVADE_STATUS_BAD_WORKSPACE,
        "workspace",
        "was overwritten since the last decision (its results are not the library's)",
    )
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
        let r = ws.result(index)?;
        crate::ptr::write(out, "out", r)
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
        let (n, b) = (INTERVADE_MAX_SECONDARIES, INTERVADE_MAX_BOXES);
        assert!(layout(n, b).end <= size_for(n, b).unwrap(), "at the bounds");
    }

    fn fresh(n: usize, b: usize) -> (Vec<u128>, *mut intervade_workspace) {
        let size = size_for(n, b).unwrap();
        let mut memory = vec![0u128; size.div_ceil(16)];
        let mut ws = core::ptr::null_mut();
        let st = intervade_workspace_init(memory.as_mut_ptr().cast(), size, n, b, &mut ws, core::ptr::null_mut());
        assert_eq!(st, intervade_status::INTERVADE_STATUS_OK);
        (memory, ws)
    }

    /// The header's words, by field (the order of `Header`).
    fn word(ws: *mut intervade_workspace, field: usize) -> &'static AtomicUsize {
        // SAFETY: the test's live workspace; every header field is an `AtomicUsize`.
        unsafe { &*ws.cast::<AtomicUsize>().add(field) }
    }

    #[test]
    fn a_header_changed_behind_the_librarys_back_is_refused() {
        const SEAL: usize = 1;
        const BUSY: usize = 5;
        assert_eq!(core::mem::offset_of!(Header, seal), SEAL * size_of::<usize>());
        assert_eq!(core::mem::offset_of!(Header, busy), BUSY * size_of::<usize>());
        // Magic, seal, size, max_secondaries, max_boxes: any change is caught.
        for field in 0..5 {
            let (_memory, ws) = fresh(2, 3);
            word(ws, field).fetch_xor(1, Ordering::Relaxed);
            let e = Workspace::open(ws, "workspace").err().expect("refused");
            assert_eq!((e.status, e.field), (intervade_status::INTERVADE_STATUS_BAD_WORKSPACE, "workspace"), "{field}");
        }
        // The busy flag: held is BUSY, anything else is not the library's.
        let (_memory, ws) = fresh(2, 3);
        let held = Workspace::open(ws, "workspace").expect("free");
        let e = Workspace::open(ws, "workspace").err().expect("refused");
        assert_eq!((e.status, e.field), (intervade_status::INTERVADE_STATUS_BUSY, "workspace"));
        drop(held);
        assert!(Workspace::open(ws, "workspace").is_ok(), "released on drop");
        word(ws, BUSY).store(7, Ordering::Relaxed);
        let e = Workspace::open(ws, "workspace").err().expect("refused");
        assert_eq!(e.status, intervade_status::INTERVADE_STATUS_BAD_WORKSPACE);
        // Set up again (the memory is not in use): fine.
        word(ws, BUSY).store(FREE, Ordering::Relaxed);
        let mut out = core::ptr::null_mut();
        let st = intervade_workspace_init(ws.cast(), size_for(2, 3).unwrap(), 1, 1, &mut out, core::ptr::null_mut());
        assert_eq!(st, intervade_status::INTERVADE_STATUS_OK);
        let w = Workspace::open(ws, "workspace").expect("free");
        assert_eq!((w.max_secondaries(), w.max_boxes()), (1, 1));
    }

    #[test]
    fn a_panic_during_a_call_releases_the_workspace() {
        let (_memory, ws) = fresh(1, 0);
        let r = std::panic::catch_unwind(|| {
            let _held = Workspace::open(ws, "workspace").expect("free");
            panic!("test panic");
        });
        assert!(r.is_err());
        assert!(Workspace::open(ws, "workspace").is_ok());
    }

    #[test]
    fn sizes() {
        eprintln!("secondary {SECONDARY} prepared {PREPARED} result {RESULT} box {BOX} header {}", size_of::<Header>());
    }
}
