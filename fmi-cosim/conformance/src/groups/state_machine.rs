//! Every state-dependent call in each of five states, against each standard's own table of
//! allowed calls (FMI 2.0, section 4.2.4; FMI 3.0, sections 2.3 and 4.2.1).

// This module plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use super::setup::{instance_in, State, NAME, STATES};
use crate::cases::Cases;
use crate::host::{Instance, ERROR, OK};
use crate::model::Model;
use crate::standard::Standard;
use crate::subject::Subject;
use fmi_description::Kind;
use std::ptr::{null, null_mut};

type Call = fn(&Instance, &Model) -> u32;

/// The value reference of a variable of `kind` for a getter, and how many (none if the model
/// has none of that kind: an empty call, where only the state decides).
fn readable(model: &Model, kind: Kind) -> (u32, usize) {
    let readable = |v: &&fmi_description::Variable| {
        v.kind == kind && v.causality != fmi_description::Causality::Independent
    };
    match model.variables().iter().find(readable) {
        Some(variable) => (variable.value_reference, 1),
        None => (0, 0),
    }
}

const FMI2_GET: &[State] = &[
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
/// FMI 3.0 gets from instantiation on and in Terminated, where a failed step also ends.
const FMI3_GET: &[State] = &STATES;

fn fmi2_table() -> Vec<(&'static str, Call, &'static [State])> {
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
                let (vr, n) = readable(m, Kind::Real);
                unsafe { (i.host.fmi2().fmi2GetReal)(i.component, &vr, n, &mut 0.0) }
            },
            FMI2_GET,
        ),
        (
            "fmi2GetInteger",
            |i, m| {
                let (vr, n) = readable(m, Kind::Integer);
                unsafe { (i.host.fmi2().fmi2GetInteger)(i.component, &vr, n, &mut 0) }
            },
            FMI2_GET,
        ),
        (
            "fmi2GetBoolean",
            |i, m| {
                let (vr, n) = readable(m, Kind::Boolean);
                unsafe { (i.host.fmi2().fmi2GetBoolean)(i.component, &vr, n, &mut 0) }
            },
            FMI2_GET,
        ),
        (
            "fmi2SetReal",
            |i, m| match m.real_input() {
                Some(input) => i.set_real(input, 0.1),
                None => unsafe { (i.host.fmi2().fmi2SetReal)(i.component, null(), 0, null()) },
            },
            SET,
        ),
        (
            "fmi2GetRealStatus",
            |i, _| unsafe { (i.host.fmi2().fmi2GetRealStatus)(i.component, 2, &mut 0.0) },
            &[StepComplete, Terminated],
        ),
        ("fmi2Reset", |i, _| i.reset(), &STATES),
        (
            "fmi2GetFMUstate",
            |i, _| {
                let mut state = null_mut();
                let status = i.get_state_into(&mut state);
                i.free_state_at(&mut state);
                status
            },
            &STATES,
        ),
        (
            "fmi2SetDebugLogging",
            |i, _| i.set_debug_logging(false),
            &STATES,
        ),
        // with nvr = 0 only the state decides
        (
            "fmi2GetString",
            |i, _| unsafe { (i.host.fmi2().fmi2GetString)(i.component, null(), 0, null_mut()) },
            FMI2_GET,
        ),
        (
            "fmi2SetInteger",
            |i, _| unsafe { (i.host.fmi2().fmi2SetInteger)(i.component, null(), 0, null()) },
            SET,
        ),
        (
            "fmi2SetBoolean",
            |i, _| unsafe { (i.host.fmi2().fmi2SetBoolean)(i.component, null(), 0, null()) },
            SET,
        ),
        (
            "fmi2SetString",
            |i, _| unsafe { (i.host.fmi2().fmi2SetString)(i.component, null(), 0, null()) },
            SET,
        ),
        (
            "fmi2GetStatus",
            |i, _| unsafe { (i.host.fmi2().fmi2GetStatus)(i.component, 0, &mut 0) },
            &[StepComplete, Terminated],
        ),
        (
            "fmi2GetBooleanStatus",
            |i, _| unsafe { (i.host.fmi2().fmi2GetBooleanStatus)(i.component, 3, &mut 0) },
            &[StepComplete, Terminated],
        ),
        (
            "fmi2FreeFMUstate",
            |i, _| i.free_state_at(&mut null_mut()),
            &STATES,
        ),
        ("fmi2SetFMUstate", |i, _| state_set(i), &STATES),
        (
            "fmi2SerializedFMUstateSize, fmi2SerializeFMUstate and fmi2DeSerializeFMUstate",
            |i, _| state_through_bytes(i),
            &STATES,
        ),
    ]
}

fn fmi3_table() -> Vec<(&'static str, Call, &'static [State])> {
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
            |i, m| {
                let (vr, n) = readable(m, Kind::Real);
                unsafe { (i.host.fmi3().fmi3GetFloat64)(i.component, &vr, n, &mut 0.0, n) }
            },
            FMI3_GET,
        ),
        (
            "fmi3GetInt32",
            |i, m| {
                let (vr, n) = readable(m, Kind::Integer);
                unsafe { (i.host.fmi3().fmi3GetInt32)(i.component, &vr, n, &mut 0, n) }
            },
            FMI3_GET,
        ),
        (
            "fmi3GetInt64",
            |i, m| {
                let (vr, n) = readable(m, Kind::Enumeration);
                unsafe { (i.host.fmi3().fmi3GetInt64)(i.component, &vr, n, &mut 0, n) }
            },
            FMI3_GET,
        ),
        (
            "fmi3GetBoolean",
            |i, m| {
                let (vr, n) = readable(m, Kind::Boolean);
                unsafe { (i.host.fmi3().fmi3GetBoolean)(i.component, &vr, n, &mut false, n) }
            },
            FMI3_GET,
        ),
        (
            "fmi3SetFloat64",
            |i, m| match m.real_input() {
                Some(input) => i.set_real(input, 0.1),
                None => unsafe {
                    (i.host.fmi3().fmi3SetFloat64)(i.component, null(), 0, null(), 0)
                },
            },
            SET,
        ),
        (
            "fmi3SetInt32",
            |i, m| match m.integer_input() {
                Some((input, min, _)) => i.set_integer(input, min),
                None => unsafe { (i.host.fmi3().fmi3SetInt32)(i.component, null(), 0, null(), 0) },
            },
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
            "fmi3GetString",
            |i, _| unsafe { (i.host.fmi3().fmi3GetString)(i.component, null(), 0, null_mut(), 0) },
            FMI3_GET,
        ),
        (
            "fmi3GetFloat32",
            |i, _| unsafe { (i.host.fmi3().fmi3GetFloat32)(i.component, null(), 0, null_mut(), 0) },
            FMI3_GET,
        ),
        (
            "fmi3SetInt64",
            |i, _| unsafe { (i.host.fmi3().fmi3SetInt64)(i.component, null(), 0, null(), 0) },
            SET,
        ),
        (
            "fmi3SetBoolean",
            |i, _| unsafe { (i.host.fmi3().fmi3SetBoolean)(i.component, null(), 0, null(), 0) },
            SET,
        ),
        (
            "fmi3SetBinary",
            |i, _| unsafe {
                (i.host.fmi3().fmi3SetBinary)(i.component, null(), 0, null(), null(), 0)
            },
            SET,
        ),
        (
            "fmi3FreeFMUState",
            |i, _| i.free_state_at(&mut null_mut()),
            &STATES,
        ),
        ("fmi3SetFMUState", |i, _| state_set(i), &STATES),
        (
            "fmi3SerializedFMUStateSize, fmi3SerializeFMUState and fmi3DeserializeFMUState",
            |i, _| state_through_bytes(i),
            &STATES,
        ),
        // no Event Mode, so Step Mode is never entered by this function
        (
            "fmi3EnterStepMode",
            |i, _| unsafe { (i.host.fmi3().fmi3EnterStepMode)(i.component) },
            &[],
        ),
    ]
}

/// Takes the state and sets it again.
fn state_set(instance: &Instance) -> u32 {
    let mut state = null_mut();
    instance.get_state_into(&mut state);
    let status = instance.set_state(state);
    instance.free_state_at(&mut state);
    status
}

/// Takes the state, serializes it and deserializes the bytes.
fn state_through_bytes(instance: &Instance) -> u32 {
    let mut state = null_mut();
    instance.get_state_into(&mut state);
    let mut size = 0;
    let mut status = instance.serialized_size(state, &mut size);
    let mut bytes = vec![0u8; size];
    if status == OK {
        status = instance.serialize_into(state, bytes.as_mut_ptr(), size);
    }
    if status == OK {
        let mut copy = null_mut();
        status = instance.deserialize_raw(bytes.as_ptr(), size, &mut copy);
        instance.free_state_at(&mut copy);
    }
    instance.free_state_at(&mut state);
    status
}

pub fn every_call_in_every_state(subject: &Subject, cases: &mut Cases, standard: Standard) {
    let table = match standard {
        Standard::Fmi2 => fmi2_table(),
        Standard::Fmi3 => fmi3_table(),
    };
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        for state in STATES {
            // one instance per call, made only to tell whether the state can be reached
            if let Err(why) = instance_in(host, model, state, standard) {
                cases.skip(format!("{state:?}: {why}"));
                continue;
            }
            for (function, call, allowed) in &table {
                let instance = instance_in(host, model, state, standard).expect("reached above");
                let expected = if allowed.contains(&state) { OK } else { ERROR };
                let label = format!("{} {function} in {state:?}", model.identifier);
                let status = call(&instance, model);
                cases.check(
                    host,
                    NAME,
                    &label,
                    status,
                    expected,
                    "illegal call sequence",
                );
            }
        }
    });
}
