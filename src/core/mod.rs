//! Pure model cores: the switched plant in its lumped form and as the physical manipulator
//! (with smooth or stick-slip friction) and the switching signals. Nothing here knows about
//! FMI, and nothing here is `unsafe`. The controller's cores are the `smc-controller` crate,
//! which builds without the standard library for the firmware too.
//!
//! Every transcendental function comes from the `libm` crate, as in the controller, so that
//! the plant computes the same bits on every platform.

pub mod dormand_prince;
pub mod manipulator;
pub mod plant;
pub mod stick_slip;
pub mod switching;
