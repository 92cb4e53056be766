//! Pure model cores: the switched plant, the switching signals, the sliding-mode law, the
//! disturbance observer and the reference generator. Nothing here knows about FMI, and
//! nothing here is `unsafe`.

pub mod observer;
pub mod plant;
pub mod reference;
pub mod sliding_mode;
pub mod switching;
pub mod time;
