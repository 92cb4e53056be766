//! The shapes both standards' functions share: instantiation, the getters and setters, the
//! debug-logging switch, the six FMU-state functions and Model Exchange's arrays of states,
//! derivatives and event indicators. Each takes the C function's name for its messages.

use super::exports::Exports;
use super::pointers::{getter_arrays, input_slice, output_slice, setter_arrays, text};
use super::{guarded, trace, CStatus, Component, Logger};
use crate::fmu_state::FmuState;
use crate::instance::Instance;
use crate::instantiation::Instantiation;
use crate::standard::{Call, InterfaceType};
use crate::status::Status;
use std::ffi::{c_char, c_void};
use std::panic::catch_unwind;

/// A new instance of the model `token` names, or NULL with the reason logged.
///
/// # Safety
/// `instance_name` and `token` are NULL or NUL-terminated strings.
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn instantiate<I: Exports>(
    function: &'static str,
    token_name: &'static str,
    logger: impl Fn(&str) -> Logger,
    instance_name: *const c_char,
    token: *const c_char,
    logging_on: bool,
    interface: InterfaceType,
    refusal: Option<String>,
    trace_arguments: impl FnOnce() -> String,
) -> *mut c_void {
    let created = catch_unwind(std::panic::AssertUnwindSafe(|| {
        // SAFETY: as the caller promises, for both strings.
        let (name, token) = unsafe { (text(instance_name), text(token)) };
        let request = Instantiation {
            function,
            token_name,
            name,
            token,
            logging_on,
            interface,
            refusal,
        };
        let component = Component::new(request.instance::<I, _>(logger)?);
        trace!(
            component,
            "{function}(instanceName = {:?}, {})",
            name.unwrap_or_default(),
            trace_arguments()
        );
        Some(component.into_handle())
    }));
    created.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `handle` is NULL or a live handle of `I`; `categories` points to `n_categories`
/// NUL-terminated strings when `n_categories > 0`.
pub(super) unsafe fn set_debug_logging<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    logging_on: bool,
    n_categories: usize,
    categories: *const *const c_char,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            let Some(pointers) = input_slice(categories, n_categories) else {
                return Err(component.instance.refuse(format_args!(
                    "{function}: categories is NULL with nCategories = {n_categories}"
                )));
            };
            let mut names = Vec::with_capacity(pointers.len());
            for &pointer in pointers {
                match text(pointer) {
                    Some(name) => names.push(name),
                    None => {
                        return Err(component
                            .instance
                            .refuse(format_args!("{function}: a category is NULL or not UTF-8")))
                    }
                }
            }
            let result = component
                .instance
                .set_debug_logging(function, logging_on, &names);
            component.follow_logging();
            result
        })
    }
}

/// A getter: checked slices in, the instance decides.
///
/// # Safety
/// `handle` is NULL or a live handle of `I`; `vr` and `value` point to `nvr` elements when
/// `nvr > 0`.
#[inline]
pub(super) unsafe fn get_values<I: Instance, T>(
    handle: *mut c_void,
    function: &'static str,
    vr: *const u32,
    nvr: usize,
    value: *mut T,
    n_values: usize,
    get: impl FnOnce(&mut I, &[u32], &mut [T]) -> Result<(), Status>,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, move |component| {
            trace!(component, "{function}(nvr = {nvr})");
            if n_values != nvr {
                return Err(refuse_value_count(
                    &mut component.instance,
                    function,
                    nvr,
                    n_values,
                ));
            }
            match getter_arrays(vr, value, nvr) {
                Some((vrs, values)) => get(&mut component.instance, vrs, values),
                None => Err(refuse_null_arrays(&mut component.instance, function, nvr)),
            }
        })
    }
}

/// A setter: checked slices in, the instance decides.
///
/// # Safety
/// As for [`get_values`], with `value` readable.
#[inline]
pub(super) unsafe fn set_values<I: Instance, T>(
    handle: *mut c_void,
    function: &'static str,
    vr: *const u32,
    nvr: usize,
    value: *const T,
    n_values: usize,
    set: impl FnOnce(&mut I, &[u32], &[T]) -> Result<(), Status>,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, move |component| {
            trace!(component, "{function}(nvr = {nvr})");
            if n_values != nvr {
                return Err(refuse_value_count(
                    &mut component.instance,
                    function,
                    nvr,
                    n_values,
                ));
            }
            match setter_arrays(vr, value, nvr) {
                Some((vrs, values)) => set(&mut component.instance, vrs, values),
                None => Err(refuse_null_arrays(&mut component.instance, function, nvr)),
            }
        })
    }
}

/// Out of line, so that the getters and setters keep nothing in memory for this message.
#[cold]
#[inline(never)]
fn refuse_null_arrays<I: Instance>(instance: &mut I, function: &str, nvr: usize) -> Status {
    instance.refuse(format_args!(
        "{function}: the value reference or value array is NULL with nvr = {nvr}"
    ))
}

/// FMI 3.0 passes the length of the values array apart; every variable here is a scalar.
#[cold]
#[inline(never)]
fn refuse_value_count<I: Instance>(
    instance: &mut I,
    function: &str,
    nvr: usize,
    n_values: usize,
) -> Status {
    instance.refuse(format_args!(
        "{function}: nValues = {n_values} with nValueReferences = {nvr}; every variable of \
         this FMU is a scalar, so the two must be equal"
    ))
}

/// A getter or setter of a type the model has no variables of: only the value references
/// are read, to name the first.
///
/// # Safety
/// `handle` is NULL or a live handle of `I`; `vr` points to `nvr` elements when `nvr > 0`.
pub(super) unsafe fn no_variables<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    call: Call,
    vr: *const u32,
    nvr: usize,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            trace!(component, "{function}(nvr = {nvr})");
            match input_slice(vr, nvr) {
                Some(vrs) => component.instance.no_variables_of_type(function, call, vrs),
                None => Err(refuse_null_arrays(&mut component.instance, function, nvr)),
            }
        })
    }
}

/// A function this FMU does not provide: `Error` and the reason, nothing changes.
///
/// # Safety
/// `handle` is NULL or a live handle of `I`.
pub(super) unsafe fn unsupported<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    why: &'static str,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            Err(component
                .instance
                .refuse(format_args!("{function} is not supported: {why}")))
        })
    }
}

/// The FMU-state argument's name in the standard of `function`.
fn state_argument(function: &str) -> &'static str {
    if function.starts_with("fmi2") {
        "FMUstate"
    } else {
        "FMUState"
    }
}

/// Puts a new FMU state into `*target`, reusing the one there if there is one (a non-NULL
/// state is updated in place, in both standards).
///
/// # Safety
/// `target` points to NULL or to a state from this library not yet freed.
unsafe fn store_state(target: *mut *mut c_void, state: FmuState, reuse: bool) {
    // SAFETY: as the caller promises.
    unsafe {
        if reuse && !(*target).is_null() {
            *(*target as *mut FmuState) = state;
        } else {
            *target = Box::into_raw(Box::new(state)) as *mut c_void;
        }
    }
}

/// # Safety
/// `state` is NULL or a state from this library not yet freed.
unsafe fn state_ref<'a>(state: *mut c_void) -> Option<&'a FmuState> {
    // SAFETY: as the caller promises.
    unsafe { (state as *const FmuState).as_ref() }
}

/// # Safety
/// `handle` is NULL or a live handle of `I`; `state` points to NULL or to a state from this
/// library not yet freed.
pub(super) unsafe fn get_fmu_state<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    state: *mut *mut c_void,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            trace!(component, "{function}()");
            if state.is_null() {
                return Err(component.instance.refuse(format_args!(
                    "{function}: {} is NULL",
                    state_argument(function)
                )));
            }
            let snapshot = component.instance.get_fmu_state(function)?;
            store_state(state, snapshot, true);
            Ok(())
        })
    }
}

/// # Safety
/// `handle` is NULL or a live handle of `I`; `state` is NULL or a state from this library
/// not yet freed.
pub(super) unsafe fn set_fmu_state<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    state: *mut c_void,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            trace!(component, "{function}()");
            match state_ref(state) {
                Some(state) => component.instance.set_fmu_state(function, state),
                None => Err(component.instance.refuse(format_args!(
                    "{function}: {} is NULL",
                    state_argument(function)
                ))),
            }
        })
    }
}

/// # Safety
/// `handle` is NULL or a live handle of `I`; `state` points to NULL or to a state from this
/// library not yet freed.
pub(super) unsafe fn free_fmu_state<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    state: *mut *mut c_void,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            trace!(component, "{function}()");
            if state.is_null() {
                return Err(component.instance.refuse(format_args!(
                    "{function}: {} is NULL",
                    state_argument(function)
                )));
            }
            component.instance.check_call(function, Call::FmuState)?;
            if !(*state).is_null() {
                drop(Box::from_raw(*state as *mut FmuState));
                *state = std::ptr::null_mut();
            }
            Ok(())
        })
    }
}

/// # Safety
/// `handle` is NULL or a live handle of `I`; `state` is NULL or a state from this library;
/// `size` is NULL or writable.
pub(super) unsafe fn serialized_fmu_state_size<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    state: *mut c_void,
    size: *mut usize,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            trace!(component, "{function}()");
            let (Some(state), Some(size)) = (state_ref(state), size.as_mut()) else {
                return Err(component.instance.refuse(format_args!(
                    "{function}: {} or size is NULL",
                    state_argument(function)
                )));
            };
            *size = component
                .instance
                .serialize_fmu_state(function, state)?
                .len();
            Ok(())
        })
    }
}

/// # Safety
/// `handle` is NULL or a live handle of `I`; `state` is NULL or a state from this library;
/// `buffer` is NULL or holds `size` writable bytes.
pub(super) unsafe fn serialize_fmu_state<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    state: *mut c_void,
    buffer: *mut u8,
    size: usize,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            trace!(component, "{function}(size = {size})");
            let (Some(state), Some(buffer)) = (state_ref(state), output_slice(buffer, size)) else {
                return Err(component.instance.refuse(format_args!(
                    "{function}: {} or serializedState is NULL",
                    state_argument(function)
                )));
            };
            let bytes = component.instance.serialize_fmu_state(function, state)?;
            if bytes.len() != buffer.len() {
                return Err(component.instance.refuse(format_args!(
                    "{function}: size = {size}, but the state takes {} bytes (ask for the \
                     serialized size first)",
                    bytes.len()
                )));
            }
            buffer.copy_from_slice(&bytes);
            Ok(())
        })
    }
}

/// # Safety
/// `handle` is NULL or a live handle of `I`; `buffer` is NULL or holds `size` readable
/// bytes; `state` is NULL or writable.
pub(super) unsafe fn deserialize_fmu_state<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    buffer: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            trace!(component, "{function}(size = {size})");
            let Some(bytes) = input_slice(buffer, size).filter(|_| !state.is_null()) else {
                return Err(component.instance.refuse(format_args!(
                    "{function}: serializedState or {} is NULL",
                    state_argument(function)
                )));
            };
            let snapshot = component.instance.deserialize_fmu_state(function, bytes)?;
            store_state(state, snapshot, false);
            Ok(())
        })
    }
}

/// A Model Exchange call that takes no array.
///
/// # Safety
/// `handle` is NULL or a live handle of `I`.
pub(super) unsafe fn model_exchange<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    call: impl FnOnce(&mut I) -> Result<(), Status>,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            trace!(component, "{function}()");
            call(&mut component.instance)
        })
    }
}

/// A Model Exchange call that reads an array of `n` values (`argument` names the count).
///
/// # Safety
/// `handle` is NULL or a live handle of `I`; `values` points to `n` readable values when
/// `n > 0`.
pub(super) unsafe fn model_exchange_in<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    argument: &str,
    values: *const f64,
    n: usize,
    call: impl FnOnce(&mut I, &[f64]) -> Result<(), Status>,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            trace!(component, "{function}({argument} = {n})");
            match input_slice(values, n) {
                Some(values) => call(&mut component.instance, values),
                None => Err(component.instance.refuse(format_args!(
                    "{function}: the array is NULL with {argument} = {n}"
                ))),
            }
        })
    }
}

/// A Model Exchange call that fills an array of `n` values (`argument` names the count).
///
/// # Safety
/// `handle` is NULL or a live handle of `I`; `values` points to `n` writable values when
/// `n > 0`.
pub(super) unsafe fn model_exchange_out<I: Instance>(
    handle: *mut c_void,
    function: &'static str,
    argument: &str,
    values: *mut f64,
    n: usize,
    call: impl FnOnce(&mut I, &mut [f64]) -> Result<(), Status>,
) -> CStatus {
    // SAFETY: as the caller promises.
    unsafe {
        guarded::<I>(handle, function, |component| {
            trace!(component, "{function}({argument} = {n})");
            match output_slice(values, n) {
                Some(values) => call(&mut component.instance, values),
                None => Err(component.instance.refuse(format_args!(
                    "{function}: the array is NULL with {argument} = {n}"
                ))),
            }
        })
    }
}
