//! The checks a model's parameters pass before a run starts and whenever a tunable one
//! changes: what their declarations say (a finite value within `min` and `max`), then the
//! model's own conditions.

use crate::model::Model;
use crate::variables::{Causality, Variable, VariableValue};

/// The first parameter that is not admissible, named with its value and what is wrong.
pub fn problem<M: Model>(model: &M) -> Option<String> {
    for &v in M::Real::ALL {
        let info = v.info();
        if info.causality == Causality::Parameter {
            if let Some(problem) = model.real_value(v).parameter_problem(info) {
                return Some(problem);
            }
        }
    }
    for &v in M::Integer::ALL {
        let info = v.info();
        if info.causality == Causality::Parameter {
            if let Some(problem) = model.integer_value(v).parameter_problem(info) {
                return Some(problem);
            }
        }
    }
    model.check_parameters().err()
}
