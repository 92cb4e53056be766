//! Why the functions this layer does not provide are refused, in the words both bindings log:
//! the C functions of FMI 3.0 and the WebAssembly component's methods.

/// Co-simulation without Event Mode: `eventModeUsed` is refused, `fmi3EnterStepMode` is
/// never needed.
pub(crate) const EVENT_MODE_USED: &str =
    "eventModeUsed = true, but this FMU has no Event Mode (hasEventMode=\"false\")";
pub(crate) const STEP_MODE_ENTERED_BY_INITIALIZATION: &str =
    "illegal call sequence: this FMU has no Event Mode (hasEventMode=\"false\"), so \
     fmi3ExitInitializationMode enters Step Mode itself";
pub(crate) const NO_EVALUATE_DISCRETE_STATES: &str = "providesEvaluateDiscreteStates=\"false\"";
pub(crate) const NO_CLOCKS: &str = "this FMU has no clocks";
pub(crate) const NO_STRUCTURAL_PARAMETERS: &str = "this FMU has no structural parameters";
pub(crate) const NO_DEPENDENCIES: &str = "providesPerElementDependencies=\"false\"; the \
                                          dependencies are in the ModelStructure of \
                                          modelDescription.xml";
pub(crate) const NO_DIRECTIONAL_DERIVATIVES: &str = "providesDirectionalDerivatives=\"false\"";
pub(crate) const NO_ADJOINT_DERIVATIVES: &str = "providesAdjointDerivatives=\"false\"";
pub(crate) const NO_OUTPUT_DERIVATIVES: &str = "maxOutputDerivativeOrder=\"0\"";
pub(crate) const NO_SCHEDULED_EXECUTION: &str = "this FMU does not implement Scheduled Execution";
