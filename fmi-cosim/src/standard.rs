//! The two co-simulation state machines: FMI 2.0's (section 4.2.4 of that standard) and FMI
//! 3.0's (sections 2.3 and 4.2.1 of that one), each encoded once from its own table.

use crate::model::Interface;
use serde::{Deserialize, Serialize};

/// The states an instance can be in. Both standards use a subset: steps are synchronous, so
/// FMI 2.0's `StepInProgress`, `StepFailed` and `StepCanceled` never occur, and FMI 3.0's
/// configuration, event and intermediate-update modes are not offered.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    /// FMI 2.0's `stepComplete`, FMI 3.0's Step Mode.
    StepMode,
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

    #[inline]
    fn allows(call: Call, phase: Phase) -> bool {
        use Phase::*;
        match call {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => phase != Fatal,
            Call::SetupExperiment | Call::EnterInitializationMode => phase == Instantiated,
            Call::ExitInitializationMode => phase == InitializationMode,
            Call::Terminate | Call::DoStep => phase == StepMode,
            Call::GetValues => matches!(phase, InitializationMode | StepMode | Terminated | Error),
            Call::SetValues => matches!(phase, Instantiated | InitializationMode | StepMode),
            Call::GetStatus => matches!(phase, StepMode | Terminated),
        }
    }

    fn phase_name(phase: Phase) -> &'static str {
        match phase {
            Phase::Instantiated => "Instantiated",
            Phase::InitializationMode => "InitializationMode",
            Phase::StepMode => "StepComplete",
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

    /// Getting is allowed from instantiation on (it returns the start values there) and in
    /// Terminated, where a failed run also ends; setting until the run ends.
    #[inline]
    fn allows(call: Call, phase: Phase) -> bool {
        use Phase::*;
        match call {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => phase != Fatal,
            Call::EnterInitializationMode => phase == Instantiated,
            Call::ExitInitializationMode => phase == InitializationMode,
            Call::Terminate | Call::DoStep => phase == StepMode,
            Call::GetValues => matches!(
                phase,
                Instantiated | InitializationMode | StepMode | Terminated
            ),
            Call::SetValues => matches!(phase, Instantiated | InitializationMode | StepMode),
            Call::SetupExperiment | Call::GetStatus => false,
        }
    }

    fn phase_name(phase: Phase) -> &'static str {
        match phase {
            Phase::Instantiated => "Instantiated",
            Phase::InitializationMode => "Initialization Mode",
            Phase::StepMode => "Step Mode",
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
