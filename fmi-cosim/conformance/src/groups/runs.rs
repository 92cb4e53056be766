//! The runs the groups that compare runs make: each model is driven the same way, so that two
//! runs with the same index must agree bit for bit and runs with different indices differ.

use super::setup::exercised;
use crate::host::{Instance, OK};
use crate::model::Model;
use fmi_description::Kind;

/// The communication step of every compared run.
pub const STEP: f64 = 2e-3;

/// How run `index` of a model goes: the facts' exercise before initialization; a Real input
/// that outputs depend on following a sine, offset by the index; and a tunable Real parameter
/// that outputs depend on, if there is one, scaled by `1 + 0.01 index`. Either alone may
/// leave the outputs as they are under some settings (an input the configuration ignores),
/// so both move.
pub struct Drive {
    input: Option<(String, f64)>,
    tunable: Option<(String, f64)>,
    outputs: Vec<String>,
}

fn start(model: &Model, name: &str) -> f64 {
    model
        .variables()
        .iter()
        .find(|v| v.name == name)
        .and_then(|v| v.start.as_deref()?.parse::<f64>().ok())
        .unwrap_or(0.0)
}

impl Drive {
    pub fn new(model: &Model, index: usize) -> Drive {
        let shift = 0.01 * index as f64;
        let input = model
            .driving_input()
            .map(|name| (name.to_owned(), start(model, name) + shift));
        let tunable = model
            .driving_tunable()
            .map(|name| (name.to_owned(), start(model, name) * (1.0 + shift)));
        let outputs = model
            .outputs()
            .filter(|v| v.kind == Kind::Real)
            .map(|v| v.name.clone())
            .collect();
        Drive {
            input,
            tunable,
            outputs,
        }
    }

    /// Before initialization.
    pub fn prepare(&self, instance: &Instance, model: &Model) {
        exercised(instance, model);
        for (name, value) in self.input.iter().chain(&self.tunable) {
            assert_eq!(instance.set_real(name, *value), OK, "{name}");
        }
    }

    /// One step from `t`: every Real output's bits after it.
    pub fn step(&self, instance: &Instance, t: f64) -> Vec<u64> {
        if let Some((name, offset)) = &self.input {
            assert_eq!(instance.set_real(name, offset + 0.5 * (3.0 * t).sin()), OK);
        }
        assert_eq!(instance.step(t, STEP), OK, "{:?}", instance.host.lines());
        self.outputs
            .iter()
            .map(|o| instance.try_real(o).1.to_bits())
            .collect()
    }

    /// `steps` steps from `t0`.
    pub fn steps(&self, instance: &Instance, t0: f64, steps: usize) -> Vec<Vec<u64>> {
        (0..steps)
            .map(|k| self.step(instance, t0 + k as f64 * STEP))
            .collect()
    }
}
