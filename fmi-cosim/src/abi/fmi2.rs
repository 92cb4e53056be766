//! The functions of FMI 2.0, co-simulation, Model Exchange and their common part, generic
//! over the binary's instance type. [`export_fmus!`](crate::export_fmus) exports each under its C
//! name; the `# Safety` of each is the standard's contract on its arguments.

use super::exports::Exports;
use super::headers::fmi2::*;
use super::logger::Logger;
use super::shared;
use super::{free, guarded, trace, CStatus};
use crate::instance::Instance;
use crate::standard::{Call, InterfaceType};
use crate::status::Status;
use std::ffi::c_char;

type Component = fmi2Component;
type FmuStateHandle = fmi2FMUstate;
type Boolean = fmi2Boolean;

pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Memory management is the FMU's own (`canNotUseMemoryManagementFunctions="true"`), so of
/// `functions` only the logger and the environment are used.
///
/// # Safety
/// `functions` is NULL or points to an `fmi2CallbackFunctions`; the strings are NULL or
/// NUL-terminated.
pub unsafe fn fmi2Instantiate<I: Exports>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    // SAFETY: as the host promises.
    let Some(functions) = (unsafe { functions.as_ref() }) else {
        return std::ptr::null_mut();
    };
    if functions.logger.is_none() {
        return std::ptr::null_mut();
    }
    let (callback, environment) = (functions.logger, functions.componentEnvironment);
    let (interface, refusal) = match fmu_type {
        fmi2CoSimulation => (InterfaceType::CoSimulation, None),
        fmi2ModelExchange => (InterfaceType::ModelExchange, None),
        other => (
            InterfaceType::CoSimulation,
            Some(format!(
                "fmuType = {other} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
            )),
        ),
    };
    // SAFETY: as the host promises, for all three strings.
    unsafe {
        shared::instantiate::<I>(
            "fmi2Instantiate",
            "fmuGUID",
            |name| Logger::fmi2(callback, environment, name),
            instance_name,
            fmu_guid,
            logging_on != 0,
            interface,
            refusal,
            || {
                format!(
                    "fmuResourceLocation = {}",
                    super::pointers::quoted(fmu_resource_location)
                )
            },
        )
    }
}

/// # Safety
/// `c` is NULL or a component from `fmi2Instantiate`, not used again afterwards.
pub unsafe fn fmi2FreeInstance<I: Instance>(c: Component) {
    // SAFETY: as the host promises.
    unsafe { free::<I>(c, "fmi2FreeInstance") }
}

/// # Safety
/// `c` is NULL or a live component; `categories` points to `n_categories` NUL-terminated
/// strings when `n_categories > 0`.
pub unsafe fn fmi2SetDebugLogging<I: Instance>(
    c: Component,
    logging_on: Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        shared::set_debug_logging::<I>(
            c,
            "fmi2SetDebugLogging",
            logging_on != 0,
            n_categories,
            categories,
        )
    }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2SetupExperiment<I: Instance>(
    c: Component,
    _tolerance_defined: Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Boolean,
    stop_time: f64,
) -> CStatus {
    let function = "fmi2SetupExperiment";
    // SAFETY: as the host promises.
    unsafe {
        guarded::<I>(c, function, |component| {
            trace!(
                component,
                "{function}(startTime = {start_time:?}, stopTimeDefined = {stop_time_defined}, \
                 stopTime = {stop_time:?})"
            );
            let stop = (stop_time_defined != 0).then_some(stop_time);
            component
                .instance
                .setup_experiment(function, start_time, stop)
        })
    }
}

/// The functions that take the component alone.
///
/// # Safety
/// `c` is NULL or a live component.
unsafe fn plain<I: Instance>(
    c: Component,
    function: &'static str,
    call: impl FnOnce(&mut I, &'static str) -> Result<(), Status>,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        guarded::<I>(c, function, |component| {
            trace!(component, "{function}()");
            call(&mut component.instance, function)
        })
    }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2EnterInitializationMode<I: Instance>(c: Component) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        plain::<I>(c, "fmi2EnterInitializationMode", |i, f| {
            i.enter_initialization_mode(f, None)
        })
    }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2ExitInitializationMode<I: Instance>(c: Component) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { plain::<I>(c, "fmi2ExitInitializationMode", I::exit_initialization_mode) }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2Terminate<I: Instance>(c: Component) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { plain::<I>(c, "fmi2Terminate", I::terminate) }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2Reset<I: Instance>(c: Component) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { plain::<I>(c, "fmi2Reset", I::reset) }
}

/// # Safety
/// `c` is NULL or a live component; `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[inline]
pub unsafe fn fmi2GetReal<I: Instance>(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *mut f64,
) -> CStatus {
    let function = "fmi2GetReal";
    // SAFETY: as the host promises.
    unsafe {
        shared::get_values::<I, _>(c, function, vr, nvr, value, nvr, |i, v, x| {
            i.get_real(function, v, x)
        })
    }
}

/// # Safety
/// As for [`fmi2GetReal`].
#[inline]
pub unsafe fn fmi2GetInteger<I: Instance>(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *mut fmi2Integer,
) -> CStatus {
    let function = "fmi2GetInteger";
    // SAFETY: as the host promises.
    unsafe {
        shared::get_values::<I, _>(c, function, vr, nvr, value, nvr, |i, v, x| {
            i.get_integer(function, v, x)
        })
    }
}

/// # Safety
/// As for [`fmi2GetReal`].
#[inline]
pub unsafe fn fmi2GetBoolean<I: Instance>(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *mut Boolean,
) -> CStatus {
    let function = "fmi2GetBoolean";
    // SAFETY: as the host promises.
    unsafe {
        shared::get_values::<I, _>(c, function, vr, nvr, value, nvr, |i, v, x| {
            i.get_boolean(function, v, x)
        })
    }
}

/// # Safety
/// As for [`fmi2GetReal`].
pub unsafe fn fmi2GetString<I: Instance>(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *mut fmi2String,
) -> CStatus {
    let function = "fmi2GetString";
    // SAFETY: as the host promises.
    unsafe {
        shared::get_values::<I, _>(c, function, vr, nvr, value, nvr, |i, v, _| {
            i.no_variables_of_type(function, Call::GetValues, v)
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `vr` and `value` point to `nvr` elements when `nvr > 0`.
#[inline]
pub unsafe fn fmi2SetReal<I: Instance>(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *const f64,
) -> CStatus {
    let function = "fmi2SetReal";
    // SAFETY: as the host promises.
    unsafe {
        shared::set_values::<I, _>(c, function, vr, nvr, value, nvr, |i, v, x| {
            i.set_real(function, v, x)
        })
    }
}

/// # Safety
/// As for [`fmi2SetReal`].
#[inline]
pub unsafe fn fmi2SetInteger<I: Instance>(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *const fmi2Integer,
) -> CStatus {
    let function = "fmi2SetInteger";
    // SAFETY: as the host promises.
    unsafe {
        shared::set_values::<I, _>(c, function, vr, nvr, value, nvr, |i, v, x| {
            i.set_integer(function, v, x)
        })
    }
}

/// # Safety
/// As for [`fmi2SetReal`].
#[inline]
pub unsafe fn fmi2SetBoolean<I: Instance>(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *const Boolean,
) -> CStatus {
    let function = "fmi2SetBoolean";
    // SAFETY: as the host promises.
    unsafe {
        shared::set_values::<I, _>(c, function, vr, nvr, value, nvr, |i, v, x| {
            i.set_boolean(function, v, x)
        })
    }
}

/// # Safety
/// As for [`fmi2SetReal`].
pub unsafe fn fmi2SetString<I: Instance>(
    c: Component,
    vr: *const u32,
    nvr: usize,
    value: *const fmi2String,
) -> CStatus {
    let function = "fmi2SetString";
    // SAFETY: as the host promises.
    unsafe {
        shared::set_values::<I, _>(c, function, vr, nvr, value, nvr, |i, v, _| {
            i.no_variables_of_type(function, Call::SetValues, v)
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `state` is NULL or points to NULL or to a state of this
/// library not yet freed.
pub unsafe fn fmi2GetFMUstate<I: Instance>(c: Component, state: *mut FmuStateHandle) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { shared::get_fmu_state::<I>(c, "fmi2GetFMUstate", state) }
}

/// # Safety
/// `c` is NULL or a live component; `state` is NULL or a state of this library not yet
/// freed.
pub unsafe fn fmi2SetFMUstate<I: Instance>(c: Component, state: FmuStateHandle) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { shared::set_fmu_state::<I>(c, "fmi2SetFMUstate", state) }
}

/// # Safety
/// As for [`fmi2GetFMUstate`].
pub unsafe fn fmi2FreeFMUstate<I: Instance>(c: Component, state: *mut FmuStateHandle) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { shared::free_fmu_state::<I>(c, "fmi2FreeFMUstate", state) }
}

/// # Safety
/// As for [`fmi2SetFMUstate`]; `size` is NULL or writable.
pub unsafe fn fmi2SerializedFMUstateSize<I: Instance>(
    c: Component,
    state: FmuStateHandle,
    size: *mut usize,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { shared::serialized_fmu_state_size::<I>(c, "fmi2SerializedFMUstateSize", state, size) }
}

/// # Safety
/// As for [`fmi2SetFMUstate`]; `buffer` is NULL or holds `size` bytes.
pub unsafe fn fmi2SerializeFMUstate<I: Instance>(
    c: Component,
    state: FmuStateHandle,
    buffer: *mut fmi2Byte,
    size: usize,
) -> CStatus {
    let buffer = buffer.cast::<u8>();
    // SAFETY: as the host promises.
    unsafe { shared::serialize_fmu_state::<I>(c, "fmi2SerializeFMUstate", state, buffer, size) }
}

/// # Safety
/// `c` is NULL or a live component; `buffer` is NULL or holds `size` bytes; `state` is NULL
/// or writable.
pub unsafe fn fmi2DeSerializeFMUstate<I: Instance>(
    c: Component,
    buffer: *const fmi2Byte,
    size: usize,
    state: *mut FmuStateHandle,
) -> CStatus {
    let buffer = buffer.cast::<u8>();
    // SAFETY: as the host promises.
    unsafe { shared::deserialize_fmu_state::<I>(c, "fmi2DeSerializeFMUstate", buffer, size, state) }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2GetDirectionalDerivative<I: Instance>(
    c: Component,
    _unknowns: *const u32,
    _n_unknowns: usize,
    _knowns: *const u32,
    _n_knowns: usize,
    _known_seed: *const f64,
    _unknown_sensitivity: *mut f64,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        shared::unsupported::<I>(
            c,
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative=\"false\"",
        )
    }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2SetRealInputDerivatives<I: Instance>(
    c: Component,
    _vr: *const u32,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const f64,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        shared::unsupported::<I>(
            c,
            "fmi2SetRealInputDerivatives",
            "canInterpolateInputs=\"false\": inputs are held over each step",
        )
    }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2GetRealOutputDerivatives<I: Instance>(
    c: Component,
    _vr: *const u32,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut f64,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        shared::unsupported::<I>(
            c,
            "fmi2GetRealOutputDerivatives",
            "maxOutputDerivativeOrder=\"0\"",
        )
    }
}

/// # Safety
/// `c` is NULL or a live component.
#[inline]
pub unsafe fn fmi2DoStep<I: Instance>(
    c: Component,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: Boolean,
) -> CStatus {
    let function = "fmi2DoStep";
    // SAFETY: as the host promises.
    unsafe {
        guarded::<I>(c, function, |component| {
            trace!(
                component,
                "{function}(currentCommunicationPoint = {current_communication_point:?}, \
                 communicationStepSize = {communication_step_size:?})"
            );
            component.instance.do_step(
                function,
                current_communication_point,
                communication_step_size,
            )
        })
    }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2CancelStep<I: Instance>(c: Component) -> CStatus {
    let function = "fmi2CancelStep";
    // SAFETY: as the host promises.
    unsafe {
        guarded::<I>(c, function, |component| {
            Err(component.instance.refuse(format_args!(
                "{function}: illegal call sequence: steps are synchronous, none is in progress"
            )))
        })
    }
}

/// A status getter: allowed after initialization, `value` checked, `answer` decides.
///
/// # Safety
/// `c` is NULL or a live component; `value` is NULL or writable.
unsafe fn status<I: Instance, T>(
    c: Component,
    function: &'static str,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&mut I) -> Result<T, Status>,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        guarded::<I>(c, function, |component| {
            trace!(component, "{function}(kind = {kind})");
            let instance = &mut component.instance;
            let Some(value) = value.as_mut() else {
                return Err(instance.refuse(format_args!("{function}: value is NULL")));
            };
            instance.check_call(function, Call::GetStatus)?;
            *value = answer(instance)?;
            Ok(())
        })
    }
}

/// The answer to a status kind this function does not provide.
fn not_provided<I: Instance>(instance: &mut I, function: &str, kind: fmi2StatusKind) -> Status {
    instance.discard(format_args!(
        "{function}: status kind {kind} is not provided by this function (steps are \
         synchronous)"
    ))
}

/// # Safety
/// `c` is NULL or a live component; `value` is NULL or writable.
pub unsafe fn fmi2GetStatus<I: Instance>(
    c: Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> CStatus {
    let function = "fmi2GetStatus";
    // SAFETY: as the host promises.
    unsafe {
        status::<I, _>(c, function, kind, value, |instance| match kind {
            fmi2DoStepStatus => Ok(fmi2OK),
            _ => Err(not_provided(instance, function, kind)),
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `value` is NULL or writable.
pub unsafe fn fmi2GetRealStatus<I: Instance>(
    c: Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> CStatus {
    let function = "fmi2GetRealStatus";
    // SAFETY: as the host promises.
    unsafe {
        status::<I, _>(c, function, kind, value, |instance| match kind {
            fmi2LastSuccessfulTime => Ok(instance.time()),
            _ => Err(not_provided(instance, function, kind)),
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `value` is NULL or writable.
pub unsafe fn fmi2GetIntegerStatus<I: Instance>(
    c: Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> CStatus {
    let function = "fmi2GetIntegerStatus";
    // SAFETY: as the host promises; no integer status exists, nothing is written.
    unsafe {
        status::<I, fmi2Integer>(c, function, kind, value, |instance| {
            Err(not_provided(instance, function, kind))
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `value` is NULL or writable.
pub unsafe fn fmi2GetBooleanStatus<I: Instance>(
    c: Component,
    kind: fmi2StatusKind,
    value: *mut Boolean,
) -> CStatus {
    let function = "fmi2GetBooleanStatus";
    // SAFETY: as the host promises.
    unsafe {
        status::<I, _>(c, function, kind, value, |instance| match kind {
            fmi2Terminated => Ok(Boolean::from(false)),
            _ => Err(not_provided(instance, function, kind)),
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `value` is NULL or writable.
pub unsafe fn fmi2GetStringStatus<I: Instance>(
    c: Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> CStatus {
    let function = "fmi2GetStringStatus";
    // SAFETY: as the host promises; no string status exists, nothing is written.
    unsafe {
        status::<I, fmi2String>(c, function, kind, value, |instance| {
            Err(not_provided(instance, function, kind))
        })
    }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2EnterEventMode<I: Instance>(c: Component) -> CStatus {
    let function = "fmi2EnterEventMode";
    // SAFETY: as the host promises.
    unsafe { shared::model_exchange::<I>(c, function, |i| i.enter_event_mode(function)) }
}

/// # Safety
/// `c` is NULL or a live component; `event_info` is NULL or writable.
pub unsafe fn fmi2NewDiscreteStates<I: Instance>(
    c: Component,
    event_info: *mut fmi2EventInfo,
) -> CStatus {
    let function = "fmi2NewDiscreteStates";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange::<I>(c, function, |instance| {
            let Some(info) = event_info.as_mut() else {
                return Err(instance.refuse(format_args!("{function}: fmi2eventInfo is NULL")));
            };
            let update = instance.update_discrete_states(function)?;
            info.newDiscreteStatesNeeded = Boolean::from(update.needs_update);
            info.terminateSimulation = Boolean::from(update.terminate);
            info.nominalsOfContinuousStatesChanged = Boolean::from(update.nominals_changed);
            info.valuesOfContinuousStatesChanged = Boolean::from(update.values_changed);
            info.nextEventTimeDefined = Boolean::from(update.next_event_time.is_some());
            info.nextEventTime = update.next_event_time.unwrap_or(0.0);
            Ok(())
        })
    }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2EnterContinuousTimeMode<I: Instance>(c: Component) -> CStatus {
    let function = "fmi2EnterContinuousTimeMode";
    // SAFETY: as the host promises.
    unsafe { shared::model_exchange::<I>(c, function, |i| i.enter_continuous_time_mode(function)) }
}

/// # Safety
/// `c` is NULL or a live component; both flags are NULL or writable.
pub unsafe fn fmi2CompletedIntegratorStep<I: Instance>(
    c: Component,
    _no_set_fmu_state_prior_to_current_point: Boolean,
    enter_event_mode: *mut Boolean,
    terminate_simulation: *mut Boolean,
) -> CStatus {
    let function = "fmi2CompletedIntegratorStep";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange::<I>(c, function, |instance| {
            let (Some(enter), Some(terminate)) =
                (enter_event_mode.as_mut(), terminate_simulation.as_mut())
            else {
                return Err(instance.refuse(format_args!(
                    "{function}: enterEventMode or terminateSimulation is NULL"
                )));
            };
            instance.completed_integrator_step(function)?;
            *enter = 0;
            *terminate = 0;
            Ok(())
        })
    }
}

/// # Safety
/// `c` is NULL or a live component.
pub unsafe fn fmi2SetTime<I: Instance>(c: Component, time: fmi2Real) -> CStatus {
    let function = "fmi2SetTime";
    // SAFETY: as the host promises.
    unsafe {
        guarded::<I>(c, function, |component| {
            trace!(component, "{function}(time = {time:?})");
            component.instance.set_time(function, time)
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `x` holds `nx` values.
pub unsafe fn fmi2SetContinuousStates<I: Instance>(
    c: Component,
    x: *const fmi2Real,
    nx: usize,
) -> CStatus {
    let function = "fmi2SetContinuousStates";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange_in::<I>(c, function, "nx", x, nx, |i, x| {
            i.set_continuous_states(function, x)
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `derivatives` holds `nx` values.
pub unsafe fn fmi2GetDerivatives<I: Instance>(
    c: Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> CStatus {
    let function = "fmi2GetDerivatives";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange_out::<I>(c, function, "nx", derivatives, nx, |i, dx| {
            i.get_derivatives(function, dx)
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `indicators` holds `ni` values.
pub unsafe fn fmi2GetEventIndicators<I: Instance>(
    c: Component,
    indicators: *mut fmi2Real,
    ni: usize,
) -> CStatus {
    let function = "fmi2GetEventIndicators";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange_out::<I>(c, function, "ni", indicators, ni, |i, z| {
            i.get_event_indicators(function, z)
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `x` holds `nx` values.
pub unsafe fn fmi2GetContinuousStates<I: Instance>(
    c: Component,
    x: *mut fmi2Real,
    nx: usize,
) -> CStatus {
    let function = "fmi2GetContinuousStates";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange_out::<I>(c, function, "nx", x, nx, |i, x| {
            i.get_continuous_states(function, x)
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `nominals` holds `nx` values.
pub unsafe fn fmi2GetNominalsOfContinuousStates<I: Instance>(
    c: Component,
    nominals: *mut fmi2Real,
    nx: usize,
) -> CStatus {
    let function = "fmi2GetNominalsOfContinuousStates";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange_out::<I>(c, function, "nx", nominals, nx, |i, n| {
            i.get_nominals_of_continuous_states(function, n)
        })
    }
}
