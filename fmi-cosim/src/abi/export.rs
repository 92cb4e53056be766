//! [`export_fmus!`]: the one line with which a binary exports its models.

/// Exports the models of a binary as FMUs of both standards.
///
/// `export_fmus!(Plant, Controller)` declares `AnyInstance<S>`, an enum with one variant
/// per model holding a [`ModelInstance`](crate::ModelInstance), implements
/// [`Instance`](crate::Instance) for it by forwarding each call to the variant (the match
/// inlines, so a call costs what the instance's own code costs), implements
/// [`Exports`](crate::Exports) (an instance is picked by the GUID or instantiation token it
/// is given), and declares `pub mod exports` with every `fmi2*` and `fmi3*` function under
/// its C name, each forwarding to its namesake in [`abi::fmi2`](crate::abi::fmi2) or
/// [`abi::fmi3`](crate::abi::fmi3).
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
            fn constructor(token: &str) -> Option<fn($crate::Logger, bool) -> Self> {
                $(
                    if token == <S as $crate::Standard>::token::<$model>() {
                        return Some(|logger, logging_on| {
                            AnyInstance::$model($crate::ModelInstance::new(logger, logging_on))
                        });
                    }
                )+
                None
            }

            fn describe() -> String {
                let models: &[String] = &[$(format!(
                    "{} {}",
                    <$model as $crate::Model>::MODEL_IDENTIFIER,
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
                fn traces_calls() -> bool;
                fn trace(message: ::std::fmt::Arguments) -> ();
            );
        }

        /// The C functions of FMI 2.0 and FMI 3.0 co-simulation.
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        #[allow(clippy::too_many_arguments)]
        pub mod exports {
            use super::AnyInstance;
            use ::std::ffi::{c_char, c_int, c_void};
            pub use $crate::abi::fmi2::CallbackFunctions;
            pub use $crate::abi::fmi3::Fmi3LogMessageCallback;
            type Fmi2 = AnyInstance<$crate::Fmi2>;
            type Fmi3 = AnyInstance<$crate::Fmi3>;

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
                fn fmi2Instantiate(
                    instance_name: *const c_char, fmu_type: c_int, guid: *const c_char,
                    resource_location: *const c_char, functions: *const CallbackFunctions,
                    visible: c_int, logging_on: c_int
                ) -> *mut c_void;
                fn fmi2FreeInstance(c: *mut c_void);
                fn fmi2SetDebugLogging(
                    c: *mut c_void, logging_on: c_int, n: usize, categories: *const *const c_char
                ) -> c_int;
                fn fmi2SetupExperiment(
                    c: *mut c_void, tolerance_defined: c_int, tolerance: f64, start: f64,
                    stop_defined: c_int, stop: f64
                ) -> c_int;
                fn fmi2EnterInitializationMode(c: *mut c_void) -> c_int;
                fn fmi2ExitInitializationMode(c: *mut c_void) -> c_int;
                fn fmi2Terminate(c: *mut c_void) -> c_int;
                fn fmi2Reset(c: *mut c_void) -> c_int;
                fn fmi2GetReal(c: *mut c_void, vr: *const u32, nvr: usize, value: *mut f64)
                    -> c_int;
                fn fmi2GetInteger(c: *mut c_void, vr: *const u32, nvr: usize, value: *mut c_int)
                    -> c_int;
                fn fmi2GetBoolean(c: *mut c_void, vr: *const u32, nvr: usize, value: *mut c_int)
                    -> c_int;
                fn fmi2GetString(
                    c: *mut c_void, vr: *const u32, nvr: usize, value: *mut *const c_char
                ) -> c_int;
                fn fmi2SetReal(c: *mut c_void, vr: *const u32, nvr: usize, value: *const f64)
                    -> c_int;
                fn fmi2SetInteger(
                    c: *mut c_void, vr: *const u32, nvr: usize, value: *const c_int
                ) -> c_int;
                fn fmi2SetBoolean(
                    c: *mut c_void, vr: *const u32, nvr: usize, value: *const c_int
                ) -> c_int;
                fn fmi2SetString(
                    c: *mut c_void, vr: *const u32, nvr: usize, value: *const *const c_char
                ) -> c_int;
                fn fmi2GetFMUstate(c: *mut c_void, state: *mut *mut c_void) -> c_int;
                fn fmi2SetFMUstate(c: *mut c_void, state: *mut c_void) -> c_int;
                fn fmi2FreeFMUstate(c: *mut c_void, state: *mut *mut c_void) -> c_int;
                fn fmi2SerializedFMUstateSize(c: *mut c_void, state: *mut c_void, size: *mut usize)
                    -> c_int;
                fn fmi2SerializeFMUstate(
                    c: *mut c_void, state: *mut c_void, buffer: *mut u8, size: usize
                ) -> c_int;
                fn fmi2DeSerializeFMUstate(
                    c: *mut c_void, buffer: *const u8, size: usize, state: *mut *mut c_void
                ) -> c_int;
                fn fmi2GetDirectionalDerivative(
                    c: *mut c_void, unknowns: *const u32, n_unknowns: usize, knowns: *const u32,
                    n_knowns: usize, seed: *const f64, sensitivity: *mut f64
                ) -> c_int;
                fn fmi2SetRealInputDerivatives(
                    c: *mut c_void, vr: *const u32, nvr: usize, order: *const c_int,
                    value: *const f64
                ) -> c_int;
                fn fmi2GetRealOutputDerivatives(
                    c: *mut c_void, vr: *const u32, nvr: usize, order: *const c_int,
                    value: *mut f64
                ) -> c_int;
                fn fmi2DoStep(c: *mut c_void, time: f64, step: f64, no_set_prior: c_int) -> c_int;
                fn fmi2CancelStep(c: *mut c_void) -> c_int;
                fn fmi2GetStatus(c: *mut c_void, kind: c_int, value: *mut c_int) -> c_int;
                fn fmi2GetRealStatus(c: *mut c_void, kind: c_int, value: *mut f64) -> c_int;
                fn fmi2GetIntegerStatus(c: *mut c_void, kind: c_int, value: *mut c_int) -> c_int;
                fn fmi2GetBooleanStatus(c: *mut c_void, kind: c_int, value: *mut c_int) -> c_int;
                fn fmi2GetStringStatus(c: *mut c_void, kind: c_int, value: *mut *const c_char)
                    -> c_int;
            );

            $crate::__forward_c!(fmi3, Fmi3;
                fn fmi3InstantiateCoSimulation(
                    instance_name: *const c_char, token: *const c_char,
                    resource_path: *const c_char, visible: bool, logging_on: bool,
                    event_mode_used: bool, early_return_allowed: bool,
                    required_intermediate_variables: *const u32, n_required: usize,
                    environment: *mut c_void, log_message: Option<Fmi3LogMessageCallback>,
                    intermediate_update: *mut c_void
                ) -> *mut c_void;
                fn fmi3InstantiateModelExchange(
                    instance_name: *const c_char, token: *const c_char,
                    resource_path: *const c_char, visible: bool, logging_on: bool,
                    environment: *mut c_void, log_message: Option<Fmi3LogMessageCallback>
                ) -> *mut c_void;
                fn fmi3InstantiateScheduledExecution(
                    instance_name: *const c_char, token: *const c_char,
                    resource_path: *const c_char, visible: bool, logging_on: bool,
                    environment: *mut c_void, log_message: Option<Fmi3LogMessageCallback>,
                    clock_update: *mut c_void, lock_preemption: *mut c_void,
                    unlock_preemption: *mut c_void
                ) -> *mut c_void;
                fn fmi3FreeInstance(instance: *mut c_void);
                fn fmi3SetDebugLogging(
                    instance: *mut c_void, logging_on: bool, n: usize,
                    categories: *const *const c_char
                ) -> c_int;
                fn fmi3EnterInitializationMode(
                    instance: *mut c_void, tolerance_defined: bool, tolerance: f64, start: f64,
                    stop_defined: bool, stop: f64
                ) -> c_int;
                fn fmi3ExitInitializationMode(instance: *mut c_void) -> c_int;
                fn fmi3EnterEventMode(instance: *mut c_void) -> c_int;
                fn fmi3Terminate(instance: *mut c_void) -> c_int;
                fn fmi3Reset(instance: *mut c_void) -> c_int;
                fn fmi3GetFloat32(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut f32,
                    n_values: usize
                ) -> c_int;
                fn fmi3GetFloat64(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut f64,
                    n_values: usize
                ) -> c_int;
                fn fmi3GetInt8(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut i8,
                    n_values: usize
                ) -> c_int;
                fn fmi3GetUInt8(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut u8,
                    n_values: usize
                ) -> c_int;
                fn fmi3GetInt16(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut i16,
                    n_values: usize
                ) -> c_int;
                fn fmi3GetUInt16(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut u16,
                    n_values: usize
                ) -> c_int;
                fn fmi3GetInt32(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut i32,
                    n_values: usize
                ) -> c_int;
                fn fmi3GetUInt32(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut u32,
                    n_values: usize
                ) -> c_int;
                fn fmi3GetInt64(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut i64,
                    n_values: usize
                ) -> c_int;
                fn fmi3GetUInt64(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut u64,
                    n_values: usize
                ) -> c_int;
                fn fmi3GetBoolean(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut u8,
                    n_values: usize
                ) -> c_int;
                fn fmi3GetString(
                    instance: *mut c_void, vr: *const u32, nvr: usize,
                    values: *mut *const c_char, n_values: usize
                ) -> c_int;
                fn fmi3GetBinary(
                    instance: *mut c_void, vr: *const u32, nvr: usize, sizes: *mut usize,
                    values: *mut *const u8, n_values: usize
                ) -> c_int;
                fn fmi3GetClock(instance: *mut c_void, vr: *const u32, nvr: usize, values: *mut u8)
                    -> c_int;
                fn fmi3SetFloat32(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const f32,
                    n_values: usize
                ) -> c_int;
                fn fmi3SetFloat64(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const f64,
                    n_values: usize
                ) -> c_int;
                fn fmi3SetInt8(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const i8,
                    n_values: usize
                ) -> c_int;
                fn fmi3SetUInt8(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const u8,
                    n_values: usize
                ) -> c_int;
                fn fmi3SetInt16(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const i16,
                    n_values: usize
                ) -> c_int;
                fn fmi3SetUInt16(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const u16,
                    n_values: usize
                ) -> c_int;
                fn fmi3SetInt32(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const i32,
                    n_values: usize
                ) -> c_int;
                fn fmi3SetUInt32(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const u32,
                    n_values: usize
                ) -> c_int;
                fn fmi3SetInt64(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const i64,
                    n_values: usize
                ) -> c_int;
                fn fmi3SetUInt64(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const u64,
                    n_values: usize
                ) -> c_int;
                fn fmi3SetBoolean(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const u8,
                    n_values: usize
                ) -> c_int;
                fn fmi3SetString(
                    instance: *mut c_void, vr: *const u32, nvr: usize,
                    values: *const *const c_char, n_values: usize
                ) -> c_int;
                fn fmi3SetBinary(
                    instance: *mut c_void, vr: *const u32, nvr: usize, sizes: *const usize,
                    values: *const *const u8, n_values: usize
                ) -> c_int;
                fn fmi3SetClock(
                    instance: *mut c_void, vr: *const u32, nvr: usize, values: *const u8
                ) -> c_int;
                fn fmi3GetNumberOfVariableDependencies(
                    instance: *mut c_void, vr: u32, n: *mut usize
                ) -> c_int;
                fn fmi3GetVariableDependencies(
                    instance: *mut c_void, dependent: u32, element_indices: *mut usize,
                    independents: *mut u32, independent_indices: *mut usize,
                    kinds: *mut c_int, n: usize
                ) -> c_int;
                fn fmi3GetFMUState(instance: *mut c_void, state: *mut *mut c_void) -> c_int;
                fn fmi3SetFMUState(instance: *mut c_void, state: *mut c_void) -> c_int;
                fn fmi3FreeFMUState(instance: *mut c_void, state: *mut *mut c_void) -> c_int;
                fn fmi3SerializedFMUStateSize(
                    instance: *mut c_void, state: *mut c_void, size: *mut usize
                ) -> c_int;
                fn fmi3SerializeFMUState(
                    instance: *mut c_void, state: *mut c_void, buffer: *mut u8, size: usize
                ) -> c_int;
                fn fmi3DeserializeFMUState(
                    instance: *mut c_void, buffer: *const u8, size: usize,
                    state: *mut *mut c_void
                ) -> c_int;
                fn fmi3GetDirectionalDerivative(
                    instance: *mut c_void, unknowns: *const u32, n_unknowns: usize,
                    knowns: *const u32, n_knowns: usize, seed: *const f64, n_seed: usize,
                    sensitivity: *mut f64, n_sensitivity: usize
                ) -> c_int;
                fn fmi3GetAdjointDerivative(
                    instance: *mut c_void, unknowns: *const u32, n_unknowns: usize,
                    knowns: *const u32, n_knowns: usize, seed: *const f64, n_seed: usize,
                    sensitivity: *mut f64, n_sensitivity: usize
                ) -> c_int;
                fn fmi3EnterConfigurationMode(instance: *mut c_void) -> c_int;
                fn fmi3ExitConfigurationMode(instance: *mut c_void) -> c_int;
                fn fmi3GetIntervalDecimal(
                    instance: *mut c_void, vr: *const u32, nvr: usize, intervals: *mut f64,
                    qualifiers: *mut c_int
                ) -> c_int;
                fn fmi3GetIntervalFraction(
                    instance: *mut c_void, vr: *const u32, nvr: usize, counters: *mut u64,
                    resolutions: *mut u64, qualifiers: *mut c_int
                ) -> c_int;
                fn fmi3GetShiftDecimal(
                    instance: *mut c_void, vr: *const u32, nvr: usize, shifts: *mut f64
                ) -> c_int;
                fn fmi3GetShiftFraction(
                    instance: *mut c_void, vr: *const u32, nvr: usize, counters: *mut u64,
                    resolutions: *mut u64
                ) -> c_int;
                fn fmi3SetIntervalDecimal(
                    instance: *mut c_void, vr: *const u32, nvr: usize, intervals: *const f64
                ) -> c_int;
                fn fmi3SetIntervalFraction(
                    instance: *mut c_void, vr: *const u32, nvr: usize, counters: *const u64,
                    resolutions: *const u64
                ) -> c_int;
                fn fmi3SetShiftDecimal(
                    instance: *mut c_void, vr: *const u32, nvr: usize, shifts: *const f64
                ) -> c_int;
                fn fmi3SetShiftFraction(
                    instance: *mut c_void, vr: *const u32, nvr: usize, counters: *const u64,
                    resolutions: *const u64
                ) -> c_int;
                fn fmi3EvaluateDiscreteStates(instance: *mut c_void) -> c_int;
                fn fmi3UpdateDiscreteStates(
                    instance: *mut c_void, need_update: *mut bool, terminate: *mut bool,
                    nominals_changed: *mut bool, values_changed: *mut bool,
                    next_event_time_defined: *mut bool, next_event_time: *mut f64
                ) -> c_int;
                fn fmi3EnterContinuousTimeMode(instance: *mut c_void) -> c_int;
                fn fmi3CompletedIntegratorStep(
                    instance: *mut c_void, no_set_prior: bool, enter_event_mode: *mut bool,
                    terminate: *mut bool
                ) -> c_int;
                fn fmi3SetTime(instance: *mut c_void, time: f64) -> c_int;
                fn fmi3SetContinuousStates(instance: *mut c_void, states: *const f64, n: usize)
                    -> c_int;
                fn fmi3GetContinuousStateDerivatives(
                    instance: *mut c_void, derivatives: *mut f64, n: usize
                ) -> c_int;
                fn fmi3GetEventIndicators(instance: *mut c_void, indicators: *mut f64, n: usize)
                    -> c_int;
                fn fmi3GetContinuousStates(instance: *mut c_void, states: *mut f64, n: usize)
                    -> c_int;
                fn fmi3GetNominalsOfContinuousStates(
                    instance: *mut c_void, nominals: *mut f64, n: usize
                ) -> c_int;
                fn fmi3GetNumberOfEventIndicators(instance: *mut c_void, n: *mut usize) -> c_int;
                fn fmi3GetNumberOfContinuousStates(instance: *mut c_void, n: *mut usize)
                    -> c_int;
                fn fmi3EnterStepMode(instance: *mut c_void) -> c_int;
                fn fmi3GetOutputDerivatives(
                    instance: *mut c_void, vr: *const u32, nvr: usize, orders: *const i32,
                    values: *mut f64, n_values: usize
                ) -> c_int;
                fn fmi3DoStep(
                    instance: *mut c_void, time: f64, step: f64, no_set_prior: bool,
                    event_handling_needed: *mut bool, terminate: *mut bool,
                    early_return: *mut bool, last_successful_time: *mut f64
                ) -> c_int;
                fn fmi3ActivateModelPartition(
                    instance: *mut c_void, clock_reference: u32, activation_time: f64
                ) -> c_int;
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

/// One exported C function per entry, forwarding to its namesake in the layer.
#[doc(hidden)]
#[macro_export]
macro_rules! __forward_c {
    ($module:ident, $instances:ty; $(
        fn $name:ident($($arg:ident: $type:ty),* $(,)?) $(-> $result:ty)?;
    )+) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name($($arg: $type),*) $(-> $result)? {
                // SAFETY: the host keeps the standard's contract on the arguments, which is
                // all the layer's function asks.
                unsafe { $crate::abi::$module::$name::<$instances>($($arg),*) }
            }
        )+
    };
}
