//! The log lines of every model through both standards, with every category on, over a run
//! that switches, saturates, and meets refused calls and a failed step: each is a sentence a
//! person can read, with no Rust debug dumps (`Some(`, `None)`, `{ `) and no float longer
//! than the shortest form that reads back (17 significant digits at most).

// This file plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

mod common;

use common::{Host, Instance, Model, Standard, ERROR, OK};

/// The most significant digits of any number in `text`.
fn longest_number(text: &str) -> usize {
    text.split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .map(|number| {
            let digits: String = number.chars().filter(char::is_ascii_digit).collect();
            digits.trim_start_matches('0').len()
        })
        .max()
        .unwrap_or(0)
}

/// A run of `instance` that makes it log what it can: events, calls, refusals.
fn exercise(instance: &Instance, model: &Model) {
    assert_eq!(instance.set_debug_logging(true), OK);
    let settings: &[(&str, f64)] = match model.identifier {
        "SwitchedManipulator" => &[("tau_D", 0.05)],
        "SmcDoController" => &[("u_max", 1.0), ("du_max", 30.0)],
        _ => &[("plant.tau_D", 0.05), ("controller.u_max", 1.0)],
    };
    for &(name, value) in settings {
        assert_eq!(instance.set_real(name, value), OK);
    }
    instance.initialize(0.0, Some(1.0));
    for k in 0..300 {
        assert_eq!(instance.step(k as f64 * 1e-3, 1e-3), OK);
    }
    // refusals: an unknown reference, a mismatched time, a value out of range
    assert_eq!(instance.get_real_vr(4096), ERROR);
    assert_eq!(instance.step(0.5, 1e-3), ERROR);
    assert_eq!(instance.set_integer(model.integer_input(), 7), ERROR);
    // a state round trip, a failed step and what it leaves
    let state = instance.get_state();
    let bytes = instance.serialize(state);
    let (status, copy) = instance.deserialize(&bytes);
    assert_eq!(status, OK);
    instance.free_state(copy);
    instance.free_state(state);
    let (input, value) = model.facts().overflow;
    assert_eq!(instance.set_real(input, value), OK);
    assert_eq!(instance.step(0.3, 1.0), ERROR);
    assert_eq!(instance.step(1.3, 1e-3), ERROR);
    assert_eq!(instance.reset(), OK);
}

#[test]
fn every_log_line_reads_as_a_sentence_in_both_standards() {
    for model in Model::all() {
        for standard in Standard::BOTH {
            let host = Host::new();
            let instance = host.instantiate_in(standard, &model, "readable");
            exercise(&instance, &model);
            drop(instance);
            let lines = host.lines();
            let events = lines.iter().filter(|l| l.category == "logEvents").count();
            let calls = lines.iter().filter(|l| l.category == "logCalls").count();
            assert!(
                events >= 2 && calls > 300,
                "{} {standard:?}",
                model.identifier
            );
            for line in &lines {
                let text = &line.message;
                for dump in ["Some(", "None)", "{ "] {
                    assert!(
                        !text.contains(dump),
                        "{} {standard:?}: {text}",
                        model.identifier
                    );
                }
                assert!(
                    longest_number(text) <= 17,
                    "{} {standard:?}: {text}",
                    model.identifier
                );
            }
        }
    }
}
