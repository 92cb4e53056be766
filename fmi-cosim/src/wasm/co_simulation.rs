//! The `co-simulation-instance` resource: instantiation, the methods both resources share,
//! and the step.

use super::bindings::exports::fmi::fmi3::co_simulation::{
    CoSimulationInstance, DoStepResult, GuestCoSimulationInstance,
};
use super::bindings::fmi::fmi3::types::{
    DiscreteStatesInfo, IntervalFraction, IntervalQualifier, Status as WitStatus,
    VariableDependency,
};
use super::{failed, none_of_type, shared_methods, status, Hosted};
use super::{NO_CLOCKS, NO_DEPENDENCIES, NO_EVENT_MODE};
use crate::abi::Exports;
use crate::fmu_state::FmuState;
use crate::standard::{Call, InterfaceType};

impl<I: Exports + 'static> GuestCoSimulationInstance for Hosted<I> {
    #[allow(clippy::too_many_arguments)]
    fn instantiate_co_simulation(
        instance_name: String,
        instantiation_token: String,
        _resource_path: String,
        _visible: bool,
        logging_on: bool,
        event_mode_used: bool,
        _early_return_allowed: bool,
        _required_intermediate_variables: Vec<u32>,
    ) -> Option<CoSimulationInstance> {
        // as in C: no intermediate update ever happens, so steps never return early
        let refusal = event_mode_used.then(|| {
            "eventModeUsed = true, but this FMU has no Event Mode (hasEventMode=\"false\")"
                .to_owned()
        });
        let hosted = Hosted::<I>::instantiate(
            "fmi3InstantiateCoSimulation",
            &instance_name,
            &instantiation_token,
            logging_on,
            InterfaceType::CoSimulation,
            refusal,
        )?;
        Some(CoSimulationInstance::new(hosted))
    }

    shared_methods!();

    fn set_input_derivatives(&self, _requests: Vec<(u32, u32)>, _values: Vec<f64>) -> WitStatus {
        let why = "no input has canInterpolateInputs; there are no input derivatives to set";
        self.unsupported("fmi3SetInputDerivatives", why).into()
    }

    fn do_step(
        &self,
        current_communication_point: f64,
        communication_step_size: f64,
        _no_set_fmu_state_prior_to_current_point: bool,
    ) -> Result<DoStepResult, WitStatus> {
        let function = "fmi3DoStep";
        failed(self.call(
            function,
            || {
                format!(
                    "currentCommunicationPoint = {current_communication_point:?}, \
                     communicationStepSize = {communication_step_size:?}"
                )
            },
            |instance| {
                instance.do_step(
                    function,
                    current_communication_point,
                    communication_step_size,
                )?;
                // synchronous steps to the end: no event, no early return, no request to stop
                Ok(DoStepResult {
                    last_successful_time: instance.time(),
                    event_handling_needed: false,
                    terminate_simulation: false,
                    early_return: false,
                })
            },
        ))
    }
}
