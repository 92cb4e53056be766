#![deny(unsafe_code)]

//! A sliding-mode switching controller with a disturbance observer, and the switched
//! manipulator plant it controls, as FMI 2.0 and FMI 3.0 co-simulation FMUs.
//!
//! - [`core`]: the models as plain Rust, no FMI, no `unsafe`;
//! - [`models`]: for each FMU, the glue from its generated variables to a core; the FMI
//!   layer (the `fmi-cosim` crate) exports them all, as [`exports`];
//!
//! A model is registered by its description in `modelDescription/`: `build.rs` finds it,
//! generates its variables and declares its glue module.

pub mod core;
pub mod models;

pub use models::exports;
