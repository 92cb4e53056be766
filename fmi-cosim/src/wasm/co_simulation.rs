//! The `co-simulation-instance` resource: instantiation, the methods both resources share,
//! and the step.

use super::bindings::exports::fmi::fmi3::co_simulation::{
    CoSimulationInstance, DoStepResult, GuestCoSimulationInstance,
};
use super::bindings::fmi::fmi3::types::{
    DiscreteStatesInfo, IntervalFraction, IntervalQualifier, Status as WitStatus,
    VariableDependency,
};
use super::{none_of_type, shared_methods, status, wit_result, Hosted};
use crate::abi::Exports;
use crate::fmu_state::FmuState;
use crate::reasons::*;
use crate::standard::{Call, InterfaceType};

impl<I: Exports + 'static> GuestCoSimulationInstance for Hosted<I> {
    #[allow(clippy::too_many_arguments)]
    fn instantiate_co_simulation(
        instance_name: String,
        instantiation_token: String,
        resource_path: String,
        _visible: bool,
        logging_on: bool,
        event_mode_used: bool,
        // as in C: no intermediate update ever happens, so steps never return early and the
        // list of intermediate variables constrains nothing
        _early_return_allowed: bool,
        _required_intermediate_variables: Vec<u32>,
    ) -> Option<CoSimulationInstance> {
        let refusal = event_mode_used.then(|| EVENT_MODE_USED.to_owned());
        let hosted = Hosted::<I>::instantiate(
            "fmi3InstantiateCoSimulation",
            &instance_name,
            &instantiation_token,
            &resource_path,
            logging_on,
            InterfaceType::CoSimulation,
            refusal,
        )?;
        Some(CoSimulationInstance::new(hosted))
    }

    shared_methods!();

    /// A method of the draft's WIT with no FMI 3.0 function behind it: in FMI 3.0 an input's
    /// derivative is a variable of its own, with a `derivative` attribute, and these models
    /// declare none.
    fn set_input_derivatives(&self, _requests: Vec<(u32, u32)>, _values: Vec<f64>) -> WitStatus {
        let why = "no input of this FMU has a derivative variable";
        self.unsupported("set-input-derivatives", why).into()
    }

    fn enter_step_mode(&self) -> WitStatus {
        let function = "fmi3EnterStepMode";
        self.instance
            .borrow_mut()
            .refuse(format_args!(
                "{function}: {STEP_MODE_ENTERED_BY_INITIALIZATION}"
            ))
            .into()
    }

    fn do_step(
        &self,
        current_communication_point: f64,
        communication_step_size: f64,
        _no_set_fmu_state_prior_to_current_point: bool,
    ) -> Result<DoStepResult, WitStatus> {
        let function = "fmi3DoStep";
        wit_result(self.call(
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
