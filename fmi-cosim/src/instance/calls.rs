//! The calls an instance answers, as the C ABI makes them ([`Instance`]), and how a
//! [`ModelInstance`] answers each.

use super::model_exchange::DiscreteStates;
use super::state::ModelInstance;
use super::variables::{Booleans, CBoolean, Integers, Reals};
use crate::fmu_state::{self, FmuState};
use crate::logging::Category;
use crate::model::{model_with_start_values, Model};
use crate::parameters;
use crate::standard::{Call, InterfaceType, Phase, Standard};
use crate::status::Status;
use crate::variables::Variable;
use std::any::Any;
use std::fmt;

/// What the C ABI calls: implemented by [`ModelInstance`], and by the enum of a binary's
/// models that [`export_fmus!`](crate::export_fmus) declares, which forwards each call to
/// the variant's instance. `function` is the C function's name, for messages. An `Err` is
/// the status to return; its reason has been logged.
pub trait Instance {
    fn set_debug_logging(
        &mut self,
        function: &'static str,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<(), Status>;
    /// `fmi2SetupExperiment`.
    fn setup_experiment(
        &mut self,
        function: &'static str,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Status>;
    /// FMI 3.0 passes the experiment (start time, stop time) here.
    fn enter_initialization_mode(
        &mut self,
        function: &'static str,
        experiment: Option<(f64, Option<f64>)>,
    ) -> Result<(), Status>;
    fn exit_initialization_mode(&mut self, function: &'static str) -> Result<(), Status>;
    fn terminate(&mut self, function: &'static str) -> Result<(), Status>;
    fn reset(&mut self, function: &'static str) -> Result<(), Status>;
    fn get_real(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &mut [f64],
    ) -> Result<(), Status>;
    /// FMI 2.0's Integers and Enumerations, FMI 3.0's `Int32` variables.
    fn get_integer(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &mut [i32],
    ) -> Result<(), Status>;
    /// FMI 3.0's Enumerations.
    fn get_int64(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &mut [i64],
    ) -> Result<(), Status>;
    fn get_boolean<B: CBoolean>(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &mut [B],
    ) -> Result<(), Status>;
    fn set_real(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[f64],
    ) -> Result<(), Status>;
    fn set_integer(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[i32],
    ) -> Result<(), Status>;
    fn set_int64(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[i64],
    ) -> Result<(), Status>;
    fn set_boolean<B: CBoolean>(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[B],
    ) -> Result<(), Status>;
    /// A getter or setter of a type the model has no variables of (strings, binaries, the
    /// FMI 3.0 integer widths other than 32): only an empty call succeeds.
    fn no_variables_of_type(
        &mut self,
        function: &'static str,
        call: Call,
        vrs: &[u32],
    ) -> Result<(), Status>;
    fn get_fmu_state(&mut self, function: &'static str) -> Result<FmuState, Status>;
    fn set_fmu_state(&mut self, function: &'static str, state: &FmuState) -> Result<(), Status>;
    fn serialize_fmu_state(
        &mut self,
        function: &'static str,
        state: &FmuState,
    ) -> Result<Vec<u8>, Status>;
    fn deserialize_fmu_state(
        &mut self,
        function: &'static str,
        bytes: &[u8],
    ) -> Result<FmuState, Status>;
    fn do_step(&mut self, function: &'static str, time: f64, step: f64) -> Result<(), Status>;
    fn enter_event_mode(&mut self, function: &'static str) -> Result<(), Status>;
    fn update_discrete_states(&mut self, function: &'static str) -> Result<DiscreteStates, Status>;
    fn enter_continuous_time_mode(&mut self, function: &'static str) -> Result<(), Status>;
    /// No step event is ever asked for: enterEventMode and terminateSimulation are false.
    fn completed_integrator_step(&mut self, function: &'static str) -> Result<(), Status>;
    fn set_time(&mut self, function: &'static str, time: f64) -> Result<(), Status>;
    fn set_continuous_states(
        &mut self,
        function: &'static str,
        states: &[f64],
    ) -> Result<(), Status>;
    fn get_derivatives(
        &mut self,
        function: &'static str,
        derivatives: &mut [f64],
    ) -> Result<(), Status>;
    fn get_event_indicators(
        &mut self,
        function: &'static str,
        indicators: &mut [f64],
    ) -> Result<(), Status>;
    fn get_continuous_states(
        &mut self,
        function: &'static str,
        states: &mut [f64],
    ) -> Result<(), Status>;
    fn get_nominals_of_continuous_states(
        &mut self,
        function: &'static str,
        nominals: &mut [f64],
    ) -> Result<(), Status>;
    /// The model's counts, whatever the interface and state.
    fn number_of_continuous_states(&self) -> usize;
    fn number_of_event_indicators(&self) -> usize;
    /// Whether `call` is allowed in the current state; logs why not.
    fn check_call(&mut self, function: &'static str, call: Call) -> Result<(), Status>;
    /// The time the instance has reached.
    fn time(&self) -> f64;
    /// Logs a refused call (bad pointer, unsupported function) and returns `Error`.
    fn refuse(&mut self, message: fmt::Arguments) -> Status;
    /// Logs a warning and returns `Discard`: the call asked for what this FMU does not
    /// provide, and nothing changed.
    fn discard(&mut self, message: fmt::Arguments) -> Status;
    /// Whether calls are traced (`logCalls` is on); the C ABI asks after every change of
    /// the logging settings and skips [`Instance::trace`] while it is off.
    fn traces_calls(&self) -> bool;
    fn trace(&self, message: fmt::Arguments);
    /// After a panic was caught: the instance is unusable until freed.
    fn report_panic(&mut self, function: &'static str, payload: &(dyn Any + Send));
}

impl<M: Model, S: Standard> Instance for ModelInstance<M, S> {
    fn set_debug_logging(
        &mut self,
        function: &'static str,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<(), Status> {
        self.check(Call::SetDebugLogging, function)?;
        if let Some(unknown) = categories.iter().find(|c| Category::from_name(c).is_none()) {
            let known: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
            return Err(self.log.error(format_args!(
                "{function}: unknown log category {unknown:?}; the categories are {}",
                known.join(", ")
            )));
        }
        if categories.is_empty() {
            for category in Category::ALL {
                self.log.set(category, logging_on);
            }
        }
        for name in categories {
            if let Some(category) = Category::from_name(name) {
                self.log.set(category, logging_on);
            }
        }
        Ok(())
    }

    fn setup_experiment(
        &mut self,
        function: &'static str,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Status> {
        self.check(Call::SetupExperiment, function)?;
        self.set_experiment(function, start_time, stop_time)
    }

    fn enter_initialization_mode(
        &mut self,
        function: &'static str,
        experiment: Option<(f64, Option<f64>)>,
    ) -> Result<(), Status> {
        self.check(Call::EnterInitializationMode, function)?;
        if let Some((start_time, stop_time)) = experiment {
            self.set_experiment(function, start_time, stop_time)?;
        }
        self.phase = Phase::InitializationMode;
        self.outputs_stale = true;
        Ok(())
    }

    fn exit_initialization_mode(&mut self, function: &'static str) -> Result<(), Status> {
        self.check(Call::ExitInitializationMode, function)?;
        if let Some(problem) = parameters::problem(&self.model) {
            return Err(self.log.error(format_args!(
                "{function}: invalid parameter: {problem}; set a valid value and call \
                 {function} again"
            )));
        }
        self.model.initialize(self.start_time);
        self.outputs_stale = true;
        self.phase = match self.interface {
            InterfaceType::CoSimulation => Phase::StepMode,
            InterfaceType::ModelExchange => Phase::EventMode,
        };
        self.event_time = self.time;
        if let Err(status) = self.refresh_finite(function) {
            self.phase = Phase::InitializationMode;
            return Err(status);
        }
        self.start_sampling();
        match self.stop_time {
            Some(stop) => self.event(format_args!(
                "initialized at t = {:?}, stop time {stop:?}",
                self.time
            )),
            None => self.event(format_args!(
                "initialized at t = {:?}, no stop time",
                self.time
            )),
        }
        Ok(())
    }

    fn terminate(&mut self, function: &'static str) -> Result<(), Status> {
        self.check(Call::Terminate, function)?;
        self.phase = Phase::Terminated;
        self.event(format_args!("terminated at t = {:?}", self.time));
        Ok(())
    }

    fn reset(&mut self, function: &'static str) -> Result<(), Status> {
        self.check(Call::Reset, function)?;
        self.phase = Phase::Instantiated;
        self.time = 0.0;
        self.event_time = 0.0;
        self.sampling = None;
        self.start_time = 0.0;
        self.stop_time = None;
        self.outputs_stale = true;
        self.model = model_with_start_values();
        self.event(format_args!("reset to the start values"));
        Ok(())
    }

    fn get_real(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &mut [f64],
    ) -> Result<(), Status> {
        self.get_reals(function, vrs, values)
    }

    fn get_integer(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &mut [i32],
    ) -> Result<(), Status> {
        self.get_values(function, vrs, values, |s, vr| {
            s.integer_variable(vr, false)
                .map(|v| s.model.integer_value(v))
        })
    }

    fn get_int64(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &mut [i64],
    ) -> Result<(), Status> {
        self.get_values(function, vrs, values, |s, vr| {
            s.integer_variable(vr, true)
                .map(|v| i64::from(s.model.integer_value(v)))
        })
    }

    fn get_boolean<B: CBoolean>(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &mut [B],
    ) -> Result<(), Status> {
        self.get_values(function, vrs, values, |s, vr| {
            M::Boolean::from_value_reference(vr).map(|v| B::from_model(s.model.boolean_value(v)))
        })
    }

    fn set_real(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[f64],
    ) -> Result<(), Status> {
        self.set_values::<Reals, f64>(function, vrs, values, |_| true, identity)
    }

    fn set_integer(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[i32],
    ) -> Result<(), Status> {
        self.set_values::<Integers, i32>(
            function,
            vrs,
            values,
            |info| !(S::ENUMERATIONS_AS_INT64 && info.enumeration),
            identity,
        )
    }

    fn set_int64(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[i64],
    ) -> Result<(), Status> {
        self.set_values::<Integers, i64>(function, vrs, values, |info| info.enumeration, saturated)
    }

    fn set_boolean<B: CBoolean>(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[B],
    ) -> Result<(), Status> {
        self.set_values::<Booleans, B>(function, vrs, values, |_| true, B::to_model)
    }

    fn no_variables_of_type(
        &mut self,
        function: &'static str,
        call: Call,
        vrs: &[u32],
    ) -> Result<(), Status> {
        self.check(call, function)?;
        match vrs.first() {
            Some(&vr) => Err(self.unknown_reference(function, vr)),
            None => Ok(()),
        }
    }

    fn get_fmu_state(&mut self, function: &'static str) -> Result<FmuState, Status> {
        self.check(Call::FmuState, function)?;
        Ok(FmuState::new::<M>(S::token::<M>(), self.snapshot()))
    }

    fn set_fmu_state(&mut self, function: &'static str, state: &FmuState) -> Result<(), Status> {
        self.check(Call::FmuState, function)?;
        let snapshot = self.own_snapshot(function, state)?.clone();
        self.phase = snapshot.phase;
        self.time = snapshot.time;
        self.event_time = snapshot.event_time;
        self.sampling = snapshot.sampling;
        self.start_time = snapshot.start_time;
        self.stop_time = snapshot.stop_time;
        self.model = snapshot.model;
        self.outputs_stale = true;
        Ok(())
    }

    fn serialize_fmu_state(
        &mut self,
        function: &'static str,
        state: &FmuState,
    ) -> Result<Vec<u8>, Status> {
        self.check(Call::FmuState, function)?;
        let snapshot = self.own_snapshot(function, state)?;
        fmu_state::encode(S::token::<M>(), snapshot).map_err(|why| {
            self.log.error(format_args!(
                "{function}: cannot encode the FMU state: {why}"
            ))
        })
    }

    fn deserialize_fmu_state(
        &mut self,
        function: &'static str,
        bytes: &[u8],
    ) -> Result<FmuState, Status> {
        self.check(Call::FmuState, function)?;
        let snapshot = fmu_state::decode::<M>(S::token::<M>(), bytes).map_err(|why| {
            self.log.error(format_args!(
                "{function}: refused the serialized state: {why}"
            ))
        })?;
        self.same_interface(function, &snapshot)?;
        if let Some(problem) = fmu_state::snapshot_problem(&snapshot) {
            return Err(self.log.error(format_args!(
                "{function}: refused the serialized state: {problem}"
            )));
        }
        Ok(FmuState::new::<M>(S::token::<M>(), snapshot))
    }

    fn do_step(&mut self, function: &'static str, time: f64, step: f64) -> Result<(), Status> {
        self.step(function, time, step)
    }

    fn enter_event_mode(&mut self, function: &'static str) -> Result<(), Status> {
        self.enter_event_mode_checked(function)
    }

    fn update_discrete_states(&mut self, function: &'static str) -> Result<DiscreteStates, Status> {
        self.update_discrete_states_checked(function)
    }

    fn enter_continuous_time_mode(&mut self, function: &'static str) -> Result<(), Status> {
        self.enter_continuous_time_mode_checked(function)
    }

    fn completed_integrator_step(&mut self, function: &'static str) -> Result<(), Status> {
        self.completed_integrator_step_checked(function)
    }

    fn set_time(&mut self, function: &'static str, time: f64) -> Result<(), Status> {
        self.set_time_checked(function, time)
    }

    fn set_continuous_states(
        &mut self,
        function: &'static str,
        states: &[f64],
    ) -> Result<(), Status> {
        self.set_continuous_states_checked(function, states)
    }

    fn get_derivatives(
        &mut self,
        function: &'static str,
        derivatives: &mut [f64],
    ) -> Result<(), Status> {
        self.get_derivatives_checked(function, derivatives)
    }

    fn get_event_indicators(
        &mut self,
        function: &'static str,
        indicators: &mut [f64],
    ) -> Result<(), Status> {
        self.get_event_indicators_checked(function, indicators)
    }

    fn get_continuous_states(
        &mut self,
        function: &'static str,
        states: &mut [f64],
    ) -> Result<(), Status> {
        self.get_continuous_states_checked(function, states)
    }

    fn get_nominals_of_continuous_states(
        &mut self,
        function: &'static str,
        nominals: &mut [f64],
    ) -> Result<(), Status> {
        self.get_nominals_checked(function, nominals)
    }

    fn number_of_continuous_states(&self) -> usize {
        M::CONTINUOUS_STATES.len()
    }

    fn number_of_event_indicators(&self) -> usize {
        M::EVENT_INDICATORS.len()
    }

    fn check_call(&mut self, function: &'static str, call: Call) -> Result<(), Status> {
        self.check(call, function)
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn refuse(&mut self, message: fmt::Arguments) -> Status {
        self.log.error(message)
    }

    fn discard(&mut self, message: fmt::Arguments) -> Status {
        self.log.emit(Category::Warning, Status::Discard, message);
        Status::Discard
    }

    fn traces_calls(&self) -> bool {
        self.log.is_on(Category::Calls)
    }

    fn trace(&self, message: fmt::Arguments) {
        self.log.emit(Category::Calls, Status::Ok, message);
    }

    fn report_panic(&mut self, function: &'static str, payload: &(dyn Any + Send)) {
        self.phase = Phase::Fatal;
        let detail = payload
            .downcast_ref::<&str>()
            .copied()
            .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
            .unwrap_or("no message");
        self.log.emit(
            Category::Fatal,
            Status::Fatal,
            format_args!(
                "{function}: internal error ({detail}) in instance {}; it can only be freed",
                self.log.instance_name()
            ),
        );
    }
}

fn identity<T>(value: T) -> T {
    value
}

/// An `Int64` beyond `i32` becomes the nearest `i32`, which every declared range refuses.
fn saturated(value: i64) -> i32 {
    value.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32
}
