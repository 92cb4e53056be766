//! The variables of a model as the description declares them. A model's build script
//! generates one enum per value type from its description (see `fmi-description`).

use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    /// Computed by the FMU and readable, but not an output: Model Exchange's derivatives.
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// What the model description says of one variable.
#[derive(Debug)]
pub struct VariableInfo<T: 'static> {
    pub name: &'static str,
    /// The description's text, which messages about the variable's value quote.
    pub description: &'static str,
    pub value_reference: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub start: Option<T>,
    pub min: Option<T>,
    pub max: Option<T>,
    /// Whether some output depends on it (ModelStructure); an input that none depends on
    /// can change without the outputs being recomputed.
    pub affects_outputs: bool,
    /// An Enumeration rather than an Integer: FMI 3.0 reaches it through `fmi3GetInt64`.
    pub enumeration: bool,
}

/// A generated enum of the variables of one FMI type (Real, Integer or Boolean).
pub trait Variable: Copy + 'static {
    type Value: VariableValue;
    const ALL: &'static [Self];
    /// The outputs among them, checked after every change.
    const OUTPUTS: &'static [Self];
    fn from_value_reference(vr: u32) -> Option<Self>;
    fn info(self) -> &'static VariableInfo<Self::Value>;
    /// Whether it is computed only when read: a continuous state's derivative or an event
    /// indicator (see [`Model::evaluate`](crate::Model::evaluate)).
    #[inline]
    fn is_evaluated_on_read(self) -> bool {
        false
    }
}

/// The value types, with what makes a value inadmissible whatever the model.
pub trait VariableValue: Copy + PartialOrd + fmt::Debug + 'static {
    /// The FMI type's name, for messages.
    const TYPE_NAME: &'static str;
    /// Whether `self` can be set at all; a value that cannot keeps the previous one.
    fn admissible(self, info: &VariableInfo<Self>) -> bool;
    /// Why `self` cannot be set, if it cannot: the message for a refused [`admissible`].
    ///
    /// [`admissible`]: VariableValue::admissible
    fn refusal(self, info: &VariableInfo<Self>) -> Option<String>;
    /// Why `self` cannot start a simulation, checked when initialization ends.
    fn parameter_problem(self, info: &VariableInfo<Self>) -> Option<String> {
        out_of_range(self, info)
    }
}

fn in_range<T: VariableValue>(value: T, info: &VariableInfo<T>) -> bool {
    info.min.is_none_or(|min| value >= min) && info.max.is_none_or(|max| value <= max)
}

fn out_of_range<T: VariableValue>(value: T, info: &VariableInfo<T>) -> Option<String> {
    (!in_range(value, info)).then(|| {
        let bound = |b: Option<T>| b.map_or("..".to_owned(), |b| format!("{b:?}"));
        format!(
            "{} = {value:?} is outside its declared range [{}, {}] ({})",
            info.name,
            bound(info.min),
            bound(info.max),
            info.description
        )
    })
}

impl VariableValue for f64 {
    const TYPE_NAME: &'static str = "Real";
    /// Real inputs must be finite when set; Real parameters are checked as a whole when
    /// initialization ends, so a tool may set them in any order.
    #[inline]
    fn admissible(self, info: &VariableInfo<f64>) -> bool {
        info.causality != Causality::Input || self.is_finite()
    }

    fn refusal(self, info: &VariableInfo<f64>) -> Option<String> {
        (!self.admissible(info)).then(|| format!("{} = {self:?} is not a finite number", info.name))
    }

    fn parameter_problem(self, info: &VariableInfo<f64>) -> Option<String> {
        if self.is_finite() {
            out_of_range(self, info)
        } else {
            Some(format!("{} = {self:?} is not a finite number", info.name))
        }
    }
}

impl VariableValue for i32 {
    const TYPE_NAME: &'static str = "Integer";
    /// Integers and enumerations outside their declared range never reach the model.
    #[inline]
    fn admissible(self, info: &VariableInfo<i32>) -> bool {
        in_range(self, info)
    }

    fn refusal(self, info: &VariableInfo<i32>) -> Option<String> {
        out_of_range(self, info)
    }
}

impl VariableValue for bool {
    const TYPE_NAME: &'static str = "Boolean";
    #[inline]
    fn admissible(self, _: &VariableInfo<bool>) -> bool {
        true
    }

    fn refusal(self, _: &VariableInfo<bool>) -> Option<String> {
        None
    }
}
