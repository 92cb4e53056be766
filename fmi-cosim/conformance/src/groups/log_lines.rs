//! The log lines of every model through both standards, with every category on, over a run
//! that meets refused calls, a state round trip and a failed step: each is a sentence a
//! person can read, with no Rust debug dumps (`Some(`, `None)`, `{ `) and no float longer
//! than the shortest form that reads back (17 significant digits at most).

use crate::cases::Cases;
use crate::host::{Instance, ERROR, OK};
use crate::model::Model;
use crate::standard::Standard;
use crate::subject::Subject;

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
    super::setup::exercised(instance, model);
    instance.initialize(0.0, Some(1.0));
    for k in 0..300 {
        assert_eq!(instance.step(k as f64 * 1e-3, 1e-3), OK);
    }
    // refusals: an unknown reference, a mismatched time, a value out of range
    assert_eq!(instance.get_real_vr(4096), ERROR);
    assert_eq!(instance.step(0.5, 1e-3), ERROR);
    if let Some((input, _, max)) = model.integer_input() {
        assert_eq!(instance.set_integer(input, max.saturating_add(1)), ERROR);
    }
    if let Some(input) = model.real_input() {
        assert_eq!(instance.set_real(input, f64::NAN), ERROR);
    }
    // a state round trip, a failed step and what it leaves
    let state = instance.get_state();
    let bytes = instance.serialize(state);
    let (status, copy) = instance.deserialize(&bytes);
    assert_eq!(status, OK);
    instance.free_state(copy);
    instance.free_state(state);
    for (name, value) in &model.facts.overflow {
        assert_eq!(instance.set_number(name, *value), OK);
    }
    if !model.facts.overflow.is_empty() {
        assert_eq!(instance.step(0.3, 1.0), ERROR);
        assert_eq!(instance.step(1.3, 1e-3), ERROR);
    }
    assert_eq!(instance.reset(), OK);
}

pub fn log_lines_read_as_sentences(subject: &Subject, cases: &mut Cases) {
    for model in &subject.models {
        for standard in Standard::BOTH {
            let host = subject.host();
            let instance = host.instantiate(standard, model, "readable");
            exercise(&instance, model);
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
            if model.facts.overflow.is_empty() {
                cases.skip(format!(
                    "{}: its facts give no overflow; its log has no failed step",
                    model.identifier
                ));
            }
            cases.passed();
        }
    }
}
