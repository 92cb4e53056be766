//! What a model supplies: the interface its description declares, which its build script
//! generates ([`Interface`]), and its physics behind that interface ([`Model`]).

use crate::variables::Variable;
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::fmt;

/// What a model's description declares: its identity and its variables. The build script
/// generates this implementation from the description (see `fmi-description`), so that no
/// glue restates it.
pub trait Interface: 'static {
    const MODEL_IDENTIFIER: &'static str;
    /// The FMI 2.0 description's `guid`.
    const GUID: &'static str;
    /// The FMI 3.0 description's `instantiationToken`.
    const INSTANTIATION_TOKEN: &'static str;
    const TIME_VALUE_REFERENCE: u32;
    const LOG_CATEGORIES: &'static [&'static str];
    /// Whether the description offers Model Exchange beside co-simulation.
    const MODEL_EXCHANGE: bool;
    /// The continuous states, in the order of the description's derivatives: the order of
    /// the vectors of `GetContinuousStates` and `GetDerivatives`.
    const CONTINUOUS_STATES: &'static [Self::Real];
    /// The states' derivatives, in the same order.
    const DERIVATIVES: &'static [Self::Real];
    /// The event indicators, as the variables that hold them, in order.
    const EVENT_INDICATORS: &'static [Self::Real];
    type Real: Variable<Value = f64>;
    type Integer: Variable<Value = i32>;
    type Boolean: Variable<Value = bool>;
}

/// One FMU's model: its variables as fields, its physics in the cores it wraps.
pub trait Model: Interface + Default + Clone + Serialize + DeserializeOwned {
    /// The variable's field, to set it. [`accessors!`](crate::accessors) writes these six
    /// methods from one table of variables and fields.
    fn real(&mut self, variable: Self::Real) -> &mut f64;
    fn integer(&mut self, variable: Self::Integer) -> &mut i32;
    fn boolean(&mut self, variable: Self::Boolean) -> &mut bool;
    /// The variable's value, borrowing the model: the checks of parameters and restored
    /// states read every variable without a copy of the model.
    fn real_value(&self, variable: Self::Real) -> f64;
    fn integer_value(&self, variable: Self::Integer) -> i32;
    fn boolean_value(&self, variable: Self::Boolean) -> bool;

    /// Conditions on the parameters beyond what their declarations say (a declared `min` or
    /// `max` is the layer's to check): for instance one parameter bounded by another, or a
    /// bound that holds only for the modes in use. The message names the parameter and its
    /// value.
    fn check_parameters(&self) -> Result<(), String>;

    /// Why an Integer input cannot take `value` now although its declared range admits it,
    /// if it cannot: a bound that a parameter sets, such as the number of modes. Asked when
    /// the input is set after initialization; before, `check_parameters` must check the
    /// inputs' values too, so that a tool may set parameters and inputs in any order.
    fn input_refusal(&self, _variable: Self::Integer, _value: i32) -> Option<String> {
        None
    }

    /// Whether setting the Real input `variable`, on which the description declares some
    /// output to depend, can change the outputs under the parameters in force. The
    /// description's dependencies are the union over every configuration; a model whose
    /// dependency holds only in some (the physical plant's `f` on `u`) says so here, and the
    /// instance then keeps the outputs it computed instead of computing them again.
    fn real_input_affects_outputs(&self, _variable: Self::Real) -> bool {
        true
    }

    /// Whether the internal states (those that are not variables) are consistent; used on
    /// deserialized FMU states.
    fn check_states(&self) -> Result<(), String>;

    /// Sets the internal states from the parameters for a run starting at `start_time`.
    fn initialize(&mut self, start_time: f64);

    /// Computes the outputs at `time` from the inputs and the internal states.
    fn update_outputs(&mut self, time: f64);

    /// Model Exchange: the continuous states, `Interface::CONTINUOUS_STATES` in order.
    fn continuous_states(&self, _states: &mut [f64]) {}

    /// Model Exchange: sets the continuous states (finite, and as many as declared).
    fn set_continuous_states(&mut self, _states: &[f64]) {}

    /// Computes the derivative variables (`Interface::DERIVATIVES`) and the event indicator
    /// variables (`Interface::EVENT_INDICATORS`, whose sign changes are state events) at
    /// `time` under the inputs set and the states in force. The outputs are current. The
    /// layer asks before each read, so they need not be kept current otherwise.
    fn evaluate(&mut self, _time: f64) {}

    /// Model Exchange: the next time event after the last event handled, if one is due.
    fn next_time_event(&self) -> Option<f64> {
        None
    }

    /// Model Exchange: handles the events due at `time` (time events that have come, the
    /// discrete inputs' new values), logging each through `events`. Returns whether the
    /// importer's integrator must restart here: the continuous states jumped, or the
    /// equations of their derivatives changed (a switch of mode). FMI says either with one
    /// flag, `valuesOfContinuousStatesChanged`, on which some importers (fmusim's CVode)
    /// restart and without which they carry the old equations' history past the event. On
    /// error nothing has changed.
    fn update_discrete_states(
        &mut self,
        _time: f64,
        _events: &mut dyn FnMut(fmt::Arguments),
    ) -> Result<bool, String> {
        Ok(false)
    }

    /// Model Exchange as a sampled-data system, for a model without continuous states: the
    /// period at which it samples its inputs, steps and updates its outputs, from its
    /// parameters. The layer then runs it as co-simulation with that period inside time
    /// events (see the module `instance::model_exchange`); `None` offers no such sampling.
    fn sample_period(&self) -> Option<f64> {
        None
    }

    /// Model Exchange, for a model with continuous states, once initialized: a model that
    /// samples a part of itself (a loop with a sampled controller) starts its clock here.
    fn start_model_exchange(&mut self, _start_time: f64) {}

    /// Advances from `time` to `time + step` with the inputs held. The outputs are current:
    /// the step must use them as the master read them. On error nothing has changed.
    fn do_step(
        &mut self,
        time: f64,
        step: f64,
        events: &mut dyn FnMut(fmt::Arguments),
    ) -> Result<(), String>;
}

/// A model with the start values of its description, initialized for a start at t = 0: what
/// instantiation and reset begin from.
pub fn model_with_start_values<M: Model>() -> M {
    let mut model = M::default();
    for &v in M::Real::ALL {
        if let Some(start) = v.info().start {
            *model.real(v) = start;
        }
    }
    for &v in M::Integer::ALL {
        if let Some(start) = v.info().start {
            *model.integer(v) = start;
        }
    }
    for &v in M::Boolean::ALL {
        if let Some(start) = v.info().start {
            *model.boolean(v) = start;
        }
    }
    model.initialize(0.0);
    model
}

/// The six accessors of [`Model`] from one table: each variable of the generated enums and
/// the field (or field path, or an element of an array field) that holds it.
///
/// ```ignore
/// fmi_cosim::accessors! {
///     Real { U => u, Theta => joint.theta, A1 => a[0] }
///     Integer { Sigma => sigma }
///     Boolean {}
/// }
/// ```
#[macro_export]
macro_rules! accessors {
    (
        $real_type:ident { $($real:ident => $($real_field:ident).+ $([$real_index:literal])?),* $(,)? }
        $integer_type:ident { $($integer:ident => $($integer_field:ident).+ $([$integer_index:literal])?),* $(,)? }
        $boolean_type:ident { $($boolean:ident => $($boolean_field:ident).+ $([$boolean_index:literal])?),* $(,)? }
    ) => {
        #[inline]
        fn real(&mut self, variable: $real_type) -> &mut f64 {
            match variable { $($real_type::$real => &mut self.$($real_field).+ $([$real_index])?,)* }
        }
        #[inline]
        fn integer(&mut self, variable: $integer_type) -> &mut i32 {
            match variable { $($integer_type::$integer => &mut self.$($integer_field).+ $([$integer_index])?,)* }
        }
        #[inline]
        fn boolean(&mut self, variable: $boolean_type) -> &mut bool {
            match variable { $($boolean_type::$boolean => &mut self.$($boolean_field).+ $([$boolean_index])?,)* }
        }
        #[inline]
        fn real_value(&self, variable: $real_type) -> f64 {
            match variable { $($real_type::$real => self.$($real_field).+ $([$real_index])?,)* }
        }
        #[inline]
        fn integer_value(&self, variable: $integer_type) -> i32 {
            match variable { $($integer_type::$integer => self.$($integer_field).+ $([$integer_index])?,)* }
        }
        #[inline]
        fn boolean_value(&self, variable: $boolean_type) -> bool {
            match variable { $($boolean_type::$boolean => self.$($boolean_field).+ $([$boolean_index])?,)* }
        }
    };
}
