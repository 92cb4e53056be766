//! What the groups share: the states an instance is brought into, the instance name, running
//! a group on every model, and the facts' exercise.

use crate::cases::Cases;
use crate::host::{Host, Instance, ERROR, OK};
use crate::model::Model;
use crate::standard::Standard;
use crate::subject::Subject;

/// The states of the standards' tables that an instance can be brought into by legal calls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    /// FMI 2.0's Error after a failed step; FMI 3.0 ends such a step in Terminated.
    Error,
}

pub const STATES: [State; 5] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::Terminated,
    State::Error,
];

/// The instance name every group's instances have.
pub const NAME: &str = "victim";

/// The overflow settings of the model's facts, if it has them, or why not.
fn overflow(model: &Model) -> Result<&crate::facts::Settings, String> {
    if model.facts.overflow.is_empty() {
        Err(format!(
            "{}: its facts give no overflow, the values that make a step fail",
            model.identifier
        ))
    } else {
        Ok(&model.facts.overflow)
    }
}

/// An instance brought into `state` by legal calls (the error state by a failed step, which
/// in FMI 3.0 ends in Terminated), or why it cannot be.
pub fn instance_in<'h>(
    host: &'h Host,
    model: &Model,
    state: State,
    standard: Standard,
) -> Result<Instance<'h>, String> {
    let settings = match state {
        State::Error => Some(overflow(model)?),
        _ => None,
    };
    let instance = host.instantiate(standard, model, NAME);
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            assert_eq!(instance.setup(0.0, Some(10.0)), OK);
            assert_eq!(instance.enter_initialization(), OK);
        }
        State::StepComplete | State::Terminated | State::Error => {
            instance.initialize(0.0, Some(10.0));
            if state == State::Terminated {
                assert_eq!(instance.terminate(), OK);
            }
            if let Some(settings) = settings {
                for (name, value) in settings {
                    assert_eq!(
                        instance.set_number(name, *value),
                        OK,
                        "{} overflow {name}: {:?}",
                        model.identifier,
                        host.lines()
                    );
                }
                assert_eq!(
                    instance.step(0.0, 1.0),
                    ERROR,
                    "{}: the overflow values must fail the step",
                    model.identifier
                );
            }
        }
    }
    host.clear();
    Ok(instance)
}

/// Runs `group` on every model of the subject, with a host of its own.
pub fn for_every_model(
    subject: &Subject,
    cases: &mut Cases,
    group: impl Fn(&mut Cases, &Host, &Model),
) {
    let host = subject.host();
    for model in &subject.models {
        group(cases, &host, model);
    }
}

/// The settings of the model's facts that make a run show what it does, before
/// initialization.
pub fn exercised(instance: &Instance, model: &Model) {
    for (name, value) in &model.facts.exercise {
        assert_eq!(
            instance.set_number(name, *value),
            OK,
            "{} exercise {name}: {:?}",
            model.identifier,
            instance.host.lines()
        );
    }
}
