//! The FMUs of this crate: glue modules and the export line generated from
//! `modelDescription/` by the build script.

include!(concat!(env!("OUT_DIR"), "/exports.rs"));
