//! Model Exchange, for the models that offer it: every call in each of its five states
//! against the standard's own table (FMI 2.0, section 3.2.3; FMI 3.0, section 3.2), the
//! misuses an importer's solver can make (time set before the last event or not finite,
//! non-finite states, wrong array sizes, NULL arrays, calls out of the event iteration,
//! discrete inputs set in Continuous-Time Mode, FMU states of the other interface), and a
//! run under a forward-Euler solver whose FMU state continues it bit for bit.

// This module plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use super::setup::NAME;
use crate::cases::Cases;
use crate::host::{Array, Host, Instance, ERROR, OK};
use crate::model::Model;
use crate::standard::{Interface, Standard};
use crate::subject::Subject;
use std::ptr::{null, null_mut};

/// The states of Model Exchange that legal calls reach.
#[derive(Clone, Copy, Debug, PartialEq)]
enum State {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
}

use State::*;

const STATES: [State; 5] = [
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
];

fn instantiate<'h>(host: &'h Host, model: &Model, standard: Standard) -> Instance<'h> {
    host.instantiate_interface(Interface::ModelExchange, standard, model, NAME)
}

/// A Model Exchange instance brought into `state` by legal calls.
fn instance_in<'h>(
    host: &'h Host,
    model: &Model,
    state: State,
    standard: Standard,
) -> Instance<'h> {
    let instance = instantiate(host, model, standard);
    match state {
        Instantiated => {}
        InitializationMode => {
            assert_eq!(instance.setup(0.0, Some(10.0)), OK);
            assert_eq!(instance.enter_initialization(), OK);
        }
        EventMode | ContinuousTimeMode | Terminated => {
            instance.initialize(0.0, Some(10.0));
            if state == ContinuousTimeMode {
                assert_eq!(instance.update_discrete_states().0, OK);
                assert_eq!(instance.enter_continuous_time_mode(), OK);
            }
            if state == Terminated {
                assert_eq!(instance.terminate(), OK);
            }
        }
    }
    host.clear();
    instance
}

/// The models that offer Model Exchange; the others are skipped with the reason.
fn for_every_model_exchange_model(
    subject: &Subject,
    cases: &mut Cases,
    group: impl Fn(&mut Cases, &Host, &Model),
) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        if model.model_exchange() {
            group(cases, host, model);
        } else {
            cases.skip(format!(
                "{}: its description has no <ModelExchange>",
                model.identifier
            ));
        }
    });
}

type Call = fn(&Instance, &Model) -> u32;

/// A row of a table: the function, how to call it legally, the states that allow it, and
/// what its refusal in Continuous-Time Mode says (elsewhere: an illegal call sequence).
type Row = (&'static str, Call, &'static [State], &'static str);

const ILLEGAL: &str = "illegal call sequence";

fn states_of(instance: &Instance) -> Vec<f64> {
    vec![0.0; instance.model.continuous_states()]
}

fn shared_rows(standard: Standard) -> Vec<Row> {
    let everywhere: &'static [State] = &STATES;
    let get: &'static [State] = match standard {
        Standard::Fmi2 => &[
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
        ],
        Standard::Fmi3 => &STATES,
    };
    vec![
        (
            "EnterInitializationMode",
            |i, _| i.enter_initialization(),
            &[Instantiated],
            ILLEGAL,
        ),
        (
            "ExitInitializationMode",
            |i, _| i.exit_initialization(),
            &[InitializationMode],
            ILLEGAL,
        ),
        (
            "Terminate",
            |i, _| i.terminate(),
            &[EventMode, ContinuousTimeMode],
            ILLEGAL,
        ),
        ("DoStep", |i, _| i.step(0.0, 1e-3), &[], ILLEGAL),
        ("Reset", |i, _| i.reset(), everywhere, ILLEGAL),
        (
            "SetDebugLogging",
            |i, _| i.set_debug_logging(false),
            everywhere,
            ILLEGAL,
        ),
        (
            "GetFMUstate",
            |i, _| {
                let mut state = null_mut();
                let status = i.get_state_into(&mut state);
                i.free_state_at(&mut state);
                status
            },
            everywhere,
            ILLEGAL,
        ),
        (
            "GetReal of an output",
            |i, m| {
                let vr = m.output().map_or(0, |name| i.vr(name));
                i.get_real_vr(vr)
            },
            get,
            ILLEGAL,
        ),
        (
            "SetReal of a continuous input",
            |i, m| i.set_real(m.real_input().expect("a Real input"), 0.1),
            &[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
            ],
            ILLEGAL,
        ),
        (
            "SetInteger of a discrete input",
            |i, m| match m.integer_input() {
                Some((input, min, _)) => i.set_integer(input, min),
                None => OK,
            },
            &[Instantiated, InitializationMode, EventMode],
            "in Continuous-Time Mode only continuous-time inputs",
        ),
        (
            "UpdateDiscreteStates",
            |i, _| i.update_discrete_states().0,
            &[EventMode],
            ILLEGAL,
        ),
        (
            "EnterContinuousTimeMode",
            |i, _| i.enter_continuous_time_mode(),
            &[EventMode],
            ILLEGAL,
        ),
        (
            "CompletedIntegratorStep",
            |i, _| i.completed_integrator_step().0,
            &[ContinuousTimeMode],
            ILLEGAL,
        ),
        (
            "SetTime",
            |i, _| i.set_time(0.0),
            &[ContinuousTimeMode],
            ILLEGAL,
        ),
        (
            "SetContinuousStates",
            |i, _| i.set_continuous_states(&states_of(i)),
            &[ContinuousTimeMode],
            ILLEGAL,
        ),
    ]
}

fn fmi2_rows() -> Vec<Row> {
    vec![
        (
            "fmi2EnterEventMode",
            |i, _| i.enter_event_mode(),
            &[EventMode, ContinuousTimeMode],
            ILLEGAL,
        ),
        (
            "fmi2GetDerivatives",
            |i, _| i.array(Array::Derivatives).0,
            &[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
            ],
            ILLEGAL,
        ),
        (
            "fmi2GetEventIndicators",
            |i, _| i.array(Array::EventIndicators).0,
            &[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
            ],
            ILLEGAL,
        ),
        (
            "fmi2GetContinuousStates",
            |i, _| i.array(Array::States).0,
            &[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
            ],
            ILLEGAL,
        ),
        (
            "fmi2GetNominalsOfContinuousStates",
            |i, _| i.array(Array::Nominals).0,
            &STATES,
            ILLEGAL,
        ),
    ]
}

fn fmi3_rows() -> Vec<Row> {
    const EVALUATIONS: &[State] = &[
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
    ];
    vec![
        (
            "fmi3EnterEventMode",
            |i, _| i.enter_event_mode(),
            &[ContinuousTimeMode],
            ILLEGAL,
        ),
        (
            "fmi3GetContinuousStateDerivatives",
            |i, _| i.array(Array::Derivatives).0,
            EVALUATIONS,
            ILLEGAL,
        ),
        (
            "fmi3GetEventIndicators",
            |i, _| i.array(Array::EventIndicators).0,
            EVALUATIONS,
            ILLEGAL,
        ),
        (
            "fmi3GetContinuousStates",
            |i, _| i.array(Array::States).0,
            EVALUATIONS,
            ILLEGAL,
        ),
        (
            "fmi3GetNominalsOfContinuousStates",
            |i, _| i.array(Array::Nominals).0,
            EVALUATIONS,
            ILLEGAL,
        ),
        (
            "fmi3GetNumberOfContinuousStates",
            |i, _| {
                let mut n = usize::MAX;
                let status =
                    unsafe { (i.host.fmi3().fmi3GetNumberOfContinuousStates)(i.component, &mut n) };
                assert_eq!(n, i.model.continuous_states());
                status
            },
            &STATES,
            ILLEGAL,
        ),
        (
            "fmi3GetNumberOfEventIndicators",
            |i, _| {
                let mut n = usize::MAX;
                let status =
                    unsafe { (i.host.fmi3().fmi3GetNumberOfEventIndicators)(i.component, &mut n) };
                assert_eq!(n, i.model.event_indicators());
                status
            },
            &STATES,
            ILLEGAL,
        ),
        (
            "fmi3EnterStepMode",
            |i, _| unsafe { (i.host.fmi3().fmi3EnterStepMode)(i.component) },
            &[],
            ILLEGAL,
        ),
    ]
}

pub fn model_exchange_in_every_state(subject: &Subject, cases: &mut Cases, standard: Standard) {
    let mut table = shared_rows(standard);
    table.extend(match standard {
        Standard::Fmi2 => fmi2_rows(),
        Standard::Fmi3 => fmi3_rows(),
    });
    for_every_model_exchange_model(subject, cases, |cases, host, model| {
        for state in STATES {
            for (function, call, allowed, needle) in &table {
                let instance = instance_in(host, model, state, standard);
                // FMI 2.0 also in Event Mode, for a model without continuous states
                let allowed = allowed.contains(&state)
                    || (*function == "SetTime"
                        && standard == Standard::Fmi2
                        && state == EventMode
                        && model.continuous_states() == 0);
                let expected = if allowed { OK } else { ERROR };
                let label = format!(
                    "{} {function} in Model Exchange's {state:?}",
                    model.identifier
                );
                let status = call(&instance, model);
                let needle = if state == ContinuousTimeMode {
                    needle
                } else {
                    ILLEGAL
                };
                cases.check(host, NAME, &label, status, expected, needle);
            }
        }
    });
}

pub fn model_exchange_misuse(subject: &Subject, cases: &mut Cases, standard: Standard) {
    for_every_model_exchange_model(subject, cases, |cases, host, model| {
        let nx = model.continuous_states();
        let id = &model.identifier;

        let fresh = instance_in(host, model, Instantiated, standard);
        let status = fresh.array(Array::Derivatives).0;
        cases.check(
            host,
            NAME,
            "derivatives before initialization",
            status,
            ERROR,
            ILLEGAL,
        );
        drop(fresh);

        let instance = instance_in(host, model, EventMode, standard);
        let (status, update) = instance.update_discrete_states();
        assert_eq!(status, OK);
        assert!(
            !update.needs_update && !update.terminate,
            "{id}: {update:?}"
        );
        let status = instance.completed_integrator_step().0;
        cases.check(
            host,
            NAME,
            "CompletedIntegratorStep in Event Mode",
            status,
            ERROR,
            ILLEGAL,
        );
        assert_eq!(instance.enter_continuous_time_mode(), OK);
        let status = instance.update_discrete_states().0;
        cases.check(
            host,
            NAME,
            "event update in Continuous-Time Mode",
            status,
            ERROR,
            ILLEGAL,
        );
        let status = instance.enter_continuous_time_mode();
        cases.check(
            host,
            NAME,
            "Continuous-Time Mode entered twice",
            status,
            ERROR,
            ILLEGAL,
        );

        for time in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let label = format!("SetTime({time})");
            cases.check(
                host,
                NAME,
                &label,
                instance.set_time(time),
                ERROR,
                "not finite",
            );
        }
        // an event at t = 1: time cannot be set before it afterwards
        assert_eq!(instance.set_time(1.0), OK);
        assert_eq!(instance.completed_integrator_step().0, OK);
        assert_eq!(instance.enter_event_mode(), OK);
        assert_eq!(instance.update_discrete_states().0, OK);
        assert_eq!(instance.enter_continuous_time_mode(), OK);
        let status = instance.set_time(0.5);
        cases.check(
            host,
            NAME,
            "SetTime before the last event",
            status,
            ERROR,
            "before the last event",
        );
        assert_eq!(instance.set_time(1.0), OK, "{:?}", host.lines());

        let count = match standard {
            Standard::Fmi2 => "nx",
            Standard::Fmi3 => "nContinuousStates",
        };
        let more = vec![0.0; nx + 1];
        let status = instance.set_continuous_states(&more);
        cases.check(host, NAME, "one state too many", status, ERROR, count);
        // a sampled-data model has no state to spoil or derivative to miss
        if nx > 0 {
            let (status, before) = instance.array(Array::States);
            assert_eq!(status, OK);
            for bad in [f64::NAN, f64::INFINITY] {
                let mut states = before.clone();
                states[0] = bad;
                let label = format!("a state of {bad}");
                let status = instance.set_continuous_states(&states);
                cases.check(host, NAME, &label, status, ERROR, "not finite");
                assert_eq!(
                    instance.array(Array::States).1,
                    before,
                    "{id}: the states kept"
                );
            }
            let mut fewer = vec![0.0; nx - 1];
            let status = instance.get_array(Array::Derivatives, fewer.as_mut_ptr(), fewer.len());
            cases.check(host, NAME, "one derivative too few", status, ERROR, count);
        }
        let nz = model.event_indicators();
        let mut indicators = vec![0.0; nz + 1];
        let status = instance.get_array(
            Array::EventIndicators,
            indicators.as_mut_ptr(),
            indicators.len(),
        );
        cases.check(
            host,
            NAME,
            "one event indicator too many",
            status,
            ERROR,
            "event indicators",
        );
        // NULL with a count: with none, an empty array needs no pointer
        let some = nx.max(1);
        for array in [Array::States, Array::Derivatives, Array::Nominals] {
            let status = instance.get_array(array, null_mut(), some);
            cases.check(
                host,
                NAME,
                &format!("{array:?} into NULL"),
                status,
                ERROR,
                "NULL",
            );
        }
        let status = instance.set_continuous_states_raw(null(), some);
        cases.check(host, NAME, "states from NULL", status, ERROR, "NULL");
        let status = instance.step(1.0, 1e-3);
        cases.check(
            host,
            NAME,
            "DoStep on Model Exchange",
            status,
            ERROR,
            ILLEGAL,
        );

        if let Some((input, min, _)) = model.integer_input() {
            let label = format!("discrete input {input} in Continuous-Time Mode");
            let status = instance.set_integer(input, min);
            cases.check(host, NAME, &label, status, ERROR, "Continuous-Time Mode");
        }
        let (status, derivatives) = instance.array(Array::Derivatives);
        assert_eq!(status, OK, "{:?}", host.lines());
        assert!(
            derivatives.iter().all(|d| d.is_finite()),
            "{id}: {derivatives:?}"
        );
        cases.passed();

        // FMU states are restored only into the interface that took them
        let co_simulation = host.instantiate(standard, model, NAME);
        co_simulation.initialize(0.0, Some(10.0));
        let theirs = co_simulation.get_state();
        let status = instance.set_state(theirs);
        cases.check(
            host,
            NAME,
            "a co-simulation state into Model Exchange",
            status,
            ERROR,
            "taken by a co-simulation instance",
        );
        co_simulation.free_state(theirs);
        let ours = instance.get_state();
        let bytes = instance.serialize(ours);
        instance.free_state(ours);
        let (status, state) = co_simulation.deserialize(&bytes);
        cases.check(
            host,
            NAME,
            "Model Exchange bytes into co-simulation",
            status,
            ERROR,
            "taken by a Model Exchange instance",
        );
        assert!(state.is_null());
        let status = match standard {
            Standard::Fmi2 => unsafe {
                (host.fmi2_model_exchange().fmi2SetTime)(co_simulation.component, 0.0)
            },
            Standard::Fmi3 => unsafe { (host.fmi3().fmi3SetTime)(co_simulation.component, 0.0) },
        };
        cases.check(
            host,
            NAME,
            "SetTime on co-simulation",
            status,
            ERROR,
            "instantiated for co-simulation",
        );
        // the instance goes on
        assert_eq!(instance.array(Array::Derivatives).0, OK);
    });
}

/// Integrates with forward Euler at `step` from the instance's time to `stop`, handling the
/// time events the FMU announces; returns the states at the end, the time after each event
/// and the instance's time.
fn euler(
    instance: &Instance,
    mut time: f64,
    stop: f64,
    step: f64,
    mut next_event: Option<f64>,
) -> (Vec<f64>, Vec<f64>, Option<f64>) {
    let mut events = Vec::new();
    while time < stop {
        let end = (time + step).min(stop);
        let (end, event) = match next_event {
            Some(t) if t <= end => (t, true),
            _ => (end, false),
        };
        let (status, mut states) = instance.array(Array::States);
        assert_eq!(status, OK);
        let (status, derivatives) = instance.array(Array::Derivatives);
        assert_eq!(status, OK, "{:?}", instance.host.lines());
        for (x, dx) in states.iter_mut().zip(&derivatives) {
            *x += (end - time) * dx;
        }
        time = end;
        assert_eq!(instance.set_time(time), OK);
        assert_eq!(instance.set_continuous_states(&states), OK);
        let (status, enter, terminate) = instance.completed_integrator_step();
        assert_eq!(status, OK);
        assert!(!terminate);
        if event || enter {
            assert_eq!(instance.enter_event_mode(), OK);
            let (status, update) = instance.update_discrete_states();
            assert_eq!(status, OK, "{:?}", instance.host.lines());
            next_event = update.next_event_time;
            if let Some(next) = next_event {
                assert!(
                    next > time,
                    "the next time event {next} is after the event at {time}"
                );
            }
            events.push(time);
            assert_eq!(instance.enter_continuous_time_mode(), OK);
        }
    }
    (instance.array(Array::States).1, events, next_event)
}

pub fn model_exchange_states_continue_bit_for_bit(
    subject: &Subject,
    cases: &mut Cases,
    standard: Standard,
) {
    for_every_model_exchange_model(subject, cases, |cases, host, model| {
        let instance = instantiate(host, model, standard);
        super::setup::exercised(&instance, model);
        instance.initialize(0.0, None);
        let (status, update) = instance.update_discrete_states();
        assert_eq!(status, OK);
        assert_eq!(instance.enter_continuous_time_mode(), OK);
        let (_, _, next) = euler(&instance, 0.0, 2.5, 1e-3, update.next_event_time);
        let state = instance.get_state();
        let bytes = instance.serialize(state);
        let (first, first_events, _) = euler(&instance, 2.5, 5.0, 1e-3, next);
        assert!(first.iter().all(|x| x.is_finite()));
        assert_eq!(instance.set_state(state), OK);
        let (again, again_events, _) = euler(&instance, 2.5, 5.0, 1e-3, next);
        assert_eq!(
            first, again,
            "{}: the restored state continues bit for bit",
            model.identifier
        );
        assert_eq!(first_events, again_events);
        instance.free_state(state);
        let other = instantiate(host, model, standard);
        let (status, copy) = other.deserialize(&bytes);
        assert_eq!(status, OK, "{:?}", host.lines());
        assert_eq!(other.set_state(copy), OK);
        let (elsewhere, _, _) = euler(&other, 2.5, 5.0, 1e-3, next);
        assert_eq!(
            first, elsewhere,
            "{}: the state continues in another instance",
            model.identifier
        );
        other.free_state(copy);
        cases.passed();
    });
}
