//! A minimal FMI 2.0 host for the integration tests: it calls the exported C functions as a
//! C importer would, with a logger that records every line, and looks variables up by name
//! in the committed model descriptions (not in the generated Rust code).

#![allow(dead_code, unsafe_code)]

use smc_fmu::fmi::ffi::*;
use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::null_mut;
use std::sync::Mutex;

pub const OK: c_int = 0;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;

#[derive(Clone, Debug)]
pub struct LogLine {
    pub instance: String,
    pub status: c_int,
    pub category: String,
    pub message: String,
    pub environment: usize,
}

#[repr(C)]
pub struct Callbacks {
    logger: Option<unsafe extern "C" fn()>,
    allocate: *mut c_void,
    free: *mut c_void,
    step_finished: *mut c_void,
    environment: *mut c_void,
}

unsafe extern "C" fn record(
    environment: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    let log = unsafe { &*(environment as *const Mutex<Vec<LogLine>>) };
    log.lock().unwrap().push(LogLine {
        instance: text(instance),
        status,
        category: text(category),
        message: text(message),
        environment: environment as usize,
    });
}

pub struct Model {
    pub identifier: &'static str,
    pub guid: String,
    references: HashMap<String, u32>,
}

impl Model {
    pub fn load(identifier: &'static str) -> Model {
        let path = format!(
            "{}/modelDescription/{identifier}.xml",
            env!("CARGO_MANIFEST_DIR")
        );
        let xml = std::fs::read_to_string(path).unwrap();
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let guid = doc.root_element().attribute("guid").unwrap().to_owned();
        let references = doc
            .descendants()
            .filter(|n| n.has_tag_name("ScalarVariable"))
            .map(|n| {
                let vr = n.attribute("valueReference").unwrap().parse().unwrap();
                (n.attribute("name").unwrap().to_owned(), vr)
            })
            .collect();
        Model {
            identifier,
            guid,
            references,
        }
    }

    pub fn plant() -> Model {
        Model::load("SwitchedManipulator")
    }

    pub fn controller() -> Model {
        Model::load("SmcDoController")
    }

    pub fn closed_loop() -> Model {
        Model::load("ClosedLoop")
    }

    /// Every model of the binary.
    pub fn all() -> [Model; 3] {
        [Model::plant(), Model::controller(), Model::closed_loop()]
    }

    /// What the suites need to know of the model beyond its description.
    pub fn facts(&self) -> &'static Facts {
        match self.identifier {
            "SwitchedManipulator" => &Facts {
                real_input: "u",
                integer_input: "mode_in",
                output: "theta",
                fixed_parameter: "a1",
                overflow: ("u", 1e308),
                invalid_parameters: &[
                    ("tau_D", 0.0),
                    ("tau_D", f64::NAN),
                    ("tau_a", -1.0),
                    ("b1", -0.5),
                    ("a2", f64::INFINITY),
                    ("theta_start", f64::NAN),
                ],
            },
            "SmcDoController" => &Facts {
                real_input: "theta",
                integer_input: "sigma",
                output: "u",
                fixed_parameter: "k1",
                overflow: ("omega", 1e308),
                invalid_parameters: &[
                    ("c", 0.0),
                    ("c", f64::NAN),
                    ("k_f", -1.0),
                    ("k1", 0.0),
                    ("k2", -250.0),
                    ("a1", 0.0),
                    ("a2", f64::NEG_INFINITY),
                    ("r_frequency", f64::NAN),
                ],
            },
            "ClosedLoop" => &Facts {
                real_input: "controller.r",
                integer_input: "plant.mode_in",
                output: "plant.theta",
                fixed_parameter: "plant.a1",
                // a tunable gain so large that the second internal step computes an infinite torque
                overflow: ("controller.c", 1e308),
                invalid_parameters: &[
                    ("fixed_step", 0.0),
                    ("fixed_step", f64::NAN),
                    ("plant.tau_D", 0.0),
                    ("plant.b1", -0.5),
                    ("controller.c", 0.0),
                    ("controller.k2", -250.0),
                ],
            },
            other => panic!("no facts for {other}"),
        }
    }

    pub fn vr(&self, name: &str) -> u32 {
        *self
            .references
            .get(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }
}

/// The per-model facts of [`Model::facts`].
pub struct Facts {
    /// A Real input that may take any finite value in any state.
    pub real_input: &'static str,
    /// An Integer input declared with the range [1, 2].
    pub integer_input: &'static str,
    /// A Real output.
    pub output: &'static str,
    /// A fixed Real parameter.
    pub fixed_parameter: &'static str,
    /// A Real input or tunable parameter and a value of it that makes the next step of 1 s
    /// fail numerically.
    pub overflow: (&'static str, f64),
    /// Parameter values that initialization refuses, with a message naming them.
    pub invalid_parameters: &'static [(&'static str, f64)],
}

/// Owns the logger's storage and the callback struct; both outlive every instance.
pub struct Host {
    log: Box<Mutex<Vec<LogLine>>>,
    callbacks: Box<Callbacks>,
}

impl Host {
    pub fn new() -> Host {
        let log = Box::new(Mutex::new(Vec::new()));
        let environment = &*log as *const Mutex<Vec<LogLine>> as *mut c_void;
        // The host side of a variadic callback: a C function that reads only the fixed
        // arguments, as ctypes hosts do.
        let logger: unsafe extern "C" fn() = unsafe { std::mem::transmute(record as *const ()) };
        let callbacks = Box::new(Callbacks {
            logger: Some(logger),
            allocate: null_mut(),
            free: null_mut(),
            step_finished: null_mut(),
            environment,
        });
        Host { log, callbacks }
    }

    pub fn callbacks(&self) -> *const CallbackFunctions {
        &*self.callbacks as *const Callbacks as *const CallbackFunctions
    }

    /// Callbacks as a careless host fills them: everything but the logger.
    pub fn callbacks_without_logger(&self) -> Callbacks {
        Callbacks {
            logger: None,
            allocate: null_mut(),
            free: null_mut(),
            step_finished: null_mut(),
            environment: self.callbacks.environment,
        }
    }

    pub fn environment(&self) -> usize {
        self.callbacks.environment as usize
    }

    pub fn lines(&self) -> Vec<LogLine> {
        self.log.lock().unwrap().clone()
    }

    pub fn clear(&self) {
        self.log.lock().unwrap().clear();
    }

    /// Whether an error line for `instance` containing every piece came through the logger
    /// with this host's environment pointer.
    pub fn logged_error(&self, instance: &str, pieces: &[&str]) -> bool {
        self.lines().iter().any(|l| {
            l.status == ERROR
                && l.category == "logStatusError"
                && l.instance == instance
                && l.environment == self.environment()
                && pieces.iter().all(|p| l.message.contains(p))
        })
    }

    pub fn instantiate_raw(&self, name: Option<&str>, guid: &str, logging_on: bool) -> *mut c_void {
        let name = name.map(|n| CString::new(n).unwrap());
        let guid = CString::new(guid).unwrap();
        unsafe {
            fmi2Instantiate(
                name.as_ref().map_or(std::ptr::null(), |n| n.as_ptr()),
                1,
                guid.as_ptr(),
                c"file:///tmp/resources".as_ptr(),
                self.callbacks(),
                0,
                c_int::from(logging_on),
            )
        }
    }

    pub fn instantiate<'h>(&'h self, model: &Model, name: &str) -> Instance<'h> {
        let component = self.instantiate_raw(Some(name), &model.guid, false);
        assert!(
            !component.is_null(),
            "instantiation of {} failed",
            model.identifier
        );
        Instance {
            component,
            host: self,
            references: model.references.clone(),
            name: name.to_owned(),
        }
    }
}

pub struct Instance<'h> {
    pub component: *mut c_void,
    pub host: &'h Host,
    references: HashMap<String, u32>,
    pub name: String,
}

impl Instance<'_> {
    pub fn vr(&self, name: &str) -> u32 {
        *self
            .references
            .get(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> c_int {
        unsafe {
            fmi2SetupExperiment(
                self.component,
                0,
                0.0,
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter_initialization(&self) -> c_int {
        unsafe { fmi2EnterInitializationMode(self.component) }
    }

    pub fn exit_initialization(&self) -> c_int {
        unsafe { fmi2ExitInitializationMode(self.component) }
    }

    /// setup, enter and exit initialization, all expected to succeed.
    pub fn initialize(&self, start: f64, stop: Option<f64>) {
        assert_eq!(self.setup(start, stop), OK);
        assert_eq!(self.enter_initialization(), OK);
        assert_eq!(self.exit_initialization(), OK, "{:?}", self.host.lines());
    }

    pub fn set_real(&self, name: &str, value: f64) -> c_int {
        let vr = self.vr(name);
        unsafe { fmi2SetReal(self.component, &vr, 1, &value) }
    }

    pub fn set_integer(&self, name: &str, value: i32) -> c_int {
        let vr = self.vr(name);
        unsafe { fmi2SetInteger(self.component, &vr, 1, &value) }
    }

    pub fn set_boolean(&self, name: &str, value: bool) -> c_int {
        let vr = self.vr(name);
        let value = c_int::from(value);
        unsafe { fmi2SetBoolean(self.component, &vr, 1, &value) }
    }

    pub fn real(&self, name: &str) -> f64 {
        let (status, value) = self.try_real(name);
        assert_eq!(status, OK, "get {name}: {:?}", self.host.lines());
        value
    }

    pub fn try_real(&self, name: &str) -> (c_int, f64) {
        let vr = self.vr(name);
        let mut value = f64::NAN;
        let status = unsafe { fmi2GetReal(self.component, &vr, 1, &mut value) };
        (status, value)
    }

    pub fn integer(&self, name: &str) -> i32 {
        let vr = self.vr(name);
        let mut value = 0;
        assert_eq!(
            unsafe { fmi2GetInteger(self.component, &vr, 1, &mut value) },
            OK
        );
        value
    }

    pub fn step(&self, t: f64, h: f64) -> c_int {
        unsafe { fmi2DoStep(self.component, t, h, 1) }
    }

    pub fn terminate(&self) -> c_int {
        unsafe { fmi2Terminate(self.component) }
    }

    pub fn get_state(&self) -> *mut c_void {
        let mut state = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.component, &mut state) }, OK);
        state
    }

    pub fn set_state(&self, state: *mut c_void) -> c_int {
        unsafe { fmi2SetFMUstate(self.component, state) }
    }

    pub fn free_state(&self, mut state: *mut c_void) {
        assert_eq!(unsafe { fmi2FreeFMUstate(self.component, &mut state) }, OK);
        assert!(state.is_null());
    }

    pub fn serialize(&self, state: *mut c_void) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.component, state, &mut size) },
            OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(self.component, state, bytes.as_mut_ptr(), size) },
            OK
        );
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (c_int, *mut c_void) {
        let mut state = null_mut();
        let status = unsafe {
            fmi2DeSerializeFMUstate(self.component, bytes.as_ptr(), bytes.len(), &mut state)
        };
        (status, state)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.component) }
    }
}
