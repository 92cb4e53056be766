//! The 34 FMI 2.0 co-simulation functions, and the only module with `unsafe` code.
//!
//! Its job is to turn C pointers into safe Rust values and back: NULL and length checks,
//! C strings, the component and FMU-state handles, and the host's logger. Every entry point
//! runs inside `catch_unwind`, so a panic becomes `fmi2Fatal` and a log line, never an abort
//! of the host. Everything else is decided by the [`Slave`] behind the component.

#![allow(unsafe_code)]
#![allow(non_snake_case)]
#![deny(unsafe_op_in_unsafe_fn)]

use super::fmu_state::FmuState;
use super::instance::{AnswerType, Slave, StatusAnswer, StatusQuery};
use super::logging::Category;
use super::Status;
use crate::models::{self, AnyInstance};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ops::{Deref, DerefMut};
use std::panic::{catch_unwind, AssertUnwindSafe};

type Component = *mut c_void;
type FmuStateHandle = *mut c_void;
type Boolean = c_int;
type LoggerCallback = unsafe extern "C" fn(
    environment: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    ...
);

/// `fmi2CallbackFunctions`. Memory management is the FMU's own
/// (`canNotUseMemoryManagementFunctions="true"`), so only the logger and environment are used.
#[repr(C)]
pub struct CallbackFunctions {
    logger: Option<LoggerCallback>,
    _allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    _free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    _step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    component_environment: *mut c_void,
}

const CO_SIMULATION: c_int = 1;

/// The host's logger, bound to one instance's name and the host's environment pointer.
pub struct Logger {
    callback: LoggerCallback,
    environment: *mut c_void,
    instance_name: CString,
    name: String,
}

impl Logger {
    fn new(callback: LoggerCallback, environment: *mut c_void, name: &str) -> Self {
        Logger {
            callback,
            environment,
            instance_name: c_text(name),
            name: name.to_owned(),
        }
    }

    pub fn instance_name(&self) -> &str {
        &self.name
    }

    /// The finished text goes as the format argument with every `%` doubled: C hosts run it
    /// through printf, ctypes hosts (fmpy) cannot read varargs at all.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        let text = c_text(&message.replace('%', "%%"));
        // SAFETY: the host keeps the callback and its environment valid while the instance
        // lives (FMI 2.0, 2.1.5); every string passed is NUL-terminated and outlives the call.
        unsafe {
            (self.callback)(
                self.environment,
                self.instance_name.as_ptr(),
                status as c_int,
                category.c_name().as_ptr(),
                text.as_ptr(),
            )
        }
    }
}

fn c_text(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}

/// What a component points to: the instance, and whether it traces calls (`logCalls`). The
/// switch is kept here, beside the instance, so that with tracing off a call does not even
/// build its trace message (see [`trace!`]).
struct Handle {
    slave: AnyInstance,
    traces_calls: bool,
}

impl Handle {
    fn new(slave: AnyInstance) -> Self {
        let traces_calls = slave.traces_calls();
        Handle {
            slave,
            traces_calls,
        }
    }
}

/// The instance's own functions are reached through the handle.
impl Deref for Handle {
    type Target = AnyInstance;
    fn deref(&self) -> &AnyInstance {
        &self.slave
    }
}

impl DerefMut for Handle {
    fn deref_mut(&mut self) -> &mut AnyInstance {
        &mut self.slave
    }
}

/// Traces a call under `logCalls`; the message is formatted only when that category is on,
/// and out of line, so that a call with tracing off keeps nothing in memory for it.
macro_rules! trace {
    ($handle:expr, $($message:tt)+) => {
        if $handle.traces_calls {
            trace_out_of_line(&$handle.slave, move |slave| slave.trace(format_args!($($message)+)));
        }
    };
}

#[cold]
#[inline(never)]
fn trace_out_of_line(slave: &AnyInstance, trace: impl FnOnce(&AnyInstance)) {
    trace(slave);
}

/// SAFETY: `c` is NULL or a component from `fmi2Instantiate` not yet freed.
unsafe fn handle_of<'a>(c: Component) -> Option<&'a mut Handle> {
    // SAFETY: as the caller promises; the component is a leaked `Box<Handle>`.
    unsafe { (c as *mut Handle).as_mut() }
}

/// Runs `body` on the instance behind a component; NULL gets `fmi2Error` (there is no
/// logger to tell), a panic gets `fmi2Fatal` and a log line.
#[inline(always)]
fn guarded(
    handle: Option<&mut Handle>,
    function: &'static str,
    body: impl FnOnce(&mut Handle) -> Status,
) -> c_int {
    let Some(handle) = handle else {
        return Status::Error as c_int;
    };
    match catch_unwind(AssertUnwindSafe(|| body(&mut *handle))) {
        Ok(status) => status as c_int,
        Err(payload) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                handle.report_panic(function, &*payload)
            }));
            Status::Fatal as c_int
        }
    }
}

/// SAFETY: when `len > 0` and `ptr` is not NULL, `ptr` points to `len` readable values.
unsafe fn input_slice<'a, T>(ptr: *const T, len: usize) -> Option<&'a [T]> {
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
unsafe fn output_slice<'a, T>(ptr: *mut T, len: usize) -> Option<&'a mut [T]> {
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
unsafe fn getter_arrays<'a, T>(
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
unsafe fn setter_arrays<'a, T>(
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
unsafe fn text<'a>(ptr: *const c_char) -> Option<&'a str> {
    if ptr.is_null() {
        None
    } else {
        // SAFETY: as the caller promises.
        unsafe { CStr::from_ptr(ptr) }.to_str().ok()
    }
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// `functions` is NULL or points to an `fmi2CallbackFunctions`; the strings are NULL or
/// NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: c_int,
    fmu_guid: *const c_char,
    fmu_resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    let created = catch_unwind(|| {
        // SAFETY: as the host promises.
        let functions = unsafe { functions.as_ref() }?;
        let callback = functions.logger?;
        let environment = functions.component_environment;
        // SAFETY: as the host promises, for all three strings.
        let (name, guid, resources) = unsafe {
            (
                text(instance_name),
                text(fmu_guid),
                text(fmu_resource_location),
            )
        };
        let Some(name) = name.filter(|n| !n.is_empty()) else {
            Logger::new(callback, environment, "").log(
                Status::Error,
                Category::Error,
                "fmi2Instantiate: instanceName is NULL, empty or not UTF-8",
            );
            return None;
        };
        let logger = Logger::new(callback, environment, name);
        let refuse = |message: &str| {
            logger.log(
                Status::Error,
                Category::Error,
                &format!("fmi2Instantiate: {message}"),
            );
            None
        };
        if fmu_type != CO_SIMULATION {
            return refuse(&format!(
                "fmuType = {fmu_type}: this FMU implements co-simulation (fmi2CoSimulation = 1) \
                 only"
            ));
        }
        let Some(guid) = guid else {
            return refuse("fmuGUID is NULL or not UTF-8");
        };
        let Some(model) = models::by_guid(guid) else {
            return refuse(&format!(
                "fmuGUID {guid} matches none of the models in this binary ({}); the \
                 modelDescription.xml and the binary come from different builds",
                models::describe_all()
            ));
        };
        let slave = (model.create)(logger, logging_on != 0);
        let handle = Handle::new(slave);
        trace!(
            handle,
            "fmi2Instantiate(instanceName = {name:?}, fmuResourceLocation = {resources:?})"
        );
        Some(Box::into_raw(Box::new(handle)) as Component)
    });
    created.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate`, not used again afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: as the host promises; the component was leaked from this very box type.
        let handle = unsafe { Box::from_raw(c as *mut Handle) };
        trace!(handle, "fmi2FreeInstance()");
        drop(handle);
    });
}

/// # Safety
/// `categories` points to `n_categories` NUL-terminated strings when `n_categories > 0`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Component,
    logging_on: Boolean,
    n_categories: usize,
    categories: *const *const c_char,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, "fmi2SetDebugLogging", |handle| {
        // SAFETY: as the host promises.
        let Some(pointers) = (unsafe { input_slice(categories, n_categories) }) else {
            return handle.refuse(format_args!(
                "fmi2SetDebugLogging: categories is NULL with nCategories = {n_categories}"
            ));
        };
        let mut names = Vec::with_capacity(pointers.len());
        for &pointer in pointers {
            // SAFETY: as the host promises.
            match unsafe { text(pointer) } {
                Some(name) => names.push(name),
                None => {
                    return handle.refuse(format_args!(
                        "fmi2SetDebugLogging: a category is NULL or not UTF-8"
                    ))
                }
            }
        }
        let status = handle.set_debug_logging(logging_on != 0, &names);
        handle.traces_calls = handle.slave.traces_calls();
        status
    })
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Component,
    _tolerance_defined: Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Boolean,
    stop_time: f64,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, "fmi2SetupExperiment", |handle| {
        trace!(
            handle,
            "fmi2SetupExperiment(startTime = {start_time}, stopTimeDefined = {stop_time_defined}, \
             stopTime = {stop_time})"
        );
        handle.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
    })
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(
        unsafe { handle_of(c) },
        "fmi2EnterInitializationMode",
        |handle| {
            trace!(handle, "fmi2EnterInitializationMode()");
            handle.enter_initialization_mode()
        },
    )
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(
        unsafe { handle_of(c) },
        "fmi2ExitInitializationMode",
        |handle| {
            trace!(handle, "fmi2ExitInitializationMode()");
            handle.exit_initialization_mode()
        },
    )
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Component) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, "fmi2Terminate", |handle| {
        trace!(handle, "fmi2Terminate()");
        handle.terminate()
    })
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Component) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, "fmi2Reset", |handle| {
        trace!(handle, "fmi2Reset()");
        handle.reset()
    })
}

/// Shared shape of the getters: checked slices in, the slave decides.
///
/// # Safety
/// `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[inline]
unsafe fn get_values<T>(
    c: Component,
    function: &'static str,
    vr: *const u32,
    nvr: usize,
    value: *mut T,
    get: impl FnOnce(&mut AnyInstance, &[u32], &mut [T]) -> Status,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, function, move |handle| {
        trace!(handle, "{function}(nvr = {nvr})");
        // SAFETY: as the host promises.
        match unsafe { getter_arrays(vr, value, nvr) } {
            Some((vrs, values)) => get(handle, vrs, values),
            None => refuse_null_arrays(handle, function, nvr),
        }
    })
}

/// Out of line, so that the getters and setters keep nothing in memory for this message.
#[cold]
#[inline(never)]
fn refuse_null_arrays(handle: &mut Handle, function: &str, nvr: usize) -> Status {
    handle.refuse(format_args!(
        "{function}: vr or value is NULL with nvr = {nvr}"
    ))
}

/// Shared shape of the setters.
///
/// # Safety
/// `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[inline]
unsafe fn set_values<T>(
    c: Component,
    function: &'static str,
    vr: *const u32,
    nvr: usize,
    value: *const T,
    set: impl FnOnce(&mut AnyInstance, &[u32], &[T]) -> Status,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, function, move |handle| {
        trace!(handle, "{function}(nvr = {nvr})");
        // SAFETY: as the host promises.
        match unsafe { setter_arrays(vr, value, nvr) } {
            Some((vrs, values)) => set(handle, vrs, values),
            None => refuse_null_arrays(handle, function, nvr),
        }
    })
}

/// # Safety
/// `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *mut f64,
) -> c_int {
    // SAFETY: forwarded from the host's promise.
    unsafe { get_values(c, "fmi2GetReal", vr, nvr, value, |s, v, x| s.get_real(v, x)) }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *mut c_int,
) -> c_int {
    // SAFETY: forwarded from the host's promise.
    unsafe {
        get_values(c, "fmi2GetInteger", vr, nvr, value, |s, v, x| {
            s.get_integer(v, x)
        })
    }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *mut Boolean,
) -> c_int {
    // SAFETY: forwarded from the host's promise.
    unsafe {
        get_values(c, "fmi2GetBoolean", vr, nvr, value, |s, v, x| {
            s.get_boolean(v, x)
        })
    }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *mut *const c_char,
) -> c_int {
    // SAFETY: forwarded from the host's promise.
    unsafe {
        get_values(c, "fmi2GetString", vr, nvr, value, |s, v, _| {
            s.get_string(v)
        })
    }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *const f64,
) -> c_int {
    // SAFETY: forwarded from the host's promise.
    unsafe { set_values(c, "fmi2SetReal", vr, nvr, value, |s, v, x| s.set_real(v, x)) }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *const c_int,
) -> c_int {
    // SAFETY: forwarded from the host's promise.
    unsafe {
        set_values(c, "fmi2SetInteger", vr, nvr, value, |s, v, x| {
            s.set_integer(v, x)
        })
    }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *const Boolean,
) -> c_int {
    // SAFETY: forwarded from the host's promise.
    unsafe {
        set_values(c, "fmi2SetBoolean", vr, nvr, value, |s, v, x| {
            s.set_boolean(v, x)
        })
    }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *const *const c_char,
) -> c_int {
    // SAFETY: forwarded from the host's promise.
    unsafe {
        set_values(c, "fmi2SetString", vr, nvr, value, |s, v, _| {
            s.set_string(v)
        })
    }
}

/// Puts a new FMU state into `*handle`, reusing the one there if there is one (FMI 2.0,
/// 2.1.8: a non-NULL `*FMUstate` is updated in place).
///
/// # Safety
/// `handle` points to NULL or to a state from this library not yet freed.
unsafe fn store_state(handle: *mut FmuStateHandle, state: FmuState, reuse: bool) {
    // SAFETY: as the caller promises.
    unsafe {
        if reuse && !(*handle).is_null() {
            *(*handle as *mut FmuState) = state;
        } else {
            *handle = Box::into_raw(Box::new(state)) as FmuStateHandle;
        }
    }
}

/// # Safety
/// `state` is NULL or a state from this library not yet freed.
unsafe fn state_ref<'a>(state: FmuStateHandle) -> Option<&'a FmuState> {
    // SAFETY: as the caller promises.
    unsafe { (state as *const FmuState).as_ref() }
}

/// # Safety
/// `state` points to NULL or to a state from this library not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, state: *mut FmuStateHandle) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, "fmi2GetFMUstate", |handle| {
        trace!(handle, "fmi2GetFMUstate()");
        if state.is_null() {
            return handle.refuse(format_args!("fmi2GetFMUstate: FMUstate is NULL"));
        }
        match handle.get_fmu_state() {
            Ok(snapshot) => {
                // SAFETY: as the host promises.
                unsafe { store_state(state, snapshot, true) };
                Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// # Safety
/// `state` is NULL or a state from this library not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, state: FmuStateHandle) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, "fmi2SetFMUstate", |handle| {
        trace!(handle, "fmi2SetFMUstate()");
        // SAFETY: as the host promises.
        match unsafe { state_ref(state) } {
            Some(state) => handle.set_fmu_state(state),
            None => handle.refuse(format_args!("fmi2SetFMUstate: FMUstate is NULL")),
        }
    })
}

/// # Safety
/// `state` points to NULL or to a state from this library not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, state: *mut FmuStateHandle) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, "fmi2FreeFMUstate", |handle| {
        trace!(handle, "fmi2FreeFMUstate()");
        if state.is_null() {
            return handle.refuse(format_args!("fmi2FreeFMUstate: FMUstate is NULL"));
        }
        let allowed = handle.check_fmu_state_call("fmi2FreeFMUstate");
        if allowed != Status::Ok {
            return allowed;
        }
        // SAFETY: as the host promises; the state was leaked from this very box type.
        unsafe {
            if !(*state).is_null() {
                drop(Box::from_raw(*state as *mut FmuState));
                *state = std::ptr::null_mut();
            }
        }
        Status::Ok
    })
}

/// # Safety
/// `state` is NULL or a state from this library; `size` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Component,
    state: FmuStateHandle,
    size: *mut usize,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(
        unsafe { handle_of(c) },
        "fmi2SerializedFMUstateSize",
        |handle| {
            trace!(handle, "fmi2SerializedFMUstateSize()");
            // SAFETY: as the host promises.
            let (state, size) = unsafe { (state_ref(state), size.as_mut()) };
            let (Some(state), Some(size)) = (state, size) else {
                return handle.refuse(format_args!(
                    "fmi2SerializedFMUstateSize: FMUstate or size is NULL"
                ));
            };
            match handle.serialize_fmu_state(state) {
                Ok(bytes) => {
                    *size = bytes.len();
                    Status::Ok
                }
                Err(status) => status,
            }
        },
    )
}

/// # Safety
/// `state` is NULL or a state from this library; `buffer` is NULL or holds `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Component,
    state: FmuStateHandle,
    buffer: *mut u8,
    size: usize,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, "fmi2SerializeFMUstate", |handle| {
        trace!(handle, "fmi2SerializeFMUstate(size = {size})");
        // SAFETY: as the host promises.
        let (state, buffer) = unsafe { (state_ref(state), output_slice(buffer, size)) };
        let (Some(state), Some(buffer)) = (state, buffer) else {
            return handle.refuse(format_args!(
                "fmi2SerializeFMUstate: FMUstate or serializedState is NULL"
            ));
        };
        match handle.serialize_fmu_state(state) {
            Ok(bytes) if bytes.len() == buffer.len() => {
                buffer.copy_from_slice(&bytes);
                Status::Ok
            }
            Ok(bytes) => handle.refuse(format_args!(
                "fmi2SerializeFMUstate: size = {size}, but the state takes {} bytes (ask \
                 fmi2SerializedFMUstateSize)",
                bytes.len()
            )),
            Err(status) => status,
        }
    })
}

/// # Safety
/// `buffer` is NULL or holds `size` bytes; `state` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Component,
    buffer: *const u8,
    size: usize,
    state: *mut FmuStateHandle,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(
        unsafe { handle_of(c) },
        "fmi2DeSerializeFMUstate",
        |handle| {
            trace!(handle, "fmi2DeSerializeFMUstate(size = {size})");
            // SAFETY: as the host promises.
            let bytes = unsafe { input_slice(buffer, size) };
            let Some(bytes) = bytes.filter(|_| !state.is_null()) else {
                return handle.refuse(format_args!(
                    "fmi2DeSerializeFMUstate: serializedState or FMUstate is NULL"
                ));
            };
            match handle.deserialize_fmu_state(bytes) {
                Ok(snapshot) => {
                    // SAFETY: `state` is writable, as the host promises; a new state is made.
                    unsafe { store_state(state, snapshot, false) };
                    Status::Ok
                }
                Err(status) => status,
            }
        },
    )
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Component,
    _unknowns: *const u32,
    _n_unknowns: usize,
    _knowns: *const u32,
    _n_knowns: usize,
    _known_seed: *const f64,
    _unknown_sensitivity: *mut f64,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(
        unsafe { handle_of(c) },
        "fmi2GetDirectionalDerivative",
        |handle| {
            handle.refuse(format_args!(
            "fmi2GetDirectionalDerivative is not supported (providesDirectionalDerivative=\"false\")"
        ))
        },
    )
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Component,
    _vr: *const u32,
    _nvr: usize,
    _order: *const c_int,
    _value: *const f64,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(
        unsafe { handle_of(c) },
        "fmi2SetRealInputDerivatives",
        |handle| {
            handle.refuse(format_args!(
                "fmi2SetRealInputDerivatives is not supported (canInterpolateInputs=\"false\"): \
             inputs are held over each step"
            ))
        },
    )
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Component,
    _vr: *const u32,
    _nvr: usize,
    _order: *const c_int,
    _value: *mut f64,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(
        unsafe { handle_of(c) },
        "fmi2GetRealOutputDerivatives",
        |handle| {
            handle.refuse(format_args!(
                "fmi2GetRealOutputDerivatives is not supported (maxOutputDerivativeOrder=\"0\")"
            ))
        },
    )
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Component,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: Boolean,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, "fmi2DoStep", |handle| {
        trace!(
            handle,
            "fmi2DoStep(currentCommunicationPoint = {current_communication_point}, \
             communicationStepSize = {communication_step_size})"
        );
        handle.do_step(current_communication_point, communication_step_size)
    })
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Component) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, "fmi2CancelStep", |handle| {
        handle.refuse(format_args!(
            "fmi2CancelStep: illegal call sequence: steps are synchronous, none is in progress"
        ))
    })
}

/// Shared shape of the status getters.
///
/// # Safety
/// `value` is NULL or writable.
unsafe fn get_status<T>(
    c: Component,
    query: StatusQuery,
    value: *mut T,
    convert: fn(StatusAnswer) -> Option<T>,
) -> c_int {
    // SAFETY: `c` is NULL or a live component, as the host promises.
    guarded(unsafe { handle_of(c) }, query.function, |handle| {
        trace!(handle, "{}(kind = {})", query.function, query.kind);
        // SAFETY: as the host promises.
        let Some(value) = (unsafe { value.as_mut() }) else {
            return handle.refuse(format_args!("{}: value is NULL", query.function));
        };
        match handle.status(query).map(convert) {
            Ok(Some(answer)) => {
                *value = answer;
                Status::Ok
            }
            Ok(None) => Status::Discard,
            Err(status) => status,
        }
    })
}

fn status_query(function: &'static str, kind: c_int, answer: AnswerType) -> StatusQuery {
    StatusQuery {
        function,
        kind,
        answer,
    }
}

/// # Safety
/// `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: Component, kind: c_int, value: *mut c_int) -> c_int {
    let query = status_query("fmi2GetStatus", kind, AnswerType::Status);
    // SAFETY: forwarded from the host's promise.
    unsafe {
        get_status(c, query, value, |answer| match answer {
            StatusAnswer::Status(status) => Some(status as c_int),
            _ => None,
        })
    }
}

/// # Safety
/// `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, kind: c_int, value: *mut f64) -> c_int {
    let query = status_query("fmi2GetRealStatus", kind, AnswerType::Real);
    // SAFETY: forwarded from the host's promise.
    unsafe {
        get_status(c, query, value, |answer| match answer {
            StatusAnswer::Real(time) => Some(time),
            _ => None,
        })
    }
}

/// # Safety
/// `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Component,
    kind: c_int,
    value: *mut c_int,
) -> c_int {
    let query = status_query("fmi2GetIntegerStatus", kind, AnswerType::Integer);
    // SAFETY: forwarded from the host's promise; no integer status exists, nothing is written.
    unsafe { get_status(c, query, value, |_| None) }
}

/// # Safety
/// `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Component,
    kind: c_int,
    value: *mut Boolean,
) -> c_int {
    let query = status_query("fmi2GetBooleanStatus", kind, AnswerType::Boolean);
    // SAFETY: forwarded from the host's promise.
    unsafe {
        get_status(c, query, value, |answer| match answer {
            StatusAnswer::Boolean(flag) => Some(Boolean::from(flag)),
            _ => None,
        })
    }
}

/// # Safety
/// `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Component,
    kind: c_int,
    value: *mut *const c_char,
) -> c_int {
    let query = status_query("fmi2GetStringStatus", kind, AnswerType::String);
    // SAFETY: forwarded from the host's promise; no string status exists, nothing is written.
    unsafe { get_status(c, query, value, |_| None) }
}
