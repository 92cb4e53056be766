//! Log categories, the sink a log line goes to, and the per-instance filter in front of it.

use crate::status::Status;
use std::ffi::CStr;
use std::fmt;

/// The categories this layer logs under; each model description declares all of them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events,
    Warning,
    Error,
    Fatal,
    Calls,
}

impl Category {
    pub const ALL: [Category; 5] = [
        Category::Events,
        Category::Warning,
        Category::Error,
        Category::Fatal,
        Category::Calls,
    ];

    pub fn c_name(self) -> &'static CStr {
        match self {
            Category::Events => c"logEvents",
            Category::Warning => c"logStatusWarning",
            Category::Error => c"logStatusError",
            Category::Fatal => c"logStatusFatal",
            Category::Calls => c"logCalls",
        }
    }

    pub fn name(self) -> &'static str {
        self.c_name().to_str().unwrap_or_default()
    }

    pub fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }

    /// Problems reach the user whatever the debug-logging setting, as in the Reference FMUs.
    fn always_on(self) -> bool {
        matches!(self, Category::Warning | Category::Error | Category::Fatal)
    }
}

/// Where an instance's log lines go: the host's callback, bound to the instance (the C ABI's
/// logger), or whatever a test or another host puts there.
pub trait LogSink {
    fn log(&self, status: Status, category: Category, message: &str);
    /// The name the host gave the instance, for messages that must name it.
    fn instance_name(&self) -> &str;
}

pub struct InstanceLog {
    sink: Box<dyn LogSink>,
    enabled: [bool; Category::ALL.len()],
}

impl InstanceLog {
    pub fn new(sink: Box<dyn LogSink>, logging_on: bool) -> Self {
        let mut log = InstanceLog {
            sink,
            enabled: [false; Category::ALL.len()],
        };
        log.enabled[Category::Events as usize] = logging_on;
        log
    }

    pub fn set(&mut self, category: Category, on: bool) {
        self.enabled[category as usize] = on;
    }

    #[inline]
    pub fn is_on(&self, category: Category) -> bool {
        category.always_on() || self.enabled[category as usize]
    }

    /// Formats only when the category is on: with logging off, a call costs one inlined
    /// branch, and the formatting stays out of the hot path.
    #[inline]
    pub fn emit(&self, category: Category, status: Status, message: fmt::Arguments) {
        if self.is_on(category) {
            self.send(category, status, message);
        }
    }

    #[cold]
    #[inline(never)]
    fn send(&self, category: Category, status: Status, message: fmt::Arguments) {
        self.sink.log(status, category, &message.to_string());
    }

    pub fn error(&self, message: fmt::Arguments) -> Status {
        self.emit(Category::Error, Status::Error, message);
        Status::Error
    }

    pub fn instance_name(&self) -> &str {
        self.sink.instance_name()
    }
}
