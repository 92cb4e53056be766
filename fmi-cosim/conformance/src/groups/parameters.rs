//! Parameters and inputs the FMU must refuse: every value its declarations rule out (a
//! non-finite Real, a value beyond `min` or `max`, an Integer or Enumeration outside its
//! range), the values its facts name, inputs its facts say the model refuses once it runs,
//! and tunable parameters retuned out of range, which keep their values.

use super::setup::{instance_in, State, NAME};
use crate::cases::Cases;
use crate::facts::Settings;
use crate::host::{Host, ERROR, OK};
use crate::model::Model;
use crate::standard::Standard;
use crate::subject::Subject;
use fmi_description::{Causality, Kind, Variable};

/// A value beyond a bound: zero below a positive minimum (the strict `> 0` that a tiny
/// minimum stands for), else a step of at least 1 past it.
fn beyond(bound: f64, below: bool) -> f64 {
    match below {
        true if bound > 0.0 => 0.0,
        true => bound - bound.abs().max(1.0),
        false => bound + bound.abs().max(1.0),
    }
}

/// The Real values the declaration of `variable` rules out.
fn inadmissible_reals(model: &Model, variable: &Variable) -> Vec<f64> {
    let mut values = vec![f64::NAN, f64::INFINITY];
    let bound = |text: Option<&str>| text.and_then(|t| t.parse::<f64>().ok());
    if let Some(min) = bound(model.fmi2.min(variable)).filter(|m| m.is_finite()) {
        values.push(beyond(min, true));
    }
    if let Some(max) = bound(model.fmi2.max(variable)).filter(|m| m.is_finite()) {
        values.push(beyond(max, false));
    }
    values
}

/// The whole numbers outside the declared range or items of an Integer or Enumeration.
fn inadmissible_integers(model: &Model, variable: &Variable) -> Vec<i32> {
    let (min, max) = if variable.kind == Kind::Enumeration {
        let items: Vec<i64> = model.fmi2.items(variable).iter().map(|i| i.value).collect();
        let text = |pick: Option<&str>, items: Option<i64>| {
            pick.and_then(|t| t.parse::<i64>().ok()).or(items)
        };
        (
            text(model.fmi2.min(variable), items.iter().min().copied()),
            text(model.fmi2.max(variable), items.iter().max().copied()),
        )
    } else {
        let text = |pick: Option<&str>| pick.and_then(|t| t.parse::<i64>().ok());
        (
            text(model.fmi2.min(variable)),
            text(model.fmi2.max(variable)),
        )
    };
    let mut values: Vec<i64> = Vec::new();
    if let Some(min) = min {
        values.extend([min - 1, i64::from(i32::MIN)]);
    }
    if let Some(max) = max {
        values.extend([max + 1, i64::from(i32::MAX)]);
    }
    values.sort_unstable();
    values.dedup();
    values
        .into_iter()
        .filter(|&v| min.is_none_or(|min| v < min) || max.is_none_or(|max| v > max))
        .filter_map(|v| i32::try_from(v).ok())
        .collect()
}

/// Initialization refused after `settings`, with a message containing `named`.
fn refused_at_initialization(
    cases: &mut Cases,
    host: &Host,
    model: &Model,
    standard: Standard,
    settings: &Settings,
    named: &str,
) {
    let instance = host.instantiate(standard, model, NAME);
    assert_eq!(instance.setup(0.0, None), OK);
    for (name, value) in settings {
        assert_eq!(
            instance.set_number(name, *value),
            OK,
            "{} {name} = {value} is refused when set, not at initialization: {:?}",
            model.identifier,
            host.lines()
        );
    }
    assert_eq!(instance.enter_initialization(), OK);
    let status = instance.exit_initialization();
    cases.check(
        host,
        NAME,
        &format!("{} {named}", model.identifier),
        status,
        ERROR,
        named,
    );
}

pub fn bad_parameters(subject: &Subject, cases: &mut Cases, standard: Standard) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let parameters = model
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Parameter);
        for variable in parameters {
            let name = &variable.name;
            match variable.kind {
                Kind::Real => {
                    for value in inadmissible_reals(model, variable) {
                        let settings = vec![(name.clone(), value)];
                        let named = format!("{name} = {value:?}");
                        refused_at_initialization(cases, host, model, standard, &settings, &named);
                    }
                }
                Kind::Integer | Kind::Enumeration => {
                    let instance = host.instantiate(standard, model, NAME);
                    for value in inadmissible_integers(model, variable) {
                        let status = instance.set_integer(name, value);
                        let label = format!("{} {name} = {value}", model.identifier);
                        cases.check(host, NAME, &label, status, ERROR, name);
                    }
                }
                Kind::Boolean => {}
            }
        }
        if model.facts.invalid.is_empty() {
            cases.skip(format!(
                "{}: its facts name no values beyond what its declarations rule out",
                model.identifier
            ));
        }
        for refusal in &model.facts.invalid {
            refused_at_initialization(cases, host, model, standard, &refusal.set, &refusal.named);
        }
    });
}

pub fn refused_inputs(subject: &Subject, cases: &mut Cases, standard: Standard) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        if model.facts.refused_inputs.is_empty() {
            cases.skip(format!(
                "{}: its facts name no input the model refuses within its declared range",
                model.identifier
            ));
        }
        for refusal in &model.facts.refused_inputs {
            let instance = instance_in(host, model, State::StepComplete, standard)
                .expect("Step Mode is reached");
            for (name, value) in &refusal.set {
                let before = instance.number(name);
                let status = instance.set_number(name, *value);
                let label = format!("{} {name} = {value}", model.identifier);
                cases.check(host, NAME, &label, status, ERROR, &refusal.named);
                assert_eq!(instance.number(name), before, "{label}: the value is kept");
            }
            assert_eq!(instance.step(0.0, 1e-3), OK, "{:?}", host.lines());
        }
    });
}

/// A tunable parameter set beyond its declared bound in Step Mode is refused, and the
/// parameters and outputs keep their values.
pub fn retuned_parameters(subject: &Subject, cases: &mut Cases, standard: Standard) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let Some((name, min)) = model.bounded_tunable() else {
            cases.skip(format!(
                "{}: no tunable Real parameter with a declared minimum",
                model.identifier
            ));
            return;
        };
        let instance =
            instance_in(host, model, State::StepComplete, standard).expect("Step Mode is reached");
        let outputs: Vec<&str> = model
            .outputs()
            .filter(|v| v.kind == Kind::Real)
            .map(|v| v.name.as_str())
            .collect();
        let read = |instance: &crate::host::Instance| -> Vec<u64> {
            outputs
                .iter()
                .map(|o| instance.try_real(o).1.to_bits())
                .collect()
        };
        let (before, kept) = (read(&instance), instance.real(name));
        let value = beyond(min, true);
        let status = instance.set_real(name, value);
        let needle = format!("{name} = {value:?}");
        cases.check(
            host,
            NAME,
            &format!("{} retune {needle}", model.identifier),
            status,
            ERROR,
            &needle,
        );
        assert_eq!(instance.real(name), kept, "{name} keeps its value");
        assert_eq!(read(&instance), before, "the outputs keep their values");
        assert_eq!(instance.step(0.0, 1e-3), OK, "{:?}", host.lines());
    });
}
