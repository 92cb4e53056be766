#![no_std]
#![forbid(unsafe_code)]

//! The sliding-mode controller with its disturbance observer, as plain Rust with neither the
//! standard library nor a heap: the FMUs' glue and the microcontroller firmware run this one
//! source.
//!
//! - [`controller`]: one sample of the whole controller (outputs, then the step to the next
//!   sample), with the per-mode estimates, the super-twisting integral, the actuator's limits
//!   and the tracking measures;
//! - its parts: the sliding-mode law ([`sliding_mode`]) and its reaching laws
//!   ([`reaching_law`]), the observer and its exact discretization ([`observer`]), the
//!   actuator's limits ([`actuator`]), the internal reference ([`reference`]) and the
//!   tracking measures ([`monitor`]).
//!
//! Every transcendental function comes from the `libm` crate, in every build: the platform's
//! own math library computes `sin` or `tanh` its own way in the last bits, and a sliding-mode
//! loop amplifies such bits into different trajectories.

pub mod actuator;
pub mod controller;
mod matrix;
pub mod monitor;
pub mod observer;
pub mod reaching_law;
pub mod reference;
pub mod sign;
pub mod sliding_mode;
pub mod time;

/// The most modes a plant has, and so the most nominal models the controller holds.
pub const MAX_MODES: usize = 8;
