//! An exported binary, loaded: every function of both standards as a typed pointer.

// This module loads the binary: its unsafe blocks read symbols of the types the headers give.
#![allow(unsafe_code, non_snake_case)]

use fmi_cosim::abi::headers::fmi2::*;
use fmi_cosim::abi::headers::fmi3::*;
use libloading::Library;
use std::path::{Path, PathBuf};

/// The function pointer inside a header's `Option<...>` function type.
pub trait FunctionType {
    type Pointer: Copy;
}

impl<F: Copy> FunctionType for Option<F> {
    type Pointer = F;
}

macro_rules! functions {
    ($(#[$doc:meta])* $table:ident { $($name:ident: $header_type:ident,)+ }) => {
        $(#[$doc])*
        pub struct $table {
            $(pub $name: <$header_type as FunctionType>::Pointer,)+
        }

        impl $table {
            /// Every function, or the first the binary does not export.
            fn load(library: &Library) -> Result<Self, String> {
                Ok($table {
                    $($name: symbol::<$header_type>(library, stringify!($name))?,)+
                })
            }
        }
    };
}

/// The exported function `name`, as the type its header gives it.
fn symbol<T: FunctionType>(library: &Library, name: &str) -> Result<T::Pointer, String> {
    // SAFETY: the binary is an FMU, whose symbol of this name has the standard's type; the
    // pointer is used only while the library is loaded (`Binary` owns both).
    unsafe { library.get::<T::Pointer>(name.as_bytes()) }
        .map(|symbol| *symbol)
        .map_err(|e| format!("{name}: {e}"))
}

functions! {
    /// Every FMI 2.0 co-simulation function, as the header types it.
    Fmi2Functions {
        fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
        fmi2GetVersion: fmi2GetVersionTYPE,
        fmi2Instantiate: fmi2InstantiateTYPE,
        fmi2FreeInstance: fmi2FreeInstanceTYPE,
        fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
        fmi2SetupExperiment: fmi2SetupExperimentTYPE,
        fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
        fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
        fmi2Terminate: fmi2TerminateTYPE,
        fmi2Reset: fmi2ResetTYPE,
        fmi2GetReal: fmi2GetRealTYPE,
        fmi2GetInteger: fmi2GetIntegerTYPE,
        fmi2GetBoolean: fmi2GetBooleanTYPE,
        fmi2GetString: fmi2GetStringTYPE,
        fmi2SetReal: fmi2SetRealTYPE,
        fmi2SetInteger: fmi2SetIntegerTYPE,
        fmi2SetBoolean: fmi2SetBooleanTYPE,
        fmi2SetString: fmi2SetStringTYPE,
        fmi2GetFMUstate: fmi2GetFMUstateTYPE,
        fmi2SetFMUstate: fmi2SetFMUstateTYPE,
        fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
        fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
        fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
        fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
        fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
        fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
        fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
        fmi2DoStep: fmi2DoStepTYPE,
        fmi2CancelStep: fmi2CancelStepTYPE,
        fmi2GetStatus: fmi2GetStatusTYPE,
        fmi2GetRealStatus: fmi2GetRealStatusTYPE,
        fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
        fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
        fmi2GetStringStatus: fmi2GetStringStatusTYPE,
    }
}

functions! {
    /// The FMI 2.0 Model Exchange functions, which a co-simulation-only binary may lack.
    Fmi2ModelExchangeFunctions {
        fmi2EnterEventMode: fmi2EnterEventModeTYPE,
        fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE,
        fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE,
        fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE,
        fmi2SetTime: fmi2SetTimeTYPE,
        fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE,
        fmi2GetDerivatives: fmi2GetDerivativesTYPE,
        fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE,
        fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE,
        fmi2GetNominalsOfContinuousStates: fmi2GetNominalsOfContinuousStatesTYPE,
    }
}

functions! {
    /// Every FMI 3.0 function, as the header types it.
    Fmi3Functions {
        fmi3GetVersion: fmi3GetVersionTYPE,
        fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE,
        fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE,
        fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE,
        fmi3FreeInstance: fmi3FreeInstanceTYPE,
        fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE,
        fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE,
        fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE,
        fmi3EnterEventMode: fmi3EnterEventModeTYPE,
        fmi3Terminate: fmi3TerminateTYPE,
        fmi3Reset: fmi3ResetTYPE,
        fmi3GetFloat32: fmi3GetFloat32TYPE,
        fmi3GetFloat64: fmi3GetFloat64TYPE,
        fmi3GetInt8: fmi3GetInt8TYPE,
        fmi3GetUInt8: fmi3GetUInt8TYPE,
        fmi3GetInt16: fmi3GetInt16TYPE,
        fmi3GetUInt16: fmi3GetUInt16TYPE,
        fmi3GetInt32: fmi3GetInt32TYPE,
        fmi3GetUInt32: fmi3GetUInt32TYPE,
        fmi3GetInt64: fmi3GetInt64TYPE,
        fmi3GetUInt64: fmi3GetUInt64TYPE,
        fmi3GetBoolean: fmi3GetBooleanTYPE,
        fmi3GetString: fmi3GetStringTYPE,
        fmi3GetBinary: fmi3GetBinaryTYPE,
        fmi3GetClock: fmi3GetClockTYPE,
        fmi3SetFloat32: fmi3SetFloat32TYPE,
        fmi3SetFloat64: fmi3SetFloat64TYPE,
        fmi3SetInt8: fmi3SetInt8TYPE,
        fmi3SetUInt8: fmi3SetUInt8TYPE,
        fmi3SetInt16: fmi3SetInt16TYPE,
        fmi3SetUInt16: fmi3SetUInt16TYPE,
        fmi3SetInt32: fmi3SetInt32TYPE,
        fmi3SetUInt32: fmi3SetUInt32TYPE,
        fmi3SetInt64: fmi3SetInt64TYPE,
        fmi3SetUInt64: fmi3SetUInt64TYPE,
        fmi3SetBoolean: fmi3SetBooleanTYPE,
        fmi3SetString: fmi3SetStringTYPE,
        fmi3SetBinary: fmi3SetBinaryTYPE,
        fmi3SetClock: fmi3SetClockTYPE,
        fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE,
        fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE,
        fmi3GetFMUState: fmi3GetFMUStateTYPE,
        fmi3SetFMUState: fmi3SetFMUStateTYPE,
        fmi3FreeFMUState: fmi3FreeFMUStateTYPE,
        fmi3SerializedFMUStateSize: fmi3SerializedFMUStateSizeTYPE,
        fmi3SerializeFMUState: fmi3SerializeFMUStateTYPE,
        fmi3DeserializeFMUState: fmi3DeserializeFMUStateTYPE,
        fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE,
        fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE,
        fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE,
        fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE,
        fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE,
        fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE,
        fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE,
        fmi3GetShiftFraction: fmi3GetShiftFractionTYPE,
        fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE,
        fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE,
        fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE,
        fmi3SetShiftFraction: fmi3SetShiftFractionTYPE,
        fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE,
        fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE,
        fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE,
        fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE,
        fmi3SetTime: fmi3SetTimeTYPE,
        fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE,
        fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE,
        fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE,
        fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE,
        fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE,
        fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE,
        fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE,
        fmi3EnterStepMode: fmi3EnterStepModeTYPE,
        fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE,
        fmi3DoStep: fmi3DoStepTYPE,
        fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE,
    }
}

/// One loaded binary and the functions of each standard it exports: this layer's binaries
/// export both, other FMUs often one.
pub struct Binary {
    pub path: PathBuf,
    pub fmi2: Option<Fmi2Functions>,
    pub fmi2_model_exchange: Option<Fmi2ModelExchangeFunctions>,
    pub fmi3: Option<Fmi3Functions>,
    // last, so that the tables go before the library is unloaded
    _library: Library,
}

impl Binary {
    /// The binary at `path`, with every function of each standard it exports whole.
    pub fn load(path: &Path) -> Result<Binary, String> {
        // SAFETY: loading runs the library's initializers; an FMU's are its own and its
        // language runtime's.
        let library =
            unsafe { Library::new(path) }.map_err(|e| format!("{}: {e}", path.display()))?;
        let (fmi2, fmi3) = (Fmi2Functions::load(&library), Fmi3Functions::load(&library));
        if let (Err(two), Err(three)) = (&fmi2, &fmi3) {
            return Err(format!(
                "{}: exports neither standard's functions ({two}; {three})",
                path.display()
            ));
        }
        Ok(Binary {
            path: path.to_path_buf(),
            fmi2: fmi2.ok(),
            fmi2_model_exchange: Fmi2ModelExchangeFunctions::load(&library).ok(),
            fmi3: fmi3.ok(),
            _library: library,
        })
    }

    pub fn fmi2(&self) -> &Fmi2Functions {
        self.fmi2
            .as_ref()
            .unwrap_or_else(|| panic!("{} exports no FMI 2.0 functions", self.path.display()))
    }

    pub fn fmi2_model_exchange(&self) -> &Fmi2ModelExchangeFunctions {
        self.fmi2_model_exchange.as_ref().unwrap_or_else(|| {
            panic!(
                "{} exports no FMI 2.0 Model Exchange functions",
                self.path.display()
            )
        })
    }

    pub fn fmi3(&self) -> &Fmi3Functions {
        self.fmi3
            .as_ref()
            .unwrap_or_else(|| panic!("{} exports no FMI 3.0 functions", self.path.display()))
    }
}
