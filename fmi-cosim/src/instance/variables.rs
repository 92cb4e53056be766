//! Reading and writing variables by value reference, with every rule of the standards and
//! the description checked; the master's every-step calls take a fast path.

use super::ModelInstance;
use crate::model::Model;
use crate::standard::{Call, Phase, Standard};
use crate::variables::{Causality, Variability, Variable, VariableInfo, VariableValue};
use crate::Status;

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

/// Where a setter writes a variable of type `V`, and the model's own refusal of a value of an
/// input after initialization (see [`Model::input_refusal`]).
pub(super) struct Slots<M: Model, V: Variable> {
    slot: fn(&mut M, V) -> &mut V::Value,
    refusal: fn(&M, V, V::Value) -> Option<String>,
}

impl<M: Model, V: Variable> Slots<M, V> {
    /// Variables whose admissible values the declaration alone says.
    pub(super) fn plain(slot: fn(&mut M, V) -> &mut V::Value) -> Self {
        Slots {
            slot,
            refusal: |_, _, _| None,
        }
    }
}

impl<M: Model> Slots<M, M::Integer> {
    pub(super) fn integers() -> Self {
        Slots {
            slot: M::integer,
            refusal: M::input_refusal,
        }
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
        // the variables first: time is read far less often than the outputs
        self.get_values(
            function,
            vrs,
            values,
            |s, vr| match M::Real::from_value_reference(vr) {
                Some(v) => Some(s.model.real_value(v)),
                None => (vr == M::TIME_VALUE_REFERENCE).then_some(s.time),
            },
        )?;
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
        self.log.error(format_args!(
            "{function}: {vr} is not the value reference of a {} variable of {}",
            Self::type_of(function),
            M::MODEL_IDENTIFIER
        ))
    }

    /// Why a variable with this causality and variability cannot be set now, if it cannot.
    fn set_refusal(&self, causality: Causality, variability: Variability) -> Option<&str> {
        match (causality, self.phase) {
            (Causality::Output, _) => Some("it is an output, computed by the FMU"),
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
    pub(super) fn set_values<V: Variable, I: Copy>(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: &[I],
        reaches: fn(&VariableInfo<V::Value>) -> bool,
        convert: fn(I) -> V::Value,
        slots: Slots<M, V>,
    ) -> Result<(), Status> {
        let slot = slots.slot;
        let initialized = self.initialized();
        let model = &self.model;
        let input = |vr: u32, value: I| {
            V::from_value_reference(vr).filter(|&variable| {
                let info = variable.info();
                info.causality == Causality::Input
                    && reaches(info)
                    && convert(value).admissible(info)
                    && !(initialized && (slots.refusal)(model, variable, convert(value)).is_some())
            })
        };
        if S::allows(Call::SetValues, self.phase) {
            if let (&[vr], &[value]) = (vrs, values) {
                if let Some(variable) = input(vr, value) {
                    *slot(&mut self.model, variable) = convert(value);
                    self.outputs_stale |= variable.info().affects_outputs;
                    return Ok(());
                }
            } else if vrs
                .iter()
                .zip(values)
                .all(|(&vr, &v)| input(vr, v).is_some())
            {
                let mut stales = false;
                for (&vr, &value) in vrs.iter().zip(values) {
                    if let Some(variable) = V::from_value_reference(vr) {
                        stales |= variable.info().affects_outputs;
                        *slot(&mut self.model, variable) = convert(value);
                    }
                }
                self.outputs_stale |= stales;
                return Ok(());
            }
        }
        self.set_checked(function, vrs, values, reaches, convert, slots)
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
    fn set_checked<V: Variable, I: Copy>(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: &[I],
        reaches: fn(&VariableInfo<V::Value>) -> bool,
        convert: fn(I) -> V::Value,
        slots: Slots<M, V>,
    ) -> Result<(), Status> {
        let slot = slots.slot;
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
            let Some(variable) = V::from_value_reference(vr).filter(|v| reaches(v.info())) else {
                return Err(self.unknown_reference(function, vr));
            };
            let info: &VariableInfo<V::Value> = variable.info();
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
                    .then(|| (slots.refusal)(&self.model, variable, value))
                    .flatten()
            };
            if let Some(why) = value.refusal(info).or_else(model_refusal) {
                return Err(self.log.error(format_args!(
                    "{function}: refused {why}; {} keeps its value {:?}",
                    info.name,
                    *slot(&mut self.model, variable)
                )));
            }
            retunes |= info.causality == Causality::Parameter && self.phase == Phase::StepMode;
            stales |= info.causality != Causality::Input || info.affects_outputs;
        }
        let before = retunes.then(|| self.model.clone());
        for (&vr, &value) in vrs.iter().zip(values) {
            if let Some(variable) = V::from_value_reference(vr) {
                *slot(&mut self.model, variable) = convert(value);
            }
        }
        if let Some(before) = before {
            if let Err(why) = self.model.check_parameters() {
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
