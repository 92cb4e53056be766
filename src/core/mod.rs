//! Pure model cores: the switched plant in its lumped form and as the physical manipulator
//! (with smooth or stick-slip friction),
//! the switching signals, the sliding-mode law and its
//! reaching laws, the actuator's limits, the disturbance observer, the reference
//! generator and the tracking monitor. Nothing here knows about FMI, and
//! nothing here is `unsafe`.

pub mod actuator;
pub mod manipulator;
pub mod monitor;
pub mod observer;
pub mod plant;
pub mod reaching_law;
pub mod reference;
pub mod sign;
pub mod sliding_mode;
pub mod stick_slip;
pub mod switching;
pub mod time;
