//! C arrays and strings as Rust slices and `&str`, with the NULL and length checks that
//! keep a wrong argument an error rather than undefined behaviour.

use std::ffi::{c_char, CStr};

/// SAFETY: when `len > 0` and `ptr` is not NULL, `ptr` points to `len` readable values.
pub(super) unsafe fn input_slice<'a, T>(ptr: *const T, len: usize) -> Option<&'a [T]> {
    if len == 0 {
        Some(&[])
    } else if ptr.is_null() || len > isize::MAX as usize / size_of::<T>().max(1) {
        None
    } else {
        // SAFETY: as the caller promises.
        Some(unsafe { std::slice::from_raw_parts(ptr, len) })
    }
}

/// SAFETY: when `len > 0` and `ptr` is not NULL, `ptr` points to `len` writable values.
pub(super) unsafe fn output_slice<'a, T>(ptr: *mut T, len: usize) -> Option<&'a mut [T]> {
    if len == 0 {
        Some(&mut [])
    } else if ptr.is_null() || len > isize::MAX as usize / size_of::<T>().max(1) {
        None
    } else {
        // SAFETY: as the caller promises.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, len) })
    }
}

/// Whether a getter's or setter's two arrays can hold `nvr` elements of `T`: both pointers
/// non-NULL and the length within what a slice may span. One test for both, since these
/// calls are the inner loop of every master.
fn arrays_usable<T>(vr: *const u32, value: *const T, nvr: usize) -> bool {
    let widest = size_of::<T>().max(size_of::<u32>());
    !vr.is_null() && !value.is_null() && nvr <= isize::MAX as usize / widest
}

/// SAFETY: when `nvr > 0` and both are not NULL, `vr` points to `nvr` readable and `value`
/// to `nvr` writable values.
pub(super) unsafe fn getter_arrays<'a, T>(
    vr: *const u32,
    value: *mut T,
    nvr: usize,
) -> Option<(&'a [u32], &'a mut [T])> {
    if nvr == 0 {
        Some((&[], &mut []))
    } else if arrays_usable(vr, value.cast_const(), nvr) {
        // SAFETY: as the caller promises.
        Some(unsafe {
            (
                std::slice::from_raw_parts(vr, nvr),
                std::slice::from_raw_parts_mut(value, nvr),
            )
        })
    } else {
        None
    }
}

/// SAFETY: when `nvr > 0` and both are not NULL, both point to `nvr` readable values.
pub(super) unsafe fn setter_arrays<'a, T>(
    vr: *const u32,
    value: *const T,
    nvr: usize,
) -> Option<(&'a [u32], &'a [T])> {
    if nvr == 0 {
        Some((&[], &[]))
    } else if arrays_usable(vr, value, nvr) {
        // SAFETY: as the caller promises.
        Some(unsafe {
            (
                std::slice::from_raw_parts(vr, nvr),
                std::slice::from_raw_parts(value, nvr),
            )
        })
    } else {
        None
    }
}

/// SAFETY: `ptr` is NULL or a NUL-terminated string.
pub(super) unsafe fn text<'a>(ptr: *const c_char) -> Option<&'a str> {
    if ptr.is_null() {
        None
    } else {
        // SAFETY: as the caller promises.
        unsafe { CStr::from_ptr(ptr) }.to_str().ok()
    }
}

/// A string argument for a trace: quoted, or NULL.
///
/// SAFETY: `ptr` is NULL or a NUL-terminated string.
pub(super) unsafe fn quoted(ptr: *const c_char) -> String {
    // SAFETY: as the caller promises.
    match unsafe { text(ptr) } {
        Some(text) => format!("{text:?}"),
        None if ptr.is_null() => "NULL".to_owned(),
        None => "(not UTF-8)".to_owned(),
    }
}
