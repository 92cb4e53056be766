#![deny(unsafe_code)]

//! A first-order lag `T y' = K u - y` as an FMU of both standards: the smallest model that
//! uses every part of fmi-cosim (a Real input and output, tunable and fixed parameters, an
//! Enumeration, a Boolean input, internal state, a declared minimum).

pub mod core;
pub mod models;

pub use models::exports;
