//! Model Exchange: the importer's solver owns time and the continuous states; the instance
//! evaluates derivatives and event indicators at what it is given, and handles the events
//! (time events, discrete inputs) in Event Mode.
//!
//! A model without continuous states that has a sample period ([`Model::sample_period`])
//! is a sampled-data system, as a Modelica `sample()` block exports: its samples are time
//! events at `t0 + k T`. At each it steps over the last period exactly as co-simulation
//! steps (from the inputs it sampled then, with the outputs it computed then), then samples
//! the inputs in force and computes its outputs from them. Between samples its outputs hold,
//! whatever its inputs do. Its times are a co-simulation master's: step `k` starts at
//! `t0 + k T` and ends at `(t0 + k T) + T`, the next sample's instant, so that the same
//! inputs give the same outputs bit for bit in both interfaces.

use super::state::ModelInstance;
use crate::logging::Category;
use crate::model::Model;
use crate::sample_clock::{SampleClock, Sampling};
use crate::standard::{Call, InterfaceType, Phase, Standard};
use crate::status::Status;
use crate::variables::{Causality, Variable};
use std::fmt;

/// Copies what the importer sets (inputs, tunable parameters) from `live` into `into`.
fn copy_settable<M: Model>(live: &M, into: &mut M) {
    let settable = |causality| matches!(causality, Causality::Input | Causality::Parameter);
    for &v in M::Real::ALL {
        if settable(v.info().causality) {
            *into.real(v) = live.real_value(v);
        }
    }
    for &v in M::Integer::ALL {
        if settable(v.info().causality) {
            *into.integer(v) = live.integer_value(v);
        }
    }
    for &v in M::Boolean::ALL {
        if settable(v.info().causality) {
            *into.boolean(v) = live.boolean_value(v);
        }
    }
}

/// What the event iteration's update tells the importer (`fmi2EventInfo`, and the outputs
/// of `fmi3UpdateDiscreteStates`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscreteStates {
    /// The update reached a fixed point in one call, so this is always `false`.
    pub needs_update: bool,
    pub terminate: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

impl<M: Model, S: Standard> ModelInstance<M, S> {
    /// The state check for a Model Exchange function: first that this instance is one.
    #[inline]
    pub(super) fn check_model_exchange(&self, call: Call, function: &str) -> Result<(), Status> {
        if self.interface != InterfaceType::ModelExchange {
            return Err(self.log.error(format_args!(
                "{function}: this instance was instantiated for co-simulation, where \
                 {function} is not supported; Model Exchange needs an instance from {}",
                S::MODEL_EXCHANGE_INSTANTIATION
            )));
        }
        self.check(call, function)
    }

    /// An array of the size the model declares, or an error naming both.
    fn check_length(
        &self,
        function: &str,
        argument: &str,
        given: usize,
        declared: usize,
        what: &str,
    ) -> Result<(), Status> {
        if given == declared {
            return Ok(());
        }
        Err(self.log.error(format_args!(
            "{function}: {argument} = {given}, but {} has {declared} {what}",
            M::MODEL_IDENTIFIER
        )))
    }

    /// The state check of a call that passes the continuous states' array, and its size.
    fn check_states_array(&self, call: Call, function: &str, given: usize) -> Result<(), Status> {
        self.check_model_exchange(call, function)?;
        self.check_length(
            function,
            S::STATE_COUNT,
            given,
            M::CONTINUOUS_STATES.len(),
            "continuous states",
        )
    }

    /// The values of variables computed only when read (derivatives, event indicators), at
    /// the instance's time.
    fn evaluated(&mut self, variables: &[M::Real], values: &mut [f64]) {
        self.model.evaluate(self.time);
        for (value, &variable) in values.iter_mut().zip(variables) {
            *value = self.model.real_value(variable);
        }
    }

    pub(super) fn enter_event_mode_checked(&mut self, function: &str) -> Result<(), Status> {
        self.check_model_exchange(Call::EnterEventMode, function)?;
        self.phase = Phase::EventMode;
        self.event_time = self.time;
        Ok(())
    }

    /// After initialization, in Model Exchange: a sampled-data model's first sample is due
    /// at the start.
    /// A model with continuous states that samples a part of itself starts that clock.
    pub(super) fn start_sampling(&mut self) {
        if self.interface != InterfaceType::ModelExchange {
            return;
        }
        if !M::CONTINUOUS_STATES.is_empty() {
            self.model.start_model_exchange(self.start_time);
            return;
        }
        self.sampling = self.model.sample_period().map(|period| Sampling {
            clock: SampleClock::new(self.start_time, period),
            last: self.model.clone(),
        });
    }

    /// Every sample due by the instance's time (an importer late by more than a period owes
    /// several), each the step over its period and the new outputs; whether one was.
    fn samples(&mut self, function: &str) -> Result<bool, Status> {
        let mut sampled = false;
        while self.sample(function)? {
            sampled = true;
        }
        Ok(sampled)
    }

    /// The sample due at the instance's time, if one is: the step over the last period and
    /// the new outputs; otherwise nothing changes.
    fn sample(&mut self, function: &str) -> Result<bool, Status> {
        let time = self.time;
        let Some(sampling) = &self.sampling else {
            return Ok(false);
        };
        if !sampling.clock.is_due(time) {
            return Ok(false);
        }
        let mut clock = sampling.clock;
        let period = clock.period();
        let mut model = sampling.last.clone();
        if let Some(previous) = clock.take() {
            let ModelInstance { log, .. } = self;
            let mut events =
                |message: fmt::Arguments| log.emit(Category::Events, Status::Ok, message);
            model
                .do_step(previous, period, &mut events)
                .map_err(|why| {
                    self.log.error(format_args!(
                        "{function}: the sample at t = {time:?} failed: the step from t = \
                     {previous:?} by {period:?} failed: {why}"
                    ))
                })?;
        }
        copy_settable(&self.model, &mut model);
        model.update_outputs(time);
        let model_ref = &model;
        if let Some(v) = M::Real::OUTPUTS
            .iter()
            .copied()
            .find(|&v| !model_ref.real_value(v).is_finite())
        {
            let value = model.real_value(v);
            return Err(self.non_finite(function, v.info().name, value));
        }
        self.sampling = Some(Sampling {
            clock,
            last: model.clone(),
        });
        self.model = model;
        self.non_finite_output = None;
        self.outputs_stale = false;
        Ok(true)
    }

    pub(super) fn update_discrete_states_checked(
        &mut self,
        function: &str,
    ) -> Result<DiscreteStates, Status> {
        self.check_model_exchange(Call::UpdateDiscreteStates, function)?;
        // a failed event ends the run, as a failed step does in co-simulation
        let sampled = self
            .samples(function)
            .inspect_err(|_| self.phase = S::AFTER_FAILURE)?;
        self.refresh_finite(function)
            .inspect_err(|_| self.phase = S::AFTER_FAILURE)?;
        let time = self.time;
        let ModelInstance { model, log, .. } = self;
        let mut events = |message: fmt::Arguments| log.emit(Category::Events, Status::Ok, message);
        let values_changed = model
            .update_discrete_states(time, &mut events)
            .map_err(|why| {
                self.phase = S::AFTER_FAILURE;
                self.log.error(format_args!(
                    "{function}: the event at t = {time:?} failed: {why}"
                ))
            })?;
        self.event_time = time;
        self.outputs_stale = true;
        let next_sample = self.sampling.as_ref().map(|s| s.clock.next());
        let next_event_time = match (self.model.next_time_event(), next_sample) {
            (Some(event), Some(sample)) => Some(event.min(sample)),
            (event, sample) => event.or(sample),
        };
        Ok(DiscreteStates {
            needs_update: false,
            terminate: false,
            nominals_changed: false,
            values_changed: values_changed || sampled,
            next_event_time,
        })
    }

    pub(super) fn enter_continuous_time_mode_checked(
        &mut self,
        function: &str,
    ) -> Result<(), Status> {
        self.check_model_exchange(Call::EnterContinuousTimeMode, function)?;
        self.phase = Phase::ContinuousTimeMode;
        Ok(())
    }

    /// No step events: the integrator never has to stop for this FMU's sake.
    pub(super) fn completed_integrator_step_checked(
        &mut self,
        function: &str,
    ) -> Result<(), Status> {
        self.check_model_exchange(Call::CompletedIntegratorStep, function)
    }

    /// Time may go back within a step (an integrator retrying it) but never before the last
    /// event, whose discrete states would then be wrong.
    pub(super) fn set_time_checked(&mut self, function: &str, time: f64) -> Result<(), Status> {
        self.check_model_exchange(Call::SetTime, function)?;
        // FMI 2.0 lets a model without continuous states advance its time in Event Mode
        if self.phase == Phase::EventMode && !M::CONTINUOUS_STATES.is_empty() {
            return Err(self.illegal_call(function));
        }
        if !time.is_finite() {
            return Err(self.log.error(format_args!(
                "{function}: time = {time:?} is not finite; the FMU keeps t = {:?}",
                self.time
            )));
        }
        if time < self.event_time {
            return Err(self.log.error(format_args!(
                "{function}: time = {time:?} is before the last event at t = {:?}; the FMU \
                 keeps t = {:?} (restore an FMU state to go back further)",
                self.event_time, self.time
            )));
        }
        if time != self.time {
            self.time = time;
            self.outputs_stale = true;
        }
        Ok(())
    }

    pub(super) fn set_continuous_states_checked(
        &mut self,
        function: &str,
        states: &[f64],
    ) -> Result<(), Status> {
        self.check_states_array(Call::SetContinuousStates, function, states.len())?;
        if let Some((i, value)) = states.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(self.log.error(format_args!(
                "{function}: state {} = {value:?} is not finite; the states keep their values",
                M::CONTINUOUS_STATES[i].info().name
            )));
        }
        self.model.set_continuous_states(states);
        self.outputs_stale = true;
        Ok(())
    }

    pub(super) fn get_derivatives_checked(
        &mut self,
        function: &str,
        derivatives: &mut [f64],
    ) -> Result<(), Status> {
        self.check_states_array(Call::GetDerivatives, function, derivatives.len())?;
        self.refresh_finite(function)?;
        self.evaluated(M::DERIVATIVES, derivatives);
        if let Some((i, value)) = derivatives.iter().enumerate().find(|(_, d)| !d.is_finite()) {
            self.phase = S::AFTER_FAILURE;
            return Err(self.log.error(format_args!(
                "{function}: the derivative of {} = {value:?} at t = {:?} is not finite; \
                 check the states, inputs and parameters",
                M::CONTINUOUS_STATES[i].info().name,
                self.time
            )));
        }
        Ok(())
    }

    pub(super) fn get_event_indicators_checked(
        &mut self,
        function: &str,
        indicators: &mut [f64],
    ) -> Result<(), Status> {
        self.check_model_exchange(Call::GetContinuousStates, function)?;
        self.check_length(
            function,
            S::EVENT_INDICATOR_COUNT,
            indicators.len(),
            M::EVENT_INDICATORS.len(),
            "event indicators",
        )?;
        self.refresh_finite(function)?;
        self.evaluated(M::EVENT_INDICATORS, indicators);
        Ok(())
    }

    pub(super) fn get_continuous_states_checked(
        &mut self,
        function: &str,
        states: &mut [f64],
    ) -> Result<(), Status> {
        self.check_states_array(Call::GetContinuousStates, function, states.len())?;
        // in Initialization Mode the states follow the parameters set so far
        self.refresh();
        self.model.continuous_states(states);
        Ok(())
    }

    /// The descriptions declare no `nominal` for the states, so each is the standard's 1.
    pub(super) fn get_nominals_checked(
        &mut self,
        function: &str,
        nominals: &mut [f64],
    ) -> Result<(), Status> {
        self.check_states_array(
            Call::GetNominalsOfContinuousStates,
            function,
            nominals.len(),
        )?;
        nominals.fill(1.0);
        Ok(())
    }
}
