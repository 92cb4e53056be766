//! The host: it calls a loaded binary's C functions as a C importer would, with a logger that
//! records every line, and drives instances of either standard through one interface.

// The host side: its unsafe blocks call the C ABI with arguments it owns, or with the raw
// pointers a group hands it on purpose, which the FMU must survive.
#![allow(
    unsafe_code,
    clippy::undocumented_unsafe_blocks,
    clippy::not_unsafe_ptr_arg_deref
)]

use crate::binary::{Binary, Fmi2Functions, Fmi2ModelExchangeFunctions, Fmi3Functions};
use crate::model::Model;
use crate::standard::{Interface, Standard};
use fmi_cosim::abi::headers::fmi2::{
    fmi2CallbackFunctions, fmi2CallbackLogger, fmi2EventInfo, fmi2Status,
};
use fmi_cosim::abi::headers::fmi3::{fmi3LogMessageCallback, fmi3Status};
use std::cell::Cell;
use std::collections::HashSet;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::{Arc, Mutex};

/// The statuses, as both standards' functions return them.
pub const OK: u32 = 0;
pub const WARNING: u32 = 1;
pub const DISCARD: u32 = 2;
pub const ERROR: u32 = 3;
pub const FATAL: u32 = 4;

#[derive(Clone, Debug)]
pub struct LogLine {
    /// FMI 3.0's callback passes no instance name: empty there.
    pub instance: String,
    pub status: u32,
    pub category: String,
    pub message: String,
    pub environment: usize,
}

type Log = Mutex<Vec<LogLine>>;

fn text(pointer: *const c_char) -> String {
    if pointer.is_null() {
        return String::new();
    }
    unsafe { CStr::from_ptr(pointer) }
        .to_string_lossy()
        .into_owned()
}

/// `fmi2CallbackLogger`, reading only the fixed arguments as ctypes hosts do: the FMU passes
/// the finished message as the format string's only content.
unsafe extern "C" fn record2(
    environment: *mut c_void,
    instance: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    message: *const c_char,
) {
    let log = unsafe { &*(environment as *const Log) };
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
    status: fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    let log = unsafe { &*(environment as *const Log) };
    log.lock().unwrap().push(LogLine {
        instance: String::new(),
        status,
        category: text(category),
        message: text(message),
        environment: environment as usize,
    });
}

/// Owns the logger's storage and the callback struct; both outlive every instance.
pub struct Host {
    pub binary: Arc<Binary>,
    log: Box<Log>,
    callbacks: Box<fmi2CallbackFunctions>,
}

impl Host {
    pub fn new(binary: Arc<Binary>) -> Host {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let environment = &*log as *const Log as *mut c_void;
        // a function with the fixed arguments only, as the variadic callback's pointer
        let logger: fmi2CallbackLogger = Some(unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    fmi2Status,
                    *const c_char,
                    *const c_char,
                ),
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    fmi2Status,
                    *const c_char,
                    *const c_char,
                    ...
                ),
            >(record2)
        });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: environment,
        });
        Host {
            binary,
            log,
            callbacks,
        }
    }

    pub fn fmi2(&self) -> &Fmi2Functions {
        self.binary.fmi2()
    }

    pub fn fmi3(&self) -> &Fmi3Functions {
        self.binary.fmi3()
    }

    pub fn fmi2_model_exchange(&self) -> &Fmi2ModelExchangeFunctions {
        self.binary.fmi2_model_exchange()
    }

    pub fn callbacks(&self) -> *const fmi2CallbackFunctions {
        &*self.callbacks
    }

    /// Callbacks as a careless host fills them: everything but the logger.
    pub fn callbacks_without_logger(&self) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: None,
            ..*self.callbacks
        }
    }

    /// The FMI 3.0 logger, for groups that call the instantiate functions themselves with
    /// [`Host::environment`].
    pub fn logger3(&self) -> fmi3LogMessageCallback {
        Some(record3)
    }

    pub fn environment(&self) -> *mut c_void {
        self.callbacks.componentEnvironment
    }

    pub fn lines(&self) -> Vec<LogLine> {
        self.log.lock().unwrap().clone()
    }

    pub fn clear(&self) {
        self.log.lock().unwrap().clear();
    }

    /// Whether an error line for `instance` containing every piece came through the logger
    /// with this host's environment pointer; FMI 3.0's lines match any instance.
    pub fn logged_error(&self, instance: &str, pieces: &[&str]) -> bool {
        self.lines().iter().any(|l| {
            l.status == ERROR
                && l.category == "logStatusError"
                && (l.instance == instance || l.instance.is_empty())
                && l.environment == self.environment() as usize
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
        self.instantiate_for(Interface::CoSimulation, standard, name, token, logging_on)
    }

    pub fn instantiate_for(
        &self,
        interface: Interface,
        standard: Standard,
        name: Option<&str>,
        token: &str,
        logging_on: bool,
    ) -> *mut c_void {
        let name = name.map(|n| CString::new(n).unwrap());
        let name = name.as_ref().map_or(null(), |n| n.as_ptr());
        let token = CString::new(token).unwrap();
        unsafe {
            match (standard, interface) {
                (Standard::Fmi3, Interface::ModelExchange) => {
                    (self.fmi3().fmi3InstantiateModelExchange)(
                        name,
                        token.as_ptr(),
                        c"/tmp/resources/".as_ptr(),
                        false,
                        logging_on,
                        self.environment(),
                        self.logger3(),
                    )
                }
                (Standard::Fmi2, _) => (self.fmi2().fmi2Instantiate)(
                    name,
                    match interface {
                        Interface::CoSimulation => 1,
                        Interface::ModelExchange => 0,
                    },
                    token.as_ptr(),
                    c"file:///tmp/resources".as_ptr(),
                    self.callbacks(),
                    0,
                    c_int::from(logging_on),
                ),
                (Standard::Fmi3, Interface::CoSimulation) => {
                    (self.fmi3().fmi3InstantiateCoSimulation)(
                        name,
                        token.as_ptr(),
                        c"/tmp/resources/".as_ptr(),
                        false,
                        logging_on,
                        false,
                        false,
                        null(),
                        0,
                        self.environment(),
                        self.logger3(),
                        None,
                    )
                }
            }
        }
    }

    pub fn free_raw(&self, standard: Standard, instance: *mut c_void) {
        unsafe {
            match standard {
                Standard::Fmi2 => (self.fmi2().fmi2FreeInstance)(instance),
                Standard::Fmi3 => (self.fmi3().fmi3FreeInstance)(instance),
            }
        }
    }

    pub fn instantiate<'h>(
        &'h self,
        standard: Standard,
        model: &Model,
        name: &str,
    ) -> Instance<'h> {
        self.instantiate_interface(Interface::CoSimulation, standard, model, name)
    }

    pub fn instantiate_interface<'h>(
        &'h self,
        interface: Interface,
        standard: Standard,
        model: &Model,
        name: &str,
    ) -> Instance<'h> {
        let component = self.instantiate_for(
            interface,
            standard,
            Some(name),
            model.token(standard),
            false,
        );
        assert!(
            !component.is_null(),
            "instantiation of {} for {interface:?} through {standard:?} failed: {:?}",
            model.identifier,
            self.lines()
        );
        Instance {
            component,
            host: self,
            interface,
            standard,
            model: model.clone(),
            name: name.to_owned(),
            experiment: Cell::new((0.0, None)),
        }
    }
}

/// One instance of a model, through one standard.
pub struct Instance<'h> {
    pub component: *mut c_void,
    pub host: &'h Host,
    pub interface: Interface,
    pub standard: Standard,
    pub model: Model,
    pub name: String,
    /// FMI 3.0 passes the experiment to fmi3EnterInitializationMode; `setup` keeps it here.
    experiment: Cell<(f64, Option<f64>)>,
}

impl Instance<'_> {
    fn f2(&self) -> &Fmi2Functions {
        self.host.fmi2()
    }

    fn f3(&self) -> &Fmi3Functions {
        self.host.fmi3()
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.model.vr(name)
    }

    fn enumerations(&self) -> &HashSet<String> {
        &self.model.enumerations
    }

    /// `fmi2SetupExperiment`; in FMI 3.0 the experiment is kept for
    /// `fmi3EnterInitializationMode`, which checks it.
    pub fn setup(&self, start: f64, stop: Option<f64>) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe {
                (self.f2().fmi2SetupExperiment)(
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

    pub fn enter_initialization(&self) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2EnterInitializationMode)(self.component) },
            Standard::Fmi3 => {
                let (start, stop) = self.experiment.get();
                unsafe {
                    (self.f3().fmi3EnterInitializationMode)(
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

    pub fn exit_initialization(&self) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2ExitInitializationMode)(self.component) },
            Standard::Fmi3 => unsafe { (self.f3().fmi3ExitInitializationMode)(self.component) },
        }
    }

    /// setup, enter and exit initialization, all expected to succeed.
    pub fn initialize(&self, start: f64, stop: Option<f64>) {
        assert_eq!(self.setup(start, stop), OK);
        assert_eq!(self.enter_initialization(), OK, "{:?}", self.host.lines());
        assert_eq!(self.exit_initialization(), OK, "{:?}", self.host.lines());
    }

    pub fn set_real(&self, name: &str, value: f64) -> u32 {
        self.set_real_vr(self.vr(name), value)
    }

    pub fn set_integer(&self, name: &str, value: i32) -> u32 {
        let vr = self.vr(name);
        match self.standard {
            Standard::Fmi3 if self.enumerations().contains(name) => {
                let value = i64::from(value);
                unsafe { (self.f3().fmi3SetInt64)(self.component, &vr, 1, &value, 1) }
            }
            _ => self.set_integer_vr(vr, value),
        }
    }

    pub fn set_boolean(&self, name: &str, value: bool) -> u32 {
        self.set_boolean_vr(self.vr(name), c_int::from(value))
    }

    /// A value given as a number, set as the variable's type takes it: a Real, a whole
    /// number for an Integer or Enumeration, nonzero for a true Boolean.
    pub fn set_number(&self, name: &str, value: f64) -> u32 {
        match self.model.kind(name) {
            fmi_description::Kind::Real => self.set_real(name, value),
            fmi_description::Kind::Boolean => self.set_boolean(name, value != 0.0),
            _ => self.set_integer(name, value as i32),
        }
    }

    /// Any variable's value as a number (see [`Instance::set_number`]), or the status that
    /// refused the read.
    pub fn try_number(&self, name: &str) -> (u32, f64) {
        match self.model.kind(name) {
            fmi_description::Kind::Real => self.try_real(name),
            fmi_description::Kind::Boolean => {
                let (status, value) = self.try_boolean(name);
                (status, f64::from(u8::from(value)))
            }
            _ => {
                let (status, value) = self.try_integer(name);
                (status, f64::from(value))
            }
        }
    }

    pub fn number(&self, name: &str) -> f64 {
        let (status, value) = self.try_number(name);
        assert_eq!(status, OK, "get {name}: {:?}", self.host.lines());
        value
    }

    pub fn real(&self, name: &str) -> f64 {
        let (status, value) = self.try_real(name);
        assert_eq!(status, OK, "get {name}: {:?}", self.host.lines());
        value
    }

    pub fn try_real(&self, name: &str) -> (u32, f64) {
        let vr = self.vr(name);
        let mut value = f64::NAN;
        let status = match self.standard {
            Standard::Fmi2 => unsafe {
                (self.f2().fmi2GetReal)(self.component, &vr, 1, &mut value)
            },
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3GetFloat64)(self.component, &vr, 1, &mut value, 1)
            },
        };
        (status, value)
    }

    pub fn integer(&self, name: &str) -> i32 {
        let (status, value) = self.try_integer(name);
        assert_eq!(status, OK, "get {name}: {:?}", self.host.lines());
        value
    }

    pub fn try_integer(&self, name: &str) -> (u32, i32) {
        let vr = self.vr(name);
        let mut value = 0;
        let status = match self.standard {
            Standard::Fmi2 => unsafe {
                (self.f2().fmi2GetInteger)(self.component, &vr, 1, &mut value)
            },
            Standard::Fmi3 if self.enumerations().contains(name) => {
                let mut wide = 0i64;
                let status =
                    unsafe { (self.f3().fmi3GetInt64)(self.component, &vr, 1, &mut wide, 1) };
                value = i32::try_from(wide).unwrap_or(i32::MIN);
                status
            }
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3GetInt32)(self.component, &vr, 1, &mut value, 1)
            },
        };
        (status, value)
    }

    pub fn try_boolean(&self, name: &str) -> (u32, bool) {
        let vr = self.vr(name);
        match self.standard {
            Standard::Fmi2 => {
                let mut value = 0;
                let status =
                    unsafe { (self.f2().fmi2GetBoolean)(self.component, &vr, 1, &mut value) };
                (status, value != 0)
            }
            Standard::Fmi3 => {
                let mut value = false;
                let status =
                    unsafe { (self.f3().fmi3GetBoolean)(self.component, &vr, 1, &mut value, 1) };
                (status, value)
            }
        }
    }

    pub fn step(&self, t: f64, h: f64) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2DoStep)(self.component, t, h, 1) },
            Standard::Fmi3 => {
                let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
                let status = unsafe {
                    (self.f3().fmi3DoStep)(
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

    pub fn terminate(&self) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2Terminate)(self.component) },
            Standard::Fmi3 => unsafe { (self.f3().fmi3Terminate)(self.component) },
        }
    }

    pub fn reset(&self) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2Reset)(self.component) },
            Standard::Fmi3 => unsafe { (self.f3().fmi3Reset)(self.component) },
        }
    }

    pub fn get_state(&self) -> *mut c_void {
        let mut state = null_mut();
        assert_eq!(
            self.get_state_into(&mut state),
            OK,
            "{:?}",
            self.host.lines()
        );
        state
    }

    /// Get*FMUstate into `state`, which may hold a state to update in place.
    pub fn get_state_into(&self, state: *mut *mut c_void) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2GetFMUstate)(self.component, state) },
            Standard::Fmi3 => unsafe { (self.f3().fmi3GetFMUState)(self.component, state) },
        }
    }

    pub fn set_state(&self, state: *mut c_void) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2SetFMUstate)(self.component, state) },
            Standard::Fmi3 => unsafe { (self.f3().fmi3SetFMUState)(self.component, state) },
        }
    }

    pub fn free_state(&self, mut state: *mut c_void) {
        assert_eq!(self.free_state_at(&mut state), OK);
        assert!(state.is_null());
    }

    pub fn free_state_at(&self, state: *mut *mut c_void) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2FreeFMUstate)(self.component, state) },
            Standard::Fmi3 => unsafe { (self.f3().fmi3FreeFMUState)(self.component, state) },
        }
    }

    pub fn serialized_size(&self, state: *mut c_void, size: *mut usize) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe {
                (self.f2().fmi2SerializedFMUstateSize)(self.component, state, size)
            },
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3SerializedFMUStateSize)(self.component, state, size)
            },
        }
    }

    pub fn serialize_into(&self, state: *mut c_void, buffer: *mut u8, size: usize) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe {
                (self.f2().fmi2SerializeFMUstate)(self.component, state, buffer.cast(), size)
            },
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3SerializeFMUState)(self.component, state, buffer, size)
            },
        }
    }

    pub fn serialize(&self, state: *mut c_void) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(self.serialized_size(state, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(self.serialize_into(state, bytes.as_mut_ptr(), size), OK);
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (u32, *mut c_void) {
        let mut state = null_mut();
        let status = self.deserialize_raw(bytes.as_ptr(), bytes.len(), &mut state);
        (status, state)
    }

    pub fn deserialize_raw(&self, bytes: *const u8, size: usize, state: *mut *mut c_void) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe {
                (self.f2().fmi2DeSerializeFMUstate)(self.component, bytes.cast(), size, state)
            },
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3DeserializeFMUState)(self.component, bytes, size, state)
            },
        }
    }

    /// `Set*` by value reference: Real, Integer (FMI 3.0: Int32), Boolean.
    pub fn set_real_vr(&self, vr: u32, value: f64) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2SetReal)(self.component, &vr, 1, &value) },
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3SetFloat64)(self.component, &vr, 1, &value, 1)
            },
        }
    }

    pub fn set_integer_vr(&self, vr: u32, value: i32) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2SetInteger)(self.component, &vr, 1, &value) },
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3SetInt32)(self.component, &vr, 1, &value, 1)
            },
        }
    }

    /// A Boolean from an `int`: FMI 2.0 passes it as it is, FMI 3.0 as `value != 0`.
    pub fn set_boolean_vr(&self, vr: u32, value: c_int) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2SetBoolean)(self.component, &vr, 1, &value) },
            Standard::Fmi3 => {
                let flag = value != 0;
                unsafe { (self.f3().fmi3SetBoolean)(self.component, &vr, 1, &flag, 1) }
            }
        }
    }

    pub fn get_real_vr(&self, vr: u32) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2GetReal)(self.component, &vr, 1, &mut 0.0) },
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3GetFloat64)(self.component, &vr, 1, &mut 0.0, 1)
            },
        }
    }

    pub fn get_integer_vr(&self, vr: u32) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2GetInteger)(self.component, &vr, 1, &mut 0) },
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3GetInt32)(self.component, &vr, 1, &mut 0, 1)
            },
        }
    }

    pub fn get_boolean_vr(&self, vr: u32) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.f2().fmi2GetBoolean)(self.component, &vr, 1, &mut 0) },
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3GetBoolean)(self.component, &vr, 1, &mut false, 1)
            },
        }
    }

    /// Every category on or off.
    pub fn set_debug_logging(&self, on: bool) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe {
                (self.f2().fmi2SetDebugLogging)(self.component, c_int::from(on), 0, null())
            },
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3SetDebugLogging)(self.component, on, 0, null())
            },
        }
    }

    /// This standard's name of an FMI 2.0 function, for messages.
    pub fn function(&self, fmi2_name: &str) -> String {
        self.standard.function(fmi2_name)
    }

    /// Whether an error line from this instance contains every piece.
    pub fn logged_error(&self, pieces: &[&str]) -> bool {
        self.host.logged_error(&self.name, pieces)
    }
}

/// What an event update returned (`fmi2EventInfo`, `fmi3UpdateDiscreteStates`'s outputs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventUpdate {
    pub needs_update: bool,
    pub terminate: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// Model Exchange, through either standard.
impl Instance<'_> {
    fn me2(&self) -> &Fmi2ModelExchangeFunctions {
        self.host.fmi2_model_exchange()
    }

    pub fn enter_event_mode(&self) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.me2().fmi2EnterEventMode)(self.component) },
            Standard::Fmi3 => unsafe { (self.f3().fmi3EnterEventMode)(self.component) },
        }
    }

    pub fn update_discrete_states(&self) -> (u32, EventUpdate) {
        match self.standard {
            Standard::Fmi2 => {
                let mut info = fmi2EventInfo {
                    newDiscreteStatesNeeded: 7,
                    terminateSimulation: 7,
                    nominalsOfContinuousStatesChanged: 7,
                    valuesOfContinuousStatesChanged: 7,
                    nextEventTimeDefined: 7,
                    nextEventTime: f64::NAN,
                };
                let status =
                    unsafe { (self.me2().fmi2NewDiscreteStates)(self.component, &mut info) };
                let update = EventUpdate {
                    needs_update: info.newDiscreteStatesNeeded != 0,
                    terminate: info.terminateSimulation != 0,
                    nominals_changed: info.nominalsOfContinuousStatesChanged != 0,
                    values_changed: info.valuesOfContinuousStatesChanged != 0,
                    next_event_time: (info.nextEventTimeDefined != 0).then_some(info.nextEventTime),
                };
                (status, update)
            }
            Standard::Fmi3 => {
                let (mut needs, mut terminate, mut nominals, mut values, mut defined) =
                    (true, true, true, true, true);
                let mut next = f64::NAN;
                let status = unsafe {
                    (self.f3().fmi3UpdateDiscreteStates)(
                        self.component,
                        &mut needs,
                        &mut terminate,
                        &mut nominals,
                        &mut values,
                        &mut defined,
                        &mut next,
                    )
                };
                let update = EventUpdate {
                    needs_update: needs,
                    terminate,
                    nominals_changed: nominals,
                    values_changed: values,
                    next_event_time: defined.then_some(next),
                };
                (status, update)
            }
        }
    }

    pub fn enter_continuous_time_mode(&self) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.me2().fmi2EnterContinuousTimeMode)(self.component) },
            Standard::Fmi3 => unsafe { (self.f3().fmi3EnterContinuousTimeMode)(self.component) },
        }
    }

    /// Returns the status and whether the FMU asked for Event Mode or the end.
    pub fn completed_integrator_step(&self) -> (u32, bool, bool) {
        match self.standard {
            Standard::Fmi2 => {
                let (mut enter, mut terminate) = (7, 7);
                let status = unsafe {
                    (self.me2().fmi2CompletedIntegratorStep)(
                        self.component,
                        1,
                        &mut enter,
                        &mut terminate,
                    )
                };
                (status, enter != 0, terminate != 0)
            }
            Standard::Fmi3 => {
                let (mut enter, mut terminate) = (true, true);
                let status = unsafe {
                    (self.f3().fmi3CompletedIntegratorStep)(
                        self.component,
                        true,
                        &mut enter,
                        &mut terminate,
                    )
                };
                (status, enter, terminate)
            }
        }
    }

    pub fn set_time(&self, time: f64) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe { (self.me2().fmi2SetTime)(self.component, time) },
            Standard::Fmi3 => unsafe { (self.f3().fmi3SetTime)(self.component, time) },
        }
    }

    pub fn set_continuous_states(&self, states: &[f64]) -> u32 {
        self.set_continuous_states_raw(states.as_ptr(), states.len())
    }

    pub fn set_continuous_states_raw(&self, states: *const f64, n: usize) -> u32 {
        match self.standard {
            Standard::Fmi2 => unsafe {
                (self.me2().fmi2SetContinuousStates)(self.component, states, n)
            },
            Standard::Fmi3 => unsafe {
                (self.f3().fmi3SetContinuousStates)(self.component, states, n)
            },
        }
    }

    /// One of the four array getters of Model Exchange into `values`.
    pub fn get_array(&self, array: Array, values: *mut f64, n: usize) -> u32 {
        let c = self.component;
        unsafe {
            match (self.standard, array) {
                (Standard::Fmi2, Array::States) => {
                    (self.me2().fmi2GetContinuousStates)(c, values, n)
                }
                (Standard::Fmi2, Array::Derivatives) => {
                    (self.me2().fmi2GetDerivatives)(c, values, n)
                }
                (Standard::Fmi2, Array::EventIndicators) => {
                    (self.me2().fmi2GetEventIndicators)(c, values, n)
                }
                (Standard::Fmi2, Array::Nominals) => {
                    (self.me2().fmi2GetNominalsOfContinuousStates)(c, values, n)
                }
                (Standard::Fmi3, Array::States) => {
                    (self.f3().fmi3GetContinuousStates)(c, values, n)
                }
                (Standard::Fmi3, Array::Derivatives) => {
                    (self.f3().fmi3GetContinuousStateDerivatives)(c, values, n)
                }
                (Standard::Fmi3, Array::EventIndicators) => {
                    (self.f3().fmi3GetEventIndicators)(c, values, n)
                }
                (Standard::Fmi3, Array::Nominals) => {
                    (self.f3().fmi3GetNominalsOfContinuousStates)(c, values, n)
                }
            }
        }
    }

    /// The array of the model's size, or the status that refused it.
    pub fn array(&self, array: Array) -> (u32, Vec<f64>) {
        let n = match array {
            Array::EventIndicators => self.model.event_indicators(),
            _ => self.model.continuous_states(),
        };
        let mut values = vec![f64::NAN; n];
        let status = self.get_array(array, values.as_mut_ptr(), n);
        (status, values)
    }
}

/// The arrays Model Exchange reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Array {
    States,
    Derivatives,
    EventIndicators,
    Nominals,
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        self.host.free_raw(self.standard, self.component)
    }
}
