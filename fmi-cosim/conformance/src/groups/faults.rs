//! After a numerical fault (the overflow of the model's facts), the FMU refuses to go on,
//! never hands out a non-finite output as a valid value, and still answers for what is
//! finite; a reset starts it over.

use super::setup::{instance_in, State, NAME};
use crate::cases::Cases;
use crate::host::{ERROR, OK};
use crate::standard::Standard;
use crate::subject::Subject;
use fmi_description::Kind;

pub fn numerical_faults(subject: &Subject, cases: &mut Cases, standard: Standard) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let instance = match instance_in(host, model, State::Error, standard) {
            Ok(instance) => instance,
            Err(why) => return cases.skip(why),
        };
        for output in model.outputs().filter(|v| v.kind == Kind::Real) {
            let (status, value) = instance.try_real(&output.name);
            let label = format!("{} {} after the fault", model.identifier, output.name);
            if status == OK {
                assert!(value.is_finite(), "{label}: {value} handed out as valid");
                cases.passed();
            } else {
                cases.check(host, NAME, &label, status, ERROR, "is not finite");
            }
        }
        let status = instance.step(1.0, 1e-3);
        cases.check(
            host,
            NAME,
            "a step after the fault",
            status,
            ERROR,
            "illegal call sequence",
        );
        assert_eq!(instance.reset(), OK, "{:?}", host.lines());
        instance.initialize(0.0, None);
        let status = instance.step(0.0, 1e-3);
        cases.check(host, NAME, "a step after a reset", status, OK, "");
    });
}
