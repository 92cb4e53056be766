//! The debug-logging switch: with logging off nothing but errors is logged; each category
//! turns on alone; an unknown one is refused. And FMI 2.0's status queries, which a
//! synchronous slave answers for the last step and refuses for what it never has.

// This module plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use super::setup::{instance_in, State, NAME};
use crate::cases::Cases;
use crate::host::{DISCARD, ERROR, OK};
use crate::standard::Standard;
use crate::subject::Subject;
use std::ffi::{c_char, CStr};
use std::ptr::null;

/// `SetDebugLogging` with the given categories.
fn set_categories(instance: &crate::host::Instance, on: bool, categories: &[&CStr]) -> u32 {
    let pointers: Vec<*const c_char> = categories.iter().map(|c| c.as_ptr()).collect();
    let (pointer, n) = match pointers.is_empty() {
        true => (null(), 0),
        false => (pointers.as_ptr(), pointers.len()),
    };
    match instance.standard {
        Standard::Fmi2 => unsafe {
            (instance.host.fmi2().fmi2SetDebugLogging)(
                instance.component,
                i32::from(on),
                n,
                pointer,
            )
        },
        Standard::Fmi3 => unsafe {
            (instance.host.fmi3().fmi3SetDebugLogging)(instance.component, on, n, pointer)
        },
    }
}

pub fn debug_logging(subject: &Subject, cases: &mut Cases, standard: Standard) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let instance = host.instantiate(standard, model, NAME);
        super::setup::exercised(&instance, model);
        instance.initialize(0.0, None);
        for k in 0..50 {
            assert_eq!(instance.step(k as f64 * 2e-3, 2e-3), OK);
        }
        assert!(
            host.lines().is_empty(),
            "logging is off: {:?}",
            host.lines()
        );
        let status = instance.step(7.0, 1e-3);
        assert_eq!(status, ERROR);
        assert_eq!(
            host.lines().len(),
            1,
            "errors are always logged: {:?}",
            host.lines()
        );
        cases.passed();
        host.clear();
        assert_eq!(set_categories(&instance, true, &[c"logEvents"]), OK);
        for k in 50..100 {
            assert_eq!(instance.step(k as f64 * 2e-3, 2e-3), OK);
        }
        let lines = host.lines();
        assert!(lines.iter().all(|l| l.category == "logEvents"), "{lines:?}");
        cases.passed();
        let status = set_categories(&instance, true, &[c"logEverything"]);
        cases.check(
            host,
            NAME,
            "unknown category",
            status,
            ERROR,
            "unknown log category \"logEverything\"",
        );
        assert_eq!(set_categories(&instance, true, &[]), OK);
        host.clear();
        if let Some(output) = model.output() {
            instance.real(output);
            let getter = instance.function("fmi2GetReal");
            assert!(
                host.lines()
                    .iter()
                    .any(|l| l.category == "logCalls" && l.message.starts_with(&getter)),
                "{:?}",
                host.lines()
            );
            cases.passed();
        }
        assert_eq!(set_categories(&instance, false, &[]), OK);
        host.clear();
        assert_eq!(instance.step(0.2, 2e-3), OK);
        assert!(
            host.lines().is_empty(),
            "logging is off again: {:?}",
            host.lines()
        );
    });
}

pub fn fmi2_status_queries(subject: &Subject, cases: &mut Cases) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let instance = instance_in(host, model, State::StepComplete, Standard::Fmi2)
            .expect("Step Mode is reached");
        let f = host.fmi2();
        let c = instance.component;
        assert_eq!(instance.step(0.0, 0.25), OK);
        let mut time = 0.0;
        assert_eq!(unsafe { (f.fmi2GetRealStatus)(c, 2, &mut time) }, OK);
        assert_eq!(time, 0.25, "the last successful time");
        let mut terminated = 1;
        assert_eq!(
            unsafe { (f.fmi2GetBooleanStatus)(c, 3, &mut terminated) },
            OK
        );
        assert_eq!(terminated, 0);
        let mut step_status = 9;
        assert_eq!(unsafe { (f.fmi2GetStatus)(c, 0, &mut step_status) }, OK);
        assert_eq!(step_status, OK, "the last step's status");
        let mut pending = null();
        let status = unsafe { (f.fmi2GetStringStatus)(c, 1, &mut pending) };
        cases.check(host, NAME, "string status", status, DISCARD, "");
        let status = unsafe { (f.fmi2CancelStep)(c) };
        cases.check(host, NAME, "cancel step", status, ERROR, "fmi2CancelStep");
    });
}
