//! Property-based fuzzing through the C ABI: FMU-state deserialization and random sequences
//! of FMI calls with random arguments, on both FMUs. A panic caught at the boundary would
//! show as `fmi2Fatal`; every refusal must come with a log line.
//!
//! CI runs the default number of cases; run longer with, for instance,
//! `PROPTEST_CASES=100000 cargo test --release --test fuzz`.

#![allow(unsafe_code)]

mod common;

use common::{Host, Instance, Model, ERROR, OK};
use proptest::collection::vec;
use proptest::prelude::*;
use smc_fmu::fmi::ffi::*;
use std::ffi::c_int;
use std::ptr::null_mut;

const FATAL: c_int = 4;

fn models() -> [Model; 3] {
    Model::all()
}

/// A state with a valid frame (magic, version, GUID, length, checksum) around `payload`, so
/// that the decoder and the checks behind the checksum see the bytes.
fn framed(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut bytes = b"SMCFMUST".to_vec();
    bytes.extend_from_slice(&1u32.to_le_bytes());
    bytes.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    bytes.extend_from_slice(guid.as_bytes());
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(payload);
    let crc = crc32fast::hash(&bytes);
    bytes.extend_from_slice(&crc.to_le_bytes());
    bytes
}

/// The payload of a real state of `instance`, after a few steps.
fn real_payload(instance: &Instance, guid: &str) -> Vec<u8> {
    let state = instance.get_state();
    let bytes = instance.serialize(state);
    instance.free_state(state);
    let start = 8 + 4 + 4 + guid.len() + 8;
    bytes[start..bytes.len() - 4].to_vec()
}

/// Deserializes `bytes`; an accepted state must restore and then behave: steps and reads
/// may be refused, but never with a panic and never silently.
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
        prop_assert!(host.logged_error(&instance.name, &["fmi2DeSerializeFMUstate"]));
        return Ok(());
    }
    prop_assert_eq!(instance.set_state(state), OK);
    instance.free_state(state);
    let mut time = 0.0;
    let status = unsafe { fmi2GetRealStatus(instance.component, 2, &mut time) };
    let t = if status == OK { time } else { 0.0 };
    for status in [
        instance.step(t, 1e-3),
        instance.try_real(model.facts().output).0,
    ] {
        prop_assert_ne!(status, FATAL);
    }
    Ok(())
}

proptest! {
    #[test]
    fn random_bytes_are_refused_without_harm(bytes in vec(any::<u8>(), 0..600), which in 0..3usize) {
        let host = Host::new();
        let model = &models()[which];
        let instance = host.instantiate(model, "fuzz");
        instance.initialize(0.0, None);
        deserialize_and_use(&host, model, &instance, &bytes)?;
        prop_assert_eq!(instance.step(0.0, 1e-3), OK);
    }

    #[test]
    fn forged_states_decode_only_when_consistent(
        flips in vec((any::<usize>(), any::<u8>()), 0..8),
        cut in any::<usize>(),
        extra in vec(any::<u8>(), 0..16),
        which in 0..3usize,
    ) {
        let host = Host::new();
        let model = &models()[which];
        let instance = host.instantiate(model, "fuzz");
        instance.initialize(0.0, None);
        for k in 0..7 {
            prop_assert_eq!(instance.step(k as f64 * 1e-3, 1e-3), OK);
        }
        let mut payload = real_payload(&instance, &model.guid);
        for (position, value) in flips {
            let position = position % payload.len();
            payload[position] ^= value;
        }
        payload.truncate(payload.len() - cut % 4.min(payload.len()));
        payload.extend_from_slice(&extra);
        deserialize_and_use(&host, model, &instance, &framed(&model.guid, &payload))?;
    }

    #[test]
    fn random_call_sequences_never_panic_and_never_fail_silently(
        calls in vec(call(), 1..60),
        which in 0..3usize,
    ) {
        let host = Host::new();
        let model = &models()[which];
        let instance = host.instantiate(model, "fuzz");
        let mut time = 0.0;
        for call in calls {
            host.clear();
            let status = apply(&instance, &call, &mut time);
            prop_assert_ne!(status, FATAL, "{:?}", call);
            if status == ERROR {
                prop_assert!(host.logged_error("fuzz", &[]), "{:?} failed silently", call);
            }
        }
    }
}

#[derive(Clone, Debug)]
enum Call {
    Setup(f64, Option<f64>),
    Enter,
    Exit,
    Step(f64, f64),
    SetReal(u32, f64),
    SetInteger(u32, i32),
    SetBoolean(u32, c_int),
    GetReal(u32),
    GetInteger(u32),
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
        (reference.clone(), any::<c_int>()).prop_map(|(vr, v)| Call::SetBoolean(vr, v)),
        reference.clone().prop_map(Call::GetReal),
        reference.clone().prop_map(Call::GetInteger),
        reference.prop_map(Call::GetBoolean),
        Just(Call::Terminate),
        Just(Call::Reset),
        Just(Call::StateRoundTrip),
        any::<bool>().prop_map(Call::Logging),
    ]
}

/// Makes the call; `time` follows the FMU's clock so that steps are mostly well placed.
fn apply(instance: &Instance, call: &Call, time: &mut f64) -> c_int {
    let c = instance.component;
    unsafe {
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
            Call::SetReal(vr, value) => fmi2SetReal(c, &vr, 1, &value),
            Call::SetInteger(vr, value) => fmi2SetInteger(c, &vr, 1, &value),
            Call::SetBoolean(vr, value) => fmi2SetBoolean(c, &vr, 1, &value),
            Call::GetReal(vr) => fmi2GetReal(c, &vr, 1, &mut 0.0),
            Call::GetInteger(vr) => fmi2GetInteger(c, &vr, 1, &mut 0),
            Call::GetBoolean(vr) => fmi2GetBoolean(c, &vr, 1, &mut 0),
            Call::Terminate => fmi2Terminate(c),
            Call::Reset => {
                let status = fmi2Reset(c);
                if status == OK {
                    *time = 0.0;
                }
                status
            }
            Call::StateRoundTrip => {
                let mut state = null_mut();
                let status = fmi2GetFMUstate(c, &mut state);
                if status != OK {
                    return status;
                }
                let mut size = 0;
                let mut result = fmi2SerializedFMUstateSize(c, state, &mut size);
                if result == OK {
                    let mut bytes = vec![0u8; size];
                    result = fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size);
                    let mut restored = null_mut();
                    if result == OK {
                        result = fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut restored);
                    }
                    if result == OK {
                        result = fmi2SetFMUstate(c, restored);
                        fmi2FreeFMUstate(c, &mut restored);
                    }
                }
                fmi2FreeFMUstate(c, &mut state);
                result
            }
            Call::Logging(on) => fmi2SetDebugLogging(c, c_int::from(on), 0, std::ptr::null()),
        }
    }
}
