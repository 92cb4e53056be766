//! One model of a subject, as the suite sees it: its two descriptions, its facts, and the
//! variables of the kinds the groups need, picked from the description.

use crate::facts::Facts;
use crate::standard::Standard;
use fmi_description::{Causality, Description, FmiVersion, Kind, Variability, Variable};
use std::collections::{HashMap, HashSet};
use std::sync::Arc;

/// One model of the binary, as the suite sees it.
#[derive(Clone)]
pub struct Model {
    pub identifier: String,
    pub fmi2: Arc<Description>,
    pub fmi3: Arc<Description>,
    pub facts: Arc<Facts>,
    references: Arc<HashMap<String, u32>>,
    kinds: Arc<HashMap<String, Kind>>,
    /// The variables declared as Enumerations, which FMI 3.0 reaches as Int64.
    pub enumerations: Arc<HashSet<String>>,
}

impl Model {
    /// Whether the description offers Model Exchange.
    pub fn model_exchange(&self) -> bool {
        self.fmi2.model_exchange.is_some()
    }

    /// The number of continuous states: the derivatives of the model structure.
    pub fn continuous_states(&self) -> usize {
        self.fmi2.derivatives.len()
    }

    pub fn event_indicators(&self) -> usize {
        self.fmi2
            .number_of_event_indicators
            .as_deref()
            .and_then(|n| n.parse().ok())
            .unwrap_or(0)
    }

    pub fn new(fmi2: Description, fmi3: Description, facts: Facts) -> Result<Model, String> {
        let identifier = fmi2.co_simulation.model_identifier.clone();
        if fmi2.fmi_version != FmiVersion::Fmi2 || fmi3.fmi_version != FmiVersion::Fmi3 {
            return Err(format!(
                "{identifier}: an FMI 2.0 and an FMI 3.0 description are needed"
            ));
        }
        if fmi3.co_simulation.model_identifier != identifier {
            return Err(format!(
                "{identifier}: the FMI 3.0 description is of {}",
                fmi3.co_simulation.model_identifier
            ));
        }
        let references = fmi2
            .variables
            .iter()
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        let kinds = fmi2
            .variables
            .iter()
            .map(|v| (v.name.clone(), v.kind))
            .collect();
        let enumerations = fmi2
            .variables
            .iter()
            .filter(|v| v.kind == Kind::Enumeration)
            .map(|v| v.name.clone())
            .collect();
        Ok(Model {
            identifier,
            fmi2: Arc::new(fmi2),
            fmi3: Arc::new(fmi3),
            facts: Arc::new(facts),
            references: Arc::new(references),
            kinds: Arc::new(kinds),
            enumerations: Arc::new(enumerations),
        })
    }

    /// The FMI 2.0 GUID.
    pub fn guid(&self) -> &str {
        &self.fmi2.token
    }

    /// The string instantiation takes in `standard`.
    pub fn token(&self, standard: Standard) -> &str {
        match standard {
            Standard::Fmi2 => &self.fmi2.token,
            Standard::Fmi3 => &self.fmi3.token,
        }
    }

    pub fn vr(&self, name: &str) -> u32 {
        *self
            .references
            .get(name)
            .unwrap_or_else(|| panic!("{} has no variable {name}", self.identifier))
    }

    pub fn kind(&self, name: &str) -> Kind {
        *self
            .kinds
            .get(name)
            .unwrap_or_else(|| panic!("{} has no variable {name}", self.identifier))
    }

    pub fn variables(&self) -> &[Variable] {
        &self.fmi2.variables
    }

    fn first(&self, wanted: impl Fn(&Variable) -> bool) -> Option<&Variable> {
        self.fmi2.variables.iter().find(|v| wanted(v))
    }

    /// A Real input, which may take any finite value in any state.
    pub fn real_input(&self) -> Option<&str> {
        self.first(|v| v.causality == Causality::Input && v.kind == Kind::Real)
            .map(|v| v.name.as_str())
    }

    /// An Integer input with a declared range, and the range.
    pub fn integer_input(&self) -> Option<(&str, i32, i32)> {
        self.fmi2.variables.iter().find_map(|v| {
            let bound = |text: Option<&str>| text?.parse::<i32>().ok();
            let wanted = v.causality == Causality::Input && v.kind == Kind::Integer;
            match (wanted, bound(self.fmi2.min(v)), bound(self.fmi2.max(v))) {
                (true, Some(min), Some(max)) => Some((v.name.as_str(), min, max)),
                _ => None,
            }
        })
    }

    /// A Real output.
    pub fn output(&self) -> Option<&str> {
        self.first(|v| v.causality == Causality::Output && v.kind == Kind::Real)
            .map(|v| v.name.as_str())
    }

    pub fn outputs(&self) -> impl Iterator<Item = &Variable> {
        self.fmi2
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
    }

    /// A fixed parameter, of any type.
    pub fn fixed_parameter(&self) -> Option<&Variable> {
        self.first(|v| {
            v.causality == Causality::Parameter
                && v.variability(FmiVersion::Fmi2) == Variability::Fixed
        })
    }

    /// A tunable Real parameter with a declared minimum, and the minimum.
    pub fn bounded_tunable(&self) -> Option<(&str, f64)> {
        self.fmi2.variables.iter().find_map(|v| {
            let tunable = v.causality == Causality::Parameter
                && v.kind == Kind::Real
                && v.variability(FmiVersion::Fmi2) == Variability::Tunable;
            let min = self.fmi2.min(v)?.parse::<f64>().ok()?;
            tunable.then_some((v.name.as_str(), min))
        })
    }

    /// An Enumeration variable that can be set, if the model has one.
    pub fn enumeration(&self) -> Option<&Variable> {
        self.first(|v| {
            v.kind == Kind::Enumeration
                && matches!(v.causality, Causality::Parameter | Causality::Input)
        })
    }

    /// A Real input: what the groups that compare runs move (its effect may show in the
    /// outputs at once or only through the state).
    pub fn driving_input(&self) -> Option<&str> {
        self.real_input()
    }

    /// A tunable Real parameter, which the groups that compare runs offset.
    pub fn driving_tunable(&self) -> Option<&str> {
        self.first(|v| {
            v.causality == Causality::Parameter
                && v.kind == Kind::Real
                && v.variability(FmiVersion::Fmi2) == Variability::Tunable
        })
        .map(|v| v.name.as_str())
    }
}
