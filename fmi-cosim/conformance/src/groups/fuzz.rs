//! Property-based fuzzing through the C ABI of both standards: FMU-state deserialization and
//! random sequences of calls with random arguments, on every model. A panic caught at the
//! boundary would show as a Fatal status; every refusal must come with a log line.
//!
//! Forged states are framed by the layer's own encoder (`fmi_cosim::fmu_state::frame`), so
//! that they reach the decoder and the checks behind the checksum whatever the frame format;
//! a group checks that an unaltered frame of a real state is accepted.
//!
//! The default number of cases is proptest's; `PROPTEST_CASES=100000` runs longer.

// This module plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use crate::cases::Cases;
use crate::host::{Host, Instance, ERROR, FATAL, OK};
use crate::model::Model;
use crate::standard::Standard;
use crate::subject::Subject;
use fmi_cosim::fmu_state;
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

/// The model and standard generated indices pick, whatever the number of models.
fn pick(subject: &Subject, which: usize, through: usize) -> (&Model, Standard) {
    (
        &subject.models[which % subject.models.len()],
        Standard::BOTH[through % 2],
    )
}

/// The payload of a real state of `instance`, after the steps it has taken.
fn real_payload(instance: &Instance) -> Vec<u8> {
    let state = instance.get_state();
    let bytes = instance.serialize(state);
    instance.free_state(state);
    fmu_state::payload(&bytes).expect("a framed state").to_vec()
}

/// Deserializes `bytes`; an accepted state must restore and then behave: steps and reads may
/// be refused, but never with a panic and never silently.
fn deserialize_and_use(
    host: &Host,
    model: &Model,
    instance: &Instance,
    bytes: &[u8],
) -> Result<(), TestCaseError> {
    host.clear();
    let (status, state) = instance.deserialize(bytes);
    prop_assert!(status == OK || status == ERROR, "status {status}");
    if status == ERROR {
        prop_assert!(state.is_null());
        let function = instance.function("fmi2DeSerializeFMUstate");
        prop_assert!(instance.logged_error(&[&function]));
        return Ok(());
    }
    prop_assert_eq!(instance.set_state(state), OK);
    instance.free_state(state);
    let time = model
        .fmi2
        .time()
        .map(|v| v.name.clone())
        .unwrap_or_default();
    let (read, now) = instance.try_real(&time);
    let t = if read == OK { now } else { 0.0 };
    let mut statuses = vec![instance.step(t, 1e-3)];
    if let Some(output) = model.output() {
        statuses.push(instance.try_real(output).0);
    }
    for status in statuses {
        prop_assert_ne!(status, FATAL);
    }
    Ok(())
}

fn run<S: Strategy>(
    cases: &mut Cases,
    group: &str,
    strategy: S,
    test: impl Fn(S::Value) -> Result<(), TestCaseError>,
) {
    let mut runner = TestRunner::new(Config::default());
    if let Err(failure) = runner.run(&strategy, test) {
        panic!("{group}: {failure}");
    }
    cases.passed();
}

pub fn real_frames_are_accepted(subject: &Subject, cases: &mut Cases) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        for standard in Standard::BOTH {
            let instance = host.instantiate(standard, model, "frame");
            instance.initialize(0.0, None);
            assert_eq!(instance.step(0.0, 1e-3), OK);
            let framed = fmu_state::frame(model.token(standard), &real_payload(&instance));
            let (status, state) = instance.deserialize(&framed);
            assert_eq!(
                status,
                OK,
                "{} {standard:?}: {:?}",
                model.identifier,
                host.lines()
            );
            instance.free_state(state);
            cases.passed();
        }
    });
}

pub fn fuzzed_states(subject: &Subject, cases: &mut Cases) {
    run(
        cases,
        "random bytes",
        (vec(any::<u8>(), 0..600), 0..64usize, 0..2usize),
        |(bytes, which, through)| {
            let host = subject.host();
            let (model, standard) = pick(subject, which, through);
            let instance = host.instantiate(standard, model, "fuzz");
            instance.initialize(0.0, None);
            deserialize_and_use(&host, model, &instance, &bytes)?;
            prop_assert_eq!(instance.step(0.0, 1e-3), OK);
            Ok(())
        },
    );
    run(
        cases,
        "forged states",
        (
            vec((any::<usize>(), any::<u8>()), 0..8),
            any::<usize>(),
            vec(any::<u8>(), 0..16),
            0..64usize,
            0..2usize,
        ),
        |(flips, cut, extra, which, through)| {
            let host = subject.host();
            let (model, standard) = pick(subject, which, through);
            let instance = host.instantiate(standard, model, "fuzz");
            instance.initialize(0.0, None);
            for k in 0..7 {
                prop_assert_eq!(instance.step(k as f64 * 1e-3, 1e-3), OK);
            }
            let mut payload = real_payload(&instance);
            for (position, value) in flips {
                let position = position % payload.len();
                payload[position] ^= value;
            }
            payload.truncate(payload.len() - cut % 4.min(payload.len()));
            payload.extend_from_slice(&extra);
            let framed = fmu_state::frame(model.token(standard), &payload);
            deserialize_and_use(&host, model, &instance, &framed)
        },
    );
}

pub fn fuzzed_calls(subject: &Subject, cases: &mut Cases) {
    run(
        cases,
        "random call sequences",
        (vec(call(), 1..60), 0..64usize, 0..2usize),
        |(calls, which, through)| {
            let host = subject.host();
            let (model, standard) = pick(subject, which, through);
            let instance = host.instantiate(standard, model, "fuzz");
            let mut time = 0.0;
            for call in calls {
                host.clear();
                let status = apply(&instance, &call, &mut time);
                prop_assert_ne!(status, FATAL, "{:?}", call);
                if status == ERROR {
                    prop_assert!(instance.logged_error(&[]), "{:?} failed silently", call);
                }
            }
            Ok(())
        },
    );
}

#[derive(Clone, Debug)]
enum Call {
    Setup(f64, Option<f64>),
    Enter,
    Exit,
    Step(f64, f64),
    SetReal(u32, f64),
    SetInteger(u32, i32),
    SetInt64(u32, i64),
    SetBoolean(u32, i32),
    GetReal(u32),
    GetInteger(u32),
    GetInt64(u32),
    GetBoolean(u32),
    Terminate,
    Reset,
    StateRoundTrip,
    Logging(bool),
}

fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        -10.0..10.0,
        Just(0.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(-1e308),
        any::<f64>(),
    ]
}

fn call() -> impl Strategy<Value = Call> {
    let reference = 0u32..64;
    prop_oneof![
        (number(), proptest::option::of(number())).prop_map(|(a, b)| Call::Setup(a, b)),
        Just(Call::Enter),
        Just(Call::Exit),
        (
            prop_oneof![Just(0.0), Just(1e-15), Just(0.5), number()],
            prop_oneof![Just(1e-3), Just(0.1), number()]
        )
            .prop_map(|(offset, h)| Call::Step(offset, h)),
        (reference.clone(), number()).prop_map(|(vr, v)| Call::SetReal(vr, v)),
        (reference.clone(), prop_oneof![0..4, any::<i32>()])
            .prop_map(|(vr, v)| Call::SetInteger(vr, v)),
        (reference.clone(), prop_oneof![0..4i64, any::<i64>()])
            .prop_map(|(vr, v)| Call::SetInt64(vr, v)),
        (reference.clone(), any::<i32>()).prop_map(|(vr, v)| Call::SetBoolean(vr, v)),
        reference.clone().prop_map(Call::GetReal),
        reference.clone().prop_map(Call::GetInteger),
        reference.clone().prop_map(Call::GetInt64),
        reference.prop_map(Call::GetBoolean),
        Just(Call::Terminate),
        Just(Call::Reset),
        Just(Call::StateRoundTrip),
        any::<bool>().prop_map(Call::Logging),
    ]
}

/// Makes the call; `time` follows the FMU's clock so that steps are mostly well placed.
/// `Int64` is FMI 3.0's; through FMI 2.0 it is an Integer call with the value cut to 32 bits.
fn apply(instance: &Instance, call: &Call, time: &mut f64) -> u32 {
    let f3 = instance.host.fmi3();
    let c = instance.component;
    match *call {
        Call::Setup(start, stop) => {
            let status = instance.setup(start, stop);
            if status == OK {
                *time = start;
            }
            status
        }
        Call::Enter => instance.enter_initialization(),
        Call::Exit => instance.exit_initialization(),
        Call::Step(offset, h) => {
            let status = instance.step(*time + offset, h);
            if status == OK {
                *time += offset + h;
            }
            status
        }
        Call::SetReal(vr, value) => instance.set_real_vr(vr, value),
        Call::SetInteger(vr, value) => instance.set_integer_vr(vr, value),
        Call::SetInt64(vr, value) => match instance.standard {
            Standard::Fmi2 => instance.set_integer_vr(vr, value as i32),
            // SAFETY: a live instance and arrays of one element.
            Standard::Fmi3 => unsafe { (f3.fmi3SetInt64)(c, &vr, 1, &value, 1) },
        },
        Call::SetBoolean(vr, value) => instance.set_boolean_vr(vr, value),
        Call::GetReal(vr) => instance.get_real_vr(vr),
        Call::GetInteger(vr) => instance.get_integer_vr(vr),
        Call::GetInt64(vr) => match instance.standard {
            Standard::Fmi2 => instance.get_integer_vr(vr),
            // SAFETY: a live instance and arrays of one element.
            Standard::Fmi3 => unsafe { (f3.fmi3GetInt64)(c, &vr, 1, &mut 0, 1) },
        },
        Call::GetBoolean(vr) => instance.get_boolean_vr(vr),
        Call::Terminate => instance.terminate(),
        Call::Reset => {
            let status = instance.reset();
            if status == OK {
                *time = 0.0;
            }
            status
        }
        Call::StateRoundTrip => {
            let mut state = std::ptr::null_mut();
            let status = instance.get_state_into(&mut state);
            if status != OK {
                return status;
            }
            let mut size = 0;
            let mut result = instance.serialized_size(state, &mut size);
            if result == OK {
                let mut bytes = vec![0u8; size];
                result = instance.serialize_into(state, bytes.as_mut_ptr(), size);
                let mut restored = std::ptr::null_mut();
                if result == OK {
                    result = instance.deserialize_raw(bytes.as_ptr(), size, &mut restored);
                }
                if result == OK {
                    result = instance.set_state(restored);
                    instance.free_state_at(&mut restored);
                }
            }
            instance.free_state_at(&mut state);
            result
        }
        Call::Logging(on) => instance.set_debug_logging(on),
    }
}
