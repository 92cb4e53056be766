//! The FMI 2.0 co-simulation layer. It drives any [`Model`] and knows nothing of the physics.

pub mod ffi;
mod fmu_state;
mod instance;
mod lifecycle;
mod logging;
mod model;

pub use ffi::Logger;
pub use fmu_state::FmuState;
pub use instance::{model_with_start_values, Instance, Slave, StatusAnswer, StatusQuery};
pub use lifecycle::Lifecycle;
pub use logging::Category;
pub use model::{Causality, Model, Variability, Variable, VariableInfo, VariableValue};

/// `fmi2Status`.
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}
