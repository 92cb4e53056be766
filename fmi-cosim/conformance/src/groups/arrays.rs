//! The getters and setters misused: NULL arrays with `nvr > 0`, empty calls, unknown and
//! mistyped value references, FMI 3.0's `nValues` apart from `nvr`; time, outputs and fixed
//! parameters set after initialization; non-finite Reals and out-of-range Integers; bad log
//! categories; and the functions the description says the FMU does not provide.

// This module plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use super::setup::{instance_in, State, NAME};
use crate::cases::Cases;
use crate::host::{Host, Instance, DISCARD, ERROR, OK};
use crate::model::Model;
use crate::standard::Standard;
use crate::subject::Subject;
use fmi_description::{Causality, Kind};
use std::ffi::{c_char, c_void};
use std::ptr::{null, null_mut};

/// A reference that no variable of any model here has.
const UNKNOWN: u32 = 4096;

/// A Real variable other than time, to read.
fn real_variable(model: &Model) -> Option<u32> {
    model
        .variables()
        .iter()
        .find(|v| v.kind == Kind::Real && v.causality != Causality::Independent)
        .map(|v| v.value_reference)
}

/// Time, an output and a fixed parameter cannot be set after initialization.
fn frozen_variables(cases: &mut Cases, host: &Host, model: &Model, instance: &Instance) {
    let time = model
        .fmi2
        .time()
        .map(|v| v.name.clone())
        .unwrap_or_default();
    let mut frozen = vec![(time, "independent variable")];
    match model.output() {
        Some(output) => frozen.push((output.to_owned(), "output")),
        None => cases.skip(format!("{}: no Real output to set", model.identifier)),
    }
    match model.fixed_parameter() {
        Some(fixed) => frozen.push((fixed.name.clone(), "fixed parameter")),
        None => cases.skip(format!("{}: no fixed parameter to set", model.identifier)),
    }
    for (name, needle) in frozen {
        let status = instance.set_number(&name, 1.0);
        cases.check(host, NAME, &format!("set {name}"), status, ERROR, needle);
    }
}

/// Non-finite Reals and out-of-range Integers refused, the value kept.
fn inadmissible_values(cases: &mut Cases, host: &Host, model: &Model, instance: &Instance) {
    match model.real_input() {
        Some(input) => {
            let before = instance.real(input);
            for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let status = instance.set_real(input, value);
                let label = format!("{input} = {value}");
                cases.check(host, NAME, &label, status, ERROR, "not a finite number");
            }
            assert_eq!(
                instance.real(input).to_bits(),
                before.to_bits(),
                "{input} kept"
            );
        }
        None => cases.skip(format!("{}: no Real input", model.identifier)),
    }
    match model.integer_input() {
        Some((input, min, max)) => {
            let outside = [
                min.checked_sub(1),
                max.checked_add(1),
                Some(i32::MIN),
                Some(i32::MAX),
            ];
            for value in outside
                .into_iter()
                .flatten()
                .filter(|v| !(min..=max).contains(v))
            {
                let status = instance.set_integer(input, value);
                let label = format!("{input} = {value}");
                cases.check(
                    host,
                    NAME,
                    &label,
                    status,
                    ERROR,
                    "outside its declared range",
                );
            }
        }
        None => cases.skip(format!(
            "{}: no Integer input with a declared range",
            model.identifier
        )),
    }
}

pub fn fmi2_bad_arrays(subject: &Subject, cases: &mut Cases) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let Some(real) = real_variable(model) else {
            cases.skip(format!("{}: no Real variable", model.identifier));
            return;
        };
        let instance = instance_in(host, model, State::StepComplete, Standard::Fmi2)
            .expect("Step Mode is always reached");
        let f = host.fmi2();
        let c = instance.component;
        let mut reals = [0.0];
        let mut integers = [0];
        let mut texts = [null::<c_char>()];
        let vr = [real];
        let unknown = [UNKNOWN];
        // the same four cases for every getter and setter; `$null` makes the value array NULL
        macro_rules! array_cases {
            ($function:ident, $values:expr, $null:path) => {{
                let name = stringify!($function);
                let status = unsafe { (f.$function)(c, null(), 1, $values) };
                cases.check(
                    host,
                    NAME,
                    &format!("{name} vr NULL"),
                    status,
                    ERROR,
                    "NULL with nvr = 1",
                );
                let status = unsafe { (f.$function)(c, vr.as_ptr(), 1, $null()) };
                cases.check(
                    host,
                    NAME,
                    &format!("{name} value NULL"),
                    status,
                    ERROR,
                    "NULL with nvr = 1",
                );
                let status = unsafe { (f.$function)(c, null(), 0, $null()) };
                cases.check(host, NAME, &format!("{name} nvr 0"), status, OK, "");
                let status = unsafe { (f.$function)(c, unknown.as_ptr(), 1, $values) };
                let needle = format!("{UNKNOWN} is not the value reference");
                cases.check(
                    host,
                    NAME,
                    &format!("{name} unknown vr"),
                    status,
                    ERROR,
                    &needle,
                );
            }};
        }
        array_cases!(fmi2GetReal, reals.as_mut_ptr(), null_mut);
        array_cases!(fmi2GetInteger, integers.as_mut_ptr(), null_mut);
        array_cases!(fmi2GetBoolean, integers.as_mut_ptr(), null_mut);
        array_cases!(fmi2GetString, texts.as_mut_ptr(), null_mut);
        array_cases!(fmi2SetReal, reals.as_ptr(), null);
        array_cases!(fmi2SetInteger, integers.as_ptr(), null);
        array_cases!(fmi2SetBoolean, integers.as_ptr(), null);
        array_cases!(fmi2SetString, texts.as_ptr(), null);
        // a valid reference of another type
        let status = unsafe { (f.fmi2GetInteger)(c, vr.as_ptr(), 1, integers.as_mut_ptr()) };
        let needle = refused_as("Integer");
        cases.check(
            host,
            NAME,
            "Real reference read as Integer",
            status,
            ERROR,
            &needle,
        );
        frozen_variables(cases, host, model, &instance);
        inadmissible_values(cases, host, model, &instance);
        // logging: unknown categories, NULL category arrays
        let unknown_category = [c"logNothing".as_ptr()];
        let status = unsafe { (f.fmi2SetDebugLogging)(c, 1, 1, unknown_category.as_ptr()) };
        cases.check(
            host,
            NAME,
            "unknown category",
            status,
            ERROR,
            "unknown log category",
        );
        let status = unsafe { (f.fmi2SetDebugLogging)(c, 1, 2, null()) };
        cases.check(
            host,
            NAME,
            "NULL categories",
            status,
            ERROR,
            "categories is NULL",
        );
        // what the description declares the FMU does not provide
        let capabilities = &model.fmi2.co_simulation;
        type Unsupported = fn(&Host, *mut c_void) -> u32;
        let unsupported: [(&str, bool, Unsupported); 4] = [
            (
                "directional derivative",
                !capabilities.provides_directional_derivatives,
                |h, c| unsafe {
                    (h.fmi2().fmi2GetDirectionalDerivative)(
                        c,
                        null(),
                        0,
                        null(),
                        0,
                        null(),
                        null_mut(),
                    )
                },
            ),
            (
                "input derivatives",
                !capabilities.can_interpolate_inputs,
                |h, c| unsafe {
                    (h.fmi2().fmi2SetRealInputDerivatives)(c, null(), 0, null(), null())
                },
            ),
            (
                "output derivatives",
                capabilities.max_output_derivative_order == 0,
                |h, c| unsafe {
                    (h.fmi2().fmi2GetRealOutputDerivatives)(c, null(), 0, null(), null_mut())
                },
            ),
            (
                "cancel step",
                !capabilities.can_run_asynchronously,
                |h, c| unsafe { (h.fmi2().fmi2CancelStep)(c) },
            ),
        ];
        for (label, declared_absent, call) in unsupported {
            if declared_absent {
                cases.check(host, NAME, label, call(host, c), ERROR, "fmi2");
            }
        }
        // status kinds that a synchronous slave does not provide
        let mut integer_status = 0;
        let status = unsafe { (f.fmi2GetIntegerStatus)(c, 0, &mut integer_status) };
        cases.check(host, NAME, "integer status", status, DISCARD, "");
        let mut pending = 0;
        let status = unsafe { (f.fmi2GetStatus)(c, 1, &mut pending) };
        cases.check(
            host,
            NAME,
            "pending status as fmi2Status",
            status,
            DISCARD,
            "",
        );
        let status = unsafe { (f.fmi2GetRealStatus)(c, 2, null_mut()) };
        cases.check(
            host,
            NAME,
            "status into NULL",
            status,
            ERROR,
            "value is NULL",
        );
        // still stepping after all that
        assert_eq!(instance.step(0.0, 1e-3), OK, "{:?}", host.lines());
    });
}

pub fn fmi3_bad_arrays(subject: &Subject, cases: &mut Cases) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let Some(real) = real_variable(model) else {
            cases.skip(format!("{}: no Real variable", model.identifier));
            return;
        };
        let instance = instance_in(host, model, State::StepComplete, Standard::Fmi3)
            .expect("Step Mode is always reached");
        let f = host.fmi3();
        let i = instance.component;
        let vr = [real];
        let two = [real, real];
        let unknown = [UNKNOWN];
        let (mut reals, mut int32s, mut int64s, mut flags) =
            ([0.0; 2], [0i32; 2], [0i64; 2], [false; 2]);
        // NULL arrays, an empty call, an unknown reference, and nValues apart from nvr
        macro_rules! array_cases {
            ($function:ident, $values:expr, $null:path) => {{
                let name = stringify!($function);
                let status = unsafe { (f.$function)(i, null(), 1, $values, 1) };
                cases.check(host, "", &format!("{name} vr NULL"), status, ERROR, "NULL");
                let status = unsafe { (f.$function)(i, vr.as_ptr(), 1, $null(), 1) };
                cases.check(
                    host,
                    "",
                    &format!("{name} values NULL"),
                    status,
                    ERROR,
                    "NULL",
                );
                let status = unsafe { (f.$function)(i, null(), 0, $null(), 0) };
                cases.check(host, "", &format!("{name} nvr 0"), status, OK, "");
                let status = unsafe { (f.$function)(i, unknown.as_ptr(), 1, $values, 1) };
                let needle = format!("{UNKNOWN} is not the value reference");
                cases.check(
                    host,
                    "",
                    &format!("{name} unknown vr"),
                    status,
                    ERROR,
                    &needle,
                );
                let status = unsafe { (f.$function)(i, two.as_ptr(), 2, $values, 1) };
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
        array_cases!(fmi3GetFloat64, reals.as_mut_ptr(), null_mut);
        array_cases!(fmi3GetInt32, int32s.as_mut_ptr(), null_mut);
        array_cases!(fmi3GetInt64, int64s.as_mut_ptr(), null_mut);
        array_cases!(fmi3GetBoolean, flags.as_mut_ptr(), null_mut);
        array_cases!(fmi3SetFloat64, reals.as_ptr(), null);
        array_cases!(fmi3SetInt32, int32s.as_ptr(), null);
        array_cases!(fmi3SetInt64, int64s.as_ptr(), null);
        array_cases!(fmi3SetBoolean, flags.as_ptr(), null);
        // a valid reference of another type, and the types no model here has
        let status = unsafe { (f.fmi3GetInt32)(i, vr.as_ptr(), 1, int32s.as_mut_ptr(), 1) };
        let needle = refused_as("Int32");
        cases.check(host, "", "Float64 read as Int32", status, ERROR, &needle);
        type Absent = fn(&Host, *mut c_void, &u32) -> u32;
        let absent: [(&str, Absent); 5] = [
            ("Float32", |h, i, vr| unsafe {
                (h.fmi3().fmi3GetFloat32)(i, vr, 1, null_mut(), 1)
            }),
            ("UInt8", |h, i, vr| unsafe {
                (h.fmi3().fmi3SetUInt8)(i, vr, 1, null(), 1)
            }),
            ("String", |h, i, vr| unsafe {
                (h.fmi3().fmi3GetString)(i, vr, 1, null_mut(), 1)
            }),
            ("Binary", |h, i, vr| unsafe {
                (h.fmi3().fmi3GetBinary)(i, vr, 1, null_mut(), null_mut(), 1)
            }),
            ("Clock", |h, i, vr| unsafe {
                (h.fmi3().fmi3SetClock)(i, vr, 1, null())
            }),
        ];
        for (type_name, call) in absent {
            let needle = refused_as(type_name);
            cases.check(host, "", type_name, call(host, i, &vr[0]), ERROR, &needle);
        }
        // an Enumeration is an Int64 in FMI 3.0, never an Int32, within its items
        match model.enumeration() {
            Some(variable) => {
                let name = variable.name.as_str();
                let enumeration = [variable.value_reference];
                let status =
                    unsafe { (f.fmi3GetInt32)(i, enumeration.as_ptr(), 1, int32s.as_mut_ptr(), 1) };
                cases.check(host, "", "Enumeration as Int32", status, ERROR, "Int32");
                let status =
                    unsafe { (f.fmi3GetInt64)(i, enumeration.as_ptr(), 1, int64s.as_mut_ptr(), 1) };
                cases.check(host, "", "Enumeration as Int64", status, OK, "");
                let items: Vec<i64> = model
                    .fmi2
                    .items(variable)
                    .iter()
                    .map(|item| item.value)
                    .collect();
                let low = items.iter().min().copied().unwrap_or(0);
                let high = items.iter().max().copied().unwrap_or(0);
                for value in [low - 1, high + 1, i64::from(i32::MAX) + 1, i64::MIN] {
                    let status = unsafe { (f.fmi3SetInt64)(i, enumeration.as_ptr(), 1, &value, 1) };
                    cases.check(host, "", &format!("{name} = {value}"), status, ERROR, name);
                }
            }
            None => cases.skip(format!("{}: no Enumeration to set", model.identifier)),
        }
        // and an Int32 is no Int64
        if let Some((name, _, _)) = model.integer_input() {
            let integer = [model.vr(name)];
            let status =
                unsafe { (f.fmi3GetInt64)(i, integer.as_ptr(), 1, int64s.as_mut_ptr(), 1) };
            cases.check(host, "", "Int32 as Int64", status, ERROR, "Int64");
        }
        frozen_variables(cases, host, model, &instance);
        inadmissible_values(cases, host, model, &instance);
        // a step's results need somewhere to go
        let (mut flag, mut time) = (false, 0.0);
        let status = unsafe {
            (f.fmi3DoStep)(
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
            (f.fmi3DoStep)(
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
        let capabilities = &model.fmi3.co_simulation;
        type Unsupported = fn(&Host, *mut c_void) -> u32;
        let unsupported: [(&str, bool, Unsupported); 6] = [
            ("event mode", !capabilities.has_event_mode, |h, i| unsafe {
                (h.fmi3().fmi3EnterEventMode)(i)
            }),
            ("configuration mode", true, |h, i| unsafe {
                (h.fmi3().fmi3EnterConfigurationMode)(i)
            }),
            (
                "directional derivative",
                !capabilities.provides_directional_derivatives,
                |h, i| unsafe {
                    (h.fmi3().fmi3GetDirectionalDerivative)(
                        i,
                        null(),
                        0,
                        null(),
                        0,
                        null(),
                        0,
                        null_mut(),
                        0,
                    )
                },
            ),
            (
                "output derivatives",
                capabilities.max_output_derivative_order == 0,
                |h, i| unsafe {
                    (h.fmi3().fmi3GetOutputDerivatives)(i, null(), 0, null(), null_mut(), 0)
                },
            ),
            ("variable dependencies", true, |h, i| unsafe {
                (h.fmi3().fmi3GetNumberOfVariableDependencies)(i, 1, &mut 0)
            }),
            ("clocks", true, |h, i| unsafe {
                (h.fmi3().fmi3GetShiftDecimal)(i, null(), 0, null_mut())
            }),
        ];
        for (label, declared_absent, call) in unsupported {
            if declared_absent {
                cases.check(host, "", label, call(host, i), ERROR, "is not supported");
            }
        }
        // Model Exchange's functions on a co-simulation instance
        let status = unsafe { (f.fmi3SetTime)(i, 0.0) };
        cases.check(
            host,
            "",
            "fmi3SetTime on co-simulation",
            status,
            ERROR,
            "instantiated for co-simulation",
        );
        // still in Step Mode after all that
        assert_eq!(instance.step(0.0, 1e-3), OK, "{:?}", host.lines());
        let unknown_category = [c"logNothing".as_ptr()];
        let status = unsafe { (f.fmi3SetDebugLogging)(i, true, 1, unknown_category.as_ptr()) };
        cases.check(
            host,
            "",
            "unknown category",
            status,
            ERROR,
            "unknown log category",
        );
    });
}

/// The start of the refusal of a value reference that is not of `type_name`, in the layer's
/// English: "an Int32", "a Float64".
fn refused_as(type_name: &str) -> String {
    let article = if type_name.starts_with(['A', 'E', 'I', 'O']) {
        "an"
    } else {
        "a"
    };
    format!("not the value reference of {article} {type_name} variable")
}
