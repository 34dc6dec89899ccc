//! The caller's pointers: NULL and alignment checked before any dereference.
//!
//! Safety contract of the API (documented in the header): a non-NULL pointer points to a
//! live, initialised object of its type (an array of the given length), not written by
//! anyone else during the call. Under that contract these helpers are sound: they reject
//! NULL and misaligned pointers, which the contract does not exclude.

use crate::error::Failure;
use crate::status::intervade_status;

fn check<T>(p: *const T, name: &'static str) -> Result<(), Failure> {
    if p.is_null() {
        return Err(Failure::new(intervade_status::INTERVADE_STATUS_NULL_POINTER, name, "must not be NULL"));
    }
    if !p.is_aligned() {
        return Err(Failure::new(intervade_status::INTERVADE_STATUS_MISALIGNED, name, "is not aligned for its type"));
    }
    Ok(())
}

/// The object behind an input pointer, by value (every input type is `Copy` plain data).
pub(crate) fn read<T: Copy>(p: *const T, name: &'static str) -> Result<T, Failure> {
    check(p, name)?;
    // SAFETY: non-NULL and aligned (checked); live and initialised by the API contract.
    Ok(unsafe { *p })
}

/// Writes an output through its pointer.
pub(crate) fn write<T>(p: *mut T, name: &'static str, value: T) -> Result<(), Failure> {
    check(p, name)?;
    // SAFETY: non-NULL and aligned (checked); writable by the API contract. `write` does not
    // read (or drop) the old contents, which may be uninitialised.
    unsafe { p.write(value) };
    Ok(())
}

/// Checks an output pointer without writing it yet (so a bad one fails before any work).
pub(crate) fn check_out<T>(p: *mut T, name: &'static str) -> Result<(), Failure> {
    check(p.cast_const(), name)
}

/// The array behind `(p, len)`; an empty slice for `len == 0`, whatever `p` is.
pub(crate) fn slice<'a, T>(p: *const T, len: usize, name: &'static str) -> Result<&'a [T], Failure> {
    if len == 0 {
        return Ok(&[]);
    }
    check(p, name)?;
    // No object is larger than isize::MAX bytes.
    let most = isize::MAX as usize / size_of::<T>().max(1);
    if len > most {
        return Err(Failure::invalid(name, "has {value} elements, more than the address space holds ({bound})")
            .with_numbers(most, len));
    }
    // SAFETY: non-NULL, aligned, size within isize::MAX (checked); `len` live, initialised
    // elements by the API contract, not mutated during the call.
    Ok(unsafe { core::slice::from_raw_parts(p, len) })
}
