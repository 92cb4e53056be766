//! The functions of FMI 3.0, co-simulation, Model Exchange and the common part, generic over
//! the binary's instance type. [`export_fmus!`](crate::export_fmus) exports each under its C
//! name, with the Scheduled Execution and clock functions too: importers bind every symbol
//! of the header, and those refuse with a reason.
//!
//! The `# Safety` of each is the standard's contract on its arguments: `instance` is NULL
//! or a live instance of this binary, arrays hold the counts given with them, strings are
//! NULL or NUL-terminated.

use super::exports::Exports;
use super::headers::fmi3::*;
use super::logger::Logger;
use super::shared;
use super::{free, guarded, trace, CStatus};
use crate::instance::Instance;
use crate::reasons::*;
use crate::standard::{Call, InterfaceType};
use crate::status::Status;
use std::ffi::c_char;

type Instance3 = fmi3Instance;
type FmuStateHandle = fmi3FMUState;

pub fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// See the module.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3InstantiateCoSimulation<I: Exports>(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    logging_on: bool,
    event_mode_used: bool,
    _early_return_allowed: bool,
    _required_intermediate_variables: *const fmi3ValueReference,
    _n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> Instance3 {
    // no intermediate update ever happens (providesIntermediateUpdate="false"), so the list
    // of intermediate variables constrains nothing; steps never return early
    let refusal = event_mode_used.then(|| EVENT_MODE_USED.to_owned());
    // SAFETY: as the host promises, for all three strings.
    unsafe {
        shared::instantiate::<I>(
            "fmi3InstantiateCoSimulation",
            "instantiationToken",
            |name| Logger::fmi3(log_message, instance_environment, name),
            instance_name,
            instantiation_token,
            logging_on,
            InterfaceType::CoSimulation,
            refusal,
            || format!("resourcePath = {}", super::pointers::quoted(resource_path)),
        )
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3InstantiateModelExchange<I: Exports>(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    logging_on: bool,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> Instance3 {
    // SAFETY: as the host promises, for all three strings.
    unsafe {
        shared::instantiate::<I>(
            "fmi3InstantiateModelExchange",
            "instantiationToken",
            |name| Logger::fmi3(log_message, instance_environment, name),
            instance_name,
            instantiation_token,
            logging_on,
            InterfaceType::ModelExchange,
            None,
            || format!("resourcePath = {}", super::pointers::quoted(resource_path)),
        )
    }
}

/// # Safety
/// See the module.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3InstantiateScheduledExecution<I: Exports>(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock_preemption: fmi3LockPreemptionCallback,
    _unlock_preemption: fmi3UnlockPreemptionCallback,
) -> Instance3 {
    let refusal = Some(
        "this FMU does not implement Scheduled Execution (its \
         description has no <ScheduledExecution>)"
            .to_owned(),
    );
    // SAFETY: as the host promises.
    unsafe {
        shared::instantiate::<I>(
            "fmi3InstantiateScheduledExecution",
            "instantiationToken",
            |name| Logger::fmi3(log_message, instance_environment, name),
            instance_name,
            instantiation_token,
            false,
            InterfaceType::CoSimulation,
            refusal,
            String::new,
        )
    }
}

/// # Safety
/// See the module; the instance is not used again.
pub unsafe fn fmi3FreeInstance<I: Instance>(instance: Instance3) {
    // SAFETY: as the host promises.
    unsafe { free::<I>(instance, "fmi3FreeInstance") }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3SetDebugLogging<I: Instance>(
    instance: Instance3,
    logging_on: bool,
    n_categories: usize,
    categories: *const fmi3String,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        shared::set_debug_logging::<I>(
            instance,
            "fmi3SetDebugLogging",
            logging_on,
            n_categories,
            categories,
        )
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3EnterInitializationMode<I: Instance>(
    instance: Instance3,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: bool,
    stop_time: f64,
) -> CStatus {
    let function = "fmi3EnterInitializationMode";
    // SAFETY: as the host promises.
    unsafe {
        guarded::<I>(instance, function, |component| {
            trace!(
                component,
                "{function}(startTime = {start_time:?}, stopTimeDefined = {stop_time_defined}, \
                 stopTime = {stop_time:?})"
            );
            let stop = stop_time_defined.then_some(stop_time);
            component
                .instance
                .enter_initialization_mode(function, Some((start_time, stop)))
        })
    }
}

/// # Safety
/// See the module.
unsafe fn plain<I: Instance>(
    instance: Instance3,
    function: &'static str,
    call: impl FnOnce(&mut I, &'static str) -> Result<(), Status>,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        guarded::<I>(instance, function, |component| {
            trace!(component, "{function}()");
            call(&mut component.instance, function)
        })
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3ExitInitializationMode<I: Instance>(instance: Instance3) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        plain::<I>(
            instance,
            "fmi3ExitInitializationMode",
            I::exit_initialization_mode,
        )
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3Terminate<I: Instance>(instance: Instance3) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { plain::<I>(instance, "fmi3Terminate", I::terminate) }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3Reset<I: Instance>(instance: Instance3) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { plain::<I>(instance, "fmi3Reset", I::reset) }
}

/// # Safety
/// See the module.
#[inline]
pub unsafe fn fmi3GetFloat64<I: Instance>(
    instance: Instance3,
    vr: *const u32,
    nvr: usize,
    values: *mut f64,
    n_values: usize,
) -> CStatus {
    let function = "fmi3GetFloat64";
    // SAFETY: as the host promises.
    unsafe {
        shared::get_values::<I, _>(instance, function, vr, nvr, values, n_values, |i, v, x| {
            i.get_real(function, v, x)
        })
    }
}

/// # Safety
/// See the module.
#[inline]
pub unsafe fn fmi3GetInt32<I: Instance>(
    instance: Instance3,
    vr: *const u32,
    nvr: usize,
    values: *mut i32,
    n_values: usize,
) -> CStatus {
    let function = "fmi3GetInt32";
    // SAFETY: as the host promises.
    unsafe {
        shared::get_values::<I, _>(instance, function, vr, nvr, values, n_values, |i, v, x| {
            i.get_integer(function, v, x)
        })
    }
}

/// Enumerations, which FMI 3.0 passes as `Int64`.
///
/// # Safety
/// See the module.
#[inline]
pub unsafe fn fmi3GetInt64<I: Instance>(
    instance: Instance3,
    vr: *const u32,
    nvr: usize,
    values: *mut i64,
    n_values: usize,
) -> CStatus {
    let function = "fmi3GetInt64";
    // SAFETY: as the host promises.
    unsafe {
        shared::get_values::<I, _>(instance, function, vr, nvr, values, n_values, |i, v, x| {
            i.get_int64(function, v, x)
        })
    }
}

/// # Safety
/// See the module.
#[inline]
pub unsafe fn fmi3GetBoolean<I: Instance>(
    instance: Instance3,
    vr: *const u32,
    nvr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> CStatus {
    let function = "fmi3GetBoolean";
    // written as bytes of 0 and 1, the two values of C's bool
    let values = values.cast::<u8>();
    // SAFETY: as the host promises.
    unsafe {
        shared::get_values::<I, _>(instance, function, vr, nvr, values, n_values, |i, v, x| {
            i.get_boolean(function, v, x)
        })
    }
}

/// # Safety
/// See the module.
#[inline]
pub unsafe fn fmi3SetFloat64<I: Instance>(
    instance: Instance3,
    vr: *const u32,
    nvr: usize,
    values: *const f64,
    n_values: usize,
) -> CStatus {
    let function = "fmi3SetFloat64";
    // SAFETY: as the host promises.
    unsafe {
        shared::set_values::<I, _>(instance, function, vr, nvr, values, n_values, |i, v, x| {
            i.set_real(function, v, x)
        })
    }
}

/// # Safety
/// See the module.
#[inline]
pub unsafe fn fmi3SetInt32<I: Instance>(
    instance: Instance3,
    vr: *const u32,
    nvr: usize,
    values: *const i32,
    n_values: usize,
) -> CStatus {
    let function = "fmi3SetInt32";
    // SAFETY: as the host promises.
    unsafe {
        shared::set_values::<I, _>(instance, function, vr, nvr, values, n_values, |i, v, x| {
            i.set_integer(function, v, x)
        })
    }
}

/// # Safety
/// See the module.
#[inline]
pub unsafe fn fmi3SetInt64<I: Instance>(
    instance: Instance3,
    vr: *const u32,
    nvr: usize,
    values: *const i64,
    n_values: usize,
) -> CStatus {
    let function = "fmi3SetInt64";
    // SAFETY: as the host promises.
    unsafe {
        shared::set_values::<I, _>(instance, function, vr, nvr, values, n_values, |i, v, x| {
            i.set_int64(function, v, x)
        })
    }
}

/// # Safety
/// See the module; the values are read as bytes, any nonzero one is `true`.
#[inline]
pub unsafe fn fmi3SetBoolean<I: Instance>(
    instance: Instance3,
    vr: *const u32,
    nvr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> CStatus {
    let function = "fmi3SetBoolean";
    // a byte a host wrote as anything but 0 or 1 would be undefined behaviour as a Rust bool
    let values = values.cast::<u8>();
    // SAFETY: as the host promises.
    unsafe {
        shared::set_values::<I, _>(instance, function, vr, nvr, values, n_values, |i, v, x| {
            i.set_boolean(function, v, x)
        })
    }
}

/// Getters and setters of the types this FMU has no variables of.
macro_rules! no_variables_of_type {
    ($($function:ident: $call:expr, ($($argument:ident: $type:ty),*);)+) => {
        $(
            /// # Safety
            /// See the module.
            pub unsafe fn $function<I: Instance>(
                instance: Instance3,
                vr: *const u32,
                nvr: usize,
                $($argument: $type),*
            ) -> CStatus {
                let _ = ($($argument),*);
                // SAFETY: as the host promises; only `vr` is read.
                unsafe { shared::no_variables::<I>(instance, stringify!($function), $call, vr, nvr) }
            }
        )+
    };
}

no_variables_of_type! {
    fmi3GetFloat32: Call::GetValues, (_values: *mut f32, _n_values: usize);
    fmi3GetInt8: Call::GetValues, (_values: *mut i8, _n_values: usize);
    fmi3GetUInt8: Call::GetValues, (_values: *mut u8, _n_values: usize);
    fmi3GetInt16: Call::GetValues, (_values: *mut i16, _n_values: usize);
    fmi3GetUInt16: Call::GetValues, (_values: *mut u16, _n_values: usize);
    fmi3GetUInt32: Call::GetValues, (_values: *mut u32, _n_values: usize);
    fmi3GetUInt64: Call::GetValues, (_values: *mut u64, _n_values: usize);
    fmi3GetString: Call::GetValues, (_values: *mut *const c_char, _n_values: usize);
    fmi3GetBinary: Call::GetValues,
        (_value_sizes: *mut usize, _values: *mut fmi3Binary, _n_values: usize);
    fmi3GetClock: Call::GetValues, (_values: *mut fmi3Clock);
    fmi3SetFloat32: Call::SetValues, (_values: *const f32, _n_values: usize);
    fmi3SetInt8: Call::SetValues, (_values: *const i8, _n_values: usize);
    fmi3SetUInt8: Call::SetValues, (_values: *const u8, _n_values: usize);
    fmi3SetInt16: Call::SetValues, (_values: *const i16, _n_values: usize);
    fmi3SetUInt16: Call::SetValues, (_values: *const u16, _n_values: usize);
    fmi3SetUInt32: Call::SetValues, (_values: *const u32, _n_values: usize);
    fmi3SetUInt64: Call::SetValues, (_values: *const u64, _n_values: usize);
    fmi3SetString: Call::SetValues, (_values: *const *const c_char, _n_values: usize);
    fmi3SetBinary: Call::SetValues,
        (_value_sizes: *const usize, _values: *const fmi3Binary, _n_values: usize);
    fmi3SetClock: Call::SetValues, (_values: *const fmi3Clock);
}

/// # Safety
/// See the module.
pub unsafe fn fmi3GetFMUState<I: Instance>(
    instance: Instance3,
    state: *mut FmuStateHandle,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { shared::get_fmu_state::<I>(instance, "fmi3GetFMUState", state) }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3SetFMUState<I: Instance>(instance: Instance3, state: FmuStateHandle) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { shared::set_fmu_state::<I>(instance, "fmi3SetFMUState", state) }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3FreeFMUState<I: Instance>(
    instance: Instance3,
    state: *mut FmuStateHandle,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe { shared::free_fmu_state::<I>(instance, "fmi3FreeFMUState", state) }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3SerializedFMUStateSize<I: Instance>(
    instance: Instance3,
    state: FmuStateHandle,
    size: *mut usize,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        shared::serialized_fmu_state_size::<I>(instance, "fmi3SerializedFMUStateSize", state, size)
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3SerializeFMUState<I: Instance>(
    instance: Instance3,
    state: FmuStateHandle,
    buffer: *mut u8,
    size: usize,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        shared::serialize_fmu_state::<I>(instance, "fmi3SerializeFMUState", state, buffer, size)
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3DeserializeFMUState<I: Instance>(
    instance: Instance3,
    buffer: *const u8,
    size: usize,
    state: *mut FmuStateHandle,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        shared::deserialize_fmu_state::<I>(instance, "fmi3DeserializeFMUState", buffer, size, state)
    }
}

/// # Safety
/// See the module.
#[inline]
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3DoStep<I: Instance>(
    instance: Instance3,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: bool,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> CStatus {
    let function = "fmi3DoStep";
    // SAFETY: as the host promises.
    unsafe {
        guarded::<I>(instance, function, |component| {
            trace!(
                component,
                "{function}(currentCommunicationPoint = {current_communication_point:?}, \
                 communicationStepSize = {communication_step_size:?})"
            );
            let (Some(event), Some(terminate), Some(early), Some(last)) = (
                event_handling_needed.as_mut(),
                terminate_simulation.as_mut(),
                early_return.as_mut(),
                last_successful_time.as_mut(),
            ) else {
                return Err(component.instance.refuse(format_args!(
                    "{function}: eventHandlingNeeded, terminateSimulation, earlyReturn or \
                     lastSuccessfulTime is NULL"
                )));
            };
            let result = component.instance.do_step(
                function,
                current_communication_point,
                communication_step_size,
            );
            // synchronous steps to the end: no event, no early return, no request to stop
            *event = false;
            *terminate = false;
            *early = false;
            *last = component.instance.time();
            result
        })
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3EnterStepMode<I: Instance>(instance: Instance3) -> CStatus {
    let function = "fmi3EnterStepMode";
    // SAFETY: as the host promises.
    unsafe {
        guarded::<I>(instance, function, |component| {
            Err(component.instance.refuse(format_args!(
                "{function}: {STEP_MODE_ENTERED_BY_INITIALIZATION}"
            )))
        })
    }
}

/// The functions of capabilities this FMU does not declare: each refuses with the reason.
macro_rules! unsupported {
    ($($function:ident($($argument:ident: $type:ty),*) => $why:expr;)+) => {
        $(
            /// # Safety
            /// See the module.
            #[allow(clippy::too_many_arguments)]
            pub unsafe fn $function<I: Instance>(instance: Instance3, $($argument: $type),*)
                -> CStatus
            {
                let _ = ($($argument),*);
                // SAFETY: as the host promises; no argument but the instance is read.
                unsafe { shared::unsupported::<I>(instance, stringify!($function), $why) }
            }
        )+
    };
}

unsupported! {
    fmi3EvaluateDiscreteStates() => NO_EVALUATE_DISCRETE_STATES;
    fmi3EnterConfigurationMode() => NO_STRUCTURAL_PARAMETERS;
    fmi3ExitConfigurationMode() => NO_STRUCTURAL_PARAMETERS;
    fmi3GetNumberOfVariableDependencies(_value_reference: u32, _n_dependencies: *mut usize)
        => NO_DEPENDENCIES;
    fmi3GetVariableDependencies(
        _dependent: u32,
        _element_indices_of_dependent: *mut usize,
        _independents: *mut u32,
        _element_indices_of_independents: *mut usize,
        _dependency_kinds: *mut fmi3DependencyKind,
        _n_dependencies: usize
    ) => NO_DEPENDENCIES;
    fmi3GetDirectionalDerivative(
        _unknowns: *const u32,
        _n_unknowns: usize,
        _knowns: *const u32,
        _n_knowns: usize,
        _seed: *const f64,
        _n_seed: usize,
        _sensitivity: *mut f64,
        _n_sensitivity: usize
    ) => NO_DIRECTIONAL_DERIVATIVES;
    fmi3GetAdjointDerivative(
        _unknowns: *const u32,
        _n_unknowns: usize,
        _knowns: *const u32,
        _n_knowns: usize,
        _seed: *const f64,
        _n_seed: usize,
        _sensitivity: *mut f64,
        _n_sensitivity: usize
    ) => NO_ADJOINT_DERIVATIVES;
    fmi3GetOutputDerivatives(
        _vr: *const u32,
        _nvr: usize,
        _orders: *const i32,
        _values: *mut f64,
        _n_values: usize
    ) => NO_OUTPUT_DERIVATIVES;
    fmi3GetIntervalDecimal(
        _vr: *const u32, _nvr: usize, _intervals: *mut f64, _qualifiers: *mut fmi3IntervalQualifier
    ) => NO_CLOCKS;
    fmi3GetIntervalFraction(
        _vr: *const u32,
        _nvr: usize,
        _counters: *mut u64,
        _resolutions: *mut u64,
        _qualifiers: *mut fmi3IntervalQualifier
    ) => NO_CLOCKS;
    fmi3GetShiftDecimal(_vr: *const u32, _nvr: usize, _shifts: *mut f64) => NO_CLOCKS;
    fmi3GetShiftFraction(
        _vr: *const u32, _nvr: usize, _counters: *mut u64, _resolutions: *mut u64
    ) => NO_CLOCKS;
    fmi3SetIntervalDecimal(_vr: *const u32, _nvr: usize, _intervals: *const f64) => NO_CLOCKS;
    fmi3SetIntervalFraction(
        _vr: *const u32, _nvr: usize, _counters: *const u64, _resolutions: *const u64
    ) => NO_CLOCKS;
    fmi3SetShiftDecimal(_vr: *const u32, _nvr: usize, _shifts: *const f64) => NO_CLOCKS;
    fmi3SetShiftFraction(
        _vr: *const u32, _nvr: usize, _counters: *const u64, _resolutions: *const u64
    ) => NO_CLOCKS;
    fmi3ActivateModelPartition(_clock_reference: u32, _activation_time: f64)
        => NO_SCHEDULED_EXECUTION;
}

/// # Safety
/// See the module.
pub unsafe fn fmi3EnterEventMode<I: Instance>(instance: Instance3) -> CStatus {
    let function = "fmi3EnterEventMode";
    // SAFETY: as the host promises.
    unsafe { shared::model_exchange::<I>(instance, function, |i| i.enter_event_mode(function)) }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3UpdateDiscreteStates<I: Instance>(
    instance: Instance3,
    discrete_states_need_update: *mut bool,
    terminate_simulation: *mut bool,
    nominals_of_continuous_states_changed: *mut bool,
    values_of_continuous_states_changed: *mut bool,
    next_event_time_defined: *mut bool,
    next_event_time: *mut f64,
) -> CStatus {
    let function = "fmi3UpdateDiscreteStates";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange::<I>(instance, function, |instance| {
            let (
                Some(needs),
                Some(terminate),
                Some(nominals),
                Some(values),
                Some(defined),
                Some(next),
            ) = (
                discrete_states_need_update.as_mut(),
                terminate_simulation.as_mut(),
                nominals_of_continuous_states_changed.as_mut(),
                values_of_continuous_states_changed.as_mut(),
                next_event_time_defined.as_mut(),
                next_event_time.as_mut(),
            )
            else {
                return Err(instance.refuse(format_args!(
                    "{function}: one of its six output arguments is NULL"
                )));
            };
            let update = instance.update_discrete_states(function)?;
            *needs = update.needs_update;
            *terminate = update.terminate;
            *nominals = update.nominals_changed;
            *values = update.values_changed;
            *defined = update.next_event_time.is_some();
            *next = update.next_event_time.unwrap_or(0.0);
            Ok(())
        })
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3EnterContinuousTimeMode<I: Instance>(instance: Instance3) -> CStatus {
    let function = "fmi3EnterContinuousTimeMode";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange::<I>(instance, function, |i| {
            i.enter_continuous_time_mode(function)
        })
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3CompletedIntegratorStep<I: Instance>(
    instance: Instance3,
    _no_set_fmu_state_prior_to_current_point: bool,
    enter_event_mode: *mut bool,
    terminate_simulation: *mut bool,
) -> CStatus {
    let function = "fmi3CompletedIntegratorStep";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange::<I>(instance, function, |instance| {
            let (Some(enter), Some(terminate)) =
                (enter_event_mode.as_mut(), terminate_simulation.as_mut())
            else {
                return Err(instance.refuse(format_args!(
                    "{function}: enterEventMode or terminateSimulation is NULL"
                )));
            };
            instance.completed_integrator_step(function)?;
            *enter = false;
            *terminate = false;
            Ok(())
        })
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3SetTime<I: Instance>(instance: Instance3, time: f64) -> CStatus {
    let function = "fmi3SetTime";
    // SAFETY: as the host promises.
    unsafe {
        guarded::<I>(instance, function, |component| {
            trace!(component, "{function}(time = {time:?})");
            component.instance.set_time(function, time)
        })
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3SetContinuousStates<I: Instance>(
    instance: Instance3,
    states: *const f64,
    n_states: usize,
) -> CStatus {
    let function = "fmi3SetContinuousStates";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange_in::<I>(
            instance,
            function,
            "nContinuousStates",
            states,
            n_states,
            |i, x| i.set_continuous_states(function, x),
        )
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3GetContinuousStateDerivatives<I: Instance>(
    instance: Instance3,
    derivatives: *mut f64,
    n_states: usize,
) -> CStatus {
    let function = "fmi3GetContinuousStateDerivatives";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange_out::<I>(
            instance,
            function,
            "nContinuousStates",
            derivatives,
            n_states,
            |i, dx| i.get_derivatives(function, dx),
        )
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3GetEventIndicators<I: Instance>(
    instance: Instance3,
    indicators: *mut f64,
    n_indicators: usize,
) -> CStatus {
    let function = "fmi3GetEventIndicators";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange_out::<I>(
            instance,
            function,
            "nEventIndicators",
            indicators,
            n_indicators,
            |i, z| i.get_event_indicators(function, z),
        )
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3GetContinuousStates<I: Instance>(
    instance: Instance3,
    states: *mut f64,
    n_states: usize,
) -> CStatus {
    let function = "fmi3GetContinuousStates";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange_out::<I>(
            instance,
            function,
            "nContinuousStates",
            states,
            n_states,
            |i, x| i.get_continuous_states(function, x),
        )
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3GetNominalsOfContinuousStates<I: Instance>(
    instance: Instance3,
    nominals: *mut f64,
    n_states: usize,
) -> CStatus {
    let function = "fmi3GetNominalsOfContinuousStates";
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange_out::<I>(
            instance,
            function,
            "nContinuousStates",
            nominals,
            n_states,
            |i, n| i.get_nominals_of_continuous_states(function, n),
        )
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3GetNumberOfEventIndicators<I: Instance>(
    instance: Instance3,
    n_indicators: *mut usize,
) -> CStatus {
    let function = "fmi3GetNumberOfEventIndicators";
    // SAFETY: as the host promises.
    unsafe {
        number_of::<I>(
            instance,
            function,
            n_indicators,
            I::number_of_event_indicators,
        )
    }
}

/// # Safety
/// See the module.
pub unsafe fn fmi3GetNumberOfContinuousStates<I: Instance>(
    instance: Instance3,
    n_states: *mut usize,
) -> CStatus {
    let function = "fmi3GetNumberOfContinuousStates";
    // SAFETY: as the host promises.
    unsafe { number_of::<I>(instance, function, n_states, I::number_of_continuous_states) }
}

/// A count of the model's, in any state.
///
/// # Safety
/// See the module.
unsafe fn number_of<I: Instance>(
    instance: Instance3,
    function: &'static str,
    count: *mut usize,
    of: fn(&I) -> usize,
) -> CStatus {
    // SAFETY: as the host promises.
    unsafe {
        shared::model_exchange::<I>(instance, function, |instance| match count.as_mut() {
            Some(count) => {
                *count = of(instance);
                Ok(())
            }
            None => Err(instance.refuse(format_args!("{function}: the count's pointer is NULL"))),
        })
    }
}
