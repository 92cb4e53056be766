//! FMU state: misuse refused (NULL handles and buffers, a buffer too small, other format
//! versions, empty, zero, truncated and corrupted bytes, states of another model or taken
//! through the other standard), and a real state continuing the run bit for bit, in the
//! instance that took it and in another, and from before initialization.

use super::runs::{Drive, STEP};
use super::setup::{instance_in, State, NAME};
use crate::cases::Cases;
use crate::host::{Instance, ERROR, OK};
use crate::standard::Standard;
use crate::subject::Subject;
use std::ptr::{null, null_mut};

pub fn fmu_state_misuse(subject: &Subject, cases: &mut Cases, standard: Standard) {
    let models = &subject.models;
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let instance =
            instance_in(host, model, State::StepComplete, standard).expect("Step Mode is reached");
        let argument = match standard {
            Standard::Fmi2 => "FMUstate is NULL",
            Standard::Fmi3 => "FMUState is NULL",
        };
        type Misuse = fn(&Instance) -> u32;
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
            cases.check(host, NAME, label, misuse(&instance), ERROR, needle);
        }
        let state = instance.get_state();
        let bytes = instance.serialize(state);
        let mut short = vec![0u8; bytes.len() - 1];
        let status = instance.serialize_into(state, short.as_mut_ptr(), short.len());
        cases.check(host, NAME, "buffer too small", status, ERROR, "takes");
        let mut newer = bytes.clone();
        newer[8] = 2;
        let status = instance.deserialize(&newer).0;
        cases.check(
            host,
            NAME,
            "other format version",
            status,
            ERROR,
            "format version 2",
        );
        cases.check(
            host,
            NAME,
            "empty",
            instance.deserialize(&[]).0,
            ERROR,
            "empty",
        );
        let zeros = vec![0u8; bytes.len()];
        cases.check(
            host,
            NAME,
            "zeros",
            instance.deserialize(&zeros).0,
            ERROR,
            "magic",
        );
        let function = instance.function("fmi2DeSerializeFMUstate");
        for cut in [1, 7, 8, 12, 20, bytes.len() / 2, bytes.len() - 1] {
            let (status, handle) = instance.deserialize(&bytes[..cut]);
            assert!(handle.is_null());
            cases.check(
                host,
                NAME,
                &format!("truncated to {cut}"),
                status,
                ERROR,
                &function,
            );
        }
        for position in (0..bytes.len()).step_by(7) {
            let mut corrupted = bytes.clone();
            corrupted[position] ^= 0x5a;
            let status = instance.deserialize(&corrupted).0;
            cases.check(
                host,
                NAME,
                &format!("byte {position} flipped"),
                status,
                ERROR,
                &function,
            );
        }
        let mut longer = bytes.clone();
        longer.push(0);
        cases.check(
            host,
            NAME,
            "a byte more",
            instance.deserialize(&longer).0,
            ERROR,
            &function,
        );
        // a state of the same model taken through the other standard
        let foreign = instance_in(host, model, State::StepComplete, standard.other())
            .expect("Step Mode is reached");
        let foreign_state = foreign.get_state();
        let foreign_bytes = foreign.serialize(foreign_state);
        let status = instance.deserialize(&foreign_bytes).0;
        cases.check(
            host,
            NAME,
            "serialized through the other standard",
            status,
            ERROR,
            "saved by another model",
        );
        let status = instance.set_state(foreign_state);
        cases.check(
            host,
            NAME,
            "taken through the other standard",
            status,
            ERROR,
            "belongs to",
        );
        foreign.free_state(foreign_state);
        // and one of another model of the binary
        if let Some(other) = models.iter().find(|m| m.identifier != model.identifier) {
            let stranger = host.instantiate(standard, other, "stranger");
            let status = stranger.deserialize(&bytes).0;
            cases.check(
                host,
                "stranger",
                "another model's bytes",
                status,
                ERROR,
                "saved by another model",
            );
            let status = stranger.set_state(state);
            let needle = format!("belongs to {}", model.identifier);
            cases.check(
                host,
                "stranger",
                "another model's state",
                status,
                ERROR,
                &needle,
            );
        }
        // the refusals cost nothing: the instance goes on
        assert_eq!(instance.step(0.0, 1e-3), OK, "{:?}", instance.host.lines());
        instance.free_state(state);
    });
}

/// A state taken mid-run, through its bytes, continues the run bit for bit: restored in the
/// instance that took it, and in a fresh one. A state taken before initialization restores
/// and the run goes on.
pub fn states_continue_bit_for_bit(subject: &Subject, cases: &mut Cases, standard: Standard) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let (taken_at, ahead) = (200, 400);
        let drive = Drive::new(model, 0);
        let instance = host.instantiate(standard, model, NAME);
        drive.prepare(&instance, model);
        instance.initialize(0.0, None);
        drive.steps(&instance, 0.0, taken_at);
        let t = taken_at as f64 * STEP;
        let state = instance.get_state();
        let straight = drive.steps(&instance, t, ahead);
        let bytes = instance.serialize(state);
        let (status, copy) = instance.deserialize(&bytes);
        assert_eq!(status, OK, "{:?}", host.lines());
        assert_eq!(instance.set_state(copy), OK);
        assert!(
            drive.steps(&instance, t, ahead) == straight,
            "{} {standard:?}: the restored run differs",
            model.identifier
        );
        cases.passed();
        let fresh = host.instantiate(standard, model, "fresh");
        assert_eq!(fresh.set_state(copy), OK, "{:?}", host.lines());
        assert!(
            drive.steps(&fresh, t, ahead) == straight,
            "{} {standard:?}: the run restored in another instance differs",
            model.identifier
        );
        cases.passed();
        instance.free_state(copy);
        instance.free_state(state);
        // before initialization
        let early = host.instantiate(standard, model, "early");
        let state = early.get_state();
        let (status, restored) = early.deserialize(&early.serialize(state));
        assert_eq!(status, OK, "{}: {:?}", model.identifier, host.lines());
        assert_eq!(early.set_state(restored), OK);
        early.initialize(0.0, None);
        assert_eq!(early.step(0.0, 1e-3), OK);
        early.free_state(restored);
        early.free_state(state);
        cases.passed();
    });
}
