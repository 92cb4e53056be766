//! Counts the heap allocations made on this thread, the loaded binary's included: the host
//! executable defines `malloc` and its kin, which glibc lets a program replace for every
//! library in the process, and forwards each to glibc's own implementation.

#![allow(unsafe_code)]

use std::cell::Cell;
use std::ffi::{c_int, c_void};

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// The allocations made on this thread so far.
pub fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// The value of `f` and the number of allocations it made on this thread.
pub fn counted<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = allocations();
    let value = f();
    (value, allocations() - before)
}

fn count() {
    // during a thread's teardown the counter may be gone; those allocations are not ours
    let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
}

extern "C" {
    fn __libc_malloc(size: usize) -> *mut c_void;
    fn __libc_calloc(count: usize, size: usize) -> *mut c_void;
    fn __libc_realloc(pointer: *mut c_void, size: usize) -> *mut c_void;
    fn __libc_memalign(alignment: usize, size: usize) -> *mut c_void;
    fn __libc_free(pointer: *mut c_void);
}

/// # Safety
/// As C's `malloc`.
#[no_mangle]
pub unsafe extern "C" fn malloc(size: usize) -> *mut c_void {
    count();
    // SAFETY: glibc's own, with the caller's arguments.
    unsafe { __libc_malloc(size) }
}

/// # Safety
/// As C's `calloc`.
#[no_mangle]
pub unsafe extern "C" fn calloc(count_of: usize, size: usize) -> *mut c_void {
    count();
    // SAFETY: glibc's own, with the caller's arguments.
    unsafe { __libc_calloc(count_of, size) }
}

/// # Safety
/// As C's `realloc`.
#[no_mangle]
pub unsafe extern "C" fn realloc(pointer: *mut c_void, size: usize) -> *mut c_void {
    count();
    // SAFETY: glibc's own, with the caller's arguments.
    unsafe { __libc_realloc(pointer, size) }
}

/// # Safety
/// As C's `memalign`.
#[no_mangle]
pub unsafe extern "C" fn memalign(alignment: usize, size: usize) -> *mut c_void {
    count();
    // SAFETY: glibc's own, with the caller's arguments.
    unsafe { __libc_memalign(alignment, size) }
}

/// # Safety
/// As C's `aligned_alloc`.
#[no_mangle]
pub unsafe extern "C" fn aligned_alloc(alignment: usize, size: usize) -> *mut c_void {
    count();
    // SAFETY: glibc's own, with the caller's arguments.
    unsafe { __libc_memalign(alignment, size) }
}

/// # Safety
/// As C's `posix_memalign`.
#[no_mangle]
pub unsafe extern "C" fn posix_memalign(
    pointer: *mut *mut c_void,
    alignment: usize,
    size: usize,
) -> c_int {
    count();
    const ENOMEM: c_int = 12;
    // SAFETY: glibc's own, with the caller's arguments; `pointer` is writable as the caller
    // promises.
    unsafe {
        let memory = __libc_memalign(alignment, size);
        if memory.is_null() {
            return ENOMEM;
        }
        *pointer = memory;
    }
    0
}

/// # Safety
/// As C's `free`.
#[no_mangle]
pub unsafe extern "C" fn free(pointer: *mut c_void) {
    // SAFETY: glibc's own, with the caller's argument.
    unsafe { __libc_free(pointer) }
}

#[cfg(test)]
mod tests {
    #[test]
    fn this_threads_allocations_are_counted() {
        let ((), made) = super::counted(|| drop(std::hint::black_box(vec![0u8; 16])));
        assert_eq!(made, 1);
        let ((), none) = super::counted(|| {
            std::hint::black_box(1 + 1);
        });
        assert_eq!(none, 0);
    }
}
