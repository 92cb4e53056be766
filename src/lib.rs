#![deny(unsafe_code)]

//! A sliding-mode switching controller with a disturbance observer, and the switched
//! manipulator plant it controls, as FMI 2.0 co-simulation FMUs.
//!
//! - [`core`]: the models as plain Rust, no FMI, no `unsafe`;
//! - [`fmi`]: the FMI 2.0 co-simulation layer (state machine, variable access, logging,
//!   FMU state); its `ffi` module owns every raw pointer and exports the 34 functions;
//! - [`models`]: for each FMU, the glue from its generated variables to a core.

pub mod core;
pub mod fmi;
pub mod models;
