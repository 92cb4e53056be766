//! The first-order lag through the C functions of both standards, as an importer calls them:
//! the layer runs a model it was not written for, and both standards give the same numbers.

// This file plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use first_order_lag::exports::*;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

const OK: c_int = 0;
const ERROR: c_int = 3;
// value references, from the description
const U: u32 = 1;
const Y: u32 = 2;
const K: u32 = 3;
const T: u32 = 4;
const Y_START: u32 = 5;
const METHOD: u32 = 6;
const FROZEN: u32 = 7;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Standard {
    Fmi2,
    Fmi3,
}

fn description() -> String {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/FirstOrderLag.xml"
    );
    std::fs::read_to_string(path).unwrap()
}

/// The log lines, shared by every instance of a test.
static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

unsafe extern "C" fn record3(_: *mut c_void, _: c_int, _: *const c_char, message: *const c_char) {
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    LOG.lock().unwrap().push(text);
}

/// FMI 2.0's logger reads only the fixed arguments, as ctypes hosts do.
unsafe extern "C" fn record2(
    _: *mut c_void,
    _: *const c_char,
    _: c_int,
    _: *const c_char,
    message: *const c_char,
) {
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    LOG.lock().unwrap().push(text);
}

struct Lag {
    standard: Standard,
    instance: *mut c_void,
    _callbacks: Box<CallbackFunctions>,
}

impl Lag {
    fn new(standard: Standard) -> Lag {
        let xml = description();
        let guid = CString::new(fmi_description::stated_guid(&xml).unwrap()).unwrap();
        let fmi3 = fmi_description::fmi3_description(&xml).unwrap();
        let token = CString::new(fmi_description::stated_token(&fmi3).unwrap()).unwrap();
        let logger: unsafe extern "C" fn(
            *mut c_void,
            *const c_char,
            c_int,
            *const c_char,
            *const c_char,
            ...
        ) = unsafe { std::mem::transmute(record2 as *const ()) };
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: null_mut(),
        });
        let instance = unsafe {
            match standard {
                Standard::Fmi2 => {
                    fmi2Instantiate(c"lag".as_ptr(), 1, guid.as_ptr(), null(), &*callbacks, 0, 0)
                }
                Standard::Fmi3 => fmi3InstantiateCoSimulation(
                    c"lag".as_ptr(),
                    token.as_ptr(),
                    null(),
                    false,
                    false,
                    false,
                    false,
                    null(),
                    0,
                    null_mut(),
                    Some(record3),
                    null_mut(),
                ),
            }
        };
        assert!(
            !instance.is_null(),
            "{standard:?}: {:?}",
            LOG.lock().unwrap()
        );
        Lag {
            standard,
            instance,
            _callbacks: callbacks,
        }
    }

    fn set_real(&self, vr: u32, value: f64) -> c_int {
        unsafe {
            match self.standard {
                Standard::Fmi2 => fmi2SetReal(self.instance, &vr, 1, &value),
                Standard::Fmi3 => fmi3SetFloat64(self.instance, &vr, 1, &value, 1),
            }
        }
    }

    fn real(&self, vr: u32) -> f64 {
        let mut value = f64::NAN;
        let status = unsafe {
            match self.standard {
                Standard::Fmi2 => fmi2GetReal(self.instance, &vr, 1, &mut value),
                Standard::Fmi3 => fmi3GetFloat64(self.instance, &vr, 1, &mut value, 1),
            }
        };
        assert_eq!(status, OK);
        value
    }

    /// The Enumeration `method`: Integer in FMI 2.0, Int64 in FMI 3.0.
    fn set_method(&self, value: i32) -> c_int {
        unsafe {
            match self.standard {
                Standard::Fmi2 => fmi2SetInteger(self.instance, &METHOD, 1, &value),
                Standard::Fmi3 => fmi3SetInt64(self.instance, &METHOD, 1, &i64::from(value), 1),
            }
        }
    }

    fn set_frozen(&self, value: bool) -> c_int {
        unsafe {
            match self.standard {
                Standard::Fmi2 => fmi2SetBoolean(self.instance, &FROZEN, 1, &c_int::from(value)),
                Standard::Fmi3 => fmi3SetBoolean(self.instance, &FROZEN, 1, &u8::from(value), 1),
            }
        }
    }

    /// Into Step Mode for a run from 0 to 10 s.
    fn initialize(&self) -> c_int {
        unsafe {
            match self.standard {
                Standard::Fmi2 => {
                    assert_eq!(fmi2SetupExperiment(self.instance, 0, 0.0, 0.0, 1, 10.0), OK);
                    assert_eq!(fmi2EnterInitializationMode(self.instance), OK);
                    fmi2ExitInitializationMode(self.instance)
                }
                Standard::Fmi3 => {
                    let status =
                        fmi3EnterInitializationMode(self.instance, false, 0.0, 0.0, true, 10.0);
                    assert_eq!(status, OK);
                    fmi3ExitInitializationMode(self.instance)
                }
            }
        }
    }

    fn step(&self, t: f64, h: f64) -> c_int {
        unsafe {
            match self.standard {
                Standard::Fmi2 => fmi2DoStep(self.instance, t, h, 1),
                Standard::Fmi3 => {
                    let (mut event, mut terminate, mut early, mut last) = (true, true, true, 0.0);
                    let status = fmi3DoStep(
                        self.instance,
                        t,
                        h,
                        true,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    );
                    assert!(!event && !terminate && !early);
                    status
                }
            }
        }
    }

    fn get_state(&self) -> *mut c_void {
        let mut state = null_mut();
        let status = unsafe {
            match self.standard {
                Standard::Fmi2 => fmi2GetFMUstate(self.instance, &mut state),
                Standard::Fmi3 => fmi3GetFMUState(self.instance, &mut state),
            }
        };
        assert_eq!(status, OK);
        state
    }

    fn set_state(&self, state: *mut c_void) -> c_int {
        unsafe {
            match self.standard {
                Standard::Fmi2 => fmi2SetFMUstate(self.instance, state),
                Standard::Fmi3 => fmi3SetFMUState(self.instance, state),
            }
        }
    }

    /// The state through its byte form: serialized, deserialized, the copy returned.
    fn round_trip(&self, state: *mut c_void) -> *mut c_void {
        let (mut size, mut copy) = (0usize, null_mut());
        unsafe {
            let status = match self.standard {
                Standard::Fmi2 => fmi2SerializedFMUstateSize(self.instance, state, &mut size),
                Standard::Fmi3 => fmi3SerializedFMUStateSize(self.instance, state, &mut size),
            };
            assert_eq!(status, OK);
            let mut bytes = vec![0u8; size];
            let buffer = bytes.as_mut_ptr();
            let status = match self.standard {
                Standard::Fmi2 => fmi2SerializeFMUstate(self.instance, state, buffer, size),
                Standard::Fmi3 => fmi3SerializeFMUState(self.instance, state, buffer, size),
            };
            assert_eq!(status, OK);
            let status = match self.standard {
                Standard::Fmi2 => fmi2DeSerializeFMUstate(self.instance, buffer, size, &mut copy),
                Standard::Fmi3 => fmi3DeserializeFMUState(self.instance, buffer, size, &mut copy),
            };
            assert_eq!(status, OK);
        }
        copy
    }

    fn free_state(&self, mut state: *mut c_void) {
        let status = unsafe {
            match self.standard {
                Standard::Fmi2 => fmi2FreeFMUstate(self.instance, &mut state),
                Standard::Fmi3 => fmi3FreeFMUState(self.instance, &mut state),
            }
        };
        assert_eq!(status, OK);
    }

    /// `y` after each of `steps` steps of `h` from `t0`, with `u = 1`.
    fn run(&self, t0: f64, h: f64, steps: usize) -> Vec<f64> {
        (0..steps)
            .map(|k| {
                assert_eq!(self.set_real(U, 1.0), OK);
                assert_eq!(self.step(t0 + k as f64 * h, h), OK);
                self.real(Y)
            })
            .collect()
    }
}

impl Drop for Lag {
    fn drop(&mut self) {
        unsafe {
            match self.standard {
                Standard::Fmi2 => fmi2FreeInstance(self.instance),
                Standard::Fmi3 => fmi3FreeInstance(self.instance),
            }
        }
    }
}

/// K = 2, T = 0.5, y(0) = 0.5.
fn lag(standard: Standard) -> Lag {
    let lag = Lag::new(standard);
    assert_eq!(lag.set_real(K, 2.0), OK);
    assert_eq!(lag.set_real(T, 0.5), OK);
    assert_eq!(lag.set_real(Y_START, 0.5), OK);
    lag
}

#[test]
fn both_standards_follow_the_exact_solution_and_agree_bit_for_bit() {
    let runs: Vec<Vec<f64>> = [Standard::Fmi2, Standard::Fmi3]
        .into_iter()
        .map(|standard| {
            let lag = lag(standard);
            assert_eq!(lag.initialize(), OK);
            assert_eq!(lag.real(Y), 0.5);
            lag.run(0.0, 0.01, 100)
        })
        .collect();
    for (k, y) in runs[0].iter().enumerate() {
        let t = (k + 1) as f64 * 0.01;
        let exact = 2.0 + (0.5 - 2.0) * (-t / 0.5).exp();
        assert!((y - exact).abs() < 1e-13, "t = {t}: {y} against {exact}");
    }
    assert_eq!(runs[0], runs[1]);
}

#[test]
fn the_enumeration_and_the_boolean_reach_the_model_in_both_standards() {
    for standard in [Standard::Fmi2, Standard::Fmi3] {
        let lag = lag(standard);
        assert_eq!(lag.set_method(2), OK, "{standard:?}");
        assert_eq!(
            lag.set_method(3),
            ERROR,
            "{standard:?}: outside the enumeration"
        );
        assert_eq!(lag.initialize(), OK);
        let y = lag.run(0.0, 0.1, 1)[0];
        assert_eq!(
            y,
            0.5 + 0.1 * (2.0 - 0.5) / 0.5,
            "{standard:?}: one Euler step"
        );
        assert_eq!(lag.set_frozen(true), OK);
        assert_eq!(lag.run(0.1, 0.1, 3), vec![y; 3], "{standard:?}: frozen");
    }
    // FMI 3.0 keeps Enumerations apart from Int32s
    let lag = lag(Standard::Fmi3);
    let status = unsafe { fmi3SetInt32(lag.instance, &METHOD, 1, &2, 1) };
    assert_eq!(status, ERROR);
}

#[test]
fn a_bad_time_constant_is_refused_by_name_when_initialization_ends() {
    for standard in [Standard::Fmi2, Standard::Fmi3] {
        let lag = lag(standard);
        assert_eq!(lag.set_real(T, 0.0), OK);
        assert_eq!(lag.initialize(), ERROR);
        let log = LOG.lock().unwrap();
        assert!(
            log.iter().any(|line| line.contains("T = 0.0 is invalid")),
            "{log:?}"
        );
    }
}

#[test]
fn a_restored_state_runs_on_exactly_as_the_uninterrupted_run() {
    for standard in [Standard::Fmi2, Standard::Fmi3] {
        let lag = lag(standard);
        assert_eq!(lag.initialize(), OK);
        lag.run(0.0, 0.01, 50);
        let saved = lag.get_state();
        let straight = lag.run(0.5, 0.01, 50);
        let copy = lag.round_trip(saved);
        assert_eq!(lag.set_state(copy), OK);
        assert_eq!(lag.run(0.5, 0.01, 50), straight, "{standard:?}");
        lag.free_state(saved);
        lag.free_state(copy);
    }
}
