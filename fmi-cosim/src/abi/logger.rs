//! The host's logging callback, of either standard, bound to one instance: the log sink of
//! every instance the C ABI makes.

use super::headers::fmi2::{fmi2CallbackLogger, fmi2Status};
use super::headers::fmi3::{fmi3LogMessageCallback, fmi3Status};
use crate::logging::{Category, LogSink};
use crate::status::Status;
use std::ffi::{c_void, CString};

#[derive(Clone, Copy)]
enum Callback {
    /// `fmi2CallbackLogger`, printf-style, with the instance name; never NULL here, since
    /// FMI 2.0 requires it and instantiation refuses a NULL one.
    Fmi2(fmi2CallbackLogger),
    /// `fmi3LogMessageCallback`, the finished message; FMI 3.0 lets the host pass NULL, and
    /// then nothing is logged.
    Fmi3(fmi3LogMessageCallback),
}

/// The host's logger, bound to one instance's name and the host's environment pointer.
pub struct Logger {
    callback: Callback,
    environment: *mut c_void,
    instance_name: CString,
    name: String,
}

impl Logger {
    pub(super) fn fmi2(callback: fmi2CallbackLogger, environment: *mut c_void, name: &str) -> Self {
        Logger::with(Callback::Fmi2(callback), environment, name)
    }

    pub(super) fn fmi3(
        callback: fmi3LogMessageCallback,
        environment: *mut c_void,
        name: &str,
    ) -> Self {
        Logger::with(Callback::Fmi3(callback), environment, name)
    }

    fn with(callback: Callback, environment: *mut c_void, name: &str) -> Self {
        Logger {
            callback,
            environment,
            instance_name: c_text(name),
            name: name.to_owned(),
        }
    }
}

impl LogSink for Logger {
    fn instance_name(&self) -> &str {
        &self.name
    }

    fn log(&self, status: Status, category: Category, message: &str) {
        match self.callback {
            Callback::Fmi2(Some(callback)) => {
                // the finished text goes as the format argument with every `%` doubled: C
                // hosts run it through printf, ctypes hosts (fmpy) cannot read varargs
                let text = c_text(&message.replace('%', "%%"));
                // SAFETY: the host keeps the callback and its environment valid while the
                // instance lives (FMI 2.0, 2.1.5); every string passed is NUL-terminated and
                // outlives the call.
                unsafe {
                    callback(
                        self.environment,
                        self.instance_name.as_ptr(),
                        status as fmi2Status,
                        category.c_name().as_ptr(),
                        text.as_ptr(),
                    )
                }
            }
            Callback::Fmi3(Some(callback)) => {
                let text = c_text(message);
                // SAFETY: as for FMI 2.0 (FMI 3.0, 2.3.1: the callback and the environment
                // stay valid until the instance is freed).
                unsafe {
                    callback(
                        self.environment,
                        status as fmi3Status,
                        category.c_name().as_ptr(),
                        text.as_ptr(),
                    )
                }
            }
            Callback::Fmi2(None) | Callback::Fmi3(None) => {}
        }
    }
}

pub(super) fn c_text(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}
