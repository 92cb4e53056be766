//! Hostile callers: every misuse a host can commit through the C ABI of either standard, for
//! every model. Each case asserts the exact status and, where the FMU has a logger to speak
//! through, an error line with the instance name (FMI 2.0; FMI 3.0's callback has none) and
//! the host's environment pointer. Nothing may crash. One test per group and standard, so
//! that a failure names its group and hides no other.

// This file plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

mod common;
#[path = "hostile/fmi3.rs"]
mod fmi3;

use common::{Host, Instance, Model, Standard, ERROR, OK};
use fmi3::{
    fmi3_bad_arrays_and_references, fmi3_instantiation, fmi3_null_instance, fmi3_state_table,
};
use smc_fmu::exports::*;
use std::ffi::{c_char, c_int, c_void, CString};
use std::ptr::{null, null_mut};

const DISCARD: c_int = 2;

/// Counts the cases and checks each one.
struct Cases {
    count: usize,
}

impl Cases {
    /// `status` must be `expected`; an error must have come with a log line naming the
    /// instance, through this host's environment, containing `needle`.
    fn check(
        &mut self,
        host: &Host,
        instance: &str,
        label: &str,
        status: c_int,
        expected: c_int,
        needle: &str,
    ) {
        self.count += 1;
        assert_eq!(status, expected, "{label}: status; log {:?}", host.lines());
        if expected == ERROR {
            assert!(
                host.logged_error(instance, &[needle]),
                "{label}: no error line with {needle:?} for {instance}: {:?}",
                host.lines()
            );
        }
        host.clear();
    }

    /// A call the FMU cannot attribute to any instance: the status alone, and no crash.
    fn check_silent(&mut self, host: &Host, label: &str, status: c_int) {
        self.count += 1;
        assert_eq!(status, ERROR, "{label}");
        assert!(host.lines().is_empty(), "{label}: {:?}", host.lines());
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
}

const STATES: [State; 5] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::Terminated,
    State::Error,
];

/// An instance brought into `state` by legal calls (the error state by a failed step, which
/// in FMI 3.0 ends in Terminated).
fn instance_in<'h>(
    host: &'h Host,
    model: &Model,
    state: State,
    standard: Standard,
) -> Instance<'h> {
    let instance = host.instantiate_in(standard, model, "victim");
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            assert_eq!(instance.setup(0.0, Some(10.0)), OK);
            assert_eq!(instance.enter_initialization(), OK);
        }
        State::StepComplete | State::Terminated | State::Error => {
            instance.initialize(0.0, Some(10.0));
            if state == State::Terminated {
                assert_eq!(instance.terminate(), OK);
            }
            if state == State::Error {
                // a numerical fault: the plant's state, or the controller's u, overflows
                let (input, value) = model.facts().overflow;
                assert_eq!(instance.set_real(input, value), OK);
                assert_eq!(instance.step(0.0, 1.0), ERROR);
            }
        }
    }
    host.clear();
    instance
}

type Call = fn(&Instance, &Model) -> c_int;

/// A Real input of the model, finite whatever the state.
fn input_of(model: &Model) -> &str {
    model.real_input()
}

/// The FMI 2.0 calls whose legality depends on the state, and the states the standard allows
/// them in.
fn fmi2_state_table() -> Vec<(&'static str, Call, &'static [State])> {
    use State::*;
    vec![
        (
            "fmi2SetupExperiment",
            |i, _| i.setup(0.0, None),
            &[Instantiated],
        ),
        (
            "fmi2EnterInitializationMode",
            |i, _| i.enter_initialization(),
            &[Instantiated],
        ),
        (
            "fmi2ExitInitializationMode",
            |i, _| i.exit_initialization(),
            &[InitializationMode],
        ),
        ("fmi2Terminate", |i, _| i.terminate(), &[StepComplete]),
        ("fmi2DoStep", |i, _| i.step(0.0, 1e-3), &[StepComplete]),
        (
            "fmi2GetReal",
            |i, m| {
                let vr = m.vr(input_of(m));
                let mut value = 0.0;
                unsafe { fmi2GetReal(i.component, &vr, 1, &mut value) }
            },
            &[InitializationMode, StepComplete, Terminated, Error],
        ),
        (
            "fmi2GetInteger",
            |i, m| {
                let vr = m.vr(m.integer_input());
                let mut value = 0;
                unsafe { fmi2GetInteger(i.component, &vr, 1, &mut value) }
            },
            &[InitializationMode, StepComplete, Terminated, Error],
        ),
        (
            "fmi2SetReal",
            |i, m| i.set_real(input_of(m), 0.1),
            &[Instantiated, InitializationMode, StepComplete],
        ),
        (
            "fmi2GetRealStatus",
            |i, _| {
                let mut time = 0.0;
                unsafe { fmi2GetRealStatus(i.component, 2, &mut time) }
            },
            &[StepComplete, Terminated],
        ),
        (
            "fmi2Reset",
            |i, _| unsafe { fmi2Reset(i.component) },
            &STATES,
        ),
        (
            "fmi2GetFMUstate",
            |i, _| {
                let mut state = null_mut();
                let status = unsafe { fmi2GetFMUstate(i.component, &mut state) };
                unsafe { fmi2FreeFMUstate(i.component, &mut state) };
                status
            },
            &STATES,
        ),
        (
            "fmi2SetDebugLogging",
            |i, _| unsafe { fmi2SetDebugLogging(i.component, 0, 0, null()) },
            &STATES,
        ),
        // with nvr = 0 only the state decides
        (
            "fmi2GetBoolean",
            |i, _| unsafe { fmi2GetBoolean(i.component, null(), 0, null_mut()) },
            &[InitializationMode, StepComplete, Terminated, Error],
        ),
        (
            "fmi2GetString",
            |i, _| unsafe { fmi2GetString(i.component, null(), 0, null_mut()) },
            &[InitializationMode, StepComplete, Terminated, Error],
        ),
        (
            "fmi2SetInteger",
            |i, _| unsafe { fmi2SetInteger(i.component, null(), 0, null()) },
            &[Instantiated, InitializationMode, StepComplete],
        ),
        (
            "fmi2SetBoolean",
            |i, _| unsafe { fmi2SetBoolean(i.component, null(), 0, null()) },
            &[Instantiated, InitializationMode, StepComplete],
        ),
        (
            "fmi2SetString",
            |i, _| unsafe { fmi2SetString(i.component, null(), 0, null()) },
            &[Instantiated, InitializationMode, StepComplete],
        ),
        (
            "fmi2GetStatus",
            |i, _| unsafe { fmi2GetStatus(i.component, 0, &mut 0) },
            &[StepComplete, Terminated],
        ),
        (
            "fmi2GetBooleanStatus",
            |i, _| unsafe { fmi2GetBooleanStatus(i.component, 3, &mut 0) },
            &[StepComplete, Terminated],
        ),
        (
            "fmi2FreeFMUstate",
            |i, _| unsafe { fmi2FreeFMUstate(i.component, &mut null_mut()) },
            &STATES,
        ),
        (
            "fmi2SetFMUstate",
            |i, _| {
                let mut state = null_mut();
                unsafe { fmi2GetFMUstate(i.component, &mut state) };
                let status = unsafe { fmi2SetFMUstate(i.component, state) };
                unsafe { fmi2FreeFMUstate(i.component, &mut state) };
                status
            },
            &STATES,
        ),
        (
            "fmi2SerializedFMUstateSize and fmi2SerializeFMUstate",
            |i, _| {
                let mut state = null_mut();
                unsafe { fmi2GetFMUstate(i.component, &mut state) };
                let mut size = 0;
                let mut status =
                    unsafe { fmi2SerializedFMUstateSize(i.component, state, &mut size) };
                let mut bytes = vec![0u8; size];
                if status == OK {
                    status = unsafe {
                        fmi2SerializeFMUstate(i.component, state, bytes.as_mut_ptr(), size)
                    };
                }
                if status == OK {
                    let mut copy = null_mut();
                    status = unsafe {
                        fmi2DeSerializeFMUstate(i.component, bytes.as_ptr(), size, &mut copy)
                    };
                    unsafe { fmi2FreeFMUstate(i.component, &mut copy) };
                }
                unsafe { fmi2FreeFMUstate(i.component, &mut state) };
                status
            },
            &STATES,
        ),
    ]
}

fn every_call_in_every_state(cases: &mut Cases, host: &Host, model: &Model, standard: Standard) {
    let table = match standard {
        Standard::Fmi2 => fmi2_state_table(),
        Standard::Fmi3 => fmi3_state_table(),
    };
    for (function, call, allowed) in table {
        for state in STATES {
            let instance = instance_in(host, model, state, standard);
            let expected = if allowed.contains(&state) { OK } else { ERROR };
            let label = format!("{} {function} in {state:?}", model.identifier);
            let status = call(&instance, model);
            cases.check(
                host,
                "victim",
                &label,
                status,
                expected,
                "illegal call sequence",
            );
        }
    }
}

fn fmi2_instantiation(cases: &mut Cases, host: &Host, model: &Model) {
    let check_null =
        |cases: &mut Cases, label: &str, component: *mut c_void, instance: &str, needle: &str| {
            assert!(component.is_null(), "{label}");
            cases.check(host, instance, label, ERROR, ERROR, needle);
        };
    check_null(
        cases,
        "wrong GUID",
        host.instantiate_raw(Standard::Fmi2, Some("bad"), "{wrong}", false),
        "bad",
        "fmuGUID",
    );
    let foreign = model.guid.replace(|c: char| c.is_ascii_digit(), "0");
    check_null(
        cases,
        "near GUID",
        host.instantiate_raw(Standard::Fmi2, Some("bad"), &foreign, false),
        "bad",
        "matches none",
    );
    check_null(
        cases,
        "NULL name",
        host.instantiate_raw(Standard::Fmi2, None, &model.guid, false),
        "",
        "instanceName",
    );
    check_null(
        cases,
        "empty name",
        host.instantiate_raw(Standard::Fmi2, Some(""), &model.guid, false),
        "",
        "instanceName",
    );
    let guid = CString::new(model.guid.clone()).unwrap();
    let callbacks = host.callbacks();
    for fmu_type in [0, 2, -1] {
        let component = unsafe {
            fmi2Instantiate(
                c"t".as_ptr(),
                fmu_type,
                guid.as_ptr(),
                null(),
                callbacks,
                0,
                0,
            )
        };
        check_null(
            cases,
            &format!("fmuType {fmu_type}"),
            component,
            "t",
            "co-simulation",
        );
    }
    let component = unsafe { fmi2Instantiate(c"g".as_ptr(), 1, null(), null(), callbacks, 0, 0) };
    check_null(cases, "NULL GUID", component, "g", "fmuGUID is NULL");
    // no callbacks, or no logger: nothing to report through, so only the NULL result
    let component =
        unsafe { fmi2Instantiate(c"n".as_ptr(), 1, guid.as_ptr(), null(), null(), 0, 0) };
    assert!(component.is_null());
    cases.count += 1;
    let silent = host.callbacks_without_logger();
    let component = unsafe {
        fmi2Instantiate(
            c"n".as_ptr(),
            1,
            guid.as_ptr(),
            null(),
            &silent as *const common::Callbacks as *const CallbackFunctions,
            0,
            0,
        )
    };
    assert!(component.is_null());
    cases.count += 1;
    // every form of resource location is accepted: this FMU needs no resources
    for location in [
        Some("file:///tmp/resources/"),
        Some("file:/tmp/resources"),
        Some("not a uri"),
        None,
    ] {
        let text = location.map(|l| CString::new(l).unwrap());
        let component = unsafe {
            fmi2Instantiate(
                c"r".as_ptr(),
                1,
                guid.as_ptr(),
                text.as_ref().map_or(null(), |t| t.as_ptr()),
                callbacks,
                0,
                0,
            )
        };
        assert!(!component.is_null(), "resource location {location:?}");
        assert_eq!(
            unsafe { fmi2SetupExperiment(component, 0, 0.0, 0.0, 0, 0.0) },
            OK
        );
        unsafe { fmi2FreeInstance(component) };
        cases.count += 1;
    }
}

/// Every function that takes a component, with NULL for it.
fn fmi2_null_component(cases: &mut Cases, host: &Host) {
    let c = null_mut();
    let mut real = 0.0;
    let mut integer = 0;
    let mut text: *const c_char = null();
    let mut state = null_mut();
    let mut size = 0usize;
    let vr = 0u32;
    let calls: Vec<(&str, c_int)> = unsafe {
        vec![
            ("fmi2SetDebugLogging", fmi2SetDebugLogging(c, 1, 0, null())),
            (
                "fmi2SetupExperiment",
                fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            ),
            (
                "fmi2EnterInitializationMode",
                fmi2EnterInitializationMode(c),
            ),
            ("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c)),
            ("fmi2Terminate", fmi2Terminate(c)),
            ("fmi2Reset", fmi2Reset(c)),
            ("fmi2GetReal", fmi2GetReal(c, &vr, 1, &mut real)),
            ("fmi2GetInteger", fmi2GetInteger(c, &vr, 1, &mut integer)),
            ("fmi2GetBoolean", fmi2GetBoolean(c, &vr, 1, &mut integer)),
            ("fmi2GetString", fmi2GetString(c, &vr, 1, &mut text)),
            ("fmi2SetReal", fmi2SetReal(c, &vr, 1, &real)),
            ("fmi2SetInteger", fmi2SetInteger(c, &vr, 1, &integer)),
            ("fmi2SetBoolean", fmi2SetBoolean(c, &vr, 1, &integer)),
            ("fmi2SetString", fmi2SetString(c, &vr, 1, &text)),
            ("fmi2GetFMUstate", fmi2GetFMUstate(c, &mut state)),
            ("fmi2SetFMUstate", fmi2SetFMUstate(c, state)),
            ("fmi2FreeFMUstate", fmi2FreeFMUstate(c, &mut state)),
            (
                "fmi2SerializedFMUstateSize",
                fmi2SerializedFMUstateSize(c, state, &mut size),
            ),
            (
                "fmi2SerializeFMUstate",
                fmi2SerializeFMUstate(c, state, null_mut(), 0),
            ),
            (
                "fmi2DeSerializeFMUstate",
                fmi2DeSerializeFMUstate(c, null(), 0, &mut state),
            ),
            (
                "fmi2GetDirectionalDerivative",
                fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()),
            ),
            (
                "fmi2SetRealInputDerivatives",
                fmi2SetRealInputDerivatives(c, null(), 0, null(), null()),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut()),
            ),
            ("fmi2DoStep", fmi2DoStep(c, 0.0, 1e-3, 0)),
            ("fmi2CancelStep", fmi2CancelStep(c)),
            ("fmi2GetStatus", fmi2GetStatus(c, 0, &mut integer)),
            ("fmi2GetRealStatus", fmi2GetRealStatus(c, 2, &mut real)),
            (
                "fmi2GetIntegerStatus",
                fmi2GetIntegerStatus(c, 0, &mut integer),
            ),
            (
                "fmi2GetBooleanStatus",
                fmi2GetBooleanStatus(c, 3, &mut integer),
            ),
            ("fmi2GetStringStatus", fmi2GetStringStatus(c, 1, &mut text)),
        ]
    };
    for (function, status) in calls {
        cases.check_silent(host, &format!("{function}(NULL component)"), status);
    }
    unsafe { fmi2FreeInstance(null_mut()) };
    cases.count += 1;
}

fn fmi2_bad_arrays_and_references(cases: &mut Cases, host: &Host, model: &Model) {
    let instance = instance_in(host, model, State::StepComplete, Standard::Fmi2);
    let c = instance.component;
    let mut real = [0.0];
    let mut integer = [0];
    let mut text = [null::<c_char>()];
    let vr = [model.vr(model.real_input())];
    let unknown = [4096u32];
    // the same four cases for every getter and setter; `$null` makes the value array NULL
    macro_rules! array_cases {
        ($name:literal, $f:ident, $values:expr, $null:path) => {{
            let status = unsafe { $f(c, null(), 1, $values) };
            let label = concat!($name, " vr NULL");
            cases.check(host, "victim", label, status, ERROR, "NULL with nvr = 1");
            let status = unsafe { $f(c, vr.as_ptr(), 1, $null()) };
            let label = concat!($name, " value NULL");
            cases.check(host, "victim", label, status, ERROR, "NULL with nvr = 1");
            let status = unsafe { $f(c, null(), 0, $null()) };
            cases.check(host, "victim", concat!($name, " nvr 0"), status, OK, "");
            let status = unsafe { $f(c, unknown.as_ptr(), 1, $values) };
            let label = concat!($name, " unknown vr");
            cases.check(
                host,
                "victim",
                label,
                status,
                ERROR,
                "4096 is not the value reference",
            );
        }};
    }
    array_cases!("fmi2GetReal", fmi2GetReal, real.as_mut_ptr(), null_mut);
    array_cases!(
        "fmi2GetInteger",
        fmi2GetInteger,
        integer.as_mut_ptr(),
        null_mut
    );
    array_cases!(
        "fmi2GetBoolean",
        fmi2GetBoolean,
        integer.as_mut_ptr(),
        null_mut
    );
    array_cases!("fmi2GetString", fmi2GetString, text.as_mut_ptr(), null_mut);
    array_cases!("fmi2SetReal", fmi2SetReal, real.as_ptr(), null);
    array_cases!("fmi2SetInteger", fmi2SetInteger, integer.as_ptr(), null);
    array_cases!("fmi2SetBoolean", fmi2SetBoolean, integer.as_ptr(), null);
    array_cases!("fmi2SetString", fmi2SetString, text.as_ptr(), null);
    // a valid reference of another type
    let status = unsafe { fmi2GetInteger(c, vr.as_ptr(), 1, integer.as_mut_ptr()) };
    cases.check(
        host,
        "victim",
        "Real reference read as Integer",
        status,
        ERROR,
        "not the value reference of a Integer",
    );
    // time, outputs and fixed parameters cannot be set after initialization
    let fixed = model.fixed_parameter();
    let output = model.output();
    for (name, needle) in [
        ("time", "independent variable"),
        (output, "output"),
        (fixed, "fixed parameter"),
    ] {
        let status = instance.set_real(name, 1.0);
        cases.check(
            host,
            "victim",
            &format!("set {name}"),
            status,
            ERROR,
            needle,
        );
    }
    // non-finite inputs
    let input = model.real_input();
    for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let status = instance.set_real(input, value);
        cases.check(
            host,
            "victim",
            &format!("{input} = {value}"),
            status,
            ERROR,
            "not a finite number",
        );
    }
    // out-of-range integers
    let integer_input = model.integer_input();
    for value in [0, model.integer_input_max() + 1, i32::MIN, i32::MAX] {
        let status = instance.set_integer(integer_input, value);
        cases.check(
            host,
            "victim",
            &format!("{integer_input} = {value}"),
            status,
            ERROR,
            "outside its declared range",
        );
    }
    // within the declared range, but beyond the modes in use (n_modes = 2)
    let status = instance.set_integer(integer_input, 3);
    cases.check(
        host,
        "victim",
        &format!("{integer_input} = 3"),
        status,
        ERROR,
        "is not a mode in use",
    );
    // logging: unknown categories, NULL category arrays
    let unknown_category = [c"logNothing".as_ptr()];
    let status = unsafe { fmi2SetDebugLogging(c, 1, 1, unknown_category.as_ptr()) };
    cases.check(
        host,
        "victim",
        "unknown category",
        status,
        ERROR,
        "unknown log category",
    );
    let status = unsafe { fmi2SetDebugLogging(c, 1, 2, null()) };
    cases.check(
        host,
        "victim",
        "NULL categories",
        status,
        ERROR,
        "categories is NULL",
    );
    // functions the model description declares unsupported
    type Unsupported = fn(*mut c_void) -> c_int;
    let unsupported: [(&str, Unsupported); 4] = [
        ("directional derivative", |c| unsafe {
            fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut())
        }),
        ("input derivatives", |c| unsafe {
            fmi2SetRealInputDerivatives(c, null(), 0, null(), null())
        }),
        ("output derivatives", |c| unsafe {
            fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut())
        }),
        ("cancel step", |c| unsafe { fmi2CancelStep(c) }),
    ];
    for (label, call) in unsupported {
        cases.check(host, "victim", label, call(c), ERROR, "fmi2");
    }
    // status kinds that a synchronous slave does not provide
    let mut integer_status = 0;
    let status = unsafe { fmi2GetIntegerStatus(c, 0, &mut integer_status) };
    cases.check(host, "victim", "integer status", status, DISCARD, "");
    let status = unsafe { fmi2GetStatus(c, 1, &mut integer_status) };
    cases.check(
        host,
        "victim",
        "pending status as fmi2Status",
        status,
        DISCARD,
        "",
    );
    let status = unsafe { fmi2GetRealStatus(c, 2, null_mut()) };
    cases.check(
        host,
        "victim",
        "status into NULL",
        status,
        ERROR,
        "value is NULL",
    );
}

fn bad_steps_and_times(cases: &mut Cases, host: &Host, model: &Model, standard: Standard) {
    let instance = instance_in(host, model, State::StepComplete, standard);
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY, -f64::INFINITY] {
        cases.check(
            host,
            "victim",
            &format!("h = {h}"),
            instance.step(0.0, h),
            ERROR,
            "communicationStepSize",
        );
    }
    for t in [1e-3, -1e-3, f64::NAN, 5.0] {
        cases.check(
            host,
            "victim",
            &format!("t = {t}"),
            instance.step(t, 1e-3),
            ERROR,
            "does not match",
        );
    }
    cases.check(
        host,
        "victim",
        "t with noise",
        instance.step(1e-15, 1e-3),
        OK,
        "",
    );
    cases.check(
        host,
        "victim",
        "past stop",
        instance.step(1e-3, 10.0),
        ERROR,
        "past the stop time",
    );
    cases.check(
        host,
        "victim",
        "to stop",
        instance.step(1e-3, 10.0 - 1e-3),
        OK,
        "",
    );
    // the experiment's times: FMI 3.0 checks them when initialization is entered
    for (start, stop) in [
        (f64::NAN, Some(1.0)),
        (0.0, Some(-1.0)),
        (0.0, Some(f64::INFINITY)),
        (f64::INFINITY, None),
    ] {
        let fresh = host.instantiate_in(standard, model, "victim");
        let label = format!("experiment {start} {stop:?}");
        let status = match standard {
            Standard::Fmi2 => fresh.setup(start, stop),
            Standard::Fmi3 => {
                assert_eq!(fresh.setup(start, stop), OK);
                fresh.enter_initialization()
            }
        };
        let function = fresh.function(match standard {
            Standard::Fmi2 => "fmi2SetupExperiment",
            Standard::Fmi3 => "fmi2EnterInitializationMode",
        });
        cases.check(host, "victim", &label, status, ERROR, &function);
    }
}

fn bad_parameters(cases: &mut Cases, host: &Host, model: &Model, standard: Standard) {
    let facts = model.facts();
    let single = facts.invalid_parameters.iter().map(std::slice::from_ref);
    for settings in single.chain(facts.invalid_combinations.iter().copied()) {
        let instance = host.instantiate_in(standard, model, "victim");
        assert_eq!(instance.setup(0.0, None), OK);
        for &(name, value) in settings {
            assert_eq!(instance.set_real(name, value), OK);
        }
        assert_eq!(instance.enter_initialization(), OK);
        // the message names the first value set
        let (name, value) = settings[0];
        let needle = format!("{name} = {value:?}");
        cases.check(
            host,
            "victim",
            &needle,
            instance.exit_initialization(),
            ERROR,
            &needle,
        );
    }
}

/// After a numerical fault the FMU refuses to go on, never hands out a NaN as a valid
/// output, and still answers for what is finite.
fn numerical_faults(cases: &mut Cases, host: &Host, model: &Model, standard: Standard) {
    let instance = instance_in(host, model, State::Error, standard);
    if model.identifier != "SmcDoController" {
        // the plant (alone or in the loop) kept its last good state: theta is readable
        let output = model.output();
        let (status, theta) = instance.try_real(output);
        cases.check(
            host,
            "victim",
            &format!("{output} after the fault"),
            status,
            OK,
            "",
        );
        assert!(theta.is_finite());
    } else {
        let (status, _) = instance.try_real("u");
        cases.check(
            host,
            "victim",
            "controller u after the fault",
            status,
            ERROR,
            "u = NaN",
        );
        let (status, f_hat) = instance.try_real("f_hat");
        cases.check(
            host,
            "victim",
            "controller f_hat after the fault",
            status,
            OK,
            "",
        );
        assert!(f_hat.is_finite());
        // a gain so large that u overflows: the step is refused and names the output
        let tuned = instance_in(host, model, State::StepComplete, standard);
        assert_eq!(tuned.set_real("c", 1e308), OK);
        assert_eq!(tuned.set_real("omega", -1e10), OK);
        cases.check(
            host,
            "victim",
            "huge gain",
            tuned.step(0.0, 1e-3),
            ERROR,
            "not finite",
        );
        // legal values whose product overflows: refused at once, not spun on
        let stiff = host.instantiate_in(standard, model, "victim");
        assert_eq!(stiff.set_real("k2", 1e300), OK);
        stiff.initialize(0.0, None);
        let status = stiff.step(0.0, 1e10);
        cases.check(host, "victim", "k2 h overflows", status, ERROR, "overflows");
    }
    let status = instance.step(1.0, 1e-3);
    cases.check(
        host,
        "victim",
        "a step after the fault",
        status,
        ERROR,
        "illegal call sequence",
    );
}

fn fmu_state_misuse(cases: &mut Cases, host: &Host, model: &Model, standard: Standard) {
    let instance = instance_in(host, model, State::StepComplete, standard);
    let argument = match standard {
        Standard::Fmi2 => "FMUstate is NULL",
        Standard::Fmi3 => "FMUState is NULL",
    };
    type Misuse = fn(&Instance) -> c_int;
    let checks: [(&str, Misuse, &str); 6] = [
        ("get into NULL", |i| i.get_state_into(null_mut()), argument),
        ("set NULL", |i| i.set_state(null_mut()), argument),
        ("free NULL", |i| i.free_state_at(null_mut()), argument),
        (
            "size of NULL",
            |i| i.serialized_size(null_mut(), &mut 0),
            "NULL",
        ),
        (
            "serialize NULL",
            |i| i.serialize_into(null_mut(), null_mut(), 4),
            "NULL",
        ),
        (
            "deserialize NULL",
            |i| i.deserialize_raw(null(), 4, &mut null_mut()),
            "NULL",
        ),
    ];
    for (label, misuse, needle) in checks {
        cases.check(host, "victim", label, misuse(&instance), ERROR, needle);
    }
    let state = instance.get_state();
    let bytes = instance.serialize(state);
    let mut short = vec![0u8; bytes.len() - 1];
    let status = instance.serialize_into(state, short.as_mut_ptr(), short.len());
    cases.check(host, "victim", "buffer too small", status, ERROR, "takes");
    let mut newer = bytes.clone();
    newer[8] = 2;
    cases.check(
        host,
        "victim",
        "other format version",
        instance.deserialize(&newer).0,
        ERROR,
        "format version 2",
    );
    cases.check(
        host,
        "victim",
        "empty",
        instance.deserialize(&[]).0,
        ERROR,
        "empty",
    );
    let zeros = vec![0u8; bytes.len()];
    cases.check(
        host,
        "victim",
        "zeros",
        instance.deserialize(&zeros).0,
        ERROR,
        "magic",
    );
    // a state of the same model taken through the other standard
    let other = match standard {
        Standard::Fmi2 => Standard::Fmi3,
        Standard::Fmi3 => Standard::Fmi2,
    };
    let foreign = instance_in(host, model, State::StepComplete, other);
    let foreign_state = foreign.get_state();
    let foreign_bytes = foreign.serialize(foreign_state);
    cases.check(
        host,
        "victim",
        "serialized through the other standard",
        instance.deserialize(&foreign_bytes).0,
        ERROR,
        "saved by another model",
    );
    cases.check(
        host,
        "victim",
        "taken through the other standard",
        instance.set_state(foreign_state),
        ERROR,
        "belongs to",
    );
    foreign.free_state(foreign_state);
    instance.free_state(state);
}

/// Runs a group on every model and checks that it ran cases.
fn for_every_model(group: impl Fn(&mut Cases, &Host, &Model)) {
    let host = Host::new();
    let mut cases = Cases { count: 0 };
    for model in Model::all() {
        group(&mut cases, &host, &model);
    }
    assert!(cases.count > 0);
}

/// One test per group and standard.
macro_rules! groups {
    ($($test:ident: $group:ident, $standard:ident;)+) => {
        $(
            #[test]
            fn $test() {
                for_every_model(|cases, host, model| {
                    $group(cases, host, model, Standard::$standard)
                });
            }
        )+
    };
}

groups! {
    fmi2_every_call_in_every_state: every_call_in_every_state, Fmi2;
    fmi3_every_call_in_every_state: every_call_in_every_state, Fmi3;
    fmi2_bad_steps_and_times: bad_steps_and_times, Fmi2;
    fmi3_bad_steps_and_times: bad_steps_and_times, Fmi3;
    fmi2_bad_parameters: bad_parameters, Fmi2;
    fmi3_bad_parameters: bad_parameters, Fmi3;
    fmi2_numerical_faults: numerical_faults, Fmi2;
    fmi3_numerical_faults: numerical_faults, Fmi3;
    fmi2_fmu_state_misuse: fmu_state_misuse, Fmi2;
    fmi3_fmu_state_misuse: fmu_state_misuse, Fmi3;
}

#[test]
fn fmi2_instantiation_refusals() {
    for_every_model(fmi2_instantiation);
}

#[test]
fn fmi3_instantiation_refusals() {
    for_every_model(fmi3_instantiation);
}

#[test]
fn fmi2_null_component_on_every_function() {
    let host = Host::new();
    let mut cases = Cases { count: 0 };
    fmi2_null_component(&mut cases, &host);
    assert!(cases.count > 0);
}

#[test]
fn fmi3_null_instance_on_every_function() {
    let host = Host::new();
    let mut cases = Cases { count: 0 };
    fmi3_null_instance(&mut cases, &host);
    assert!(cases.count > 0);
}

#[test]
fn fmi2_bad_arrays_references_and_values() {
    for_every_model(fmi2_bad_arrays_and_references);
}

#[test]
fn fmi3_bad_arrays_references_and_values() {
    for_every_model(fmi3_bad_arrays_and_references);
}
