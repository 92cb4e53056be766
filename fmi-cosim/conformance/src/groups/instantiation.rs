//! Instantiation refused: wrong, near and NULL tokens, the other standard's token, NULL,
//! empty and blank names, the interface types the model does not offer, missing
//! callbacks or logger; and accepted: odd resource locations, a host without a logger where
//! FMI 3.0 allows that.

// This module plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use crate::cases::Cases;
use crate::host::{Host, ERROR, OK};
use crate::standard::Standard;
use crate::subject::Subject;
use std::ffi::{c_char, c_void, CString};
use std::ptr::{null, null_mut};

pub fn fmi2_instantiation(subject: &Subject, cases: &mut Cases) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let f2 = host.fmi2();
        let check_null = |cases: &mut Cases,
                          label: &str,
                          component: *mut c_void,
                          instance: &str,
                          needle: &str| {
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
        let near = model.guid().replace(|c: char| c.is_ascii_digit(), "0");
        check_null(
            cases,
            "near GUID",
            host.instantiate_raw(Standard::Fmi2, Some("bad"), &near, false),
            "bad",
            "matches none",
        );
        check_null(
            cases,
            "the FMI 3.0 token",
            host.instantiate_raw(
                Standard::Fmi2,
                Some("bad"),
                model.token(Standard::Fmi3),
                false,
            ),
            "bad",
            "matches none",
        );
        for name in [None, Some(""), Some("  ")] {
            let component = host.instantiate_raw(Standard::Fmi2, name, model.guid(), false);
            check_null(
                cases,
                &format!("name {name:?}"),
                component,
                "",
                "instanceName",
            );
        }
        let guid = CString::new(model.guid()).unwrap();
        let callbacks = host.callbacks();
        // model exchange, and values no fmi2Type has
        for fmu_type in [0, 2, u32::MAX] {
            let offered = fmu_type == 0 && model.model_exchange();
            let component = unsafe {
                (f2.fmi2Instantiate)(
                    c"t".as_ptr(),
                    fmu_type,
                    guid.as_ptr(),
                    null(),
                    callbacks,
                    0,
                    0,
                )
            };
            let label = format!("fmuType {fmu_type}");
            if offered {
                assert!(!component.is_null(), "{label}: {:?}", host.lines());
                host.free_raw(Standard::Fmi2, component);
                cases.passed();
            } else if fmu_type == 0 {
                check_null(cases, &label, component, "t", "co-simulation only");
            } else {
                check_null(cases, &label, component, "t", "neither fmi2ModelExchange");
            }
        }
        let component =
            unsafe { (f2.fmi2Instantiate)(c"g".as_ptr(), 1, null(), null(), callbacks, 0, 0) };
        check_null(cases, "NULL GUID", component, "g", "fmuGUID is NULL");
        // no callbacks, or no logger: nothing to report through, so only the NULL result
        let component =
            unsafe { (f2.fmi2Instantiate)(c"n".as_ptr(), 1, guid.as_ptr(), null(), null(), 0, 0) };
        assert!(component.is_null());
        cases.passed();
        let silent = host.callbacks_without_logger();
        let component =
            unsafe { (f2.fmi2Instantiate)(c"n".as_ptr(), 1, guid.as_ptr(), null(), &silent, 0, 0) };
        assert!(component.is_null());
        cases.passed();
        // every form of resource location is accepted: the FMU needs no resources
        for location in [
            Some("file:///tmp/resources/"),
            Some("file:/tmp/resources"),
            Some("not a uri"),
            None,
        ] {
            let text = location.map(|l| CString::new(l).unwrap());
            let component = unsafe {
                (f2.fmi2Instantiate)(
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
                unsafe { (f2.fmi2SetupExperiment)(component, 0, 0.0, 0.0, 0, 0.0) },
                OK
            );
            unsafe { (f2.fmi2FreeInstance)(component) };
            cases.passed();
        }
    });
}

unsafe extern "C" fn discard(_: *mut c_void, _: u32, _: *const c_char, _: *const c_char) {}

/// `fmi3InstantiateCoSimulation` with the host's logger (or none) and the given flags.
fn instantiate(
    host: &Host,
    name: Option<&str>,
    token: Option<&str>,
    event_mode_used: bool,
    logger: bool,
) -> *mut c_void {
    let name = name.map(|n| CString::new(n).unwrap());
    let token = token.map(|t| CString::new(t).unwrap());
    unsafe {
        (host.fmi3().fmi3InstantiateCoSimulation)(
            name.as_ref().map_or(null(), |n| n.as_ptr()),
            token.as_ref().map_or(null(), |t| t.as_ptr()),
            null(),
            false,
            false,
            event_mode_used,
            true,
            null(),
            0,
            host.environment(),
            if logger { host.logger3() } else { None },
            None,
        )
    }
}

pub fn fmi3_instantiation(subject: &Subject, cases: &mut Cases) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let f3 = host.fmi3();
        let token = model.token(Standard::Fmi3);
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
            instantiate(host, Some("bad"), Some(model.guid()), false, true),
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
        if !model.fmi3.co_simulation.has_event_mode {
            refused(
                cases,
                "eventModeUsed",
                instantiate(host, Some("events"), Some(token), true, true),
                "no Event Mode",
            );
        }
        let c_token = CString::new(token).unwrap();
        let model_exchange = unsafe {
            (f3.fmi3InstantiateModelExchange)(
                c"me".as_ptr(),
                c_token.as_ptr(),
                null(),
                false,
                false,
                host.environment(),
                host.logger3(),
            )
        };
        if model.model_exchange() {
            assert!(!model_exchange.is_null(), "{:?}", host.lines());
            host.free_raw(Standard::Fmi3, model_exchange);
            cases.passed();
        } else {
            refused(
                cases,
                "Model Exchange",
                model_exchange,
                "co-simulation only",
            );
        }
        let scheduled = unsafe {
            (f3.fmi3InstantiateScheduledExecution)(
                c"se".as_ptr(),
                c_token.as_ptr(),
                null(),
                false,
                false,
                host.environment(),
                host.logger3(),
                None,
                None,
                None,
            )
        };
        refused(
            cases,
            "Scheduled Execution",
            scheduled,
            "does not implement Scheduled Execution",
        );
        // FMI 3.0 lets the host pass no logger: the instance works and says nothing
        let silent = instantiate(host, Some("silent"), Some(token), false, false);
        assert!(!silent.is_null());
        let status =
            unsafe { (f3.fmi3EnterInitializationMode)(silent, false, 0.0, f64::NAN, false, 0.0) };
        assert_eq!(status, ERROR);
        assert!(host.lines().is_empty(), "{:?}", host.lines());
        unsafe { (f3.fmi3FreeInstance)(silent) };
        cases.passed();
        // nor does a logger that discards break anything
        let quiet = unsafe {
            (f3.fmi3InstantiateCoSimulation)(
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
                None,
            )
        };
        assert!(!quiet.is_null());
        unsafe { (f3.fmi3FreeInstance)(quiet) };
        cases.passed();
    });
}
