//! Glue of the ClosedLoop FMU: the plant and the controller models in one instance, coupled
//! as the Gauss-Seidel master couples the two archives, at `fixed_step` or finer.
//!
//! The composed variables route to the components through the generated `Parts`
//! (`modelDescription/ClosedLoop.toml` names the components and the connections), so that the
//! loop runs the very glue the two archives run.
//!
//! In Model Exchange the plant's states are the loop's and the importer's solver integrates
//! them; the controller is the sampled-data system its own archive is in Model Exchange: at
//! each sample (a time event every `controller.sample_period`) it steps over the period
//! from what it sampled then, samples the plant's outputs and hands the new `u` to the
//! plant, which holds it until the next sample.

use super::smc_do_controller::Integer as ControllerInteger;
use super::switched_manipulator::Integer as PlantInteger;
use fmi_cosim::{Model, SampleClock};
use std::fmt;

mod variables {
    include!(concat!(env!("OUT_DIR"), "/ClosedLoop.rs"));
}
pub use variables::{Boolean, Integer, Parts, Real};

/// A communication step is cut into at most this many internal steps.
const MAX_INTERNAL_STEPS: f64 = 1e7;

#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct ClosedLoop {
    parts: Parts,
    /// Model Exchange: the controller's samples.
    samples: Option<SampleClock>,
}

impl ClosedLoop {
    /// The Gauss-Seidel exchange at `time`: the plant's outputs, then the controller's
    /// inputs and `u`, then the plant's input, and the plant's outputs that depend on it.
    fn exchange(&mut self, time: f64) {
        let parts = &mut self.parts;
        parts.plant.update_outputs(time);
        parts.feed_from_plant();
        parts.controller.update_outputs(time);
        parts.feed_from_controller();
        parts.plant.torque_changed(time);
    }

    fn internal_steps(&self, step: f64) -> Result<u32, String> {
        let count = (step / self.parts.fixed_step).ceil();
        // a step within rounding of a whole number of fixed steps is that number of them
        let count = if count > 1.0 && (step / self.parts.fixed_step - (count - 1.0)) < 1e-9 {
            count - 1.0
        } else {
            count
        };
        if count > MAX_INTERNAL_STEPS {
            return Err(format!(
                "a communication step of {step:?} would take {count:?} internal steps of \
                 fixed_step = {:?}; the limit is {MAX_INTERNAL_STEPS}",
                self.parts.fixed_step
            ));
        }
        Ok(count.max(1.0) as u32)
    }
}

/// A component's parameter message names its variables, which the loop knows as
/// `<component>.<name>`.
fn qualified(component: &str, result: Result<(), String>) -> Result<(), String> {
    result.map_err(|message| Parts::qualify(component, &message))
}

fn in_component<T>(component: &str, result: Result<T, String>) -> Result<T, String> {
    result.map_err(|message| format!("{component}: {message}"))
}

impl Model for ClosedLoop {
    fn real(&mut self, variable: Real) -> &mut f64 {
        self.parts.real(variable)
    }

    fn integer(&mut self, variable: Integer) -> &mut i32 {
        self.parts.integer(variable)
    }

    fn boolean(&mut self, variable: Boolean) -> &mut bool {
        self.parts.boolean(variable)
    }

    fn real_value(&self, variable: Real) -> f64 {
        self.parts.real_value(variable)
    }

    fn integer_value(&self, variable: Integer) -> i32 {
        self.parts.integer_value(variable)
    }

    fn boolean_value(&self, variable: Boolean) -> bool {
        self.parts.boolean_value(variable)
    }

    /// `fixed_step > 0` is declared; the components check theirs, and the loop that the
    /// controller knows every mode of the plant.
    fn check_parameters(&self) -> Result<(), String> {
        qualified("plant", self.parts.plant.check_parameters())?;
        qualified("controller", self.parts.controller.check_parameters())?;
        let plant_modes = self.parts.plant.integer_value(PlantInteger::NModes);
        let controller_modes = self.parts.controller.integer_value(ControllerInteger::NModes);
        if controller_modes < plant_modes {
            return Err(format!(
                "controller.n_modes = {controller_modes} is invalid: the plant has \
                 plant.n_modes = {plant_modes} modes, and the controller needs the nominal \
                 a_i, b_i of each"
            ));
        }
        Ok(())
    }

    fn input_refusal(&self, variable: Integer, value: i32) -> Option<String> {
        self.parts.input_refusal(variable, value)
    }

    fn check_states(&self) -> Result<(), String> {
        in_component("plant", self.parts.plant.check_states())?;
        in_component("controller", self.parts.controller.check_states())?;
        match self.samples.and_then(|clock| clock.problem()) {
            Some(problem) => Err(format!("the controller's samples: {problem}")),
            None => Ok(()),
        }
    }

    fn initialize(&mut self, start_time: f64) {
        self.parts.plant.initialize(start_time);
        self.parts.controller.initialize(start_time);
    }

    /// In Model Exchange the controller's outputs hold between its samples.
    fn update_outputs(&mut self, time: f64) {
        match self.samples {
            Some(_) => self.parts.plant.update_outputs(time),
            None => self.exchange(time),
        }
    }

    fn continuous_states(&self, states: &mut [f64]) {
        self.parts.plant.continuous_states(states);
    }

    fn set_continuous_states(&mut self, states: &[f64]) {
        self.parts.plant.set_continuous_states(states);
    }

    fn evaluate(&mut self, time: f64) {
        self.parts.plant.evaluate(time);
    }

    fn start_model_exchange(&mut self, start_time: f64) {
        self.samples = self
            .parts
            .controller
            .sample_period()
            .map(|period| SampleClock::new(start_time, period));
    }

    fn next_time_event(&self) -> Option<f64> {
        let sample = self.samples.map(|clock| clock.next());
        match (self.parts.plant.next_time_event(), sample) {
            (Some(switch), Some(sample)) => Some(switch.min(sample)),
            (switch, sample) => switch.or(sample),
        }
    }

    /// The plant's switches first, then the controller's sample, as co-simulation has the
    /// plant's outputs after its step reach the controller.
    fn update_discrete_states(
        &mut self,
        time: f64,
        events: &mut dyn FnMut(fmt::Arguments),
    ) -> Result<bool, String> {
        let before = self.clone();
        // the plant's update changes nothing when it fails
        let switched = in_component(
            "plant",
            self.parts.plant.update_discrete_states(time, events),
        )?;
        let Some(mut clock) = self.samples.filter(|clock| clock.is_due(time)) else {
            return Ok(switched);
        };
        // every sample due (an importer late by more than a period owes several)
        while clock.is_due(time) {
            if let Some(previous) = clock.take() {
                let stepped = self
                    .parts
                    .controller
                    .do_step(previous, clock.period(), events);
                if let Err(message) = in_component("controller", stepped) {
                    *self = before;
                    return Err(message);
                }
            }
            self.exchange(time);
        }
        self.samples = Some(clock);
        // the new u changes the plant's equations
        Ok(true)
    }

    /// `n = ceil(step / fixed_step)` equal internal steps. The first uses the outputs as the
    /// master read them; each later one exchanges first. With `step = fixed_step` this is
    /// exactly what the Gauss-Seidel master does with the two archives, and the internal
    /// steps keep its arithmetic too: a step starts at `t_k = time + k h`, and the exchange
    /// before it happens at the components' own time, `t_(k-1) + h`, where an FMU stepped
    /// by a master computes the outputs the master reads. So one long step gives the master's
    /// numbers bit for bit, not only within rounding.
    fn do_step(
        &mut self,
        time: f64,
        step: f64,
        events: &mut dyn FnMut(fmt::Arguments),
    ) -> Result<(), String> {
        let count = self.internal_steps(step)?;
        let internal = step / f64::from(count);
        let before = self.parts.clone();
        let mut previous = time;
        for k in 0..count {
            let now = if k == 0 {
                time
            } else {
                time + f64::from(k) * internal
            };
            if k > 0 {
                self.exchange(previous + internal);
            }
            previous = now;
            let parts = &mut self.parts;
            let result = in_component("plant", parts.plant.do_step(now, internal, events))
                .and_then(|()| {
                    in_component(
                        "controller",
                        parts.controller.do_step(now, internal, events),
                    )
                });
            if let Err(message) = result {
                self.parts = before;
                return Err(message);
            }
        }
        Ok(())
    }
}
