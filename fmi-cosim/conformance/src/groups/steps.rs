//! Steps and experiment times refused: zero, negative, NaN and infinite steps, communication
//! points that are not the FMU's time (and noise on one that is), steps past the stop time,
//! and start and stop times that make no experiment.

use super::setup::{instance_in, State, NAME};
use crate::cases::Cases;
use crate::host::{ERROR, OK};
use crate::standard::Standard;
use crate::subject::Subject;

pub fn bad_steps_and_times(subject: &Subject, cases: &mut Cases, standard: Standard) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let instance =
            instance_in(host, model, State::StepComplete, standard).expect("Step Mode is reached");
        for h in [0.0, -1e-3, f64::NAN, f64::INFINITY, -f64::INFINITY] {
            let status = instance.step(0.0, h);
            cases.check(
                host,
                NAME,
                &format!("h = {h}"),
                status,
                ERROR,
                "communicationStepSize",
            );
        }
        for t in [1e-3, -1e-3, f64::NAN, 5.0] {
            let status = instance.step(t, 1e-3);
            cases.check(
                host,
                NAME,
                &format!("t = {t}"),
                status,
                ERROR,
                "does not match",
            );
        }
        cases.check(
            host,
            NAME,
            "t with noise",
            instance.step(1e-15, 1e-3),
            OK,
            "",
        );
        let status = instance.step(1e-3, 10.0);
        cases.check(host, NAME, "past stop", status, ERROR, "past the stop time");
        cases.check(
            host,
            NAME,
            "to stop",
            instance.step(1e-3, 10.0 - 1e-3),
            OK,
            "",
        );
        // the experiment's times: FMI 3.0 checks them when initialization is entered
        for (start, stop) in [
            (f64::NAN, Some(1.0)),
            (0.0, Some(-1.0)),
            (0.0, Some(f64::INFINITY)),
            (f64::INFINITY, None),
        ] {
            let fresh = host.instantiate(standard, model, NAME);
            let label = format!("experiment {start} {stop:?}");
            let status = match standard {
                Standard::Fmi2 => fresh.setup(start, stop),
                Standard::Fmi3 => {
                    assert_eq!(fresh.setup(start, stop), OK);
                    fresh.enter_initialization()
                }
            };
            let function = fresh.function(match standard {
                Standard::Fmi2 => "fmi2SetupExperiment",
                Standard::Fmi3 => "fmi2EnterInitializationMode",
            });
            cases.check(host, NAME, &label, status, ERROR, &function);
        }
    });
}
