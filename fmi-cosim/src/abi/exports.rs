//! How a binary exports its models: [`Exports`], the instantiation policy, and
//! [`export_fmus!`], the one line that implements it and exports every C function.

use crate::instance::Instance;
use crate::logging::LogSink;
use crate::standard::InterfaceType;

/// How an instance is made: from the sink its log lines go to, the host's `loggingOn` and
/// the interface it is instantiated for.
pub type Constructor<I> = fn(Box<dyn LogSink>, bool, InterfaceType) -> I;

/// The models one binary exports, as seen by one standard's instantiate function: which token
/// picks which model. [`export_fmus!`] implements it for the instance enum it declares.
///
/// [`export_fmus!`]: crate::export_fmus
pub trait Exports: Instance + Sized {
    /// How to make an instance of the model whose token (the FMI 2.0 GUID or the FMI 3.0
    /// instantiationToken) is `token`, if one has it; the instance logs to the sink it is
    /// given.
    fn constructor(token: &str) -> Option<Constructor<Self>>;
    /// Whether the model whose token is `token` offers Model Exchange.
    fn offers_model_exchange(token: &str) -> bool;
    /// The models and their tokens, for the message when no token matches.
    fn describe() -> String;
}

/// Exports the models of a binary as FMUs of both standards.
///
/// `export_fmus!(Plant, Controller)` declares `AnyInstance<S>`, an enum with one variant
/// per model holding a [`ModelInstance`](crate::ModelInstance), implements
/// [`Instance`](crate::Instance) for it by forwarding each call to the variant (the match
/// inlines, so a call costs what the instance's own code costs), implements
/// [`Exports`](crate::Exports) (an instance is picked by the GUID or instantiation token it
/// is given), and declares `pub mod exports` with every `fmi2*` and `fmi3*` function under
/// its C name, each forwarding to its namesake in [`abi::fmi2`](crate::abi::fmi2) or
/// [`abi::fmi3`](crate::abi::fmi3). Each is checked, when the binary compiles, against the
/// type the official header gives it (`fmi2DoStepTYPE` for `fmi2DoStep`, ...): a signature
/// that differs from the standard's is a compile error. On a WebAssembly target, `exports`
/// holds the fmi-ls-wasm component instead ([`wasm`](crate::wasm), feature `fmi-ls-wasm`).
///
/// Invoke it once per binary, at the root of a module that has the models in scope. A
/// method added to [`Instance`](crate::Instance) must be added to the forwarding here too;
/// the compiler says so.
#[macro_export]
macro_rules! export_fmus {
    ($($model:ident),+ $(,)?) => {
        /// An instance of any model of this binary, instantiated through standard `S`.
        // the enum is boxed once per instance, so the variants' sizes may differ: a
        // composed model holds others
        #[allow(clippy::large_enum_variant)]
        // a plain tag, not a niche in some variant's fields: each call decodes it, and a tag
        // compares in one instruction
        #[repr(u8)]
        pub enum AnyInstance<S: $crate::Standard> {
            $($model($crate::ModelInstance<$model, S>)),+
        }

        impl<S: $crate::Standard> $crate::Exports for AnyInstance<S> {
            fn constructor(token: &str) -> Option<$crate::abi::Constructor<Self>> {
                $(
                    if token == <S as $crate::Standard>::token::<$model>() {
                        return Some(|sink, logging_on, interface| {
                            AnyInstance::$model($crate::ModelInstance::new(
                                sink, logging_on, interface,
                            ))
                        });
                    }
                )+
                None
            }

            fn offers_model_exchange(token: &str) -> bool {
                $(
                    if token == <S as $crate::Standard>::token::<$model>() {
                        return <$model as $crate::Interface>::MODEL_EXCHANGE;
                    }
                )+
                false
            }

            fn describe() -> String {
                let models: &[String] = &[$(format!(
                    "{} {}",
                    <$model as $crate::Interface>::MODEL_IDENTIFIER,
                    <S as $crate::Standard>::token::<$model>()
                )),+];
                models.join(", ")
            }
        }

        impl<S: $crate::Standard> $crate::Instance for AnyInstance<S> {
            $crate::__forward_instance!(mut [$($model),+]
                fn set_debug_logging(
                    function: &'static str, logging_on: bool, categories: &[&str]
                ) -> Result<(), $crate::Status>;
                fn setup_experiment(
                    function: &'static str, start_time: f64, stop_time: Option<f64>
                ) -> Result<(), $crate::Status>;
                fn enter_initialization_mode(
                    function: &'static str, experiment: Option<(f64, Option<f64>)>
                ) -> Result<(), $crate::Status>;
                fn exit_initialization_mode(function: &'static str) -> Result<(), $crate::Status>;
                fn terminate(function: &'static str) -> Result<(), $crate::Status>;
                fn reset(function: &'static str) -> Result<(), $crate::Status>;
                fn get_real(
                    function: &'static str, vrs: &[u32], values: &mut [f64]
                ) -> Result<(), $crate::Status>;
                fn get_integer(
                    function: &'static str, vrs: &[u32], values: &mut [i32]
                ) -> Result<(), $crate::Status>;
                fn get_int64(
                    function: &'static str, vrs: &[u32], values: &mut [i64]
                ) -> Result<(), $crate::Status>;
                fn get_boolean<B: $crate::CBoolean>(
                    function: &'static str, vrs: &[u32], values: &mut [B]
                ) -> Result<(), $crate::Status>;
                fn set_real(
                    function: &'static str, vrs: &[u32], values: &[f64]
                ) -> Result<(), $crate::Status>;
                fn set_integer(
                    function: &'static str, vrs: &[u32], values: &[i32]
                ) -> Result<(), $crate::Status>;
                fn set_int64(
                    function: &'static str, vrs: &[u32], values: &[i64]
                ) -> Result<(), $crate::Status>;
                fn set_boolean<B: $crate::CBoolean>(
                    function: &'static str, vrs: &[u32], values: &[B]
                ) -> Result<(), $crate::Status>;
                fn no_variables_of_type(
                    function: &'static str, call: $crate::Call, vrs: &[u32]
                ) -> Result<(), $crate::Status>;
                fn get_fmu_state(
                    function: &'static str
                ) -> Result<$crate::FmuState, $crate::Status>;
                fn set_fmu_state(
                    function: &'static str, state: &$crate::FmuState
                ) -> Result<(), $crate::Status>;
                fn serialize_fmu_state(
                    function: &'static str, state: &$crate::FmuState
                ) -> Result<Vec<u8>, $crate::Status>;
                fn deserialize_fmu_state(
                    function: &'static str, bytes: &[u8]
                ) -> Result<$crate::FmuState, $crate::Status>;
                fn do_step(
                    function: &'static str, time: f64, step: f64
                ) -> Result<(), $crate::Status>;
                fn enter_event_mode(function: &'static str) -> Result<(), $crate::Status>;
                fn update_discrete_states(
                    function: &'static str
                ) -> Result<$crate::DiscreteStates, $crate::Status>;
                fn enter_continuous_time_mode(
                    function: &'static str
                ) -> Result<(), $crate::Status>;
                fn completed_integrator_step(
                    function: &'static str
                ) -> Result<(), $crate::Status>;
                fn set_time(function: &'static str, time: f64) -> Result<(), $crate::Status>;
                fn set_continuous_states(
                    function: &'static str, states: &[f64]
                ) -> Result<(), $crate::Status>;
                fn get_derivatives(
                    function: &'static str, derivatives: &mut [f64]
                ) -> Result<(), $crate::Status>;
                fn get_event_indicators(
                    function: &'static str, indicators: &mut [f64]
                ) -> Result<(), $crate::Status>;
                fn get_continuous_states(
                    function: &'static str, states: &mut [f64]
                ) -> Result<(), $crate::Status>;
                fn get_nominals_of_continuous_states(
                    function: &'static str, nominals: &mut [f64]
                ) -> Result<(), $crate::Status>;
                fn check_call(
                    function: &'static str, call: $crate::Call
                ) -> Result<(), $crate::Status>;
                fn refuse(message: ::std::fmt::Arguments) -> $crate::Status;
                fn discard(message: ::std::fmt::Arguments) -> $crate::Status;
                fn report_panic(
                    function: &'static str, payload: &(dyn ::std::any::Any + Send)
                ) -> ();
            );
            $crate::__forward_instance!(ref [$($model),+]
                fn time() -> f64;
                fn number_of_continuous_states() -> usize;
                fn number_of_event_indicators() -> usize;
                fn traces_calls() -> bool;
                fn trace(message: ::std::fmt::Arguments) -> ();
            );
        }

        /// On WebAssembly: the fmi-ls-wasm component, FMI 3.0 through its WIT.
        #[cfg(target_arch = "wasm32")]
        pub mod exports {
            $crate::__export_component!(super::AnyInstance<$crate::Fmi3>);
        }

        /// The C functions of FMI 2.0 and FMI 3.0, co-simulation and Model Exchange, in the
        /// types of the official headers.
        #[cfg(not(target_arch = "wasm32"))]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        #[allow(clippy::too_many_arguments)]
        pub mod exports {
            use super::AnyInstance;
            use $crate::abi::headers::fmi2::*;
            use $crate::abi::headers::fmi3::*;
            use ::std::ffi::c_char;
            type Fmi2 = AnyInstance<$crate::Fmi2>;
            type Fmi3 = AnyInstance<$crate::Fmi3>;
            // the three functions without arguments, checked as the others are below
            const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
            const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);
            const _: fmi3GetVersionTYPE = Some(fmi3GetVersion);

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                $crate::abi::fmi2::fmi2GetTypesPlatform()
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                $crate::abi::fmi2::fmi2GetVersion()
            }

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                $crate::abi::fmi3::fmi3GetVersion()
            }

            $crate::__forward_c!(fmi2, Fmi2;
                [fmi2InstantiateTYPE] fn fmi2Instantiate(instanceName: fmi2String, fmuType: fmi2Type,
                    fmuGUID: fmi2String, fmuResourceLocation: fmi2String, functions: *const
                    fmi2CallbackFunctions, visible: fmi2Boolean, loggingOn: fmi2Boolean) ->
                    fmi2Component;
                [fmi2FreeInstanceTYPE] fn fmi2FreeInstance(c: fmi2Component);
                [fmi2SetDebugLoggingTYPE] fn fmi2SetDebugLogging(c: fmi2Component, loggingOn:
                    fmi2Boolean, nCategories: usize, categories: *const fmi2String) -> fmi2Status;
                [fmi2SetupExperimentTYPE] fn fmi2SetupExperiment(c: fmi2Component, toleranceDefined:
                    fmi2Boolean, tolerance: fmi2Real, startTime: fmi2Real, stopTimeDefined: fmi2Boolean,
                    stopTime: fmi2Real) -> fmi2Status;
                [fmi2EnterInitializationModeTYPE] fn fmi2EnterInitializationMode(c: fmi2Component) ->
                    fmi2Status;
                [fmi2ExitInitializationModeTYPE] fn fmi2ExitInitializationMode(c: fmi2Component) ->
                    fmi2Status;
                [fmi2TerminateTYPE] fn fmi2Terminate(c: fmi2Component) -> fmi2Status;
                [fmi2ResetTYPE] fn fmi2Reset(c: fmi2Component) -> fmi2Status;
                [fmi2GetRealTYPE] fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr:
                    usize, value: *mut fmi2Real) -> fmi2Status;
                [fmi2GetIntegerTYPE] fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference,
                    nvr: usize, value: *mut fmi2Integer) -> fmi2Status;
                [fmi2GetBooleanTYPE] fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference,
                    nvr: usize, value: *mut fmi2Boolean) -> fmi2Status;
                [fmi2GetStringTYPE] fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference,
                    nvr: usize, value: *mut fmi2String) -> fmi2Status;
                [fmi2SetRealTYPE] fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr:
                    usize, value: *const fmi2Real) -> fmi2Status;
                [fmi2SetIntegerTYPE] fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference,
                    nvr: usize, value: *const fmi2Integer) -> fmi2Status;
                [fmi2SetBooleanTYPE] fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference,
                    nvr: usize, value: *const fmi2Boolean) -> fmi2Status;
                [fmi2SetStringTYPE] fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference,
                    nvr: usize, value: *const fmi2String) -> fmi2Status;
                [fmi2GetFMUstateTYPE] fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate)
                    -> fmi2Status;
                [fmi2SetFMUstateTYPE] fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) ->
                    fmi2Status;
                [fmi2FreeFMUstateTYPE] fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut
                    fmi2FMUstate) -> fmi2Status;
                [fmi2SerializedFMUstateSizeTYPE] fn fmi2SerializedFMUstateSize(c: fmi2Component,
                    FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status;
                [fmi2SerializeFMUstateTYPE] fn fmi2SerializeFMUstate(c: fmi2Component, FMUstate:
                    fmi2FMUstate, arg1: *mut fmi2Byte, size: usize) -> fmi2Status;
                [fmi2DeSerializeFMUstateTYPE] fn fmi2DeSerializeFMUstate(c: fmi2Component,
                    serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate) ->
                    fmi2Status;
                [fmi2GetDirectionalDerivativeTYPE] fn fmi2GetDirectionalDerivative(c: fmi2Component,
                    vUnknown_ref: *const fmi2ValueReference, nUnknown: usize, vKnown_ref: *const
                    fmi2ValueReference, nKnown: usize, dvKnown: *const fmi2Real, dvUnknown: *mut
                    fmi2Real) -> fmi2Status;
                [fmi2SetRealInputDerivativesTYPE] fn fmi2SetRealInputDerivatives(c: fmi2Component, vr:
                    *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *const
                    fmi2Real) -> fmi2Status;
                [fmi2GetRealOutputDerivativesTYPE] fn fmi2GetRealOutputDerivatives(c: fmi2Component, vr:
                    *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *mut
                    fmi2Real) -> fmi2Status;
                [fmi2DoStepTYPE] fn fmi2DoStep(c: fmi2Component, currentCommunicationPoint: fmi2Real,
                    communicationStepSize: fmi2Real, noSetFMUStatePriorToCurrentPoint: fmi2Boolean) ->
                    fmi2Status;
                [fmi2CancelStepTYPE] fn fmi2CancelStep(c: fmi2Component) -> fmi2Status;
                [fmi2GetStatusTYPE] fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut
                    fmi2Status) -> fmi2Status;
                [fmi2GetRealStatusTYPE] fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value:
                    *mut fmi2Real) -> fmi2Status;
                [fmi2GetIntegerStatusTYPE] fn fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind,
                    value: *mut fmi2Integer) -> fmi2Status;
                [fmi2GetBooleanStatusTYPE] fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind,
                    value: *mut fmi2Boolean) -> fmi2Status;
                [fmi2GetStringStatusTYPE] fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind,
                    value: *mut fmi2String) -> fmi2Status;
                [fmi2EnterEventModeTYPE] fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status;
                [fmi2NewDiscreteStatesTYPE] fn fmi2NewDiscreteStates(c: fmi2Component,
                    fmi2eventInfo: *mut fmi2EventInfo) -> fmi2Status;
                [fmi2EnterContinuousTimeModeTYPE] fn fmi2EnterContinuousTimeMode(c: fmi2Component) ->
                    fmi2Status;
                [fmi2CompletedIntegratorStepTYPE] fn fmi2CompletedIntegratorStep(c: fmi2Component,
                    noSetFMUStatePriorToCurrentPoint: fmi2Boolean, enterEventMode: *mut fmi2Boolean,
                    terminateSimulation: *mut fmi2Boolean) -> fmi2Status;
                [fmi2SetTimeTYPE] fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status;
                [fmi2SetContinuousStatesTYPE] fn fmi2SetContinuousStates(c: fmi2Component, x: *const
                    fmi2Real, nx: usize) -> fmi2Status;
                [fmi2GetDerivativesTYPE] fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut
                    fmi2Real, nx: usize) -> fmi2Status;
                [fmi2GetEventIndicatorsTYPE] fn fmi2GetEventIndicators(c: fmi2Component,
                    eventIndicators: *mut fmi2Real, ni: usize) -> fmi2Status;
                [fmi2GetContinuousStatesTYPE] fn fmi2GetContinuousStates(c: fmi2Component, x: *mut
                    fmi2Real, nx: usize) -> fmi2Status;
                [fmi2GetNominalsOfContinuousStatesTYPE] fn fmi2GetNominalsOfContinuousStates(c:
                    fmi2Component, x_nominal: *mut fmi2Real, nx: usize) -> fmi2Status;
            );

            $crate::__forward_c!(fmi3, Fmi3;
                [fmi3InstantiateCoSimulationTYPE] fn fmi3InstantiateCoSimulation(instanceName:
                    fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible:
                    fmi3Boolean, loggingOn: fmi3Boolean, eventModeUsed: fmi3Boolean, earlyReturnAllowed:
                    fmi3Boolean, requiredIntermediateVariables: *const fmi3ValueReference,
                    nRequiredIntermediateVariables: usize, instanceEnvironment: fmi3InstanceEnvironment,
                    logMessage: fmi3LogMessageCallback, intermediateUpdate:
                    fmi3IntermediateUpdateCallback) -> fmi3Instance;
                [fmi3InstantiateModelExchangeTYPE] fn fmi3InstantiateModelExchange(instanceName:
                    fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible:
                    fmi3Boolean, loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment,
                    logMessage: fmi3LogMessageCallback) -> fmi3Instance;
                [fmi3InstantiateScheduledExecutionTYPE] fn
                    fmi3InstantiateScheduledExecution(instanceName: fmi3String, instantiationToken:
                    fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean,
                    instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback,
                    clockUpdate: fmi3ClockUpdateCallback, lockPreemption: fmi3LockPreemptionCallback,
                    unlockPreemption: fmi3UnlockPreemptionCallback) -> fmi3Instance;
                [fmi3FreeInstanceTYPE] fn fmi3FreeInstance(instance: fmi3Instance);
                [fmi3SetDebugLoggingTYPE] fn fmi3SetDebugLogging(instance: fmi3Instance, loggingOn:
                    fmi3Boolean, nCategories: usize, categories: *const fmi3String) -> fmi3Status;
                [fmi3EnterInitializationModeTYPE] fn fmi3EnterInitializationMode(instance: fmi3Instance,
                    toleranceDefined: fmi3Boolean, tolerance: fmi3Float64, startTime: fmi3Float64,
                    stopTimeDefined: fmi3Boolean, stopTime: fmi3Float64) -> fmi3Status;
                [fmi3ExitInitializationModeTYPE] fn fmi3ExitInitializationMode(instance: fmi3Instance)
                    -> fmi3Status;
                [fmi3EnterEventModeTYPE] fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status;
                [fmi3TerminateTYPE] fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status;
                [fmi3ResetTYPE] fn fmi3Reset(instance: fmi3Instance) -> fmi3Status;
                [fmi3GetFloat32TYPE] fn fmi3GetFloat32(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Float32, nValues:
                    usize) -> fmi3Status;
                [fmi3GetFloat64TYPE] fn fmi3GetFloat64(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Float64, nValues:
                    usize) -> fmi3Status;
                [fmi3GetInt8TYPE] fn fmi3GetInt8(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int8, nValues: usize)
                    -> fmi3Status;
                [fmi3GetUInt8TYPE] fn fmi3GetUInt8(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt8, nValues: usize)
                    -> fmi3Status;
                [fmi3GetInt16TYPE] fn fmi3GetInt16(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int16, nValues: usize)
                    -> fmi3Status;
                [fmi3GetUInt16TYPE] fn fmi3GetUInt16(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt16, nValues:
                    usize) -> fmi3Status;
                [fmi3GetInt32TYPE] fn fmi3GetInt32(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int32, nValues: usize)
                    -> fmi3Status;
                [fmi3GetUInt32TYPE] fn fmi3GetUInt32(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt32, nValues:
                    usize) -> fmi3Status;
                [fmi3GetInt64TYPE] fn fmi3GetInt64(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int64, nValues: usize)
                    -> fmi3Status;
                [fmi3GetUInt64TYPE] fn fmi3GetUInt64(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt64, nValues:
                    usize) -> fmi3Status;
                [fmi3GetBooleanTYPE] fn fmi3GetBoolean(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Boolean, nValues:
                    usize) -> fmi3Status;
                [fmi3GetStringTYPE] fn fmi3GetString(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3String, nValues:
                    usize) -> fmi3Status;
                [fmi3GetBinaryTYPE] fn fmi3GetBinary(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, valueSizes: *mut usize, values: *mut
                    fmi3Binary, nValues: usize) -> fmi3Status;
                [fmi3GetClockTYPE] fn fmi3GetClock(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Clock) -> fmi3Status;
                [fmi3SetFloat32TYPE] fn fmi3SetFloat32(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3Float32, nValues:
                    usize) -> fmi3Status;
                [fmi3SetFloat64TYPE] fn fmi3SetFloat64(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3Float64, nValues:
                    usize) -> fmi3Status;
                [fmi3SetInt8TYPE] fn fmi3SetInt8(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int8, nValues:
                    usize) -> fmi3Status;
                [fmi3SetUInt8TYPE] fn fmi3SetUInt8(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt8, nValues:
                    usize) -> fmi3Status;
                [fmi3SetInt16TYPE] fn fmi3SetInt16(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int16, nValues:
                    usize) -> fmi3Status;
                [fmi3SetUInt16TYPE] fn fmi3SetUInt16(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt16, nValues:
                    usize) -> fmi3Status;
                [fmi3SetInt32TYPE] fn fmi3SetInt32(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int32, nValues:
                    usize) -> fmi3Status;
                [fmi3SetUInt32TYPE] fn fmi3SetUInt32(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt32, nValues:
                    usize) -> fmi3Status;
                [fmi3SetInt64TYPE] fn fmi3SetInt64(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int64, nValues:
                    usize) -> fmi3Status;
                [fmi3SetUInt64TYPE] fn fmi3SetUInt64(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt64, nValues:
                    usize) -> fmi3Status;
                [fmi3SetBooleanTYPE] fn fmi3SetBoolean(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3Boolean, nValues:
                    usize) -> fmi3Status;
                [fmi3SetStringTYPE] fn fmi3SetString(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3String, nValues:
                    usize) -> fmi3Status;
                [fmi3SetBinaryTYPE] fn fmi3SetBinary(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, valueSizes: *const usize, values:
                    *const fmi3Binary, nValues: usize) -> fmi3Status;
                [fmi3SetClockTYPE] fn fmi3SetClock(instance: fmi3Instance, valueReferences: *const
                    fmi3ValueReference, nValueReferences: usize, values: *const fmi3Clock) ->
                    fmi3Status;
                [fmi3GetNumberOfVariableDependenciesTYPE] fn
                    fmi3GetNumberOfVariableDependencies(instance: fmi3Instance, valueReference:
                    fmi3ValueReference, nDependencies: *mut usize) -> fmi3Status;
                [fmi3GetVariableDependenciesTYPE] fn fmi3GetVariableDependencies(instance: fmi3Instance,
                    dependent: fmi3ValueReference, elementIndicesOfDependent: *mut usize, independents:
                    *mut fmi3ValueReference, elementIndicesOfIndependents: *mut usize, dependencyKinds:
                    *mut fmi3DependencyKind, nDependencies: usize) -> fmi3Status;
                [fmi3GetFMUStateTYPE] fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut
                    fmi3FMUState) -> fmi3Status;
                [fmi3SetFMUStateTYPE] fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState)
                    -> fmi3Status;
                [fmi3FreeFMUStateTYPE] fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut
                    fmi3FMUState) -> fmi3Status;
                [fmi3SerializedFMUStateSizeTYPE] fn fmi3SerializedFMUStateSize(instance: fmi3Instance,
                    FMUState: fmi3FMUState, size: *mut usize) -> fmi3Status;
                [fmi3SerializeFMUStateTYPE] fn fmi3SerializeFMUState(instance: fmi3Instance, FMUState:
                    fmi3FMUState, serializedState: *mut fmi3Byte, size: usize) -> fmi3Status;
                [fmi3DeserializeFMUStateTYPE] fn fmi3DeserializeFMUState(instance: fmi3Instance,
                    serializedState: *const fmi3Byte, size: usize, FMUState: *mut fmi3FMUState) ->
                    fmi3Status;
                [fmi3GetDirectionalDerivativeTYPE] fn fmi3GetDirectionalDerivative(instance:
                    fmi3Instance, unknowns: *const fmi3ValueReference, nUnknowns: usize, knowns: *const
                    fmi3ValueReference, nKnowns: usize, seed: *const fmi3Float64, nSeed: usize,
                    sensitivity: *mut fmi3Float64, nSensitivity: usize) -> fmi3Status;
                [fmi3GetAdjointDerivativeTYPE] fn fmi3GetAdjointDerivative(instance: fmi3Instance,
                    unknowns: *const fmi3ValueReference, nUnknowns: usize, knowns: *const
                    fmi3ValueReference, nKnowns: usize, seed: *const fmi3Float64, nSeed: usize,
                    sensitivity: *mut fmi3Float64, nSensitivity: usize) -> fmi3Status;
                [fmi3EnterConfigurationModeTYPE] fn fmi3EnterConfigurationMode(instance: fmi3Instance)
                    -> fmi3Status;
                [fmi3ExitConfigurationModeTYPE] fn fmi3ExitConfigurationMode(instance: fmi3Instance) ->
                    fmi3Status;
                [fmi3GetIntervalDecimalTYPE] fn fmi3GetIntervalDecimal(instance: fmi3Instance,
                    valueReferences: *const fmi3ValueReference, nValueReferences: usize, intervals: *mut
                    fmi3Float64, qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
                [fmi3GetIntervalFractionTYPE] fn fmi3GetIntervalFraction(instance: fmi3Instance,
                    valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters: *mut
                    fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier) ->
                    fmi3Status;
                [fmi3GetShiftDecimalTYPE] fn fmi3GetShiftDecimal(instance: fmi3Instance,
                    valueReferences: *const fmi3ValueReference, nValueReferences: usize, shifts: *mut
                    fmi3Float64) -> fmi3Status;
                [fmi3GetShiftFractionTYPE] fn fmi3GetShiftFraction(instance: fmi3Instance,
                    valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters: *mut
                    fmi3UInt64, resolutions: *mut fmi3UInt64) -> fmi3Status;
                [fmi3SetIntervalDecimalTYPE] fn fmi3SetIntervalDecimal(instance: fmi3Instance,
                    valueReferences: *const fmi3ValueReference, nValueReferences: usize, intervals:
                    *const fmi3Float64) -> fmi3Status;
                [fmi3SetIntervalFractionTYPE] fn fmi3SetIntervalFraction(instance: fmi3Instance,
                    valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters:
                    *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status;
                [fmi3SetShiftDecimalTYPE] fn fmi3SetShiftDecimal(instance: fmi3Instance,
                    valueReferences: *const fmi3ValueReference, nValueReferences: usize, shifts: *const
                    fmi3Float64) -> fmi3Status;
                [fmi3SetShiftFractionTYPE] fn fmi3SetShiftFraction(instance: fmi3Instance,
                    valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters:
                    *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status;
                [fmi3EvaluateDiscreteStatesTYPE] fn fmi3EvaluateDiscreteStates(instance: fmi3Instance)
                    -> fmi3Status;
                [fmi3UpdateDiscreteStatesTYPE] fn fmi3UpdateDiscreteStates(instance: fmi3Instance,
                    discreteStatesNeedUpdate: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean,
                    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
                    valuesOfContinuousStatesChanged: *mut fmi3Boolean, nextEventTimeDefined: *mut
                    fmi3Boolean, nextEventTime: *mut fmi3Float64) -> fmi3Status;
                [fmi3EnterContinuousTimeModeTYPE] fn fmi3EnterContinuousTimeMode(instance: fmi3Instance)
                    -> fmi3Status;
                [fmi3CompletedIntegratorStepTYPE] fn fmi3CompletedIntegratorStep(instance: fmi3Instance,
                    noSetFMUStatePriorToCurrentPoint: fmi3Boolean, enterEventMode: *mut fmi3Boolean,
                    terminateSimulation: *mut fmi3Boolean) -> fmi3Status;
                [fmi3SetTimeTYPE] fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) ->
                    fmi3Status;
                [fmi3SetContinuousStatesTYPE] fn fmi3SetContinuousStates(instance: fmi3Instance,
                    continuousStates: *const fmi3Float64, nContinuousStates: usize) -> fmi3Status;
                [fmi3GetContinuousStateDerivativesTYPE] fn fmi3GetContinuousStateDerivatives(instance:
                    fmi3Instance, derivatives: *mut fmi3Float64, nContinuousStates: usize) ->
                    fmi3Status;
                [fmi3GetEventIndicatorsTYPE] fn fmi3GetEventIndicators(instance: fmi3Instance,
                    eventIndicators: *mut fmi3Float64, nEventIndicators: usize) -> fmi3Status;
                [fmi3GetContinuousStatesTYPE] fn fmi3GetContinuousStates(instance: fmi3Instance,
                    continuousStates: *mut fmi3Float64, nContinuousStates: usize) -> fmi3Status;
                [fmi3GetNominalsOfContinuousStatesTYPE] fn fmi3GetNominalsOfContinuousStates(instance:
                    fmi3Instance, nominals: *mut fmi3Float64, nContinuousStates: usize) -> fmi3Status;
                [fmi3GetNumberOfEventIndicatorsTYPE] fn fmi3GetNumberOfEventIndicators(instance:
                    fmi3Instance, nEventIndicators: *mut usize) -> fmi3Status;
                [fmi3GetNumberOfContinuousStatesTYPE] fn fmi3GetNumberOfContinuousStates(instance:
                    fmi3Instance, nContinuousStates: *mut usize) -> fmi3Status;
                [fmi3EnterStepModeTYPE] fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status;
                [fmi3GetOutputDerivativesTYPE] fn fmi3GetOutputDerivatives(instance: fmi3Instance,
                    valueReferences: *const fmi3ValueReference, nValueReferences: usize, orders: *const
                    fmi3Int32, values: *mut fmi3Float64, nValues: usize) -> fmi3Status;
                [fmi3DoStepTYPE] fn fmi3DoStep(instance: fmi3Instance, currentCommunicationPoint:
                    fmi3Float64, communicationStepSize: fmi3Float64, noSetFMUStatePriorToCurrentPoint:
                    fmi3Boolean, eventHandlingNeeded: *mut fmi3Boolean, terminateSimulation: *mut
                    fmi3Boolean, earlyReturn: *mut fmi3Boolean, lastSuccessfulTime: *mut fmi3Float64) ->
                    fmi3Status;
                [fmi3ActivateModelPartitionTYPE] fn fmi3ActivateModelPartition(instance: fmi3Instance,
                    clockReference: fmi3ValueReference, activationTime: fmi3Float64) -> fmi3Status;
            );
        }
    };
}

/// The forwarding of one group of [`Instance`](crate::Instance) methods to the variants.
#[doc(hidden)]
#[macro_export]
macro_rules! __forward_instance {
    (mut $models:tt $(
        fn $method:ident $(<$generic:ident: $bound:path>)? ($($arg:ident: $type:ty),*) -> $result:ty;
    )+) => {
        $(
            #[inline]
            fn $method $(<$generic: $bound>)? (&mut self $(, $arg: $type)*) -> $result {
                $crate::__forward_instance!(@match self $models $method ($($arg),*))
            }
        )+
    };
    (ref $models:tt $(
        fn $method:ident ($($arg:ident: $type:ty),*) -> $result:ty;
    )+) => {
        $(
            #[inline]
            fn $method(&self $(, $arg: $type)*) -> $result {
                $crate::__forward_instance!(@match self $models $method ($($arg),*))
            }
        )+
    };
    (@match $instance:ident [$($model:ident),+] $method:ident $arguments:tt) => {
        match $instance {
            $(Self::$model(instance) => instance.$method $arguments),+
        }
    };
}

/// One exported C function per entry, forwarding to its namesake in the layer, and checked
/// against the header's function type named in brackets.
#[doc(hidden)]
#[macro_export]
macro_rules! __forward_c {
    ($module:ident, $instances:ty; $(
        [$header_type:ident] fn $name:ident($($arg:ident: $type:ty),* $(,)?) $(-> $result:ty)?;
    )+) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name($($arg: $type),*) $(-> $result)? {
                // SAFETY: the host keeps the standard's contract on the arguments, which is
                // all the layer's function asks.
                unsafe { $crate::abi::$module::$name::<$instances>($($arg),*) }
            }
            const _: $header_type = Some($name);
        )+
    };
}

/// Exports the fmi-ls-wasm component for an instance type: the bindings' export macro wants a
/// plain name, so the type gets one.
#[cfg(feature = "fmi-ls-wasm")]
#[doc(hidden)]
#[macro_export]
macro_rules! __export_component {
    ($instances:ty) => {
        type FmiLsWasmComponent = $crate::wasm::Component<$instances>;
        $crate::wasm::bindings::__export_fmi_ls_wasm!(FmiLsWasmComponent);
    };
}

#[cfg(not(feature = "fmi-ls-wasm"))]
#[doc(hidden)]
#[macro_export]
macro_rules! __export_component {
    ($instances:ty) => {
        compile_error!(
            "a WebAssembly build exports the fmi-ls-wasm component: turn on fmi-cosim's \
             feature fmi-ls-wasm"
        );
    };
}
