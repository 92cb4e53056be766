//! A model description as data: what [`parse`](crate::parse) reads from the XML of either FMI
//! version and what [`write`](crate::write) writes back. It holds the subset of the standards
//! this project's models use; the parser refuses anything else by name rather than drop it,
//! so that nothing a description says is silently lost on the way through.
//!
//! Values whose text matters (starts, bounds, the experiment's times) keep the text of the
//! description: `1.7976931348623157e308` stays what it was written as. Variables refer to
//! one another by their position in [`Description::variables`], whichever way the version
//! spells the reference (FMI 2.0 by 1-based index, FMI 3.0 by value reference).

/// The two versions of the standard.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiVersion {
    Fmi2,
    Fmi3,
}

impl FmiVersion {
    /// The root's `fmiVersion`.
    pub fn text(self) -> &'static str {
        match self {
            FmiVersion::Fmi2 => "2.0",
            FmiVersion::Fmi3 => "3.0",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Description {
    pub fmi_version: FmiVersion,
    pub model_name: String,
    /// The FMI 2.0 `guid` or the FMI 3.0 `instantiationToken`.
    pub token: String,
    pub description: Option<String>,
    pub author: Option<String>,
    pub version: Option<String>,
    pub copyright: Option<String>,
    pub license: Option<String>,
    pub generation_tool: Option<String>,
    pub generation_date_and_time: Option<String>,
    pub variable_naming_convention: Option<String>,
    /// FMI 2.0 only; FMI 3.0 has no counterpart.
    pub number_of_event_indicators: Option<String>,
    /// Absent for a model that is co-simulation only.
    pub model_exchange: Option<ModelExchange>,
    pub co_simulation: CoSimulation,
    pub units: Vec<Unit>,
    pub types: Vec<SimpleType>,
    pub log_categories: Vec<LogCategory>,
    pub default_experiment: Option<DefaultExperiment>,
    pub variables: Vec<Variable>,
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
    /// FMI 3.0's `EventIndicator`s, as the positions of their variables. FMI 2.0 has only
    /// their number (see [`Description::event_indicator_variables`]).
    pub event_indicators: Vec<usize>,
}

impl Description {
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The position of the variable called `name`.
    pub fn position(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }

    pub fn simple_type(&self, name: &str) -> Option<&SimpleType> {
        self.types.iter().find(|t| t.name == name)
    }

    /// The variable's declared type, if it names one.
    pub fn declared_type(&self, variable: &Variable) -> Option<&SimpleType> {
        self.simple_type(variable.declared_type.as_deref()?)
    }

    /// What the variable's own attribute `pick` says, or else its declared type's: a
    /// variable's own unit and bounds take precedence.
    fn inherited<'a>(
        &'a self,
        variable: &'a Variable,
        pick: impl Fn(&'a Attributes) -> &'a Option<String>,
    ) -> Option<&'a str> {
        pick(&variable.attributes)
            .as_deref()
            .or_else(|| pick(&self.declared_type(variable)?.attributes).as_deref())
    }

    pub fn unit<'a>(&'a self, variable: &'a Variable) -> Option<&'a str> {
        self.inherited(variable, |a| &a.unit)
    }

    pub fn min<'a>(&'a self, variable: &'a Variable) -> Option<&'a str> {
        self.inherited(variable, |a| &a.min)
    }

    pub fn max<'a>(&'a self, variable: &'a Variable) -> Option<&'a str> {
        self.inherited(variable, |a| &a.max)
    }

    /// The items of an Enumeration variable's type.
    pub fn items(&self, variable: &Variable) -> &[Item] {
        match self.declared_type(variable) {
            Some(simple) if variable.kind == Kind::Enumeration => &simple.items,
            _ => &[],
        }
    }

    /// The variables of the event indicators, in order. FMI 3.0 names them in its
    /// `ModelStructure`; an FMI 2.0 description, which gives only `numberOfEventIndicators`,
    /// names them by this project's convention: its local Real variables whose names (the
    /// last part of a structured name) begin with `event_indicator`, as many as it declares.
    pub fn event_indicator_variables(&self) -> Result<Vec<usize>, String> {
        if self.fmi_version == FmiVersion::Fmi3 {
            return Ok(self.event_indicators.clone());
        }
        let named: Vec<usize> = (0..self.variables.len())
            .filter(|&i| {
                let v = &self.variables[i];
                let last = v.name.rsplit('.').next().unwrap_or(&v.name);
                last.starts_with("event_indicator")
                    && v.causality == Causality::Local
                    && v.kind == Kind::Real
            })
            .collect();
        let declared: usize = self
            .number_of_event_indicators
            .as_deref()
            .unwrap_or("0")
            .parse()
            .map_err(|_| "numberOfEventIndicators is not a count".to_owned())?;
        if named.len() != declared {
            return Err(format!(
                "numberOfEventIndicators = {declared}, but {} local Real variables are named \
                 event_indicator...",
                named.len()
            ));
        }
        Ok(named)
    }

    /// The variable of the independent variable, time.
    pub fn time(&self) -> Option<&Variable> {
        self.variables
            .iter()
            .find(|v| v.causality == Causality::Independent)
    }
}

/// The `<CoSimulation>` element: the model identifier and the capability flags. A flag one
/// version has and the other lacks is read and written only in its own version.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub max_output_derivative_order: u32,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivatives: bool,
    /// FMI 2.0 only.
    pub can_interpolate_inputs: bool,
    /// FMI 2.0 only (the standard's own spelling is `canRunAsynchronuously`).
    pub can_run_asynchronously: bool,
    /// FMI 2.0 only.
    pub can_not_use_memory_management_functions: bool,
    /// FMI 3.0 only.
    pub provides_adjoint_derivatives: bool,
    /// FMI 3.0 only.
    pub has_event_mode: bool,
    /// FMI 3.0 only.
    pub might_return_early_from_do_step: bool,
    /// FMI 3.0 only.
    pub can_return_early_after_intermediate_update: bool,
    /// FMI 3.0 only.
    pub provides_intermediate_update: bool,
}

/// The `<ModelExchange>` element: the model identifier (the same binary as co-simulation's)
/// and the capability flags. A flag one version has and the other lacks is read and written
/// only in its own version.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ModelExchange {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    /// FMI 2.0's `completedIntegratorStepNotNeeded`; FMI 3.0 states the opposite,
    /// `needsCompletedIntegratorStep`.
    pub completed_integrator_step_not_needed: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivatives: bool,
    /// FMI 2.0 only.
    pub can_not_use_memory_management_functions: bool,
    /// FMI 3.0 only.
    pub provides_adjoint_derivatives: bool,
    /// FMI 3.0 only.
    pub provides_evaluate_discrete_states: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    pub name: String,
    /// The SI exponents and the factor and offset, as attribute names and their text, in the
    /// schema's order.
    pub base_unit: Option<Vec<(String, String)>>,
    pub display_units: Vec<DisplayUnit>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: String,
    pub factor: Option<String>,
    pub offset: Option<String>,
}

/// The value types this project's models use, by their FMI 2.0 names (FMI 3.0: `Float64`,
/// `Int32`, `Boolean`, `Enumeration`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    Enumeration,
}

impl Kind {
    pub fn name(self, version: FmiVersion) -> &'static str {
        match (self, version) {
            (Kind::Real, FmiVersion::Fmi2) => "Real",
            (Kind::Real, FmiVersion::Fmi3) => "Float64",
            (Kind::Integer, FmiVersion::Fmi2) => "Integer",
            (Kind::Integer, FmiVersion::Fmi3) => "Int32",
            (Kind::Boolean, _) => "Boolean",
            (Kind::Enumeration, _) => "Enumeration",
        }
    }
}

/// The attributes a variable and a type definition share: unit, bounds and the like.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Attributes {
    pub quantity: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub relative_quantity: Option<String>,
    pub min: Option<String>,
    pub max: Option<String>,
    pub nominal: Option<String>,
    pub unbounded: Option<String>,
}

impl Attributes {
    /// (attribute name, value) of those present, in the schema's order.
    pub fn present(&self) -> Vec<(&'static str, &str)> {
        [
            ("quantity", &self.quantity),
            ("unit", &self.unit),
            ("displayUnit", &self.display_unit),
            ("relativeQuantity", &self.relative_quantity),
            ("min", &self.min),
            ("max", &self.max),
            ("nominal", &self.nominal),
            ("unbounded", &self.unbounded),
        ]
        .into_iter()
        .filter_map(|(name, value)| value.as_deref().map(|value| (name, value)))
        .collect()
    }

    pub(crate) fn slot(&mut self, name: &str) -> Option<&mut Option<String>> {
        Some(match name {
            "quantity" => &mut self.quantity,
            "unit" => &mut self.unit,
            "displayUnit" => &mut self.display_unit,
            "relativeQuantity" => &mut self.relative_quantity,
            "min" => &mut self.min,
            "max" => &mut self.max,
            "nominal" => &mut self.nominal,
            "unbounded" => &mut self.unbounded,
            _ => return None,
        })
    }
}

/// A type definition: FMI 2.0's `SimpleType`, FMI 3.0's `Float64Type` and kin.
#[derive(Clone, Debug, PartialEq)]
pub struct SimpleType {
    pub name: String,
    pub description: Option<String>,
    pub kind: Kind,
    pub attributes: Attributes,
    pub items: Vec<Item>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Item {
    pub name: String,
    pub value: i64,
    pub description: Option<String>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct LogCategory {
    pub name: String,
    pub description: Option<String>,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: Option<String>,
    pub stop_time: Option<String>,
    pub tolerance: Option<String>,
    pub step_size: Option<String>,
}

impl DefaultExperiment {
    /// (attribute name, value) of those present, in the schema's order.
    pub fn present(&self) -> Vec<(&'static str, &str)> {
        [
            ("startTime", &self.start_time),
            ("stopTime", &self.stop_time),
            ("tolerance", &self.tolerance),
            ("stepSize", &self.step_size),
        ]
        .into_iter()
        .filter_map(|(name, value)| value.as_deref().map(|value| (name, value)))
        .collect()
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

macro_rules! spelled {
    ($type:ident { $($variant:ident = $text:literal),+ $(,)? }) => {
        impl $type {
            pub const ALL: &'static [$type] = &[$($type::$variant),+];

            /// The attribute value the standard spells it with.
            pub fn text(self) -> &'static str {
                match self { $($type::$variant => $text),+ }
            }

            pub fn from_text(text: &str) -> Option<$type> {
                $type::ALL.iter().copied().find(|value| value.text() == text)
            }
        }
    };
}

spelled!(Causality {
    Parameter = "parameter",
    CalculatedParameter = "calculatedParameter",
    Input = "input",
    Output = "output",
    Local = "local",
    Independent = "independent",
});

spelled!(Variability {
    Constant = "constant",
    Fixed = "fixed",
    Tunable = "tunable",
    Discrete = "discrete",
    Continuous = "continuous",
});

spelled!(Initial {
    Exact = "exact",
    Approx = "approx",
    Calculated = "calculated",
});

#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    /// As stated; [`Variable::variability`] gives the default when it is not.
    pub stated_variability: Option<Variability>,
    pub initial: Option<Initial>,
    pub can_handle_multiple_set_per_time_instant: Option<String>,
    pub kind: Kind,
    pub declared_type: Option<String>,
    pub attributes: Attributes,
    pub start: Option<String>,
    /// The position of the state this variable is the derivative of.
    pub derivative: Option<usize>,
    pub reinit: Option<String>,
}

impl Variable {
    /// The variability in force: as stated, or the standard's default for the type.
    pub fn variability(&self, version: FmiVersion) -> Variability {
        self.stated_variability
            .unwrap_or(match (version, self.kind) {
                (FmiVersion::Fmi2, _) | (_, Kind::Real) => Variability::Continuous,
                _ => Variability::Discrete,
            })
    }
}

/// An unknown of the model structure: an output, a derivative or an initial unknown, with
/// the positions of the variables it depends on. `None` is the standard's absent
/// `dependencies`, a dependency on every known; an empty list depends on none.
#[derive(Clone, Debug, PartialEq)]
pub struct Unknown {
    pub variable: usize,
    pub dependencies: Option<Vec<usize>>,
    pub dependencies_kind: Option<Vec<String>>,
}
