//! Every function that takes an instance, with NULL for it: `Error`, no log line (there is no
//! instance to log through), and no crash.

// This module plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use crate::cases::Cases;
use crate::subject::Subject;
use std::ffi::c_char;
use std::ptr::{null, null_mut};

pub fn fmi2_null_component(subject: &Subject, cases: &mut Cases) {
    let host = subject.host();
    let f = host.fmi2();
    let c = null_mut();
    let mut real = 0.0;
    let mut integer = 0;
    let mut status_value = 0u32;
    let mut text: *const c_char = null();
    let mut state = null_mut();
    let mut size = 0usize;
    let vr = 0u32;
    let calls: Vec<(&str, u32)> = unsafe {
        vec![
            (
                "fmi2SetDebugLogging",
                (f.fmi2SetDebugLogging)(c, 1, 0, null()),
            ),
            (
                "fmi2SetupExperiment",
                (f.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
            ),
            (
                "fmi2EnterInitializationMode",
                (f.fmi2EnterInitializationMode)(c),
            ),
            (
                "fmi2ExitInitializationMode",
                (f.fmi2ExitInitializationMode)(c),
            ),
            ("fmi2Terminate", (f.fmi2Terminate)(c)),
            ("fmi2Reset", (f.fmi2Reset)(c)),
            ("fmi2GetReal", (f.fmi2GetReal)(c, &vr, 1, &mut real)),
            (
                "fmi2GetInteger",
                (f.fmi2GetInteger)(c, &vr, 1, &mut integer),
            ),
            (
                "fmi2GetBoolean",
                (f.fmi2GetBoolean)(c, &vr, 1, &mut integer),
            ),
            ("fmi2GetString", (f.fmi2GetString)(c, &vr, 1, &mut text)),
            ("fmi2SetReal", (f.fmi2SetReal)(c, &vr, 1, &real)),
            ("fmi2SetInteger", (f.fmi2SetInteger)(c, &vr, 1, &integer)),
            ("fmi2SetBoolean", (f.fmi2SetBoolean)(c, &vr, 1, &integer)),
            ("fmi2SetString", (f.fmi2SetString)(c, &vr, 1, &text)),
            ("fmi2GetFMUstate", (f.fmi2GetFMUstate)(c, &mut state)),
            ("fmi2SetFMUstate", (f.fmi2SetFMUstate)(c, state)),
            ("fmi2FreeFMUstate", (f.fmi2FreeFMUstate)(c, &mut state)),
            (
                "fmi2SerializedFMUstateSize",
                (f.fmi2SerializedFMUstateSize)(c, state, &mut size),
            ),
            (
                "fmi2SerializeFMUstate",
                (f.fmi2SerializeFMUstate)(c, state, null_mut(), 0),
            ),
            (
                "fmi2DeSerializeFMUstate",
                (f.fmi2DeSerializeFMUstate)(c, null(), 0, &mut state),
            ),
            (
                "fmi2GetDirectionalDerivative",
                (f.fmi2GetDirectionalDerivative)(c, null(), 0, null(), 0, null(), null_mut()),
            ),
            (
                "fmi2SetRealInputDerivatives",
                (f.fmi2SetRealInputDerivatives)(c, null(), 0, null(), null()),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                (f.fmi2GetRealOutputDerivatives)(c, null(), 0, null(), null_mut()),
            ),
            ("fmi2DoStep", (f.fmi2DoStep)(c, 0.0, 1e-3, 0)),
            ("fmi2CancelStep", (f.fmi2CancelStep)(c)),
            ("fmi2GetStatus", (f.fmi2GetStatus)(c, 0, &mut status_value)),
            ("fmi2GetRealStatus", (f.fmi2GetRealStatus)(c, 2, &mut real)),
            (
                "fmi2GetIntegerStatus",
                (f.fmi2GetIntegerStatus)(c, 0, &mut integer),
            ),
            (
                "fmi2GetBooleanStatus",
                (f.fmi2GetBooleanStatus)(c, 3, &mut integer),
            ),
            (
                "fmi2GetStringStatus",
                (f.fmi2GetStringStatus)(c, 1, &mut text),
            ),
        ]
    };
    for (function, status) in calls {
        cases.check_silent(&host, &format!("{function}(NULL component)"), status);
    }
    unsafe { (f.fmi2FreeInstance)(null_mut()) };
    cases.passed();
}

pub fn fmi3_null_instance(subject: &Subject, cases: &mut Cases) {
    let host = subject.host();
    let f = host.fmi3();
    let i = null_mut();
    let (mut real, mut int32, mut int64, mut byte) = (0.0, 0i32, 0i64, 0u8);
    let mut flag = false;
    let mut text: *const c_char = null();
    let mut state = null_mut();
    let mut size = 0usize;
    let vr = 0u32;
    let calls: Vec<(&str, u32)> = unsafe {
        vec![
            (
                "fmi3SetDebugLogging",
                (f.fmi3SetDebugLogging)(i, true, 0, null()),
            ),
            (
                "fmi3EnterInitializationMode",
                (f.fmi3EnterInitializationMode)(i, false, 0.0, 0.0, false, 0.0),
            ),
            (
                "fmi3ExitInitializationMode",
                (f.fmi3ExitInitializationMode)(i),
            ),
            ("fmi3EnterEventMode", (f.fmi3EnterEventMode)(i)),
            ("fmi3Terminate", (f.fmi3Terminate)(i)),
            ("fmi3Reset", (f.fmi3Reset)(i)),
            (
                "fmi3GetFloat64",
                (f.fmi3GetFloat64)(i, &vr, 1, &mut real, 1),
            ),
            ("fmi3GetInt32", (f.fmi3GetInt32)(i, &vr, 1, &mut int32, 1)),
            ("fmi3GetInt64", (f.fmi3GetInt64)(i, &vr, 1, &mut int64, 1)),
            (
                "fmi3GetBoolean",
                (f.fmi3GetBoolean)(i, &vr, 1, &mut flag, 1),
            ),
            ("fmi3GetString", (f.fmi3GetString)(i, &vr, 1, &mut text, 1)),
            ("fmi3GetUInt8", (f.fmi3GetUInt8)(i, &vr, 1, &mut byte, 1)),
            ("fmi3GetClock", (f.fmi3GetClock)(i, &vr, 1, &mut flag)),
            ("fmi3SetFloat64", (f.fmi3SetFloat64)(i, &vr, 1, &real, 1)),
            ("fmi3SetInt32", (f.fmi3SetInt32)(i, &vr, 1, &int32, 1)),
            ("fmi3SetInt64", (f.fmi3SetInt64)(i, &vr, 1, &int64, 1)),
            ("fmi3SetBoolean", (f.fmi3SetBoolean)(i, &vr, 1, &flag, 1)),
            ("fmi3SetString", (f.fmi3SetString)(i, &vr, 1, &text, 1)),
            (
                "fmi3SetBinary",
                (f.fmi3SetBinary)(i, &vr, 1, &size, null(), 1),
            ),
            ("fmi3GetFMUState", (f.fmi3GetFMUState)(i, &mut state)),
            ("fmi3SetFMUState", (f.fmi3SetFMUState)(i, state)),
            ("fmi3FreeFMUState", (f.fmi3FreeFMUState)(i, &mut state)),
            (
                "fmi3SerializedFMUStateSize",
                (f.fmi3SerializedFMUStateSize)(i, state, &mut size),
            ),
            (
                "fmi3SerializeFMUState",
                (f.fmi3SerializeFMUState)(i, state, null_mut(), 0),
            ),
            (
                "fmi3DeserializeFMUState",
                (f.fmi3DeserializeFMUState)(i, null(), 0, &mut state),
            ),
            (
                "fmi3GetDirectionalDerivative",
                (f.fmi3GetDirectionalDerivative)(i, null(), 0, null(), 0, null(), 0, null_mut(), 0),
            ),
            (
                "fmi3EnterConfigurationMode",
                (f.fmi3EnterConfigurationMode)(i),
            ),
            ("fmi3EnterStepMode", (f.fmi3EnterStepMode)(i)),
            (
                "fmi3GetOutputDerivatives",
                (f.fmi3GetOutputDerivatives)(i, null(), 0, null(), null_mut(), 0),
            ),
            (
                "fmi3DoStep",
                (f.fmi3DoStep)(
                    i, 0.0, 1e-3, false, &mut flag, &mut flag, &mut flag, &mut real,
                ),
            ),
            ("fmi3SetTime", (f.fmi3SetTime)(i, 0.0)),
            (
                "fmi3GetNumberOfContinuousStates",
                (f.fmi3GetNumberOfContinuousStates)(i, &mut size),
            ),
            (
                "fmi3UpdateDiscreteStates",
                (f.fmi3UpdateDiscreteStates)(
                    i, &mut flag, &mut flag, &mut flag, &mut flag, &mut flag, &mut real,
                ),
            ),
        ]
    };
    for (function, status) in calls {
        cases.check_silent(&host, &format!("{function}(NULL instance)"), status);
    }
    unsafe { (f.fmi3FreeInstance)(null_mut()) };
    cases.passed();
}
