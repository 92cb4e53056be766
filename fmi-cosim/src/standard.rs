//! The state machines of both standards, each encoded once from its own tables: FMI 2.0's
//! co-simulation (section 4.2.4 of that standard) and Model Exchange (3.2.3), and FMI 3.0's
//! (sections 2.3, 3.2 and 4.2.1 of that one).

use crate::model::Interface;
use serde::{Deserialize, Serialize};

/// The interface an instance was instantiated for; one binary serves both.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum InterfaceType {
    CoSimulation,
    ModelExchange,
}

impl InterfaceType {
    pub fn name(self) -> &'static str {
        match self {
            InterfaceType::CoSimulation => "co-simulation",
            InterfaceType::ModelExchange => "Model Exchange",
        }
    }
}

/// The states an instance can be in. Both standards use a subset: steps are synchronous, so
/// FMI 2.0's `StepInProgress`, `StepFailed` and `StepCanceled` never occur, and FMI 3.0's
/// configuration and intermediate-update modes, and co-simulation's Event Mode, are not
/// offered. Event Mode and Continuous-Time Mode are Model Exchange's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    /// FMI 2.0's `stepComplete`, FMI 3.0's Step Mode.
    StepMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    /// FMI 2.0 only: after a failed step. FMI 3.0 goes to `Terminated` instead.
    Error,
    Fatal,
}

/// Groups of functions that share a row of the standards' tables of allowed calls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    /// `fmi2SetupExperiment`; FMI 3.0 passes the experiment to `fmi3EnterInitializationMode`.
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValues,
    SetValues,
    FmuState,
    DoStep,
    /// `fmi2Get*Status`; FMI 3.0 returns the same facts from `fmi3DoStep`.
    GetStatus,
    EnterEventMode,
    /// `fmi2NewDiscreteStates`, `fmi3UpdateDiscreteStates`.
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    /// `GetEventIndicators` and `GetContinuousStates`.
    GetContinuousStates,
    GetNominalsOfContinuousStates,
}

/// One of the two standards, as a type, so that an instance is compiled for the one it was
/// instantiated through and a component of one is never driven by the other's functions.
pub trait Standard: Copy + Default + 'static {
    /// For messages: `FMI 2.0`.
    const NAME: &'static str;
    /// The prefix of the standard's function names, `fmi2` or `fmi3`.
    const PREFIX: &'static str;
    /// Where a failed step or a non-finite output leaves the instance.
    const AFTER_FAILURE: Phase;
    /// FMI 3.0 reads and writes Enumerations as `Int64`; FMI 2.0 as `Integer`.
    const ENUMERATIONS_AS_INT64: bool;
    /// Model Exchange: the call that makes an instance for it, and the names of the
    /// arguments that count states and event indicators, for messages.
    const MODEL_EXCHANGE_INSTANTIATION: &'static str;
    const STATE_COUNT: &'static str;
    const EVENT_INDICATOR_COUNT: &'static str;

    fn allows(call: Call, phase: Phase) -> bool;

    /// The standard's own name for a state, for messages.
    fn phase_name(phase: Phase) -> &'static str;

    /// The string the importer passes to instantiate, from the model description.
    fn token<M: Interface>() -> &'static str;
}

#[derive(Clone, Copy, Debug, Default)]
pub struct Fmi2;

#[derive(Clone, Copy, Debug, Default)]
pub struct Fmi3;

impl Standard for Fmi2 {
    const NAME: &'static str = "FMI 2.0";
    const PREFIX: &'static str = "fmi2";
    const AFTER_FAILURE: Phase = Phase::Error;
    const ENUMERATIONS_AS_INT64: bool = false;
    const MODEL_EXCHANGE_INSTANTIATION: &'static str =
        "fmi2Instantiate with fmuType = fmi2ModelExchange";
    const STATE_COUNT: &'static str = "nx";
    const EVENT_INDICATOR_COUNT: &'static str = "ni";

    #[inline]
    fn allows(call: Call, phase: Phase) -> bool {
        use Phase::*;
        match call {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => phase != Fatal,
            Call::SetupExperiment | Call::EnterInitializationMode => phase == Instantiated,
            Call::ExitInitializationMode => phase == InitializationMode,
            Call::DoStep => phase == StepMode,
            Call::Terminate => matches!(phase, StepMode | EventMode | ContinuousTimeMode),
            Call::GetValues => matches!(
                phase,
                InitializationMode | StepMode | EventMode | ContinuousTimeMode | Terminated | Error
            ),
            Call::SetValues => matches!(
                phase,
                Instantiated | InitializationMode | StepMode | EventMode | ContinuousTimeMode
            ),
            Call::GetStatus => matches!(phase, StepMode | Terminated),
            // in Event Mode only for a model without continuous states (condition 8 of the
            // table), which the instance checks
            Call::EnterEventMode | Call::SetTime => matches!(phase, EventMode | ContinuousTimeMode),
            Call::UpdateDiscreteStates | Call::EnterContinuousTimeMode => phase == EventMode,
            Call::CompletedIntegratorStep | Call::SetContinuousStates => {
                phase == ContinuousTimeMode
            }
            // the 2.0.1 errata add Initialization Mode for the derivatives
            Call::GetDerivatives | Call::GetContinuousStates => matches!(
                phase,
                InitializationMode | EventMode | ContinuousTimeMode | Terminated
            ),
            Call::GetNominalsOfContinuousStates => matches!(
                phase,
                Instantiated | InitializationMode | EventMode | ContinuousTimeMode | Terminated
            ),
        }
    }

    fn phase_name(phase: Phase) -> &'static str {
        match phase {
            Phase::Instantiated => "Instantiated",
            Phase::InitializationMode => "InitializationMode",
            Phase::StepMode => "StepComplete",
            Phase::EventMode => "EventMode",
            Phase::ContinuousTimeMode => "ContinuousTimeMode",
            Phase::Terminated => "Terminated",
            Phase::Error => "Error",
            Phase::Fatal => "Fatal",
        }
    }

    fn token<M: Interface>() -> &'static str {
        M::GUID
    }
}

impl Standard for Fmi3 {
    const NAME: &'static str = "FMI 3.0";
    const PREFIX: &'static str = "fmi3";
    const AFTER_FAILURE: Phase = Phase::Terminated;
    const ENUMERATIONS_AS_INT64: bool = true;
    const MODEL_EXCHANGE_INSTANTIATION: &'static str = "fmi3InstantiateModelExchange";
    const STATE_COUNT: &'static str = "nContinuousStates";
    const EVENT_INDICATOR_COUNT: &'static str = "nEventIndicators";

    /// Getting is allowed from instantiation on (it returns the start values there) and in
    /// Terminated, where a failed run also ends; setting until the run ends.
    #[inline]
    fn allows(call: Call, phase: Phase) -> bool {
        use Phase::*;
        match call {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => phase != Fatal,
            Call::EnterInitializationMode => phase == Instantiated,
            Call::ExitInitializationMode => phase == InitializationMode,
            Call::DoStep => phase == StepMode,
            Call::Terminate => matches!(phase, StepMode | EventMode | ContinuousTimeMode),
            Call::GetValues => matches!(
                phase,
                Instantiated
                    | InitializationMode
                    | StepMode
                    | EventMode
                    | ContinuousTimeMode
                    | Terminated
            ),
            Call::SetValues => matches!(
                phase,
                Instantiated | InitializationMode | StepMode | EventMode | ContinuousTimeMode
            ),
            Call::SetupExperiment | Call::GetStatus => false,
            Call::EnterEventMode | Call::CompletedIntegratorStep | Call::SetContinuousStates => {
                phase == ContinuousTimeMode
            }
            Call::UpdateDiscreteStates | Call::EnterContinuousTimeMode => phase == EventMode,
            Call::SetTime => phase == ContinuousTimeMode,
            Call::GetDerivatives
            | Call::GetContinuousStates
            | Call::GetNominalsOfContinuousStates => matches!(
                phase,
                InitializationMode | EventMode | ContinuousTimeMode | Terminated
            ),
        }
    }

    fn phase_name(phase: Phase) -> &'static str {
        match phase {
            Phase::Instantiated => "Instantiated",
            Phase::InitializationMode => "Initialization Mode",
            Phase::StepMode => "Step Mode",
            Phase::EventMode => "Event Mode",
            Phase::ContinuousTimeMode => "Continuous-Time Mode",
            Phase::Terminated => "Terminated",
            Phase::Error => "Error",
            Phase::Fatal => "Fatal",
        }
    }

    fn token<M: Interface>() -> &'static str {
        M::INSTANTIATION_TOKEN
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Phase::*;

    #[test]
    fn fmi2_allows_a_normal_run_and_refuses_the_classic_misuses() {
        assert!(Fmi2::allows(Call::SetupExperiment, Instantiated));
        assert!(Fmi2::allows(Call::SetValues, Instantiated));
        assert!(!Fmi2::allows(Call::GetValues, Instantiated));
        assert!(Fmi2::allows(Call::GetValues, InitializationMode));
        assert!(Fmi2::allows(Call::DoStep, StepMode));
        assert!(!Fmi2::allows(Call::DoStep, InitializationMode));
        assert!(!Fmi2::allows(Call::DoStep, Terminated));
        assert!(!Fmi2::allows(
            Call::EnterInitializationMode,
            InitializationMode
        ));
        assert!(!Fmi2::allows(Call::Terminate, Terminated));
        assert!(!Fmi2::allows(Call::DoStep, Error));
        assert!(Fmi2::allows(Call::Reset, Error));
        for call in [
            Call::SetDebugLogging,
            Call::Reset,
            Call::FmuState,
            Call::GetValues,
        ] {
            assert!(!Fmi2::allows(call, Fatal));
        }
    }

    #[test]
    fn fmi3_reads_start_values_before_initialization_and_ends_failed_runs_in_terminated() {
        assert!(Fmi3::allows(Call::GetValues, Instantiated));
        assert!(Fmi3::allows(Call::GetValues, Terminated));
        assert!(!Fmi3::allows(Call::SetValues, Terminated));
        assert!(Fmi3::allows(Call::Reset, Terminated));
        assert!(!Fmi3::allows(Call::DoStep, InitializationMode));
        assert!(!Fmi3::allows(Call::SetupExperiment, Instantiated));
        assert!(!Fmi3::allows(Call::GetStatus, StepMode));
        assert_eq!(Fmi3::AFTER_FAILURE, Terminated);
        for call in [
            Call::SetDebugLogging,
            Call::Reset,
            Call::FmuState,
            Call::GetValues,
        ] {
            assert!(!Fmi3::allows(call, Fatal));
        }
    }
}
