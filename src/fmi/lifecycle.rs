//! The co-simulation state machine of FMI 2.0 (section 4.2.4), encoded once.

use serde::{Deserialize, Serialize};

/// The slave's states. This FMU steps synchronously, so `StepInProgress`, `StepFailed` and
/// `StepCanceled` never occur; a failed step leads to `Error`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Lifecycle {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

/// Groups of functions that share a row of the spec's table of allowed calls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValues,
    SetValues,
    FmuState,
    DoStep,
    GetStatus,
}

impl Call {
    pub fn allowed_in(self, state: Lifecycle) -> bool {
        use Lifecycle::*;
        match self {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => state != Fatal,
            Call::SetupExperiment | Call::EnterInitializationMode => state == Instantiated,
            Call::ExitInitializationMode => state == InitializationMode,
            Call::Terminate | Call::DoStep => state == StepComplete,
            Call::GetValues => matches!(
                state,
                InitializationMode | StepComplete | Terminated | Error
            ),
            Call::SetValues => matches!(state, Instantiated | InitializationMode | StepComplete),
            Call::GetStatus => matches!(state, StepComplete | Terminated),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_normal_run_is_allowed_and_the_classic_misuses_are_not() {
        use Lifecycle::*;
        assert!(Call::SetupExperiment.allowed_in(Instantiated));
        assert!(Call::SetValues.allowed_in(Instantiated));
        assert!(!Call::GetValues.allowed_in(Instantiated));
        assert!(Call::GetValues.allowed_in(InitializationMode));
        assert!(Call::DoStep.allowed_in(StepComplete));
        assert!(!Call::DoStep.allowed_in(InitializationMode));
        assert!(!Call::DoStep.allowed_in(Terminated));
        assert!(!Call::EnterInitializationMode.allowed_in(InitializationMode));
        assert!(!Call::Terminate.allowed_in(Terminated));
        assert!(!Call::DoStep.allowed_in(Error));
        assert!(Call::Reset.allowed_in(Error));
        for call in [
            Call::SetDebugLogging,
            Call::Reset,
            Call::FmuState,
            Call::GetValues,
        ] {
            assert!(!call.allowed_in(Fatal));
        }
    }
}
