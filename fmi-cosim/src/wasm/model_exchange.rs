//! The `model-exchange-instance` resource: instantiation, the methods both resources share,
//! and Model Exchange's own: time, continuous states, derivatives and event indicators.

use super::bindings::exports::fmi::fmi3::model_exchange::{
    CompletedStepResult, GuestModelExchangeInstance, ModelExchangeInstance,
};
use super::bindings::fmi::fmi3::types::{
    DiscreteStatesInfo, IntervalFraction, IntervalQualifier, Status as WitStatus,
    VariableDependency,
};
use super::{none_of_type, shared_methods, status, wit_result, Hosted};
use crate::abi::Exports;
use crate::fmu_state::FmuState;
use crate::instance::Instance;
use crate::reasons::*;
use crate::standard::{Call, InterfaceType};
use crate::status::Status;

impl<I: Instance> Hosted<I> {
    /// One of the arrays of Model Exchange, as long as the model's count: filled by `fill`.
    fn array_out(
        &self,
        function: &'static str,
        count: fn(&I) -> usize,
        fill: impl FnOnce(&mut I, &'static str, &mut [f64]) -> Result<(), Status>,
    ) -> Result<Vec<f64>, WitStatus> {
        wit_result(self.call(function, String::new, |instance| {
            let mut values = vec![0.0; count(instance)];
            fill(instance, function, &mut values)?;
            Ok(values)
        }))
    }
}

impl<I: Exports + 'static> GuestModelExchangeInstance for Hosted<I> {
    fn instantiate_model_exchange(
        instance_name: String,
        instantiation_token: String,
        resource_path: String,
        _visible: bool,
        logging_on: bool,
    ) -> Option<ModelExchangeInstance> {
        let hosted = Hosted::<I>::instantiate(
            "fmi3InstantiateModelExchange",
            &instance_name,
            &instantiation_token,
            &resource_path,
            logging_on,
            InterfaceType::ModelExchange,
            None,
        )?;
        Some(ModelExchangeInstance::new(hosted))
    }

    shared_methods!();

    fn enter_step_mode(&self) -> WitStatus {
        let function = "fmi3EnterStepMode";
        self.instance
            .borrow_mut()
            .refuse(format_args!(
                "{function}: illegal call sequence: Step Mode is co-simulation's; a Model \
                 Exchange instance leaves Event Mode by fmi3EnterContinuousTimeMode"
            ))
            .into()
    }

    fn enter_continuous_time_mode(&self) -> WitStatus {
        self.without_arguments("fmi3EnterContinuousTimeMode", I::enter_continuous_time_mode)
    }

    fn set_time(&self, time: f64) -> WitStatus {
        let function = "fmi3SetTime";
        status(self.call(
            function,
            || format!("time = {time:?}"),
            |instance| instance.set_time(function, time),
        ))
    }

    fn set_continuous_states(&self, continuous_states: Vec<f64>) -> WitStatus {
        let function = "fmi3SetContinuousStates";
        status(self.call(
            function,
            || format!("nContinuousStates = {}", continuous_states.len()),
            |instance| instance.set_continuous_states(function, &continuous_states),
        ))
    }

    fn get_continuous_state_derivatives(&self) -> Result<Vec<f64>, WitStatus> {
        self.array_out(
            "fmi3GetContinuousStateDerivatives",
            I::number_of_continuous_states,
            I::get_derivatives,
        )
    }

    fn get_event_indicators(&self) -> Result<Vec<f64>, WitStatus> {
        self.array_out(
            "fmi3GetEventIndicators",
            I::number_of_event_indicators,
            I::get_event_indicators,
        )
    }

    fn get_continuous_states(&self) -> Result<Vec<f64>, WitStatus> {
        self.array_out(
            "fmi3GetContinuousStates",
            I::number_of_continuous_states,
            I::get_continuous_states,
        )
    }

    fn get_nominals_of_continuous_states(&self) -> Result<Vec<f64>, WitStatus> {
        self.array_out(
            "fmi3GetNominalsOfContinuousStates",
            I::number_of_continuous_states,
            I::get_nominals_of_continuous_states,
        )
    }

    /// A count of the model's, in any state, as in C.
    fn get_number_of_event_indicators(&self) -> Result<u64, WitStatus> {
        Ok(self.instance.borrow().number_of_event_indicators() as u64)
    }

    fn get_number_of_continuous_states(&self) -> Result<u64, WitStatus> {
        Ok(self.instance.borrow().number_of_continuous_states() as u64)
    }

    fn completed_integrator_step(
        &self,
        _no_set_fmu_state_prior_to_current_point: bool,
    ) -> Result<CompletedStepResult, WitStatus> {
        let function = "fmi3CompletedIntegratorStep";
        wit_result(self.call(function, String::new, |instance| {
            instance.completed_integrator_step(function)?;
            // no step event is ever asked for
            Ok(CompletedStepResult {
                enter_event_mode: false,
                terminate_simulation: false,
            })
        }))
    }
}
