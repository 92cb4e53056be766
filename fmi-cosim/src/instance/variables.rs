//! Reading and writing variables by value reference, with every rule of the standards and
//! the description checked; the master's every-step calls take a fast path.

use super::state::ModelInstance;
use crate::model::Model;
use crate::parameters;
use crate::standard::{Call, Phase, Standard};
use crate::status::Status;
use crate::variables::{Causality, Variability, Variable, VariableInfo, VariableValue};

/// How a standard passes Booleans: FMI 2.0 as `int`, FMI 3.0 as C's one-byte `bool`, read
/// as a byte so that a host's stray value is a `true` rather than undefined behaviour.
pub trait CBoolean: Copy {
    fn from_model(value: bool) -> Self;
    fn to_model(self) -> bool;
}

impl CBoolean for i32 {
    #[inline]
    fn from_model(value: bool) -> Self {
        i32::from(value)
    }
    #[inline]
    fn to_model(self) -> bool {
        self != 0
    }
}

impl CBoolean for u8 {
    #[inline]
    fn from_model(value: bool) -> Self {
        u8::from(value)
    }
    #[inline]
    fn to_model(self) -> bool {
        self != 0
    }
}

/// One FMI type's variables as the setters reach them: where a value goes, the model's own
/// refusal of an input's value after initialization (see [`Model::input_refusal`]), and
/// whether an input that the description makes outputs depend on does so in the model's
/// configuration (see [`Model::real_input_affects_outputs`]). Static, so that the master's
/// every-step path inlines all three.
pub(super) trait Access<M: Model> {
    type Variable: Variable;
    fn slot(model: &mut M, variable: Self::Variable) -> &mut Value<M, Self>;
    #[inline]
    fn refusal(_model: &M, _variable: Self::Variable, _value: Value<M, Self>) -> Option<String> {
        None
    }
    #[inline]
    fn affects_outputs(_model: &M, _variable: Self::Variable) -> bool {
        true
    }
}

/// The value type of an [`Access`]'s variables.
pub(super) type Value<M, A> = <<A as Access<M>>::Variable as Variable>::Value;

pub(super) struct Reals;
pub(super) struct Integers;
pub(super) struct Booleans;

impl<M: Model> Access<M> for Reals {
    type Variable = M::Real;
    #[inline]
    fn slot(model: &mut M, variable: M::Real) -> &mut f64 {
        model.real(variable)
    }
    #[inline]
    fn affects_outputs(model: &M, variable: M::Real) -> bool {
        model.real_input_affects_outputs(variable)
    }
}

impl<M: Model> Access<M> for Integers {
    type Variable = M::Integer;
    #[inline]
    fn slot(model: &mut M, variable: M::Integer) -> &mut i32 {
        model.integer(variable)
    }
    #[inline]
    fn refusal(model: &M, variable: M::Integer, value: i32) -> Option<String> {
        model.input_refusal(variable, value)
    }
}

impl<M: Model> Access<M> for Booleans {
    type Variable = M::Boolean;
    #[inline]
    fn slot(model: &mut M, variable: M::Boolean) -> &mut bool {
        model.boolean(variable)
    }
}

impl<M: Model, S: Standard> ModelInstance<M, S> {
    pub(super) fn get_values<O>(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: &mut [O],
        lookup: impl Fn(&Self, u32) -> Option<O>,
    ) -> Result<(), Status> {
        self.check(Call::GetValues, function)?;
        self.refresh();
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            match lookup(self, vr) {
                Some(v) => *value = v,
                None => return Err(self.unknown_reference(function, vr)),
            }
        }
        Ok(())
    }

    /// Reals, with time among them; a requested output that is not finite is an error,
    /// never a silent NaN.
    pub(super) fn get_reals(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: &mut [f64],
    ) -> Result<(), Status> {
        // the variables first: time is read far less often than the outputs; a derivative or
        // an event indicator, kept current only when read, is computed once the reads found one
        let evaluated_read = std::cell::Cell::new(false);
        self.get_values(
            function,
            vrs,
            values,
            |s, vr| match M::Real::from_value_reference(vr) {
                Some(v) => {
                    evaluated_read.set(evaluated_read.get() | v.is_evaluated_on_read());
                    Some(s.model.real_value(v))
                }
                None => (vr == M::TIME_VALUE_REFERENCE).then_some(s.time),
            },
        )?;
        if evaluated_read.get() {
            self.model.evaluate(self.time);
            for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
                if let Some(v) =
                    M::Real::from_value_reference(vr).filter(|v| v.is_evaluated_on_read())
                {
                    *value = self.model.real_value(v);
                }
            }
        }
        if self.non_finite_output.is_none() {
            return Ok(());
        }
        for (&vr, &value) in vrs.iter().zip(values.iter()) {
            if !value.is_finite() {
                if let Some(variable) = M::Real::from_value_reference(vr) {
                    let info = variable.info();
                    if info.causality == Causality::Output {
                        return Err(self.non_finite(function, info.name, value));
                    }
                }
            }
        }
        Ok(())
    }

    /// The Integer variable `vr` names, if it is one this accessor reaches: FMI 3.0 keeps
    /// Enumerations (`enumeration`) apart from `Int32`s.
    #[inline]
    pub(super) fn integer_variable(&self, vr: u32, enumeration: bool) -> Option<M::Integer> {
        M::Integer::from_value_reference(vr)
            .filter(|v| !S::ENUMERATIONS_AS_INT64 || v.info().enumeration == enumeration)
    }

    /// The type a getter or setter handles, from its name (`fmi3GetFloat64` -> `Float64`).
    fn type_of(function: &str) -> &str {
        function
            .get(S::PREFIX.len() + "Get".len()..)
            .unwrap_or(function)
    }

    #[cold]
    #[inline(never)]
    pub(super) fn unknown_reference(&self, function: &str, vr: u32) -> Status {
        let verb = if function.contains("Set") {
            "Set"
        } else {
            "Get"
        };
        let hint = self
            .variable_of_another_type(vr)
            .map(|(name, kind)| {
                format!(
                    "; it is {name}, {} {kind} variable: use {}{verb}{kind}",
                    article(kind),
                    S::PREFIX
                )
            })
            .unwrap_or_default();
        let kind = Self::type_of(function);
        self.log.error(format_args!(
            "{function}: {vr} is not the value reference of {} {kind} variable of {}{hint}",
            article(kind),
            M::MODEL_IDENTIFIER
        ))
    }

    /// The name and the standard's type name of the variable `vr` is, whatever its type:
    /// the hint for a caller who guessed the wrong accessor (an Enumeration is an Int64 in
    /// FMI 3.0, an Integer in FMI 2.0).
    #[cold]
    fn variable_of_another_type(&self, vr: u32) -> Option<(&'static str, &'static str)> {
        let fmi3 = S::ENUMERATIONS_AS_INT64;
        if let Some(v) = M::Real::from_value_reference(vr) {
            return Some((v.info().name, if fmi3 { "Float64" } else { "Real" }));
        }
        if let Some(v) = M::Integer::from_value_reference(vr) {
            let kind = match (fmi3, v.info().enumeration) {
                (false, _) => "Integer",
                (true, true) => "Int64",
                (true, false) => "Int32",
            };
            return Some((v.info().name, kind));
        }
        M::Boolean::from_value_reference(vr).map(|v| (v.info().name, "Boolean"))
    }

    /// Why a variable with this causality and variability cannot be set now, if it cannot.
    fn set_refusal(&self, causality: Causality, variability: Variability) -> Option<&str> {
        match (causality, self.phase) {
            (Causality::Output, _) => Some("it is an output, computed by the FMU"),
            (Causality::Local, _) => Some("it is a local variable, computed by the FMU"),
            (_, Phase::ContinuousTimeMode) if variability != Variability::Continuous => Some(
                "in Continuous-Time Mode only continuous-time inputs can be set; discrete \
                 inputs and tunable parameters change in Event Mode",
            ),
            (Causality::Input, _) => None,
            (Causality::Parameter, Phase::Instantiated | Phase::InitializationMode) => None,
            (Causality::Parameter, _) if variability == Variability::Tunable => None,
            (Causality::Parameter, _) => {
                Some("it is a fixed parameter, which cannot change after initialization")
            }
        }
    }

    /// Sets the values, all or none, of the variables `reaches` accepts. The master's
    /// every-step case, inputs with admissible values, costs one check per value here (and
    /// a single value is written as soon as it is checked); everything else takes
    /// [`Self::set_checked`], which applies the full rules and says what is wrong.
    #[inline]
    pub(super) fn set_values<A: Access<M>, I: Copy>(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: &[I],
        reaches: fn(&VariableInfo<Value<M, A>>) -> bool,
        convert: fn(I) -> Value<M, A>,
    ) -> Result<(), Status> {
        // in Continuous-Time Mode only some inputs may be set: the checked path says which
        if S::allows(Call::SetValues, self.phase) && self.phase != Phase::ContinuousTimeMode {
            if let (&[vr], &[value]) = (vrs, values) {
                let value = convert(value);
                if let Some(variable) = self.settable_input::<A>(vr, value, reaches) {
                    *A::slot(&mut self.model, variable) = value;
                    self.outputs_stale |= variable.info().affects_outputs
                        && A::affects_outputs(&self.model, variable);
                    return Ok(());
                }
            } else if vrs.iter().zip(values).all(|(&vr, &value)| {
                self.settable_input::<A>(vr, convert(value), reaches)
                    .is_some()
            }) {
                let mut stales = false;
                for (&vr, &value) in vrs.iter().zip(values) {
                    if let Some(variable) = A::Variable::from_value_reference(vr) {
                        *A::slot(&mut self.model, variable) = convert(value);
                        stales |= variable.info().affects_outputs
                            && A::affects_outputs(&self.model, variable);
                    }
                }
                self.outputs_stale |= stales;
                return Ok(());
            }
        }
        self.set_checked::<A, I>(function, vrs, values, reaches, convert)
    }

    /// The input `vr` names, if the fast path may set it to `value`: an input of this type
    /// whose declaration admits the value, and after initialization the model too.
    #[inline(always)]
    fn settable_input<A: Access<M>>(
        &self,
        vr: u32,
        value: Value<M, A>,
        reaches: fn(&VariableInfo<Value<M, A>>) -> bool,
    ) -> Option<A::Variable> {
        let variable = A::Variable::from_value_reference(vr)?;
        let info = variable.info();
        let accepted = info.causality == Causality::Input
            && reaches(info)
            && value.admissible(info)
            && !(self.initialized() && A::refusal(&self.model, variable, value).is_some());
        accepted.then_some(variable)
    }

    /// Whether initialization has ended: from then on the model's own refusals of inputs
    /// apply when they are set, since its parameters are fixed.
    #[inline]
    fn initialized(&self) -> bool {
        !matches!(self.phase, Phase::Instantiated | Phase::InitializationMode)
    }

    /// Checks every value first and changes nothing unless all are accepted; a tunable
    /// parameter changed during the run must also pass the model's parameter check.
    #[inline(never)]
    fn set_checked<A: Access<M>, I: Copy>(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: &[I],
        reaches: fn(&VariableInfo<Value<M, A>>) -> bool,
        convert: fn(I) -> Value<M, A>,
    ) -> Result<(), Status> {
        self.check(Call::SetValues, function)?;
        let mut retunes = false;
        let mut stales = false;
        for (&vr, &value) in vrs.iter().zip(values) {
            if vr == M::TIME_VALUE_REFERENCE {
                return Err(self.log.error(format_args!(
                    "{function}: value reference {vr} is the independent variable time, \
                     which cannot be set (time advances through {}DoStep)",
                    S::PREFIX
                )));
            }
            let Some(variable) =
                A::Variable::from_value_reference(vr).filter(|v| reaches(v.info()))
            else {
                return Err(self.unknown_reference(function, vr));
            };
            let info: &VariableInfo<Value<M, A>> = variable.info();
            if let Some(why) = self.set_refusal(info.causality, info.variability) {
                return Err(self.log.error(format_args!(
                    "{function}: cannot set {} (value reference {vr}) in state {}: {why}",
                    info.name,
                    S::phase_name(self.phase)
                )));
            }
            let value = convert(value);
            let model_refusal = || {
                (info.causality == Causality::Input && self.initialized())
                    .then(|| A::refusal(&self.model, variable, value))
                    .flatten()
            };
            if let Some(why) = value.refusal(info).or_else(model_refusal) {
                return Err(self.log.error(format_args!(
                    "{function}: refused {why}; {} keeps its value {:?}",
                    info.name,
                    *A::slot(&mut self.model, variable)
                )));
            }
            retunes |= info.causality == Causality::Parameter && self.initialized();
            stales |= info.causality != Causality::Input
                || info.affects_outputs && A::affects_outputs(&self.model, variable);
        }
        let before = retunes.then(|| self.model.clone());
        for (&vr, &value) in vrs.iter().zip(values) {
            if let Some(variable) = A::Variable::from_value_reference(vr) {
                *A::slot(&mut self.model, variable) = convert(value);
            }
        }
        if let Some(before) = before {
            if let Some(why) = parameters::problem(&self.model) {
                self.model = before;
                return Err(self.log.error(format_args!(
                    "{function}: refused: {why}; the parameters keep their previous values"
                )));
            }
        }
        self.outputs_stale |= stales;
        Ok(())
    }
}

/// "an" before the standards' type names that begin with a vowel sound (Integer, Int32), "a"
/// before the others (Float64, UInt8).
fn article(kind: &str) -> &'static str {
    if kind.starts_with(['A', 'E', 'I', 'O']) {
        "an"
    } else {
        "a"
    }
}
