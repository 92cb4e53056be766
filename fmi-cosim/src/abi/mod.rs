//! The C ABI of FMI 2.0 and FMI 3.0 co-simulation, and the only module with `unsafe` code.
//!
//! Its job is to turn C pointers into safe Rust values and back: NULL and length checks,
//! C strings, the instance and FMU-state handles, and the host's logger. Every entry point
//! runs inside `catch_unwind`, so a panic becomes a `Fatal` status and a log line, never an
//! abort of the host. Everything else is decided by the [`Instance`] behind the handle.
//!
//! The functions here are generic over the binary's instance type, and written in the types of
//! the official headers ([`headers`]); [`export_fmus!`] (in `exports`) declares that type and
//! exports one `extern "C"` function per standard function, each forwarding to its namesake
//! here and checked against the header's type of it.
//!
//! [`export_fmus!`]: crate::export_fmus

#![allow(unsafe_code)]
#![allow(non_snake_case)]
// the standards' own names for their constants, as the headers spell them
#![allow(non_upper_case_globals)]

mod exports;
pub mod fmi2;
pub mod fmi3;
pub mod headers;
mod logger;
mod pointers;
mod shared;

pub use exports::{Constructor, Exports};
pub use logger::Logger;

use crate::instance::Instance;
use crate::status::Status;
use std::ffi::c_void;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// `fmi2Status` and `fmi3Status`: one C enum type in both headers, which every function
/// here returns.
pub type CStatus = headers::fmi2::fmi2Status;
const _: fn(headers::fmi3::fmi3Status) -> CStatus = |status| status;

impl Status {
    fn to_c(self) -> CStatus {
        self as CStatus
    }
}

/// What an `fmi2Component` or `fmi3Instance` points to: the instance, and whether it traces
/// calls (`logCalls`). The switch is kept here, beside the instance, so that with tracing
/// off a call does not even build its trace message (see [`trace!`]).
pub struct Component<I> {
    instance: I,
    traces_calls: bool,
}

impl<I: Instance> Component<I> {
    fn new(instance: I) -> Self {
        let traces_calls = instance.traces_calls();
        Component {
            instance,
            traces_calls,
        }
    }

    /// Boxed and leaked: the host holds it until it frees the instance.
    fn into_handle(self) -> *mut c_void {
        Box::into_raw(Box::new(self)) as *mut c_void
    }

    /// To call after the logging settings may have changed.
    fn follow_logging(&mut self) {
        self.traces_calls = self.instance.traces_calls();
    }
}

/// Traces a call under `logCalls`; the message is formatted only when that category is on,
/// and out of line, so that a call with tracing off keeps nothing in memory for it.
macro_rules! trace {
    ($component:expr, $($message:tt)+) => {
        if $component.traces_calls {
            $crate::abi::trace_out_of_line(&$component.instance, move |instance| {
                $crate::instance::Instance::trace(instance, format_args!($($message)+))
            });
        }
    };
}
pub(crate) use trace;

#[cold]
#[inline(never)]
pub(crate) fn trace_out_of_line<I>(instance: &I, trace: impl FnOnce(&I)) {
    trace(instance);
}

/// The component behind a handle.
///
/// # Safety
/// `handle` is NULL or a handle from this binary's instantiate function for this very
/// instance type, not yet freed.
unsafe fn component<'a, I>(handle: *mut c_void) -> Option<&'a mut Component<I>> {
    // SAFETY: as the caller promises; the handle is a leaked `Box<Component<I>>`.
    unsafe { (handle as *mut Component<I>).as_mut() }
}

/// Runs `body` on the component behind a handle; NULL gets `Error` (there is no logger to
/// tell), a panic gets `Fatal` and a log line.
///
/// # Safety
/// As for [`component`].
#[inline(always)]
unsafe fn guarded<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    body: impl FnOnce(&mut Component<I>) -> Result<(), Status>,
) -> CStatus {
    // SAFETY: as the caller promises.
    let Some(component) = (unsafe { component::<I>(handle) }) else {
        return Status::Error.to_c();
    };
    match catch_unwind(AssertUnwindSafe(|| body(&mut *component))) {
        Ok(Ok(())) => Status::Ok.to_c(),
        Ok(Err(status)) => status.to_c(),
        Err(payload) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                component.instance.report_panic(function, &*payload)
            }));
            Status::Fatal.to_c()
        }
    }
}

/// Frees a component; NULL is a no-op, as the standards ask.
///
/// # Safety
/// As for [`component`], and the handle is not used again.
unsafe fn free<I: Instance>(handle: *mut c_void, function: &'static str) {
    if handle.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: as the caller promises; the handle was leaked from this very box type.
        let component = unsafe { Box::from_raw(handle as *mut Component<I>) };
        trace!(component, "{function}()");
        drop(component);
    });
}
