//! An instance's state: its model, its place in the standard's state machine, its time and
//! its log, with what every call needs of them (the state check, the outputs brought up to
//! date, the experiment's times, the FMU state's snapshot).

use crate::fmu_state::{FmuState, Snapshot};
use crate::logging::{Category, InstanceLog, LogSink};
use crate::model::{model_with_start_values, Model};
use crate::sample_clock::Sampling;
use crate::standard::{Call, InterfaceType, Phase, Standard};
use crate::status::Status;
use crate::variables::Variable;
use std::fmt;
use std::marker::PhantomData;

/// An instance of model `M` instantiated through standard `S`. In declared order, the log
/// first: a step hands the model a closure over it, whose address is then the instance's own.
#[repr(C)]
pub struct ModelInstance<M: Model, S: Standard> {
    pub(super) log: InstanceLog,
    pub(super) interface: InterfaceType,
    pub(super) phase: Phase,
    pub(super) time: f64,
    /// Model Exchange: the instant of the last event (or of initialization), before which
    /// time cannot be set.
    pub(super) event_time: f64,
    /// Model Exchange of a sampled-data model, once initialized: the samples taken so far.
    pub(super) sampling: Option<Sampling<M>>,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    /// Set by anything that may change the outputs; they are recomputed on the next read.
    pub(super) outputs_stale: bool,
    /// The first output that was not finite when the outputs were last computed, so that the
    /// check runs once per computation rather than on every read and step.
    pub(super) non_finite_output: Option<M::Real>,
    pub(super) model: M,
    pub(super) standard: PhantomData<S>,
}

impl<M: Model, S: Standard> ModelInstance<M, S> {
    /// A new instance for `interface` whose log lines go to `sink`; `logging_on` is the
    /// host's `loggingOn`, which turns on the events' category.
    pub fn new(sink: Box<dyn LogSink>, logging_on: bool, interface: InterfaceType) -> Self {
        let instance = ModelInstance {
            log: InstanceLog::new(sink, logging_on),
            interface,
            phase: Phase::Instantiated,
            time: 0.0,
            event_time: 0.0,
            sampling: None,
            start_time: 0.0,
            stop_time: None,
            outputs_stale: true,
            non_finite_output: None,
            model: model_with_start_values(),
            standard: PhantomData,
        };
        instance.event(format_args!(
            "instantiated {} for {} through {} ({})",
            M::MODEL_IDENTIFIER,
            interface.name(),
            S::NAME,
            S::token::<M>()
        ));
        instance
    }

    pub(super) fn event(&self, message: fmt::Arguments) {
        self.log.emit(Category::Events, Status::Ok, message);
    }

    #[inline]
    pub(super) fn check(&self, call: Call, function: &str) -> Result<(), Status> {
        if S::allows(call, self.phase) {
            Ok(())
        } else {
            Err(self.illegal_call(function))
        }
    }

    #[cold]
    #[inline(never)]
    pub(super) fn illegal_call(&self, function: &str) -> Status {
        self.log.error(format_args!(
            "{function}: illegal call sequence: not allowed in state {}",
            S::phase_name(self.phase)
        ))
    }

    /// Brings the outputs up to date; in the initialization phases the internal states
    /// follow the parameters too. A sampled-data model's outputs change only at its samples.
    #[inline]
    pub(super) fn refresh(&mut self) {
        if self.outputs_stale && self.sampling.is_none() {
            self.recompute_outputs();
        }
    }

    pub(super) fn recompute_outputs(&mut self) {
        if matches!(self.phase, Phase::Instantiated | Phase::InitializationMode) {
            self.model.initialize(self.start_time);
        }
        self.model.update_outputs(self.time);
        self.outputs_stale = false;
        let model = &self.model;
        self.non_finite_output = M::Real::OUTPUTS
            .iter()
            .copied()
            .find(|&v| !model.real_value(v).is_finite());
    }

    /// The outputs brought up to date, or an error naming the first that is not finite:
    /// nothing goes on from a NaN.
    #[inline]
    pub(super) fn refresh_finite(&mut self, function: &str) -> Result<(), Status> {
        self.refresh();
        match self.non_finite_output {
            Some(v) => {
                let value = self.model.real_value(v);
                Err(self.non_finite(function, v.info().name, value))
            }
            None => Ok(()),
        }
    }

    #[cold]
    #[inline(never)]
    pub(super) fn non_finite(&self, function: &str, name: &str, value: f64) -> Status {
        self.log.error(format_args!(
            "{function}: output {name} = {value:?} at t = {} is not finite; check the inputs \
             and parameters",
            self.time
        ))
    }

    /// Start and stop time, checked: both finite, the stop not before the start.
    pub(super) fn set_experiment(
        &mut self,
        function: &str,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Status> {
        if !start_time.is_finite() {
            return Err(self.log.error(format_args!(
                "{function}: startTime = {start_time:?} is not finite"
            )));
        }
        if let Some(stop) = stop_time {
            if !stop.is_finite() || stop < start_time {
                return Err(self.log.error(format_args!(
                    "{function}: stopTime = {stop:?} must be finite and not before startTime \
                     = {start_time:?}"
                )));
            }
        }
        self.start_time = start_time;
        self.time = start_time;
        self.event_time = start_time;
        self.stop_time = stop_time;
        self.outputs_stale = true;
        Ok(())
    }

    pub(super) fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            interface: self.interface,
            phase: self.phase,
            time: self.time,
            event_time: self.event_time,
            sampling: self.sampling.clone(),
            start_time: self.start_time,
            stop_time: self.stop_time,
            model: self.model.clone(),
        }
    }

    pub(super) fn own_snapshot<'a>(
        &self,
        function: &str,
        state: &'a FmuState,
    ) -> Result<&'a Snapshot<M>, Status> {
        let snapshot = state.snapshot::<M>(S::token::<M>()).ok_or_else(|| {
            self.log.error(format_args!(
                "{function}: the FMU state belongs to {} ({}), not to {} through {}",
                state.model_identifier(),
                state.token(),
                M::MODEL_IDENTIFIER,
                S::NAME
            ))
        })?;
        self.same_interface(function, snapshot)?;
        Ok(snapshot)
    }

    /// A state of the other interface's instance cannot be restored: its phase and its
    /// event bookkeeping mean nothing here.
    pub(super) fn same_interface(
        &self,
        function: &str,
        snapshot: &Snapshot<M>,
    ) -> Result<(), Status> {
        if snapshot.interface == self.interface {
            return Ok(());
        }
        Err(self.log.error(format_args!(
            "{function}: the FMU state was taken by a {} instance and this one is {}; a \
             state is restored only into the interface that took it",
            snapshot.interface.name(),
            self.interface.name()
        )))
    }
}
