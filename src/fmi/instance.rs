//! One FMU instance: the state machine, variable access by value reference, logging, time
//! keeping and FMU state, generic over the model. `ffi` drives it through [`Slave`].

use super::fmu_state::{self, FmuState, Snapshot};
use super::lifecycle::{Call, Lifecycle};
use super::logging::{Category, InstanceLog};
use super::model::{Causality, Model, Variability, Variable, VariableInfo, VariableValue};
use super::{Logger, Status};
use crate::core::time::same_instant_tolerance;
use std::any::Any;
use std::fmt;

/// The statuses `fmi2Get*Status` can be asked for (`fmi2StatusKind`), and the answer type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StatusQuery {
    pub function: &'static str,
    pub kind: i32,
    pub answer: AnswerType,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AnswerType {
    Status,
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StatusAnswer {
    Status(Status),
    Real(f64),
    Boolean(bool),
}

const DO_STEP_STATUS: i32 = 0;
const LAST_SUCCESSFUL_TIME: i32 = 2;
const TERMINATED: i32 = 3;

/// Why `fmi2DoStep` refuses a step before taking it.
#[derive(Clone, Copy, Debug)]
enum StepRefusal {
    StepSize,
    NotTheFmusTime,
    PastTheStopTime(f64),
}

/// What the FFI layer calls. One binary serves several models through an enum of their
/// instances made by [`slave_enum!`], so that every call is a match and no virtual call.
pub trait Slave {
    fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Status;
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status;
    fn enter_initialization_mode(&mut self) -> Status;
    fn exit_initialization_mode(&mut self) -> Status;
    fn terminate(&mut self) -> Status;
    fn reset(&mut self) -> Status;
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status;
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status;
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Status;
    /// There are no String variables: any value reference is unknown.
    fn get_string(&mut self, vrs: &[u32]) -> Status;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status;
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status;
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Status;
    fn set_string(&mut self, vrs: &[u32]) -> Status;
    fn get_fmu_state(&mut self) -> Result<FmuState, Status>;
    fn set_fmu_state(&mut self, state: &FmuState) -> Status;
    fn check_fmu_state_call(&mut self, function: &str) -> Status;
    fn serialize_fmu_state(&mut self, state: &FmuState) -> Result<Vec<u8>, Status>;
    fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState, Status>;
    fn do_step(&mut self, current_communication_point: f64, step: f64) -> Status;
    fn status(&mut self, query: StatusQuery) -> Result<StatusAnswer, Status>;
    /// Logs a refused call (bad pointer, unsupported function) and returns `fmi2Error`.
    fn refuse(&mut self, message: fmt::Arguments) -> Status;
    /// Whether calls are traced (`logCalls` is on); the FFI layer asks after every change of
    /// the logging settings and skips [`Slave::trace`] while it is off.
    fn traces_calls(&self) -> bool;
    /// Traces a call under `logCalls`.
    fn trace(&self, message: fmt::Arguments);
    /// After a panic was caught: the instance is unusable until freed.
    fn report_panic(&mut self, function: &str, payload: &(dyn Any + Send));
}

/// Declares an enum with one variant per model, `Model(Instance<Model>)`, and implements
/// [`Slave`] for it by forwarding each call to the variant's instance. The match inlines, so
/// an FMI function costs what the instance's own code costs. A method added to [`Slave`] must
/// be added here too; the compiler says so.
#[macro_export]
macro_rules! slave_enum {
    ($(#[$meta:meta])* $vis:vis enum $name:ident { $($model:ident),+ $(,)? }) => {
        $(#[$meta])*
        // fmi2Instantiate boxes each instance once, so the variants' sizes may differ: a
        // composed model holds the others
        #[allow(clippy::large_enum_variant)]
        $vis enum $name {
            $($model($crate::fmi::Instance<$model>)),+
        }

        $(
            impl From<$crate::fmi::Instance<$model>> for $name {
                fn from(instance: $crate::fmi::Instance<$model>) -> Self {
                    $name::$model(instance)
                }
            }
        )+

        impl $crate::fmi::Slave for $name {
            $crate::slave_enum!(@forward_mut $name [$($model),+]
                fn set_debug_logging(logging_on: bool, categories: &[&str]) -> $crate::fmi::Status;
                fn setup_experiment(start_time: f64, stop_time: Option<f64>) -> $crate::fmi::Status;
                fn enter_initialization_mode() -> $crate::fmi::Status;
                fn exit_initialization_mode() -> $crate::fmi::Status;
                fn terminate() -> $crate::fmi::Status;
                fn reset() -> $crate::fmi::Status;
                fn get_real(vrs: &[u32], values: &mut [f64]) -> $crate::fmi::Status;
                fn get_integer(vrs: &[u32], values: &mut [i32]) -> $crate::fmi::Status;
                fn get_boolean(vrs: &[u32], values: &mut [i32]) -> $crate::fmi::Status;
                fn get_string(vrs: &[u32]) -> $crate::fmi::Status;
                fn set_real(vrs: &[u32], values: &[f64]) -> $crate::fmi::Status;
                fn set_integer(vrs: &[u32], values: &[i32]) -> $crate::fmi::Status;
                fn set_boolean(vrs: &[u32], values: &[i32]) -> $crate::fmi::Status;
                fn set_string(vrs: &[u32]) -> $crate::fmi::Status;
                fn get_fmu_state() -> Result<$crate::fmi::FmuState, $crate::fmi::Status>;
                fn set_fmu_state(state: &$crate::fmi::FmuState) -> $crate::fmi::Status;
                fn check_fmu_state_call(function: &str) -> $crate::fmi::Status;
                fn serialize_fmu_state(
                    state: &$crate::fmi::FmuState
                ) -> Result<Vec<u8>, $crate::fmi::Status>;
                fn deserialize_fmu_state(
                    bytes: &[u8]
                ) -> Result<$crate::fmi::FmuState, $crate::fmi::Status>;
                fn do_step(current_communication_point: f64, step: f64) -> $crate::fmi::Status;
                fn status(
                    query: $crate::fmi::StatusQuery
                ) -> Result<$crate::fmi::StatusAnswer, $crate::fmi::Status>;
                fn refuse(message: ::std::fmt::Arguments) -> $crate::fmi::Status;
                fn report_panic(function: &str, payload: &(dyn ::std::any::Any + Send)) -> ();
            );
            $crate::slave_enum!(@forward_ref $name [$($model),+]
                fn traces_calls() -> bool;
                fn trace(message: ::std::fmt::Arguments) -> ();
            );
        }
    };
    (@forward_mut $name:ident $models:tt
        $(fn $method:ident($($arg:ident: $type:ty),*) -> $result:ty;)+
    ) => {
        $(
            #[inline]
            fn $method(&mut self $(, $arg: $type)*) -> $result {
                $crate::slave_enum!(@match self $name $models $method ($($arg),*))
            }
        )+
    };
    (@forward_ref $name:ident $models:tt
        $(fn $method:ident($($arg:ident: $type:ty),*) -> $result:ty;)+
    ) => {
        $(
            #[inline]
            fn $method(&self $(, $arg: $type)*) -> $result {
                $crate::slave_enum!(@match self $name $models $method ($($arg),*))
            }
        )+
    };
    (@match $instance:ident $name:ident [$($model:ident),+] $method:ident $arguments:tt) => {
        match $instance {
            $($name::$model(instance) => instance.$method $arguments),+
        }
    };
}

pub struct Instance<M: Model> {
    log: InstanceLog,
    lifecycle: Lifecycle,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    /// Set by anything that may change the outputs; they are recomputed on the next read.
    outputs_stale: bool,
    /// The first output that was not finite when the outputs were last computed, so that the
    /// check runs once per computation rather than on every read and step.
    non_finite_output: Option<M::Real>,
    model: M,
}

/// A model with the start values of its description, initialized for a start at t = 0: what
/// `fmi2Instantiate` and `fmi2Reset` begin from.
pub fn model_with_start_values<M: Model>() -> M {
    let mut model = M::default();
    for &v in M::Real::ALL {
        if let Some(start) = v.info().start {
            *model.real(v) = start;
        }
    }
    for &v in M::Integer::ALL {
        if let Some(start) = v.info().start {
            *model.integer(v) = start;
        }
    }
    for &v in M::Boolean::ALL {
        if let Some(start) = v.info().start {
            *model.boolean(v) = start;
        }
    }
    model.initialize(0.0);
    model
}

impl<M: Model> Instance<M> {
    pub fn new(logger: Logger, logging_on: bool) -> Self {
        let instance = Instance {
            log: InstanceLog::new(logger, logging_on),
            lifecycle: Lifecycle::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            outputs_stale: true,
            non_finite_output: None,
            model: model_with_start_values(),
        };
        instance.event(format_args!(
            "instantiated {} ({})",
            M::MODEL_IDENTIFIER,
            M::GUID
        ));
        instance
    }

    fn event(&self, message: fmt::Arguments) {
        self.log.emit(Category::Events, Status::Ok, message);
    }

    #[inline]
    fn check(&self, call: Call, function: &str) -> Result<(), Status> {
        if call.allowed_in(self.lifecycle) {
            Ok(())
        } else {
            Err(self.illegal_call(function))
        }
    }

    #[cold]
    #[inline(never)]
    fn illegal_call(&self, function: &str) -> Status {
        self.log.error(format_args!(
            "{function}: illegal call sequence: not allowed in state {:?}",
            self.lifecycle
        ))
    }

    /// Brings the outputs up to date; in the initialization phases the internal states
    /// follow the parameters too.
    #[inline]
    fn refresh(&mut self) {
        if self.outputs_stale {
            self.recompute_outputs();
        }
    }

    fn recompute_outputs(&mut self) {
        if matches!(
            self.lifecycle,
            Lifecycle::Instantiated | Lifecycle::InitializationMode
        ) {
            self.model.initialize(self.start_time);
        }
        self.model.update_outputs(self.time);
        self.outputs_stale = false;
        let model = &mut self.model;
        self.non_finite_output = M::Real::OUTPUTS
            .iter()
            .copied()
            .find(|&v| !model.real(v).is_finite());
    }

    /// The outputs brought up to date, or an error naming the first that is not finite:
    /// nothing goes on from a NaN.
    #[inline]
    fn refresh_finite(&mut self, function: &str) -> Result<(), Status> {
        self.refresh();
        match self.non_finite_output {
            Some(v) => {
                let value = *self.model.real(v);
                Err(self.non_finite(function, v.info().name, value))
            }
            None => Ok(()),
        }
    }

    #[cold]
    #[inline(never)]
    fn non_finite(&self, function: &str, name: &str, value: f64) -> Status {
        self.log.error(format_args!(
            "{function}: output {name} = {value:?} at t = {} is not finite; check the inputs \
             and parameters",
            self.time
        ))
    }

    fn get_values<O>(
        &mut self,
        function: &str,
        type_name: &str,
        vrs: &[u32],
        values: &mut [O],
        lookup: impl Fn(&mut Self, u32) -> Option<O>,
    ) -> Status {
        if let Err(status) = self.check(Call::GetValues, function) {
            return status;
        }
        self.refresh();
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            match lookup(self, vr) {
                Some(v) => *value = v,
                None => return self.unknown_reference(function, type_name, vr),
            }
        }
        Status::Ok
    }

    #[cold]
    #[inline(never)]
    fn unknown_reference(&self, function: &str, type_name: &str, vr: u32) -> Status {
        self.log.error(format_args!(
            "{function}: {vr} is not the value reference of a {type_name} variable of {}",
            M::MODEL_IDENTIFIER
        ))
    }

    /// Why a variable with this causality and variability cannot be set now, if it cannot.
    fn set_refusal(&self, causality: Causality, variability: Variability) -> Option<&str> {
        match (causality, self.lifecycle) {
            (Causality::Output, _) => Some("it is an output, computed by the FMU"),
            (Causality::Input, _) => None,
            (Causality::Parameter, Lifecycle::Instantiated | Lifecycle::InitializationMode) => None,
            (Causality::Parameter, _) if variability == Variability::Tunable => None,
            (Causality::Parameter, _) => {
                Some("it is a fixed parameter, which cannot change after initialization")
            }
        }
    }

    /// Sets the values, all or none. The master's every-step case, inputs with admissible
    /// values, costs one check per value here (and a single value is written as soon as it is
    /// checked); everything else takes [`Self::set_checked`], which applies the full rules and
    /// says what is wrong.
    #[inline]
    fn set_values<V: Variable, I: Copy>(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: &[I],
        convert: fn(I) -> V::Value,
        slot: fn(&mut M, V) -> &mut V::Value,
    ) -> Status {
        let input = |vr: u32, value: I| {
            V::from_value_reference(vr).filter(|variable| {
                let info = variable.info();
                info.causality == Causality::Input && convert(value).admissible(info)
            })
        };
        if Call::SetValues.allowed_in(self.lifecycle) {
            if let (&[vr], &[value]) = (vrs, values) {
                if let Some(variable) = input(vr, value) {
                    *slot(&mut self.model, variable) = convert(value);
                    self.outputs_stale |= variable.info().affects_outputs;
                    return Status::Ok;
                }
            } else if vrs
                .iter()
                .zip(values)
                .all(|(&vr, &v)| input(vr, v).is_some())
            {
                let mut stales = false;
                for (&vr, &value) in vrs.iter().zip(values) {
                    if let Some(variable) = V::from_value_reference(vr) {
                        stales |= variable.info().affects_outputs;
                        *slot(&mut self.model, variable) = convert(value);
                    }
                }
                self.outputs_stale |= stales;
                return Status::Ok;
            }
        }
        self.set_checked(function, vrs, values, convert, slot)
    }

    /// Checks every value first and changes nothing unless all are accepted; a tunable
    /// parameter changed during the run must also pass the model's parameter check.
    #[inline(never)]
    fn set_checked<V: Variable, I: Copy>(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: &[I],
        convert: fn(I) -> V::Value,
        slot: fn(&mut M, V) -> &mut V::Value,
    ) -> Status {
        if let Err(status) = self.check(Call::SetValues, function) {
            return status;
        }
        let mut retunes = false;
        let mut stales = false;
        for (&vr, &value) in vrs.iter().zip(values) {
            if vr == M::TIME_VALUE_REFERENCE {
                return self.log.error(format_args!(
                    "{function}: value reference {vr} is the independent variable time, \
                     which cannot be set (time advances through fmi2DoStep)"
                ));
            }
            let Some(variable) = V::from_value_reference(vr) else {
                return self.unknown_reference(function, V::Value::TYPE_NAME, vr);
            };
            let info: &VariableInfo<V::Value> = variable.info();
            if let Some(why) = self.set_refusal(info.causality, info.variability) {
                return self.log.error(format_args!(
                    "{function}: cannot set {} (value reference {vr}) in state {:?}: {why}",
                    info.name, self.lifecycle
                ));
            }
            let value = convert(value);
            if let Some(why) = value.refusal(info) {
                return self.log.error(format_args!(
                    "{function}: refused {why}; {} keeps its value {:?}",
                    info.name,
                    *slot(&mut self.model, variable)
                ));
            }
            retunes |=
                info.causality == Causality::Parameter && self.lifecycle == Lifecycle::StepComplete;
            stales |= info.causality != Causality::Input || info.affects_outputs;
        }
        let before = retunes.then(|| self.model.clone());
        for (&vr, &value) in vrs.iter().zip(values) {
            if let Some(variable) = V::from_value_reference(vr) {
                *slot(&mut self.model, variable) = convert(value);
            }
        }
        if let Some(before) = before {
            if let Err(why) = self.model.check_parameters() {
                self.model = before;
                return self.log.error(format_args!(
                    "{function}: refused: {why}; the parameters keep their previous values"
                ));
            }
        }
        self.outputs_stale |= stales;
        Status::Ok
    }

    /// What is wrong with a step from `t` by `step`, if anything. Each check compares exactly
    /// first, so that a regular step pays no tolerance.
    #[inline]
    fn step_refusal(&self, t: f64, step: f64) -> Option<StepRefusal> {
        if !(step > 0.0 && step <= f64::MAX) {
            return Some(StepRefusal::StepSize);
        }
        if t != self.time
            && !(t.is_finite() && (t - self.time).abs() <= same_instant_tolerance(self.time, step))
        {
            return Some(StepRefusal::NotTheFmusTime);
        }
        match self.stop_time {
            Some(stop)
                if t + step > stop && t + step > stop + same_instant_tolerance(stop, step) =>
            {
                Some(StepRefusal::PastTheStopTime(stop))
            }
            _ => None,
        }
    }

    #[cold]
    #[inline(never)]
    fn refuse_step(&self, refusal: StepRefusal, t: f64, step: f64) -> Status {
        let function = "fmi2DoStep";
        match refusal {
            StepRefusal::StepSize => self.log.error(format_args!(
                "{function}: communicationStepSize = {step:?} must be finite and > 0"
            )),
            StepRefusal::NotTheFmusTime => self.log.error(format_args!(
                "{function}: currentCommunicationPoint = {t:?} does not match the FMU's \
                 time {:?}",
                self.time
            )),
            StepRefusal::PastTheStopTime(stop) => self.log.error(format_args!(
                "{function}: a step to t = {:?} goes past the stop time {stop:?} set \
                 in fmi2SetupExperiment",
                t + step
            )),
        }
    }

    #[cold]
    #[inline(never)]
    fn step_failed(&mut self, t: f64, step: f64, why: &str) -> Status {
        self.lifecycle = Lifecycle::Error;
        self.log.error(format_args!(
            "fmi2DoStep: the step from t = {t:?} by {step:?} failed: {why}; the FMU keeps its \
             state at t = {t:?} and accepts only fmi2Reset, fmi2SetFMUstate, getters and \
             fmi2FreeInstance"
        ))
    }

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            lifecycle: self.lifecycle,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            model: self.model.clone(),
        }
    }

    /// Whether a decoded snapshot could have been produced by this FMU.
    fn snapshot_problem(&self, snapshot: &Snapshot<M>) -> Option<String> {
        if snapshot.lifecycle == Lifecycle::Fatal {
            return Some("it was taken in state Fatal".into());
        }
        let times_finite = snapshot.time.is_finite()
            && snapshot.start_time.is_finite()
            && snapshot.stop_time.is_none_or(f64::is_finite);
        if !times_finite {
            return Some("its time is not finite".into());
        }
        // what could have been set must be admissible; outputs are recomputed on restore
        let mut model = snapshot.model.clone();
        let settable = |causality| causality != Causality::Output;
        for &v in M::Integer::ALL {
            let info = v.info();
            if settable(info.causality) {
                if let Some(problem) = model.integer(v).refusal(info) {
                    return Some(problem);
                }
            }
        }
        for &v in M::Real::ALL {
            let info = v.info();
            if settable(info.causality) {
                if let Some(problem) = model.real(v).refusal(info) {
                    return Some(problem);
                }
            }
        }
        if let Err(problem) = model.check_states() {
            return Some(problem);
        }
        let initialized = !matches!(
            snapshot.lifecycle,
            Lifecycle::Instantiated | Lifecycle::InitializationMode
        );
        if initialized {
            return parameter_problem(&snapshot.model);
        }
        None
    }

    fn own_snapshot<'a>(
        &self,
        function: &str,
        state: &'a FmuState,
    ) -> Result<&'a Snapshot<M>, Status> {
        state.snapshot::<M>().ok_or_else(|| {
            self.log.error(format_args!(
                "{function}: the FMU state belongs to {}, not to {}",
                state.model_identifier(),
                M::MODEL_IDENTIFIER
            ))
        })
    }
}

/// All declared-range and model conditions on the parameters; the first failure, named.
fn parameter_problem<M: Model>(model: &M) -> Option<String> {
    let mut model = model.clone();
    for &v in M::Real::ALL {
        let info = v.info();
        if info.causality == Causality::Parameter {
            if let Some(problem) = model.real(v).parameter_problem(info) {
                return Some(problem);
            }
        }
    }
    for &v in M::Integer::ALL {
        let info = v.info();
        if info.causality == Causality::Parameter {
            if let Some(problem) = model.integer(v).parameter_problem(info) {
                return Some(problem);
            }
        }
    }
    model.check_parameters().err()
}

fn identity<T>(value: T) -> T {
    value
}

fn from_fmi_boolean(value: i32) -> bool {
    value != 0
}

impl<M: Model> Slave for Instance<M> {
    fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Status {
        if let Err(status) = self.check(Call::SetDebugLogging, "fmi2SetDebugLogging") {
            return status;
        }
        if let Some(unknown) = categories.iter().find(|c| Category::from_name(c).is_none()) {
            let known: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
            return self.log.error(format_args!(
                "fmi2SetDebugLogging: unknown log category {unknown:?}; the categories are {}",
                known.join(", ")
            ));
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
        Status::Ok
    }

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        if let Err(status) = self.check(Call::SetupExperiment, "fmi2SetupExperiment") {
            return status;
        }
        if !start_time.is_finite() {
            return self.log.error(format_args!(
                "fmi2SetupExperiment: startTime = {start_time:?} is not finite"
            ));
        }
        if let Some(stop) = stop_time {
            if !stop.is_finite() || stop < start_time {
                return self.log.error(format_args!(
                    "fmi2SetupExperiment: stopTime = {stop:?} must be finite and not before \
                     startTime = {start_time:?}"
                ));
            }
        }
        self.start_time = start_time;
        self.time = start_time;
        self.stop_time = stop_time;
        self.outputs_stale = true;
        Status::Ok
    }

    fn enter_initialization_mode(&mut self) -> Status {
        let function = "fmi2EnterInitializationMode";
        if let Err(status) = self.check(Call::EnterInitializationMode, function) {
            return status;
        }
        self.lifecycle = Lifecycle::InitializationMode;
        self.outputs_stale = true;
        Status::Ok
    }

    fn exit_initialization_mode(&mut self) -> Status {
        let function = "fmi2ExitInitializationMode";
        if let Err(status) = self.check(Call::ExitInitializationMode, function) {
            return status;
        }
        if let Some(problem) = parameter_problem(&self.model) {
            return self.log.error(format_args!(
                "{function}: invalid parameter: {problem}; set a valid value and call \
                 {function} again"
            ));
        }
        self.model.initialize(self.start_time);
        self.outputs_stale = true;
        self.lifecycle = Lifecycle::StepComplete;
        if let Err(status) = self.refresh_finite(function) {
            self.lifecycle = Lifecycle::InitializationMode;
            return status;
        }
        self.event(format_args!(
            "initialized at t = {} (stop time {:?})",
            self.time, self.stop_time
        ));
        Status::Ok
    }

    fn terminate(&mut self) -> Status {
        if let Err(status) = self.check(Call::Terminate, "fmi2Terminate") {
            return status;
        }
        self.lifecycle = Lifecycle::Terminated;
        self.event(format_args!("terminated at t = {}", self.time));
        Status::Ok
    }

    fn reset(&mut self) -> Status {
        if let Err(status) = self.check(Call::Reset, "fmi2Reset") {
            return status;
        }
        self.lifecycle = Lifecycle::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.outputs_stale = true;
        self.model = model_with_start_values();
        self.event(format_args!("reset to the start values"));
        Status::Ok
    }

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        let function = "fmi2GetReal";
        let status = self.get_values(function, "Real", vrs, values, |s, vr| {
            if vr == M::TIME_VALUE_REFERENCE {
                Some(s.time)
            } else {
                M::Real::from_value_reference(vr).map(|v| *s.model.real(v))
            }
        });
        if status != Status::Ok || self.non_finite_output.is_none() {
            return status;
        }
        // a requested output that is not finite is an error, never a silent NaN
        for (&vr, &value) in vrs.iter().zip(values.iter()) {
            if !value.is_finite() {
                if let Some(variable) = M::Real::from_value_reference(vr) {
                    let info = variable.info();
                    if info.causality == Causality::Output {
                        return self.non_finite(function, info.name, value);
                    }
                }
            }
        }
        Status::Ok
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status {
        self.get_values("fmi2GetInteger", "Integer", vrs, values, |s, vr| {
            M::Integer::from_value_reference(vr).map(|v| *s.model.integer(v))
        })
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Status {
        self.get_values("fmi2GetBoolean", "Boolean", vrs, values, |s, vr| {
            M::Boolean::from_value_reference(vr).map(|v| i32::from(*s.model.boolean(v)))
        })
    }

    fn get_string(&mut self, vrs: &[u32]) -> Status {
        if let Err(status) = self.check(Call::GetValues, "fmi2GetString") {
            return status;
        }
        match vrs.first() {
            Some(&vr) => self.unknown_reference("fmi2GetString", "String", vr),
            None => Status::Ok,
        }
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        self.set_values::<M::Real, f64>("fmi2SetReal", vrs, values, identity, M::real)
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        self.set_values::<M::Integer, i32>("fmi2SetInteger", vrs, values, identity, M::integer)
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        self.set_values::<M::Boolean, i32>(
            "fmi2SetBoolean",
            vrs,
            values,
            from_fmi_boolean,
            M::boolean,
        )
    }

    fn set_string(&mut self, vrs: &[u32]) -> Status {
        if let Err(status) = self.check(Call::SetValues, "fmi2SetString") {
            return status;
        }
        match vrs.first() {
            Some(&vr) => self.unknown_reference("fmi2SetString", "String", vr),
            None => Status::Ok,
        }
    }

    fn get_fmu_state(&mut self) -> Result<FmuState, Status> {
        self.check(Call::FmuState, "fmi2GetFMUstate")?;
        Ok(FmuState::new::<M>(self.snapshot()))
    }

    fn set_fmu_state(&mut self, state: &FmuState) -> Status {
        let function = "fmi2SetFMUstate";
        if let Err(status) = self.check(Call::FmuState, function) {
            return status;
        }
        let snapshot = match self.own_snapshot(function, state) {
            Ok(snapshot) => snapshot.clone(),
            Err(status) => return status,
        };
        self.lifecycle = snapshot.lifecycle;
        self.time = snapshot.time;
        self.start_time = snapshot.start_time;
        self.stop_time = snapshot.stop_time;
        self.model = snapshot.model;
        self.outputs_stale = true;
        Status::Ok
    }

    fn check_fmu_state_call(&mut self, function: &str) -> Status {
        self.check(Call::FmuState, function)
            .err()
            .unwrap_or(Status::Ok)
    }

    fn serialize_fmu_state(&mut self, state: &FmuState) -> Result<Vec<u8>, Status> {
        let function = "fmi2SerializeFMUstate";
        self.check(Call::FmuState, function)?;
        let snapshot = self.own_snapshot(function, state)?;
        fmu_state::encode(snapshot).map_err(|why| {
            self.log.error(format_args!(
                "{function}: cannot encode the FMU state: {why}"
            ))
        })
    }

    fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState, Status> {
        let function = "fmi2DeSerializeFMUstate";
        self.check(Call::FmuState, function)?;
        let snapshot = fmu_state::decode::<M>(bytes).map_err(|why| {
            self.log.error(format_args!(
                "{function}: refused the serialized state: {why}"
            ))
        })?;
        if let Some(problem) = self.snapshot_problem(&snapshot) {
            return Err(self.log.error(format_args!(
                "{function}: refused the serialized state: {problem}"
            )));
        }
        Ok(FmuState::new::<M>(snapshot))
    }

    fn do_step(&mut self, current_communication_point: f64, step: f64) -> Status {
        let function = "fmi2DoStep";
        if let Err(status) = self.check(Call::DoStep, function) {
            return status;
        }
        let t = current_communication_point;
        if let Some(refusal) = self.step_refusal(t, step) {
            return self.refuse_step(refusal, t, step);
        }
        // adopt the master's clock, so that floating-point noise cannot accumulate here; the
        // outputs stay as the master read them, so the step uses the very u it handed on
        self.time = t;
        if let Err(status) = self.refresh_finite(function) {
            self.lifecycle = Lifecycle::Error;
            return status;
        }
        let Instance { model, log, .. } = self;
        let mut events = |message: fmt::Arguments| log.emit(Category::Events, Status::Ok, message);
        match model.do_step(t, step, &mut events) {
            Ok(()) => {
                self.time = t + step;
                self.outputs_stale = true;
                Status::Ok
            }
            Err(why) => self.step_failed(t, step, &why),
        }
    }

    fn status(&mut self, query: StatusQuery) -> Result<StatusAnswer, Status> {
        self.check(Call::GetStatus, query.function)?;
        match (query.kind, query.answer) {
            (DO_STEP_STATUS, AnswerType::Status) => Ok(StatusAnswer::Status(Status::Ok)),
            (LAST_SUCCESSFUL_TIME, AnswerType::Real) => Ok(StatusAnswer::Real(self.time)),
            (TERMINATED, AnswerType::Boolean) => Ok(StatusAnswer::Boolean(false)),
            (kind, _) => {
                self.log.emit(
                    Category::Warning,
                    Status::Discard,
                    format_args!(
                        "{}: status kind {kind} is not provided by this function (steps \
                         are synchronous)",
                        query.function
                    ),
                );
                Err(Status::Discard)
            }
        }
    }

    fn refuse(&mut self, message: fmt::Arguments) -> Status {
        self.log.error(message)
    }

    fn traces_calls(&self) -> bool {
        self.log.is_on(Category::Calls)
    }

    fn trace(&self, message: fmt::Arguments) {
        self.log.emit(Category::Calls, Status::Ok, message);
    }

    fn report_panic(&mut self, function: &str, payload: &(dyn Any + Send)) {
        self.lifecycle = Lifecycle::Fatal;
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
