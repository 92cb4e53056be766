//! This crate's binary and models, as the FMI layer's conformance host loads them: the one
//! host every integration test drives the C functions through.

// each test file includes this module and uses what it needs of it
#![allow(dead_code)]

use fmi_conformance::{Model, Subject};
use std::sync::OnceLock;

pub fn subject() -> &'static Subject {
    static SUBJECT: OnceLock<Subject> = OnceLock::new();
    SUBJECT.get_or_init(|| {
        Subject::of_crate(env!("CARGO_MANIFEST_DIR").as_ref())
            .expect("the crate's binary and descriptions")
    })
}

pub fn plant() -> &'static Model {
    subject().model("SwitchedManipulator")
}

pub fn controller() -> &'static Model {
    subject().model("SmcDoController")
}

pub fn closed_loop() -> &'static Model {
    subject().model("ClosedLoop")
}
