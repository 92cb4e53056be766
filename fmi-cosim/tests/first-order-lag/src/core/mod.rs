//! The cores of this crate's models: plain Rust, no FMI.

pub mod lag;
