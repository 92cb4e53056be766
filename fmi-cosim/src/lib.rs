//! FMI 2.0 and FMI 3.0 co-simulation for models written in Rust.
//!
//! A model implements [`Model`]: its variables as generated enums, its physics as plain
//! Rust. This crate does everything the standards ask around it, once for every model:
//!
//! - [`abi`]: the C functions of both standards, the only module with `unsafe` code. It
//!   turns pointers into checked slices and strings, holds the host's logger, and contains
//!   panics. A binary exports them with [`export_fmus!`], naming its models;
//! - [`Standard`]: the two state machines, each from its own standard's table;
//! - [`ModelInstance`]: one instance of a model: variable access and checks, steps, logging
//!   through the host's callback, and FMU state.
//!
//! - [`wasm`] (feature `fmi-ls-wasm`): FMI 3.0 co-simulation and Model Exchange as a
//!   WebAssembly component, per the layered standard fmi-ls-wasm; [`export_fmus!`] exports
//!   it in place of the C functions on a WebAssembly target.
//!
//! It knows nothing of any model: its own tests export a first-order test equation.

#![deny(unsafe_code)]

// the paths the macros expand to, `::fmi_cosim::...`, resolve here too
extern crate self as fmi_cosim;

pub mod abi;
pub mod fmu_state;
mod instance;
mod instantiation;
mod logging;
mod model;
mod names;
mod parameters;
mod reasons;
mod sample_clock;
mod standard;
mod status;
mod variables;
#[cfg(feature = "fmi-ls-wasm")]
pub mod wasm;

pub use abi::{Exports, Logger};
pub use fmu_state::FmuState;
pub use instance::{CBoolean, DiscreteStates, Instance, ModelInstance};
pub use logging::{Category, LogSink};
pub use model::{model_with_start_values, Interface, Model};
pub use names::qualified_names;
pub use sample_clock::SampleClock;
pub use standard::{Call, Fmi2, Fmi3, InterfaceType, Phase, Standard};
pub use status::Status;
pub use variables::{Causality, Variability, Variable, VariableInfo, VariableValue};
