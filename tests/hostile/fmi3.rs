//! The groups that differ in FMI 3.0: its own state table, instantiation, the instance
//! handle on every function, and its arrays (a separate `nValues`, Int64 Enumerations,
//! one-byte Booleans, the types this FMU has no variables of).

use super::{Call, Cases, State, STATES};
use crate::common::{Host, Model, Standard, ERROR, OK};
use smc_fmu::exports::*;
use std::ffi::{c_char, c_int, c_void, CString};
use std::ptr::{null, null_mut};

/// Get is allowed from instantiation on and in Terminated, where a failed step also ends;
/// Set until the run ends.
const GET: &[State] = &[
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::Terminated,
    State::Error,
];
const SET: &[State] = &[
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
];

pub fn fmi3_state_table() -> Vec<(&'static str, Call, &'static [State])> {
    use State::*;
    vec![
        (
            "fmi3EnterInitializationMode",
            |i, _| i.enter_initialization(),
            &[Instantiated],
        ),
        (
            "fmi3ExitInitializationMode",
            |i, _| i.exit_initialization(),
            &[InitializationMode],
        ),
        ("fmi3Terminate", |i, _| i.terminate(), &[StepComplete]),
        ("fmi3DoStep", |i, _| i.step(0.0, 1e-3), &[StepComplete]),
        (
            "fmi3GetFloat64",
            |i, m| i.get_real_vr(m.vr(m.real_input())),
            GET,
        ),
        (
            "fmi3GetInt32",
            |i, m| i.get_integer_vr(m.vr(m.integer_input())),
            GET,
        ),
        (
            "fmi3SetFloat64",
            |i, m| i.set_real(m.real_input(), 0.1),
            SET,
        ),
        (
            "fmi3SetInt32",
            |i, m| i.set_integer(m.integer_input(), 1),
            SET,
        ),
        ("fmi3Reset", |i, _| i.reset(), &STATES),
        (
            "fmi3GetFMUState",
            |i, _| {
                let mut state = null_mut();
                let status = i.get_state_into(&mut state);
                i.free_state_at(&mut state);
                status
            },
            &STATES,
        ),
        (
            "fmi3SetDebugLogging",
            |i, _| i.set_debug_logging(false),
            &STATES,
        ),
        // with nvr = 0 only the state decides
        (
            "fmi3GetInt64",
            |i, _| unsafe { fmi3GetInt64(i.component, null(), 0, null_mut(), 0) },
            GET,
        ),
        (
            "fmi3GetBoolean",
            |i, _| unsafe { fmi3GetBoolean(i.component, null(), 0, null_mut(), 0) },
            GET,
        ),
        (
            "fmi3GetString",
            |i, _| unsafe { fmi3GetString(i.component, null(), 0, null_mut(), 0) },
            GET,
        ),
        (
            "fmi3GetFloat32",
            |i, _| unsafe { fmi3GetFloat32(i.component, null(), 0, null_mut(), 0) },
            GET,
        ),
        (
            "fmi3SetInt64",
            |i, _| unsafe { fmi3SetInt64(i.component, null(), 0, null(), 0) },
            SET,
        ),
        (
            "fmi3SetBoolean",
            |i, _| unsafe { fmi3SetBoolean(i.component, null(), 0, null(), 0) },
            SET,
        ),
        (
            "fmi3SetBinary",
            |i, _| unsafe { fmi3SetBinary(i.component, null(), 0, null(), null(), 0) },
            SET,
        ),
        (
            "fmi3FreeFMUState",
            |i, _| i.free_state_at(&mut null_mut()),
            &STATES,
        ),
        (
            "fmi3SetFMUState",
            |i, _| {
                let mut state = null_mut();
                i.get_state_into(&mut state);
                let status = i.set_state(state);
                i.free_state_at(&mut state);
                status
            },
            &STATES,
        ),
        (
            "fmi3SerializedFMUStateSize, fmi3SerializeFMUState and fmi3DeserializeFMUState",
            |i, _| {
                let mut state = null_mut();
                i.get_state_into(&mut state);
                let mut size = 0;
                let mut status = i.serialized_size(state, &mut size);
                let mut bytes = vec![0u8; size];
                if status == OK {
                    status = i.serialize_into(state, bytes.as_mut_ptr(), size);
                }
                if status == OK {
                    let mut copy = null_mut();
                    status = i.deserialize_raw(bytes.as_ptr(), size, &mut copy);
                    i.free_state_at(&mut copy);
                }
                i.free_state_at(&mut state);
                status
            },
            &STATES,
        ),
        // no Event Mode, so Step Mode is never entered by this function
        (
            "fmi3EnterStepMode",
            |i, _| unsafe { fmi3EnterStepMode(i.component) },
            &[],
        ),
    ]
}

unsafe extern "C" fn discard(_: *mut c_void, _: c_int, _: *const c_char, _: *const c_char) {}

/// `fmi3InstantiateCoSimulation` with the host's logger and the given flags.
fn instantiate(
    host: &Host,
    name: Option<&str>,
    token: Option<&str>,
    event_mode_used: bool,
    logger: bool,
) -> *mut c_void {
    let name = name.map(|n| CString::new(n).unwrap());
    let token = token.map(|t| CString::new(t).unwrap());
    let host_logger = host.instantiate_logger();
    unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ref().map_or(null(), |n| n.as_ptr()),
            token.as_ref().map_or(null(), |t| t.as_ptr()),
            null(),
            false,
            false,
            event_mode_used,
            true,
            null(),
            0,
            host.environment() as *mut c_void,
            if logger { Some(host_logger) } else { None },
            null_mut(),
        )
    }
}

pub fn fmi3_instantiation(cases: &mut Cases, host: &Host, model: &Model) {
    let token = model.token.as_str();
    let refused = |cases: &mut Cases, label: &str, instance: *mut c_void, needle: &str| {
        assert!(instance.is_null(), "{label}");
        cases.check(host, "", label, ERROR, ERROR, needle);
    };
    refused(
        cases,
        "wrong token",
        instantiate(host, Some("bad"), Some("{wrong}"), false, true),
        "instantiationToken {wrong} matches none",
    );
    refused(
        cases,
        "the FMI 2.0 GUID",
        instantiate(host, Some("bad"), Some(&model.guid), false, true),
        "matches none",
    );
    refused(
        cases,
        "NULL token",
        instantiate(host, Some("bad"), None, false, true),
        "instantiationToken is NULL",
    );
    for name in [None, Some(""), Some("  ")] {
        refused(
            cases,
            &format!("name {name:?}"),
            instantiate(host, name, Some(token), false, true),
            "instanceName",
        );
    }
    refused(
        cases,
        "eventModeUsed",
        instantiate(host, Some("events"), Some(token), true, true),
        "no Event Mode",
    );
    let c_token = CString::new(token).unwrap();
    let model_exchange = unsafe {
        fmi3InstantiateModelExchange(
            c"me".as_ptr(),
            c_token.as_ptr(),
            null(),
            false,
            false,
            host.environment() as *mut c_void,
            Some(host.instantiate_logger()),
        )
    };
    refused(
        cases,
        "Model Exchange",
        model_exchange,
        "co-simulation only",
    );
    let scheduled = unsafe {
        fmi3InstantiateScheduledExecution(
            c"se".as_ptr(),
            c_token.as_ptr(),
            null(),
            false,
            false,
            host.environment() as *mut c_void,
            Some(host.instantiate_logger()),
            null_mut(),
            null_mut(),
            null_mut(),
        )
    };
    refused(
        cases,
        "Scheduled Execution",
        scheduled,
        "co-simulation only",
    );
    // FMI 3.0 lets the host pass no logger: the instance works and says nothing
    let silent = instantiate(host, Some("silent"), Some(token), false, false);
    assert!(!silent.is_null());
    let status = unsafe { fmi3EnterInitializationMode(silent, false, 0.0, f64::NAN, false, 0.0) };
    assert_eq!(status, ERROR);
    assert!(host.lines().is_empty(), "{:?}", host.lines());
    unsafe { fmi3FreeInstance(silent) };
    cases.count += 1;
    // nor does a logger that discards break anything
    let quiet = unsafe {
        fmi3InstantiateCoSimulation(
            c"quiet".as_ptr(),
            c_token.as_ptr(),
            c"/no/such/folder/".as_ptr(),
            true,
            true,
            false,
            false,
            null(),
            0,
            null_mut(),
            Some(discard),
            null_mut(),
        )
    };
    assert!(!quiet.is_null());
    unsafe { fmi3FreeInstance(quiet) };
    cases.count += 1;
}

/// Every FMI 3.0 function that takes an instance, with NULL for it.
pub fn fmi3_null_instance(cases: &mut Cases, host: &Host) {
    let i = null_mut();
    let (mut real, mut int32, mut int64, mut byte) = (0.0, 0i32, 0i64, 0u8);
    let mut flag = false;
    let mut text: *const c_char = null();
    let mut state = null_mut();
    let mut size = 0usize;
    let vr = 0u32;
    let calls: Vec<(&str, c_int)> = unsafe {
        vec![
            (
                "fmi3SetDebugLogging",
                fmi3SetDebugLogging(i, true, 0, null()),
            ),
            (
                "fmi3EnterInitializationMode",
                fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
            ),
            ("fmi3ExitInitializationMode", fmi3ExitInitializationMode(i)),
            ("fmi3EnterEventMode", fmi3EnterEventMode(i)),
            ("fmi3Terminate", fmi3Terminate(i)),
            ("fmi3Reset", fmi3Reset(i)),
            ("fmi3GetFloat64", fmi3GetFloat64(i, &vr, 1, &mut real, 1)),
            ("fmi3GetInt32", fmi3GetInt32(i, &vr, 1, &mut int32, 1)),
            ("fmi3GetInt64", fmi3GetInt64(i, &vr, 1, &mut int64, 1)),
            ("fmi3GetBoolean", fmi3GetBoolean(i, &vr, 1, &mut byte, 1)),
            ("fmi3GetString", fmi3GetString(i, &vr, 1, &mut text, 1)),
            ("fmi3GetUInt8", fmi3GetUInt8(i, &vr, 1, &mut byte, 1)),
            ("fmi3GetClock", fmi3GetClock(i, &vr, 1, &mut byte)),
            ("fmi3SetFloat64", fmi3SetFloat64(i, &vr, 1, &real, 1)),
            ("fmi3SetInt32", fmi3SetInt32(i, &vr, 1, &int32, 1)),
            ("fmi3SetInt64", fmi3SetInt64(i, &vr, 1, &int64, 1)),
            ("fmi3SetBoolean", fmi3SetBoolean(i, &vr, 1, &byte, 1)),
            ("fmi3SetString", fmi3SetString(i, &vr, 1, &text, 1)),
            ("fmi3SetBinary", fmi3SetBinary(i, &vr, 1, &size, null(), 1)),
            ("fmi3GetFMUState", fmi3GetFMUState(i, &mut state)),
            ("fmi3SetFMUState", fmi3SetFMUState(i, state)),
            ("fmi3FreeFMUState", fmi3FreeFMUState(i, &mut state)),
            (
                "fmi3SerializedFMUStateSize",
                fmi3SerializedFMUStateSize(i, state, &mut size),
            ),
            (
                "fmi3SerializeFMUState",
                fmi3SerializeFMUState(i, state, null_mut(), 0),
            ),
            (
                "fmi3DeserializeFMUState",
                fmi3DeserializeFMUState(i, null(), 0, &mut state),
            ),
            (
                "fmi3GetDirectionalDerivative",
                fmi3GetDirectionalDerivative(i, null(), 0, null(), 0, null(), 0, null_mut(), 0),
            ),
            ("fmi3EnterConfigurationMode", fmi3EnterConfigurationMode(i)),
            ("fmi3EnterStepMode", fmi3EnterStepMode(i)),
            (
                "fmi3GetOutputDerivatives",
                fmi3GetOutputDerivatives(i, null(), 0, null(), null_mut(), 0),
            ),
            (
                "fmi3DoStep",
                fmi3DoStep(
                    i, 0.0, 1e-3, false, &mut flag, &mut flag, &mut flag, &mut real,
                ),
            ),
            ("fmi3SetTime", fmi3SetTime(i, 0.0)),
            (
                "fmi3GetNumberOfContinuousStates",
                fmi3GetNumberOfContinuousStates(i, &mut size),
            ),
            (
                "fmi3UpdateDiscreteStates",
                fmi3UpdateDiscreteStates(
                    i, &mut flag, &mut flag, &mut flag, &mut flag, &mut flag, &mut real,
                ),
            ),
        ]
    };
    for (function, status) in calls {
        cases.check_silent(host, &format!("{function}(NULL instance)"), status);
    }
    unsafe { fmi3FreeInstance(null_mut()) };
    cases.count += 1;
}

pub fn fmi3_bad_arrays_and_references(cases: &mut Cases, host: &Host, model: &Model) {
    let instance = super::instance_in(host, model, State::StepComplete, Standard::Fmi3);
    let i = instance.component;
    let vr = [model.vr(model.real_input())];
    let two = [vr[0], vr[0]];
    let unknown = [4096u32];
    let (mut real, mut int32, mut int64, mut byte) = ([0.0; 2], [0i32; 2], [0i64; 2], [0u8; 2]);
    // NULL arrays, an empty call, an unknown reference, and nValues apart from nvr
    macro_rules! array_cases {
        ($f:ident, $values:expr, $null:path) => {{
            let name = stringify!($f);
            let status = unsafe { $f(i, null(), 1, $values, 1) };
            cases.check(host, "", &format!("{name} vr NULL"), status, ERROR, "NULL");
            let status = unsafe { $f(i, vr.as_ptr(), 1, $null(), 1) };
            cases.check(
                host,
                "",
                &format!("{name} values NULL"),
                status,
                ERROR,
                "NULL",
            );
            let status = unsafe { $f(i, null(), 0, $null(), 0) };
            cases.check(host, "", &format!("{name} nvr 0"), status, OK, "");
            let status = unsafe { $f(i, unknown.as_ptr(), 1, $values, 1) };
            let needle = "4096 is not the value reference";
            cases.check(
                host,
                "",
                &format!("{name} unknown vr"),
                status,
                ERROR,
                needle,
            );
            let status = unsafe { $f(i, two.as_ptr(), 2, $values, 1) };
            cases.check(
                host,
                "",
                &format!("{name} nValues 1"),
                status,
                ERROR,
                "nValues = 1",
            );
        }};
    }
    array_cases!(fmi3GetFloat64, real.as_mut_ptr(), null_mut);
    array_cases!(fmi3GetInt32, int32.as_mut_ptr(), null_mut);
    array_cases!(fmi3GetInt64, int64.as_mut_ptr(), null_mut);
    array_cases!(fmi3GetBoolean, byte.as_mut_ptr(), null_mut);
    array_cases!(fmi3SetFloat64, real.as_ptr(), null);
    array_cases!(fmi3SetInt32, int32.as_ptr(), null);
    array_cases!(fmi3SetInt64, int64.as_ptr(), null);
    array_cases!(fmi3SetBoolean, byte.as_ptr(), null);
    // a valid reference of another type, and the types this FMU has none of
    let status = unsafe { fmi3GetInt32(i, vr.as_ptr(), 1, int32.as_mut_ptr(), 1) };
    let needle = "not the value reference of a Int32";
    cases.check(host, "", "Float64 read as Int32", status, ERROR, needle);
    type Absent = fn(*mut c_void, &u32) -> c_int;
    let absent: [(&str, Absent); 5] = [
        ("Float32", |i, vr| unsafe {
            fmi3GetFloat32(i, vr, 1, null_mut(), 1)
        }),
        ("UInt8", |i, vr| unsafe {
            fmi3SetUInt8(i, vr, 1, null(), 1)
        }),
        ("String", |i, vr| unsafe {
            fmi3GetString(i, vr, 1, null_mut(), 1)
        }),
        ("Binary", |i, vr| unsafe {
            fmi3GetBinary(i, vr, 1, null_mut(), null_mut(), 1)
        }),
        ("Clock", |i, vr| unsafe { fmi3SetClock(i, vr, 1, null()) }),
    ];
    for (type_name, call) in absent {
        let needle = format!("not the value reference of a {type_name}");
        cases.check(host, "", type_name, call(i, &vr[0]), ERROR, &needle);
    }
    // an Enumeration is an Int64 in FMI 3.0, never an Int32
    if let Some(name) = model.enumeration() {
        let enumeration = [model.vr(name)];
        let status = unsafe { fmi3GetInt32(i, enumeration.as_ptr(), 1, int32.as_mut_ptr(), 1) };
        cases.check(host, "", "Enumeration as Int32", status, ERROR, "Int32");
        let status = unsafe { fmi3GetInt64(i, enumeration.as_ptr(), 1, int64.as_mut_ptr(), 1) };
        cases.check(host, "", "Enumeration as Int64", status, OK, "");
        for value in [0, 4, i64::from(i32::MAX) + 1, i64::MIN] {
            let status = unsafe { fmi3SetInt64(i, enumeration.as_ptr(), 1, &value, 1) };
            let label = format!("{name} = {value}");
            cases.check(host, "", &label, status, ERROR, name);
        }
        // and an Int32 is no Int64
        let integer = [model.vr(model.integer_input())];
        let status = unsafe { fmi3GetInt64(i, integer.as_ptr(), 1, int64.as_mut_ptr(), 1) };
        cases.check(host, "", "Int32 as Int64", status, ERROR, "Int64");
    }
    // non-finite inputs, out-of-range integers
    let input = model.real_input();
    for value in [f64::NAN, f64::INFINITY] {
        let status = instance.set_real(input, value);
        let label = format!("{input} = {value}");
        cases.check(host, "", &label, status, ERROR, "not a finite number");
    }
    let integer_input = model.integer_input();
    for value in [0, model.integer_input_max() + 1, i32::MIN] {
        let status = instance.set_integer(integer_input, value);
        let label = format!("{integer_input} = {value}");
        cases.check(
            host,
            "",
            &label,
            status,
            ERROR,
            "outside its declared range",
        );
    }
    // within the declared range, but beyond the modes in use
    let status = instance.set_integer(integer_input, 3);
    let label = format!("{integer_input} = 3");
    cases.check(host, "", &label, status, ERROR, "is not a mode in use");
    // a step's results need somewhere to go
    let mut flag = false;
    let mut time = 0.0;
    let status = unsafe {
        fmi3DoStep(
            i,
            0.0,
            1e-3,
            false,
            null_mut(),
            &mut flag,
            &mut flag,
            &mut time,
        )
    };
    cases.check(
        host,
        "",
        "eventHandlingNeeded NULL",
        status,
        ERROR,
        "is NULL",
    );
    let status = unsafe {
        fmi3DoStep(
            i,
            0.0,
            1e-3,
            false,
            &mut flag,
            &mut flag,
            &mut flag,
            null_mut(),
        )
    };
    cases.check(
        host,
        "",
        "lastSuccessfulTime NULL",
        status,
        ERROR,
        "is NULL",
    );
    // what the description does not declare refuses with the reason, and changes nothing
    type Unsupported = fn(*mut c_void) -> c_int;
    let unsupported: [(&str, Unsupported); 7] = [
        ("event mode", |i| unsafe { fmi3EnterEventMode(i) }),
        ("configuration mode", |i| unsafe {
            fmi3EnterConfigurationMode(i)
        }),
        ("directional derivative", |i| unsafe {
            fmi3GetDirectionalDerivative(i, null(), 0, null(), 0, null(), 0, null_mut(), 0)
        }),
        ("output derivatives", |i| unsafe {
            fmi3GetOutputDerivatives(i, null(), 0, null(), null_mut(), 0)
        }),
        ("variable dependencies", |i| unsafe {
            fmi3GetNumberOfVariableDependencies(i, 1, &mut 0)
        }),
        ("model exchange", |i| unsafe { fmi3SetTime(i, 0.0) }),
        ("clocks", |i| unsafe {
            fmi3GetShiftDecimal(i, null(), 0, null_mut())
        }),
    ];
    for (label, call) in unsupported {
        cases.check(host, "", label, call(i), ERROR, "is not supported");
    }
    // still in Step Mode after all that
    assert_eq!(instance.step(0.0, 1e-3), OK, "{:?}", host.lines());
    let unknown_category = [c"logNothing".as_ptr()];
    let status = unsafe { fmi3SetDebugLogging(i, true, 1, unknown_category.as_ptr()) };
    cases.check(
        host,
        "",
        "unknown category",
        status,
        ERROR,
        "unknown log category",
    );
}
