//! A minimal FMI 2.0 and FMI 3.0 host for the integration tests: it calls the exported C
//! functions as a C importer would, with a logger that records every line, and looks
//! variables up by name in the committed model descriptions (not in the generated Rust
//! code). The FMI 3.0 token is derived from the committed description as the packager does.

// The host side: its unsafe blocks call the C ABI with arguments it owns.
#![allow(dead_code, unsafe_code, clippy::undocumented_unsafe_blocks)]

use smc_fmu::exports::*;
use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::null_mut;
use std::sync::Mutex;

pub const OK: c_int = 0;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;

/// The standard an instance is driven through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

impl Standard {
    pub const BOTH: [Standard; 2] = [Standard::Fmi2, Standard::Fmi3];
}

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

/// `fmi3LogMessageCallback`: no instance name, which the environment pointer stands for.
unsafe extern "C" fn record3(
    environment: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    let log = unsafe { &*(environment as *const Mutex<Vec<LogLine>>) };
    log.lock().unwrap().push(LogLine {
        instance: String::new(),
        status,
        category: text(category),
        message: text(message),
        environment: environment as usize,
    });
}

pub struct Model {
    pub identifier: &'static str,
    pub guid: String,
    /// The FMI 3.0 instantiationToken.
    pub token: String,
    references: HashMap<String, u32>,
    /// The variables declared as Enumerations, which FMI 3.0 reaches as Int64.
    enumerations: Vec<String>,
    /// What the suites pick from the description: see [`Model::real_input`] and the others.
    picked: Picked,
}

/// Variables of the kinds the suites need, the first of each in the description.
struct Picked {
    real_input: String,
    integer_input: (String, i32),
    output: String,
    fixed_parameter: String,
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
        let enumerations = doc
            .descendants()
            .filter(|n| n.has_tag_name("Enumeration") && n.attribute("declaredType").is_some())
            .filter_map(|n| n.parent()?.attribute("name").map(str::to_owned))
            .collect();
        let fmi3 = fmi_description::fmi3_description(&xml).unwrap();
        let token = fmi_description::stated_token(&fmi3).unwrap().to_owned();
        let first = |what: &str, wanted: &dyn Fn(roxmltree::Node, roxmltree::Node) -> bool| {
            doc.descendants()
                .filter(|n| n.has_tag_name("ScalarVariable"))
                .find(|n| {
                    n.children()
                        .find(|t| t.is_element())
                        .is_some_and(|t| wanted(*n, t))
                })
                .and_then(|n| n.attribute("name"))
                .unwrap_or_else(|| panic!("{identifier} has no {what}"))
                .to_owned()
        };
        let is = |node: roxmltree::Node, attribute: &str, value: &str| {
            node.attribute(attribute) == Some(value)
        };
        let picked = Picked {
            real_input: first("Real input", &|v, t| {
                is(v, "causality", "input") && t.has_tag_name("Real")
            }),
            integer_input: {
                let name = first("Integer input in [1, max]", &|v, t| {
                    is(v, "causality", "input")
                        && t.has_tag_name("Integer")
                        && is(t, "min", "1")
                        && t.attribute("max").is_some()
                });
                let max = doc
                    .descendants()
                    .find(|n| n.has_tag_name("ScalarVariable") && is(*n, "name", &name))
                    .and_then(|n| n.children().find(|t| t.has_tag_name("Integer")))
                    .and_then(|t| t.attribute("max"))
                    .and_then(|max| max.parse().ok())
                    .unwrap();
                (name, max)
            },
            output: first("Real output", &|v, t| {
                is(v, "causality", "output") && t.has_tag_name("Real")
            }),
            fixed_parameter: first("fixed Real parameter", &|v, t| {
                is(v, "causality", "parameter")
                    && is(v, "variability", "fixed")
                    && t.has_tag_name("Real")
            }),
        };
        Model {
            identifier,
            guid,
            token,
            references,
            enumerations,
            picked,
        }
    }

    /// A Real input, which may take any finite value in any state.
    pub fn real_input(&self) -> &str {
        &self.picked.real_input
    }

    /// An Integer input declared with a range from 1.
    pub fn integer_input(&self) -> &str {
        &self.picked.integer_input.0
    }

    /// The declared maximum of [`Self::integer_input`].
    pub fn integer_input_max(&self) -> i32 {
        self.picked.integer_input.1
    }

    /// A Real output.
    pub fn output(&self) -> &str {
        &self.picked.output
    }

    /// A fixed Real parameter.
    pub fn fixed_parameter(&self) -> &str {
        &self.picked.fixed_parameter
    }

    /// An Enumeration variable, if the model has one.
    pub fn enumeration(&self) -> Option<&str> {
        self.enumerations.first().map(String::as_str)
    }

    /// The string instantiation takes in `standard`.
    pub fn token(&self, standard: Standard) -> &str {
        match standard {
            Standard::Fmi2 => &self.guid,
            Standard::Fmi3 => &self.token,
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

    /// Every model of the binary: one per description in `modelDescription/`, as the build
    /// finds them.
    pub fn all() -> Vec<Model> {
        let directory = format!("{}/modelDescription", env!("CARGO_MANIFEST_DIR"));
        let mut identifiers: Vec<String> = std::fs::read_dir(directory)
            .unwrap()
            .filter_map(|entry| {
                let path = entry.ok()?.path();
                let xml = path.extension().is_some_and(|e| e == "xml");
                xml.then(|| path.file_stem()?.to_str().map(str::to_owned))?
            })
            .collect();
        identifiers.sort();
        identifiers
            .into_iter()
            .map(|identifier| Model::load(Box::leak(identifier.into_boxed_str())))
            .collect()
    }

    /// What the suites need to know of the model that its description does not say: the
    /// one table a new model adds a row to.
    pub fn facts(&self) -> &'static Facts {
        match self.identifier {
            "SwitchedManipulator" => &Facts {
                overflow: ("u", 1e308),
                invalid_parameters: &[
                    ("tau_D", 0.0),
                    ("tau_D", f64::NAN),
                    ("tau_a", -1.0),
                    ("b1", -0.5),
                    ("a1", 0.0),
                    ("a1", -2.0),
                    ("a2", f64::INFINITY),
                    ("theta_start", f64::NAN),
                ],
                invalid_combinations: &[],
            },
            "SmcDoController" => &Facts {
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
                    ("phi", 0.0),
                    ("phi", f64::NAN),
                    ("q", -1.0),
                    ("st_alpha", -0.5),
                    ("st_beta", f64::INFINITY),
                    ("du_max", 0.0),
                    ("u_max", f64::NAN),
                ],
                invalid_combinations: &[&[("u_min", 1.0), ("u_max", 0.5)]],
            },
            "ClosedLoop" => &Facts {
                // a tunable gain so large that the second internal step computes an infinite torque
                overflow: ("controller.c", 1e308),
                invalid_parameters: &[
                    ("fixed_step", 0.0),
                    ("fixed_step", f64::NAN),
                    ("plant.tau_D", 0.0),
                    ("plant.b1", -0.5),
                    ("controller.c", 0.0),
                    ("controller.k2", -250.0),
                    ("controller.phi", -0.1),
                ],
                invalid_combinations: &[&[("controller.u_min", 2.0), ("controller.u_max", -2.0)]],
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
    /// A Real input or tunable parameter and a value of it that makes the next step of 1 s
    /// fail numerically.
    pub overflow: (&'static str, f64),
    /// Parameter values that initialization refuses, with a message naming them.
    pub invalid_parameters: &'static [(&'static str, f64)],
    /// Values refused only together, the message naming the first.
    pub invalid_combinations: &'static [&'static [(&'static str, f64)]],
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

    /// The FMI 3.0 logger, for tests that call `fmi3InstantiateCoSimulation` themselves with
    /// [`Host::environment`].
    pub fn instantiate_logger(&self) -> Fmi3LogMessageCallback {
        record3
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
    /// FMI 3.0's callback passes no instance name; its lines match any instance.
    pub fn logged_error(&self, instance: &str, pieces: &[&str]) -> bool {
        self.lines().iter().any(|l| {
            l.status == ERROR
                && l.category == "logStatusError"
                && (l.instance == instance || l.instance.is_empty())
                && l.environment == self.environment()
                && pieces.iter().all(|p| l.message.contains(p))
        })
    }

    pub fn instantiate_raw(
        &self,
        standard: Standard,
        name: Option<&str>,
        token: &str,
        logging_on: bool,
    ) -> *mut c_void {
        let name = name.map(|n| CString::new(n).unwrap());
        let name = name.as_ref().map_or(std::ptr::null(), |n| n.as_ptr());
        let token = CString::new(token).unwrap();
        unsafe {
            match standard {
                Standard::Fmi2 => fmi2Instantiate(
                    name,
                    1,
                    token.as_ptr(),
                    c"file:///tmp/resources".as_ptr(),
                    self.callbacks(),
                    0,
                    c_int::from(logging_on),
                ),
                Standard::Fmi3 => fmi3InstantiateCoSimulation(
                    name,
                    token.as_ptr(),
                    c"/tmp/resources/".as_ptr(),
                    false,
                    logging_on,
                    false,
                    false,
                    std::ptr::null(),
                    0,
                    self.callbacks.environment,
                    Some(record3),
                    null_mut(),
                ),
            }
        }
    }

    pub fn free_raw(&self, standard: Standard, instance: *mut c_void) {
        unsafe {
            match standard {
                Standard::Fmi2 => fmi2FreeInstance(instance),
                Standard::Fmi3 => fmi3FreeInstance(instance),
            }
        }
    }

    /// An FMI 2.0 instance.
    pub fn instantiate<'h>(&'h self, model: &Model, name: &str) -> Instance<'h> {
        self.instantiate_in(Standard::Fmi2, model, name)
    }

    pub fn instantiate_in<'h>(
        &'h self,
        standard: Standard,
        model: &Model,
        name: &str,
    ) -> Instance<'h> {
        let component = self.instantiate_raw(standard, Some(name), model.token(standard), false);
        assert!(
            !component.is_null(),
            "instantiation of {} through {standard:?} failed: {:?}",
            model.identifier,
            self.lines()
        );
        Instance {
            component,
            host: self,
            standard,
            references: model.references.clone(),
            enumerations: model.enumerations.clone(),
            name: name.to_owned(),
            experiment: std::cell::Cell::new((0.0, None)),
        }
    }
}

pub struct Instance<'h> {
    pub component: *mut c_void,
    pub host: &'h Host,
    pub standard: Standard,
    references: HashMap<String, u32>,
    enumerations: Vec<String>,
    pub name: String,
    /// FMI 3.0 passes the experiment to fmi3EnterInitializationMode; `setup` keeps it here.
    experiment: std::cell::Cell<(f64, Option<f64>)>,
}

impl Instance<'_> {
    pub fn vr(&self, name: &str) -> u32 {
        *self
            .references
            .get(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }

    /// `fmi2SetupExperiment`; in FMI 3.0 the experiment is kept for
    /// `fmi3EnterInitializationMode`, which checks it.
    pub fn setup(&self, start: f64, stop: Option<f64>) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe {
                fmi2SetupExperiment(
                    self.component,
                    0,
                    0.0,
                    start,
                    c_int::from(stop.is_some()),
                    stop.unwrap_or(0.0),
                )
            },
            Standard::Fmi3 => {
                self.experiment.set((start, stop));
                OK
            }
        }
    }

    pub fn enter_initialization(&self) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2EnterInitializationMode(self.component) },
            Standard::Fmi3 => {
                let (start, stop) = self.experiment.get();
                unsafe {
                    fmi3EnterInitializationMode(
                        self.component,
                        false,
                        0.0,
                        start,
                        stop.is_some(),
                        stop.unwrap_or(0.0),
                    )
                }
            }
        }
    }

    pub fn exit_initialization(&self) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2ExitInitializationMode(self.component) },
            Standard::Fmi3 => unsafe { fmi3ExitInitializationMode(self.component) },
        }
    }

    /// setup, enter and exit initialization, all expected to succeed.
    pub fn initialize(&self, start: f64, stop: Option<f64>) {
        assert_eq!(self.setup(start, stop), OK);
        assert_eq!(self.enter_initialization(), OK, "{:?}", self.host.lines());
        assert_eq!(self.exit_initialization(), OK, "{:?}", self.host.lines());
    }

    pub fn set_real(&self, name: &str, value: f64) -> c_int {
        let vr = self.vr(name);
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2SetReal(self.component, &vr, 1, &value) },
            Standard::Fmi3 => unsafe { fmi3SetFloat64(self.component, &vr, 1, &value, 1) },
        }
    }

    pub fn set_integer(&self, name: &str, value: i32) -> c_int {
        let vr = self.vr(name);
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2SetInteger(self.component, &vr, 1, &value) },
            Standard::Fmi3 if self.enumerations.iter().any(|e| e == name) => {
                let value = i64::from(value);
                unsafe { fmi3SetInt64(self.component, &vr, 1, &value, 1) }
            }
            Standard::Fmi3 => unsafe { fmi3SetInt32(self.component, &vr, 1, &value, 1) },
        }
    }

    pub fn set_boolean(&self, name: &str, value: bool) -> c_int {
        let vr = self.vr(name);
        match self.standard {
            Standard::Fmi2 => {
                let value = c_int::from(value);
                unsafe { fmi2SetBoolean(self.component, &vr, 1, &value) }
            }
            Standard::Fmi3 => {
                let value = u8::from(value);
                unsafe { fmi3SetBoolean(self.component, &vr, 1, &value, 1) }
            }
        }
    }

    pub fn real(&self, name: &str) -> f64 {
        let (status, value) = self.try_real(name);
        assert_eq!(status, OK, "get {name}: {:?}", self.host.lines());
        value
    }

    pub fn try_real(&self, name: &str) -> (c_int, f64) {
        let vr = self.vr(name);
        let mut value = f64::NAN;
        let status = match self.standard {
            Standard::Fmi2 => unsafe { fmi2GetReal(self.component, &vr, 1, &mut value) },
            Standard::Fmi3 => unsafe { fmi3GetFloat64(self.component, &vr, 1, &mut value, 1) },
        };
        (status, value)
    }

    pub fn integer(&self, name: &str) -> i32 {
        let vr = self.vr(name);
        let mut value = 0;
        let status = match self.standard {
            Standard::Fmi2 => unsafe { fmi2GetInteger(self.component, &vr, 1, &mut value) },
            Standard::Fmi3 if self.enumerations.iter().any(|e| e == name) => {
                let mut wide = 0i64;
                let status = unsafe { fmi3GetInt64(self.component, &vr, 1, &mut wide, 1) };
                value = i32::try_from(wide).unwrap();
                status
            }
            Standard::Fmi3 => unsafe { fmi3GetInt32(self.component, &vr, 1, &mut value, 1) },
        };
        assert_eq!(status, OK, "get {name}: {:?}", self.host.lines());
        value
    }

    pub fn step(&self, t: f64, h: f64) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2DoStep(self.component, t, h, 1) },
            Standard::Fmi3 => {
                let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
                let status = unsafe {
                    fmi3DoStep(
                        self.component,
                        t,
                        h,
                        true,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    )
                };
                assert!(
                    !event && !terminate && !early,
                    "a synchronous step to the end"
                );
                if status == OK {
                    assert_eq!(last, t + h, "lastSuccessfulTime");
                }
                status
            }
        }
    }

    pub fn terminate(&self) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2Terminate(self.component) },
            Standard::Fmi3 => unsafe { fmi3Terminate(self.component) },
        }
    }

    pub fn reset(&self) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2Reset(self.component) },
            Standard::Fmi3 => unsafe { fmi3Reset(self.component) },
        }
    }

    pub fn get_state(&self) -> *mut c_void {
        let mut state = null_mut();
        assert_eq!(self.get_state_into(&mut state), OK);
        state
    }

    /// Get*FMUstate into `state`, which may hold a state to update in place.
    pub fn get_state_into(&self, state: *mut *mut c_void) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2GetFMUstate(self.component, state) },
            Standard::Fmi3 => unsafe { fmi3GetFMUState(self.component, state) },
        }
    }

    pub fn set_state(&self, state: *mut c_void) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2SetFMUstate(self.component, state) },
            Standard::Fmi3 => unsafe { fmi3SetFMUState(self.component, state) },
        }
    }

    pub fn free_state(&self, mut state: *mut c_void) {
        assert_eq!(self.free_state_at(&mut state), OK);
        assert!(state.is_null());
    }

    pub fn free_state_at(&self, state: *mut *mut c_void) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2FreeFMUstate(self.component, state) },
            Standard::Fmi3 => unsafe { fmi3FreeFMUState(self.component, state) },
        }
    }

    pub fn serialized_size(&self, state: *mut c_void, size: *mut usize) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2SerializedFMUstateSize(self.component, state, size) },
            Standard::Fmi3 => unsafe { fmi3SerializedFMUStateSize(self.component, state, size) },
        }
    }

    pub fn serialize_into(&self, state: *mut c_void, buffer: *mut u8, size: usize) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2SerializeFMUstate(self.component, state, buffer, size) },
            Standard::Fmi3 => unsafe { fmi3SerializeFMUState(self.component, state, buffer, size) },
        }
    }

    pub fn serialize(&self, state: *mut c_void) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(self.serialized_size(state, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(self.serialize_into(state, bytes.as_mut_ptr(), size), OK);
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (c_int, *mut c_void) {
        let mut state = null_mut();
        let status = self.deserialize_raw(bytes.as_ptr(), bytes.len(), &mut state);
        (status, state)
    }

    pub fn deserialize_raw(&self, bytes: *const u8, size: usize, state: *mut *mut c_void) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe {
                fmi2DeSerializeFMUstate(self.component, bytes, size, state)
            },
            Standard::Fmi3 => unsafe {
                fmi3DeserializeFMUState(self.component, bytes, size, state)
            },
        }
    }

    /// `Set*` by value reference: Real, Integer (FMI 3.0: Int32), Boolean.
    pub fn set_real_vr(&self, vr: u32, value: f64) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2SetReal(self.component, &vr, 1, &value) },
            Standard::Fmi3 => unsafe { fmi3SetFloat64(self.component, &vr, 1, &value, 1) },
        }
    }

    pub fn set_integer_vr(&self, vr: u32, value: i32) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2SetInteger(self.component, &vr, 1, &value) },
            Standard::Fmi3 => unsafe { fmi3SetInt32(self.component, &vr, 1, &value, 1) },
        }
    }

    pub fn set_boolean_vr(&self, vr: u32, value: c_int) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2SetBoolean(self.component, &vr, 1, &value) },
            Standard::Fmi3 => {
                let byte = value as u8;
                unsafe { fmi3SetBoolean(self.component, &vr, 1, &byte, 1) }
            }
        }
    }

    pub fn get_real_vr(&self, vr: u32) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2GetReal(self.component, &vr, 1, &mut 0.0) },
            Standard::Fmi3 => unsafe { fmi3GetFloat64(self.component, &vr, 1, &mut 0.0, 1) },
        }
    }

    pub fn get_integer_vr(&self, vr: u32) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2GetInteger(self.component, &vr, 1, &mut 0) },
            Standard::Fmi3 => unsafe { fmi3GetInt32(self.component, &vr, 1, &mut 0, 1) },
        }
    }

    pub fn get_boolean_vr(&self, vr: u32) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe { fmi2GetBoolean(self.component, &vr, 1, &mut 0) },
            Standard::Fmi3 => unsafe { fmi3GetBoolean(self.component, &vr, 1, &mut 0, 1) },
        }
    }

    pub fn set_debug_logging(&self, on: bool) -> c_int {
        match self.standard {
            Standard::Fmi2 => unsafe {
                fmi2SetDebugLogging(self.component, c_int::from(on), 0, std::ptr::null())
            },
            Standard::Fmi3 => unsafe {
                fmi3SetDebugLogging(self.component, on, 0, std::ptr::null())
            },
        }
    }

    /// The FMI 3.0 name of an FMI 2.0 function, for messages: `fmi2DoStep` -> `fmi3DoStep`.
    pub fn function(&self, fmi2_name: &str) -> String {
        match self.standard {
            Standard::Fmi2 => fmi2_name.to_owned(),
            Standard::Fmi3 => fmi2_name
                .replace("fmi2", "fmi3")
                .replace("FMUstate", "FMUState")
                .replace("DeSerialize", "Deserialize")
                .replace("GetReal", "GetFloat64")
                .replace("SetReal", "SetFloat64"),
        }
    }

    /// Whether an error line from this instance contains every piece.
    pub fn logged_error(&self, pieces: &[&str]) -> bool {
        self.host.logged_error(&self.name, pieces)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        self.host.free_raw(self.standard, self.component)
    }
}
