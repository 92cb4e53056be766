//! FMI 3.0 as a WebAssembly component: the layered standard fmi-ls-wasm.
//!
//! The draft's WIT (in `wit/`, pinned there) maps each FMI 3.0 function onto a method of an
//! instance resource, one per interface: lists instead of pointer and length, `option<f64>`
//! instead of a flag and a value, records instead of output arguments, FMU state as bytes.
//! This module implements both resources the models offer, `co-simulation-instance`
//! (`co_simulation.rs`) and `model-exchange-instance` (`model_exchange.rs`), over the same
//! [`Instance`] the C functions drive, with the same messages, named after the C function
//! each method stands for; the methods the two share are written once ([`shared_methods!`]).
//! The host's log callback is the imported `callbacks.log-message`.
//!
//! The component exports the draft's `common`, `co-simulation` and `model-exchange`
//! interfaces and imports only its `callbacks`, so it is a component of both the draft's
//! `co-simulation-fmu` and `model-exchange-fmu` worlds.
//!
//! No `unsafe` is written here: `wit-bindgen` generates the canonical ABI from the WIT, into
//! [`bindings`], the one module beside `abi` with `unsafe` code, all of it generated.
//! [`export_fmus!`](crate::export_fmus) exports the component when this feature is on and the
//! target is WebAssembly, in place of the C functions.
//!
//! A panic cannot be caught on WebAssembly (the target aborts): its message goes to the host
//! as a `logStatusFatal` line, then the component traps, and the host's runtime reports the
//! trap. A trapped component never touches the host's memory.

use crate::abi::Exports;
use crate::instance::Instance;
use crate::instantiation::Instantiation;
use crate::logging::{Category, LogSink};
use crate::standard::{Call, InterfaceType};
use crate::status::Status;
use std::cell::RefCell;
use std::marker::PhantomData;
use std::sync::Once;

/// The bindings `wit-bindgen` generates from the draft's WIT, for a world of both of its FMU
/// worlds' exports.
#[allow(clippy::all, missing_docs, unsafe_code, unsafe_op_in_unsafe_fn)]
pub mod bindings {
    wit_bindgen::generate!({
        path: "wit",
        inline: "
            package fmi-cosim:component;

            world fmu {
                import fmi:fmi3/callbacks@3.0.0;
                export fmi:fmi3/common@3.0.0;
                export fmi:fmi3/co-simulation@3.0.0;
                export fmi:fmi3/model-exchange@3.0.0;
            }
        ",
        world: "fmu",
        // the draft's interfaces are another package's: bindings for all of them
        generate_all,
        pub_export_macro: true,
        export_macro_name: "__export_fmi_ls_wasm",
        default_bindings_module: "::fmi_cosim::wasm::bindings",
        runtime_path: "::fmi_cosim::wasm::wit_bindgen::rt",
    });
}

#[doc(hidden)]
pub use wit_bindgen;

mod co_simulation;
mod model_exchange;

use bindings::exports::fmi::fmi3::{co_simulation as cs, common, model_exchange as me};
use bindings::fmi::fmi3::callbacks;
use bindings::fmi::fmi3::types::Status as WitStatus;

/// The component's exports for the binary's instance type `I` (the `AnyInstance` of
/// [`export_fmus!`](crate::export_fmus), instantiated through FMI 3.0).
pub struct Component<I>(PhantomData<I>);

impl<I: Exports + 'static> common::Guest for Component<I> {
    fn get_version() -> String {
        "3.0".to_owned()
    }
}

impl<I: Exports + 'static> cs::Guest for Component<I> {
    type CoSimulationInstance = Hosted<I>;
}

impl<I: Exports + 'static> me::Guest for Component<I> {
    type ModelExchangeInstance = Hosted<I>;
}

/// One instance, behind the resource handle the host holds, of either interface. The WIT
/// methods take `&self`; calls on one resource never overlap (the component runs one call
/// at a time), so the borrow never fails.
pub struct Hosted<I: Instance> {
    instance: RefCell<I>,
}

/// Dropping the resource is `fmi3FreeInstance`: traced as C traces it.
impl<I: Instance> Drop for Hosted<I> {
    fn drop(&mut self) {
        let instance = self.instance.get_mut();
        if instance.traces_calls() {
            instance.trace(format_args!("fmi3FreeInstance()"));
        }
    }
}

/// A panic aborts on WebAssembly: before the component traps, its message goes to the host
/// as a `logStatusFatal` line, as the C functions log the panics they catch. The hook knows
/// no instance, so the line names none.
fn report_panics_to_the_host() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            let message = format!("{info}; the component traps: drop it and instantiate again");
            callbacks::log_message("", WitStatus::Fatal, Category::Fatal.name(), &message);
        }))
    });
}

/// Log lines to the host's `log-message`, under the instance's name.
struct HostLog {
    name: String,
}

impl LogSink for HostLog {
    fn log(&self, status: Status, category: Category, message: &str) {
        callbacks::log_message(&self.name, status.into(), category.name(), message);
    }

    fn instance_name(&self) -> &str {
        &self.name
    }
}

impl From<Status> for WitStatus {
    fn from(status: Status) -> Self {
        match status {
            Status::Ok => WitStatus::Ok,
            Status::Warning => WitStatus::Warning,
            Status::Discard => WitStatus::Discard,
            Status::Error => WitStatus::Error,
            Status::Fatal => WitStatus::Fatal,
        }
    }
}

fn status(result: Result<(), Status>) -> WitStatus {
    result.err().unwrap_or(Status::Ok).into()
}

fn wit_result<T>(result: Result<T, Status>) -> Result<T, WitStatus> {
    result.map_err(WitStatus::from)
}

impl<I: Exports> Hosted<I> {
    /// A new instance, or none with the reason logged to the host.
    fn instantiate(
        function: &'static str,
        name: &str,
        token: &str,
        resource_path: &str,
        logging_on: bool,
        interface: InterfaceType,
        refusal: Option<String>,
    ) -> Option<Self> {
        report_panics_to_the_host();
        let request = Instantiation {
            function,
            token_name: "instantiationToken",
            name: Some(name),
            token: Some(token),
            logging_on,
            interface,
            refusal,
        };
        let instance = request.instance::<I, _>(|name| HostLog {
            name: name.to_owned(),
        })?;
        if instance.traces_calls() {
            instance.trace(format_args!(
                "{function}(instanceName = {name:?}, resourcePath = {resource_path:?})"
            ));
        }
        Some(Hosted {
            instance: RefCell::new(instance),
        })
    }
}

impl<I: Instance> Hosted<I> {
    /// Runs `body` on the instance, tracing the call under `logCalls` first.
    fn call<T>(
        &self,
        function: &'static str,
        arguments: impl FnOnce() -> String,
        body: impl FnOnce(&mut I) -> Result<T, Status>,
    ) -> Result<T, Status> {
        let mut instance = self.instance.borrow_mut();
        if instance.traces_calls() {
            instance.trace(format_args!("{function}({})", arguments()));
        }
        body(&mut instance)
    }

    fn without_arguments(
        &self,
        function: &'static str,
        body: impl FnOnce(&mut I, &'static str) -> Result<(), Status>,
    ) -> WitStatus {
        status(self.call(function, String::new, |i| body(i, function)))
    }

    fn get<T: Default + Clone>(
        &self,
        function: &'static str,
        vrs: &[u32],
        get: impl FnOnce(&mut I, &[u32], &mut [T]) -> Result<(), Status>,
    ) -> Result<Vec<T>, WitStatus> {
        wit_result(self.call(
            function,
            || format!("nvr = {}", vrs.len()),
            |instance| {
                let mut values = vec![T::default(); vrs.len()];
                get(instance, vrs, &mut values)?;
                Ok(values)
            },
        ))
    }

    fn set<T>(
        &self,
        function: &'static str,
        vrs: &[u32],
        values: &[T],
        set: impl FnOnce(&mut I, &[u32], &[T]) -> Result<(), Status>,
    ) -> WitStatus {
        status(self.call(
            function,
            || format!("nvr = {}", vrs.len()),
            |instance| {
                if values.len() != vrs.len() {
                    return Err(instance.refuse(format_args!(
                        "{function}: {} values for {} value references; every variable of \
                         this FMU is a scalar, so the two lists must be as long",
                        values.len(),
                        vrs.len()
                    )));
                }
                set(instance, vrs, values)
            },
        ))
    }

    /// A getter or setter of a type the model has no variables of.
    fn none_of_type(&self, function: &'static str, call: Call, vrs: &[u32]) -> WitStatus {
        status(self.call(
            function,
            || format!("nvr = {}", vrs.len()),
            |instance| instance.no_variables_of_type(function, call, vrs),
        ))
    }

    fn none_to_get<T>(&self, function: &'static str, vrs: &[u32]) -> Result<Vec<T>, WitStatus> {
        match self.none_of_type(function, Call::GetValues, vrs) {
            // an empty request of a type the model lacks is answered, as in C
            WitStatus::Ok => Ok(Vec::new()),
            refused => Err(refused),
        }
    }

    /// A function this FMU does not provide: `Error` and the reason, nothing changes.
    fn unsupported(&self, function: &'static str, why: &str) -> Status {
        self.instance
            .borrow_mut()
            .refuse(format_args!("{function} is not supported: {why}"))
    }
}

/// Getters and setters of the types no model of this layer has variables of.
macro_rules! none_of_type {
    ($($getter:ident, $get_name:literal, $setter:ident, $set_name:literal: $type:ty;)+) => {
        $(
            fn $getter(&self, vrs: Vec<u32>) -> Result<Vec<$type>, WitStatus> {
                self.none_to_get($get_name, &vrs)
            }

            fn $setter(&self, vrs: Vec<u32>, _values: Vec<$type>) -> WitStatus {
                self.none_of_type($set_name, Call::SetValues, &vrs)
            }
        )+
    };
}

use none_of_type;

/// The methods both instance resources have, with the same signatures: expanded in each
/// resource's `impl`, so that they are written once.
macro_rules! shared_methods {
    () => {
        fn set_debug_logging(&self, logging_on: bool, categories: Vec<String>) -> WitStatus {
            let function = "fmi3SetDebugLogging";
            let names: Vec<&str> = categories.iter().map(String::as_str).collect();
            // untraced, as in C: the call changes whether calls are traced
            status(
                self.instance
                    .borrow_mut()
                    .set_debug_logging(function, logging_on, &names),
            )
        }

        fn enter_initialization_mode(
            &self,
            _tolerance: Option<f64>,
            start_time: f64,
            stop_time: Option<f64>,
        ) -> WitStatus {
            let function = "fmi3EnterInitializationMode";
            status(self.call(
                function,
                || {
                    format!(
                        "startTime = {start_time:?}, stopTimeDefined = {}, stopTime = {:?}",
                        stop_time.is_some(),
                        stop_time.unwrap_or(0.0)
                    )
                },
                |instance| {
                    instance.enter_initialization_mode(function, Some((start_time, stop_time)))
                },
            ))
        }

        fn exit_initialization_mode(&self) -> WitStatus {
            self.without_arguments("fmi3ExitInitializationMode", I::exit_initialization_mode)
        }

        fn enter_event_mode(&self) -> WitStatus {
            self.without_arguments("fmi3EnterEventMode", I::enter_event_mode)
        }

        fn update_discrete_states(&self) -> Result<DiscreteStatesInfo, WitStatus> {
            let function = "fmi3UpdateDiscreteStates";
            wit_result(self.call(function, String::new, |instance| {
                let update = instance.update_discrete_states(function)?;
                Ok(DiscreteStatesInfo {
                    new_discrete_states_needed: update.needs_update,
                    terminate_simulation: update.terminate,
                    nominals_of_continuous_states_changed: update.nominals_changed,
                    values_of_continuous_states_changed: update.values_changed,
                    next_event_time_defined: update.next_event_time.is_some(),
                    next_event_time: update.next_event_time.unwrap_or(0.0),
                })
            }))
        }

        fn terminate(&self) -> WitStatus {
            self.without_arguments("fmi3Terminate", I::terminate)
        }

        fn reset(&self) -> WitStatus {
            self.without_arguments("fmi3Reset", I::reset)
        }

        fn enter_configuration_mode(&self) -> WitStatus {
            let why = NO_STRUCTURAL_PARAMETERS;
            self.unsupported("fmi3EnterConfigurationMode", why).into()
        }

        fn exit_configuration_mode(&self) -> WitStatus {
            let why = NO_STRUCTURAL_PARAMETERS;
            self.unsupported("fmi3ExitConfigurationMode", why).into()
        }

        fn get_float64(&self, vrs: Vec<u32>) -> Result<Vec<f64>, WitStatus> {
            let function = "fmi3GetFloat64";
            self.get(function, &vrs, |i, v, x| i.get_real(function, v, x))
        }

        fn get_int32(&self, vrs: Vec<u32>) -> Result<Vec<i32>, WitStatus> {
            let function = "fmi3GetInt32";
            self.get(function, &vrs, |i, v, x| i.get_integer(function, v, x))
        }

        fn get_int64(&self, vrs: Vec<u32>) -> Result<Vec<i64>, WitStatus> {
            let function = "fmi3GetInt64";
            self.get(function, &vrs, |i, v, x| i.get_int64(function, v, x))
        }

        fn get_boolean(&self, vrs: Vec<u32>) -> Result<Vec<bool>, WitStatus> {
            let function = "fmi3GetBoolean";
            let bytes = self.get::<u8>(function, &vrs, |i, v, x| i.get_boolean(function, v, x))?;
            Ok(bytes.into_iter().map(|b| b != 0).collect())
        }

        fn set_float64(&self, vrs: Vec<u32>, values: Vec<f64>) -> WitStatus {
            let function = "fmi3SetFloat64";
            self.set(function, &vrs, &values, |i, v, x| {
                i.set_real(function, v, x)
            })
        }

        fn set_int32(&self, vrs: Vec<u32>, values: Vec<i32>) -> WitStatus {
            let function = "fmi3SetInt32";
            self.set(function, &vrs, &values, |i, v, x| {
                i.set_integer(function, v, x)
            })
        }

        fn set_int64(&self, vrs: Vec<u32>, values: Vec<i64>) -> WitStatus {
            let function = "fmi3SetInt64";
            self.set(function, &vrs, &values, |i, v, x| {
                i.set_int64(function, v, x)
            })
        }

        fn set_boolean(&self, vrs: Vec<u32>, values: Vec<bool>) -> WitStatus {
            let function = "fmi3SetBoolean";
            let bytes: Vec<u8> = values.into_iter().map(u8::from).collect();
            self.set(function, &vrs, &bytes, |i, v, x| {
                i.set_boolean(function, v, x)
            })
        }

        none_of_type! {
            get_float32, "fmi3GetFloat32", set_float32, "fmi3SetFloat32": f32;
            get_int8, "fmi3GetInt8", set_int8, "fmi3SetInt8": i8;
            get_int16, "fmi3GetInt16", set_int16, "fmi3SetInt16": i16;
            get_uint8, "fmi3GetUInt8", set_uint8, "fmi3SetUInt8": u8;
            get_uint16, "fmi3GetUInt16", set_uint16, "fmi3SetUInt16": u16;
            get_uint32, "fmi3GetUInt32", set_uint32, "fmi3SetUInt32": u32;
            get_uint64, "fmi3GetUInt64", set_uint64, "fmi3SetUInt64": u64;
            get_string, "fmi3GetString", set_string, "fmi3SetString": String;
            get_binary, "fmi3GetBinary", set_binary, "fmi3SetBinary": Vec<u8>;
            get_clock, "fmi3GetClock", set_clock, "fmi3SetClock": bool;
        }

        fn get_number_of_variable_dependencies(&self, _vr: u32) -> Result<u64, WitStatus> {
            let function = "fmi3GetNumberOfVariableDependencies";
            Err(self.unsupported(function, NO_DEPENDENCIES).into())
        }

        fn get_variable_dependencies(
            &self,
            _dependent: u32,
        ) -> Result<Vec<VariableDependency>, WitStatus> {
            let function = "fmi3GetVariableDependencies";
            Err(self.unsupported(function, NO_DEPENDENCIES).into())
        }

        /// `fmi3GetFMUState` and `fmi3SerializeFMUState` in one, as the draft merges them.
        fn get_fmu_state(&self) -> Result<Vec<u8>, WitStatus> {
            let function = "fmi3GetFMUState";
            wit_result(self.call(function, String::new, |instance| {
                let state = instance.get_fmu_state(function)?;
                instance.serialize_fmu_state("fmi3SerializeFMUState", &state)
            }))
        }

        /// `fmi3DeserializeFMUState` and `fmi3SetFMUState` in one: bytes that are not a state
        /// of this model, of this build, are refused and change nothing.
        fn set_fmu_state(&self, state: Vec<u8>) -> WitStatus {
            let function = "fmi3SetFMUState";
            status(self.call(
                function,
                || format!("{} bytes", state.len()),
                |instance| {
                    let state: FmuState =
                        instance.deserialize_fmu_state("fmi3DeserializeFMUState", &state)?;
                    instance.set_fmu_state(function, &state)
                },
            ))
        }

        fn get_directional_derivative(
            &self,
            _unknowns: Vec<u32>,
            _knowns: Vec<u32>,
            _seed: Vec<f64>,
        ) -> Result<Vec<f64>, WitStatus> {
            let why = NO_DIRECTIONAL_DERIVATIVES;
            Err(self.unsupported("fmi3GetDirectionalDerivative", why).into())
        }

        fn get_adjoint_derivative(
            &self,
            _unknowns: Vec<u32>,
            _knowns: Vec<u32>,
            _seed: Vec<f64>,
        ) -> Result<Vec<f64>, WitStatus> {
            let why = NO_ADJOINT_DERIVATIVES;
            Err(self.unsupported("fmi3GetAdjointDerivative", why).into())
        }

        fn get_interval_decimal(
            &self,
            _vrs: Vec<u32>,
        ) -> Result<Vec<(f64, IntervalQualifier)>, WitStatus> {
            Err(self.unsupported("fmi3GetIntervalDecimal", NO_CLOCKS).into())
        }

        fn get_interval_fraction(
            &self,
            _vrs: Vec<u32>,
        ) -> Result<Vec<(IntervalFraction, IntervalQualifier)>, WitStatus> {
            Err(self
                .unsupported("fmi3GetIntervalFraction", NO_CLOCKS)
                .into())
        }

        fn get_shift_decimal(&self, _vrs: Vec<u32>) -> Result<Vec<f64>, WitStatus> {
            Err(self.unsupported("fmi3GetShiftDecimal", NO_CLOCKS).into())
        }

        fn get_shift_fraction(&self, _vrs: Vec<u32>) -> Result<Vec<IntervalFraction>, WitStatus> {
            Err(self.unsupported("fmi3GetShiftFraction", NO_CLOCKS).into())
        }

        fn set_interval_decimal(&self, _vrs: Vec<u32>, _intervals: Vec<f64>) -> WitStatus {
            self.unsupported("fmi3SetIntervalDecimal", NO_CLOCKS).into()
        }

        fn set_interval_fraction(
            &self,
            _vrs: Vec<u32>,
            _intervals: Vec<IntervalFraction>,
        ) -> WitStatus {
            self.unsupported("fmi3SetIntervalFraction", NO_CLOCKS)
                .into()
        }

        fn set_shift_decimal(&self, _vrs: Vec<u32>, _shifts: Vec<f64>) -> WitStatus {
            self.unsupported("fmi3SetShiftDecimal", NO_CLOCKS).into()
        }

        fn set_shift_fraction(&self, _vrs: Vec<u32>, _shifts: Vec<IntervalFraction>) -> WitStatus {
            self.unsupported("fmi3SetShiftFraction", NO_CLOCKS).into()
        }

        fn get_output_derivatives(
            &self,
            _requests: Vec<(u32, u32)>,
        ) -> Result<Vec<f64>, WitStatus> {
            let why = NO_OUTPUT_DERIVATIVES;
            Err(self.unsupported("fmi3GetOutputDerivatives", why).into())
        }

        fn evaluate_discrete_states(&self) -> WitStatus {
            let why = NO_EVALUATE_DISCRETE_STATES;
            self.unsupported("fmi3EvaluateDiscreteStates", why).into()
        }
    };
}
use shared_methods;
