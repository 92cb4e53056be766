//! The Rust side of model descriptions, for a crate's build script.
//!
//! For every hand-reviewed description of the crate (see [`Layout`]; the FMI 3.0 description
//! is derived from it) this generates `<Model>.rs`, which the model's glue includes:
//!
//! - one enum per variable type whose variants are the model's variables, with their value
//!   references, causality, variability, start values, ranges and descriptions, and one Rust
//!   enum per Enumeration type. The glue matches exhaustively on these enums, so a variable
//!   added to the XML and forgotten in Rust does not compile;
//! - the model's [`fmi_cosim::Interface`]: its identifier, GUID, FMI 3.0 token, log categories
//!   and variable types, so that no glue restates them.
//!
//! The build refuses a description whose GUID is not the one derived from its content.
//!
//! It also writes `exports.rs`, which the crate's models module includes: one `mod` per model
//! (its glue) and the `export_fmus!` line that exports them all. A model is registered by its
//! description alone.
//!
//! A model with a topology (`<Model>.toml`, see [`Topology`]) is a composition of other
//! models: for it the build also generates `Parts`, a struct holding its components and its
//! own variables, with the accessors that route each composed variable to the component it
//! belongs to, one `feed_from_<component>` function per component that copies its outputs
//! along the connections, and `Parts::qualify`, which names a component's variables in a
//! message as the composition does.
//!
//! [`fmi_cosim::Interface`]: https://docs.rs/fmi-cosim

use crate::layout::{module_name, Layout};
use crate::model::{Causality, Description, FmiVersion, Kind, SimpleType, Variable};
use crate::topology::Topology;
use std::collections::HashSet;
use std::fmt::Write as _;
use std::path::Path;

/// Generates the bindings of every model of the crate being built (see the module); call it
/// from the crate's build script.
pub fn generate_bindings() {
    let out_dir = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    let root = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let layout = Layout::of_crate(Path::new(&root)).unwrap_or_else(|e| panic!("{e}"));
    println!("cargo:rerun-if-changed=Cargo.toml");
    println!("cargo:rerun-if-changed={}", layout.descriptions.display());
    let models = layout.models().unwrap_or_else(|e| panic!("{e}"));
    let checked: Vec<(Description, String)> =
        models.iter().map(|model| checked(&layout, model)).collect();
    let descriptions: Vec<Description> = checked.iter().map(|(d, _)| d.clone()).collect();
    for ((model, description), (_, token)) in models.iter().zip(&descriptions).zip(&checked) {
        let mut code = generate(description, token);
        // only for a file that exists: cargo reruns the script whenever a listed path is
        // missing
        if let Some(topology) = Topology::of(&layout.descriptions, model) {
            let topology = topology.unwrap_or_else(|e| panic!("{e}"));
            println!(
                "cargo:rerun-if-changed={}",
                layout.descriptions.join(format!("{model}.toml")).display()
            );
            let components: Vec<(&str, &Description)> = topology
                .components
                .iter()
                .map(|c| {
                    let position = models
                        .iter()
                        .position(|m| *m == c.model)
                        .unwrap_or_else(|| {
                            panic!(
                                "{model}.toml: no description of the component model {}",
                                c.model
                            )
                        });
                    (c.name.as_str(), &descriptions[position])
                })
                .collect();
            generate_parts(&mut code, &topology, description, &components);
        }
        std::fs::write(Path::new(&out_dir).join(format!("{model}.rs")), code)
            .expect("write generated code");
    }
    let exports = generate_exports(&layout, &models);
    std::fs::write(Path::new(&out_dir).join("exports.rs"), exports).expect("write exports.rs");
}

/// The description of `model`, parsed, with the GUID its content gives, and the token of the
/// FMI 3.0 description derived from it.
fn checked(layout: &Layout, model: &str) -> (Description, String) {
    let path = layout.description(model);
    let shown = path.display();
    println!("cargo:rerun-if-changed={shown}");
    let xml = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{shown}: {e}"));
    let expected_guid = crate::identity::interface_guid(&xml)
        .unwrap_or_else(|| panic!("{shown}: no guid attribute"));
    if crate::identity::stated_guid(&xml) != Some(expected_guid.as_str()) {
        panic!(
            "{shown}: the interface changed and its GUID is stale; set guid=\"{expected_guid}\" \
             (it is the SHA-256 of the description with the guid blanked)"
        );
    }
    let description = crate::parse::parse(&xml).unwrap_or_else(|e| panic!("{shown}: {e}"));
    assert!(
        description.fmi_version == FmiVersion::Fmi2,
        "{shown}: the committed description is FMI 2.0; the FMI 3.0 one is derived from it"
    );
    assert_eq!(
        description.co_simulation.model_identifier, model,
        "{shown}: file name and modelIdentifier differ"
    );
    if let Some(model_exchange) = &description.model_exchange {
        assert_eq!(
            model_exchange.model_identifier, model,
            "{shown}: Model Exchange and co-simulation share one binary, so one modelIdentifier"
        );
    }
    let token = crate::fmi3::fmi3_description(&xml)
        .ok()
        .and_then(|fmi3| crate::identity::stated_token(&fmi3).map(str::to_owned))
        .unwrap_or_else(|| panic!("{shown}: no FMI 3.0 description derives from it"));
    (description, token)
}

/// One glue module per model and the line that exports them.
fn generate_exports(layout: &Layout, models: &[String]) -> String {
    let mut code = String::new();
    let _ = writeln!(
        code,
        "// Generated by the build script from the descriptions in {}. Do not edit.",
        layout.descriptions.display()
    );
    for model in models {
        let glue = layout.glue_file(model);
        assert!(
            glue.is_file(),
            "{model}.xml has no glue: add {} with `pub struct {model}` implementing \
             fmi_cosim::Model (see README, Adding a model)",
            glue.display()
        );
        let module = module_name(model);
        let _ = writeln!(code, "#[path = {:?}]", glue.display().to_string());
        let _ = writeln!(code, "pub mod {module};");
        let _ = writeln!(code, "pub use {module}::{model};");
    }
    let _ = writeln!(code, "fmi_cosim::export_fmus!({});", models.join(", "));
    code
}

/// The generated file of one model (see the module).
fn generate(description: &Description, token: &str) -> String {
    let model = &description.co_simulation.model_identifier;
    let time = description
        .time()
        .unwrap_or_else(|| panic!("{model}: no independent variable"));
    let mut code = String::new();
    let _ = writeln!(
        code,
        "// Generated by the build script from {model}.xml. Do not edit."
    );
    for simple in description
        .types
        .iter()
        .filter(|t| t.kind == Kind::Enumeration)
    {
        emit_enumeration_type(&mut code, simple);
    }
    let of = |kind: &[Kind]| -> Vec<&Variable> {
        description
            .variables
            .iter()
            .filter(|v| v.causality != Causality::Independent && kind.contains(&v.kind))
            .collect()
    };
    let (reals, integers, booleans) = (
        of(&[Kind::Real]),
        of(&[Kind::Integer, Kind::Enumeration]),
        of(&[Kind::Boolean]),
    );
    let mut variants = HashSet::new();
    for v in reals.iter().chain(&integers).chain(&booleans) {
        assert!(
            variants.insert(variant_name(&v.name)),
            "{model}: two variables are both {}",
            variant_name(&v.name)
        );
    }
    let affecting = output_dependencies(description);
    emit_enum(&mut code, description, "Real", "f64", &reals, &affecting);
    emit_enum(
        &mut code,
        description,
        "Integer",
        "i32",
        &integers,
        &affecting,
    );
    emit_enum(
        &mut code,
        description,
        "Boolean",
        "bool",
        &booleans,
        &affecting,
    );
    let categories: Vec<&str> = description
        .log_categories
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    let (states, derivatives) = continuous_states(description);
    let indicators: Vec<String> = description
        .event_indicator_variables()
        .unwrap_or_else(|why| panic!("{model}: {why}"))
        .iter()
        .map(|&i| format!("Real::{}", variant_name(&description.variables[i].name)))
        .collect();
    let indicators = indicators.join(", ");
    let _ = write!(
        code,
        "impl fmi_cosim::Interface for super::{model} {{\n    \
         const MODEL_IDENTIFIER: &'static str = {model:?};\n    \
         const GUID: &'static str = {guid:?};\n    \
         const INSTANTIATION_TOKEN: &'static str = {token:?};\n    \
         const TIME_VALUE_REFERENCE: u32 = {time};\n    \
         const LOG_CATEGORIES: &'static [&'static str] = &{categories:?};\n    \
         const MODEL_EXCHANGE: bool = {model_exchange};\n    \
         const CONTINUOUS_STATES: &'static [Real] = &[{states}];\n    \
         const DERIVATIVES: &'static [Real] = &[{derivatives}];\n    \
         const EVENT_INDICATORS: &'static [Real] = &[{indicators}];\n    \
         type Real = Real;\n    type Integer = Integer;\n    type Boolean = Boolean;\n}}\n",
        guid = description.token,
        time = time.value_reference,
        model_exchange = description.model_exchange.is_some(),
    );
    code
}

/// The continuous states and their derivatives (as `Real` variants), in the order of the
/// description's `Derivatives`.
fn continuous_states(description: &Description) -> (String, String) {
    let model = &description.co_simulation.model_identifier;
    let mut states = Vec::new();
    let mut derivatives = Vec::new();
    for unknown in &description.derivatives {
        let derivative = &description.variables[unknown.variable];
        let state = derivative.derivative.unwrap_or_else(|| {
            panic!(
                "{model}: {} is listed as a derivative but has no derivative attribute",
                derivative.name
            )
        });
        states.push(format!(
            "Real::{}",
            variant_name(&description.variables[state].name)
        ));
        derivatives.push(format!("Real::{}", variant_name(&derivative.name)));
    }
    (states.join(", "), derivatives.join(", "))
}

/// The positions of the variables some output's dependencies list; an output whose
/// `dependencies` is absent depends on every input and parameter.
fn output_dependencies(description: &Description) -> HashSet<usize> {
    let mut found = HashSet::new();
    for output in &description.outputs {
        match &output.dependencies {
            Some(list) => found.extend(list.iter().copied()),
            None => found.extend((0..description.variables.len()).filter(|&i| {
                matches!(
                    description.variables[i].causality,
                    Causality::Input | Causality::Parameter
                )
            })),
        }
    }
    found
}

/// The component a composition's variable lives in and its name there: `plant.theta` is
/// `theta` of `plant`, `der(plant.theta)` is `der(theta)` of `plant`; a name without a
/// component is the composition's own.
fn in_component(name: &str) -> Option<(&str, String)> {
    match name.strip_prefix("der(").and_then(|n| n.strip_suffix(')')) {
        Some(state) => {
            let (component, local) = state.split_once('.')?;
            Some((component, format!("der({local})")))
        }
        None => {
            let (component, local) = name.split_once('.')?;
            Some((component, local.to_owned()))
        }
    }
}

/// `Parts` of a composition (see the module), from its variables' names: a variable
/// `<component>.<name>` (or `der(<component>.<name>)`) lives in that component, any other
/// in `Parts` itself.
fn generate_parts(
    code: &mut String,
    topology: &Topology,
    composition: &Description,
    components: &[(&str, &Description)],
) {
    let model_of = |component: &str| {
        topology
            .model_of(component)
            .unwrap_or_else(|| panic!("no component {component}"))
    };
    // the components' glue modules are the siblings of the composition's
    let path = |component: &str, type_name: &str, name: &str| {
        format!(
            "super::super::{}::{type_name}::{}",
            module_name(model_of(component)),
            variant_name(name)
        )
    };
    let typed = [
        ("Real", "f64", "real", vec![Kind::Real]),
        (
            "Integer",
            "i32",
            "integer",
            vec![Kind::Integer, Kind::Enumeration],
        ),
        ("Boolean", "bool", "boolean", vec![Kind::Boolean]),
    ];
    let variables = |kinds: &[Kind]| -> Vec<&Variable> {
        composition
            .variables
            .iter()
            .filter(|v| v.causality != Causality::Independent && kinds.contains(&v.kind))
            .collect()
    };
    let _ = writeln!(
        code,
        "/// The components and the composition's own variables."
    );
    let _ = writeln!(
        code,
        "#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]"
    );
    let _ = writeln!(code, "pub struct Parts {{");
    for (_, value_type, _, kinds) in &typed {
        for v in variables(kinds)
            .iter()
            .filter(|v| in_component(&v.name).is_none())
        {
            let _ = writeln!(code, "    pub {}: {value_type},", v.name);
        }
    }
    for component in &topology.components {
        let _ = writeln!(
            code,
            "    pub {}: super::super::{},",
            component.name, component.model
        );
    }
    let _ = writeln!(code, "}}");
    let _ = writeln!(code, "impl Parts {{");
    for (type_name, value_type, accessor, kinds) in &typed {
        let list = variables(kinds);
        let _ = writeln!(
            code,
            "    pub fn {accessor}(&mut self, variable: {type_name}) -> &mut {value_type} {{"
        );
        let _ = writeln!(code, "        match variable {{");
        for v in &list {
            let target = match in_component(&v.name) {
                None => format!("&mut self.{}", v.name),
                Some((component, name)) => format!(
                    "fmi_cosim::Model::{accessor}(&mut self.{component}, {})",
                    path(component, type_name, &name)
                ),
            };
            let _ = writeln!(
                code,
                "            {type_name}::{} => {target},",
                variant_name(&v.name)
            );
        }
        let _ = writeln!(code, "        }}");
        let _ = writeln!(code, "    }}");
        let _ = writeln!(
            code,
            "    pub fn {accessor}_value(&self, variable: {type_name}) -> {value_type} {{"
        );
        let _ = writeln!(code, "        match variable {{");
        for v in &list {
            let source = match in_component(&v.name) {
                None => format!("self.{}", v.name),
                Some((component, name)) => format!(
                    "fmi_cosim::Model::{accessor}_value(&self.{component}, {})",
                    path(component, type_name, &name)
                ),
            };
            let _ = writeln!(
                code,
                "            {type_name}::{} => {source},",
                variant_name(&v.name)
            );
        }
        let _ = writeln!(code, "        }}");
        let _ = writeln!(code, "    }}");
    }
    let _ = writeln!(
        code,
        "    /// The component's own refusal of an Integer input, its names qualified."
    );
    let _ = writeln!(
        code,
        "    pub fn input_refusal(&self, variable: Integer, value: i32) -> Option<String> {{"
    );
    let _ = writeln!(code, "        match variable {{");
    let integers = variables(&[Kind::Integer, Kind::Enumeration]);
    for v in &integers {
        if let Some((component, name)) = v.name.split_once('.') {
            let _ = writeln!(
                code,
                "            Integer::{} => fmi_cosim::Model::input_refusal(&self.{component}, {}, value).map(|why| Self::qualify({component:?}, &why)),",
                variant_name(&v.name),
                path(component, "Integer", name)
            );
        }
    }
    if integers.iter().any(|v| !v.name.contains('.')) {
        let _ = writeln!(code, "            _ => None,");
    }
    let _ = writeln!(code, "        }}");
    let _ = writeln!(code, "    }}");
    emit_qualify(code, components);
    for component in &topology.components {
        let _ = writeln!(
            code,
            "    /// Copies the outputs of `{0}` along the connections that start there.",
            component.name
        );
        let _ = writeln!(
            code,
            "    pub fn feed_from_{}(&mut self) {{",
            component.name
        );
        for [output, input] in &topology.connections {
            let (source, output_name) = output.split_once('.').expect("<component>.<output>");
            if source != component.name {
                continue;
            }
            let (target, input_name) = input.split_once('.').expect("<component>.<input>");
            let source_description = components
                .iter()
                .find(|(name, _)| *name == source)
                .map(|(_, d)| *d)
                .unwrap_or_else(|| panic!("no component {source}"));
            let kind = source_description
                .variable(output_name)
                .unwrap_or_else(|| panic!("{output} is not a variable of {source}"))
                .kind;
            let (type_name, _, accessor, _) = typed
                .iter()
                .find(|(_, _, _, kinds)| kinds.contains(&kind))
                .expect("a supported kind");
            let _ = writeln!(
                code,
                "        *fmi_cosim::Model::{accessor}(&mut self.{target}, {}) = \
                 *fmi_cosim::Model::{accessor}(&mut self.{source}, {});",
                path(target, type_name, input_name),
                path(source, type_name, output_name)
            );
        }
        let _ = writeln!(code, "    }}");
    }
    let _ = writeln!(code, "}}");
}

/// `Parts::qualify`: a component's message in the composition's names. Each of the
/// component's variables named in it as `name = value` becomes `<component>.name`, as the
/// composition knows it.
fn emit_qualify(code: &mut String, components: &[(&str, &Description)]) {
    let _ = writeln!(
        code,
        "    /// A message of `component` with each of its variables named as `name = value` \
         in\n    /// it qualified: `mode_in = 3` of the plant becomes `plant.mode_in = 3`."
    );
    let _ = writeln!(
        code,
        "    pub fn qualify(component: &str, message: &str) -> String {{"
    );
    let _ = writeln!(code, "        let names: &[&str] = match component {{");
    for (name, description) in components {
        let names: Vec<&str> = description
            .variables
            .iter()
            .filter(|v| v.causality != Causality::Independent)
            .map(|v| v.name.as_str())
            .collect();
        let _ = writeln!(code, "            {name:?} => &{names:?},");
    }
    let _ = writeln!(code, "            _ => &[],");
    let _ = writeln!(code, "        }};");
    let _ = writeln!(
        code,
        "        fmi_cosim::qualified_names(component, names, message)"
    );
    let _ = writeln!(code, "    }}");
}

/// A Rust enum for an Enumeration type, so that the glue matches on its items by name.
fn emit_enumeration_type(code: &mut String, simple: &SimpleType) {
    let type_name = variant_name(&simple.name);
    let _ = writeln!(
        code,
        "/// The items of the Enumeration type `{}`.",
        simple.name
    );
    // a composition declares its components' types again, and its glue need not use them
    let _ = writeln!(code, "#[allow(dead_code)]");
    let _ = writeln!(code, "#[derive(Clone, Copy, Debug, PartialEq, Eq)]");
    let _ = writeln!(code, "pub enum {type_name} {{");
    for item in &simple.items {
        let _ = writeln!(code, "    {} = {},", variant_name(&item.name), item.value);
    }
    let _ = writeln!(code, "}}");
    let _ = writeln!(code, "#[allow(dead_code)]");
    let _ = writeln!(code, "impl {type_name} {{");
    let _ = writeln!(
        code,
        "    /// The item with this value; values outside the type are refused when set."
    );
    let _ = writeln!(code, "    pub fn from_value(value: i32) -> Option<Self> {{");
    let _ = writeln!(code, "        match value {{");
    for item in &simple.items {
        let _ = writeln!(
            code,
            "            {} => Some({type_name}::{}),",
            item.value,
            variant_name(&item.name)
        );
    }
    let _ = writeln!(code, "            _ => None,");
    let _ = writeln!(code, "        }}");
    let _ = writeln!(code, "    }}");
    let _ = writeln!(code, "}}");
}

/// A literal of the value type for a start or bound's text.
fn literal(value_type: &str, text: &str) -> String {
    match value_type {
        "f64" => {
            let value: f64 = text.parse().expect("real value");
            format!("{value:?}_f64")
        }
        "i32" => format!("{}_i32", text.parse::<i32>().expect("integer value")),
        _ => match text {
            "true" | "1" => "true".to_owned(),
            "false" | "0" => "false".to_owned(),
            other => panic!("boolean value {other}"),
        },
    }
}

fn emit_enum(
    code: &mut String,
    description: &Description,
    type_name: &str,
    value_type: &str,
    variables: &[&Variable],
    affecting: &HashSet<usize>,
) {
    let option = |text: Option<String>| match text {
        Some(text) => format!("Some({})", literal(value_type, &text)),
        None => "None".to_owned(),
    };
    // an Enumeration's range is its items' unless the variable narrows it
    let bound = |v: &Variable, stated: Option<&str>, pick: fn(i64, i64) -> i64| {
        stated.map(str::to_owned).or_else(|| {
            let items = description.items(v);
            items
                .iter()
                .map(|item| item.value)
                .reduce(pick)
                .map(|value| value.to_string())
        })
    };
    let _ = writeln!(code, "#[derive(Clone, Copy, Debug, PartialEq, Eq)]");
    let _ = writeln!(code, "pub enum {type_name} {{");
    for v in variables {
        let _ = writeln!(code, "    {},", variant_name(&v.name));
    }
    let _ = writeln!(code, "}}");
    let _ = writeln!(code, "impl fmi_cosim::Variable for {type_name} {{");
    let _ = writeln!(code, "    type Value = {value_type};");
    let all: Vec<String> = variables
        .iter()
        .map(|v| format!("{type_name}::{}", variant_name(&v.name)))
        .collect();
    let _ = writeln!(
        code,
        "    const ALL: &'static [Self] = &[{}];",
        all.join(", ")
    );
    let outputs: Vec<String> = variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| format!("{type_name}::{}", variant_name(&v.name)))
        .collect();
    let _ = writeln!(
        code,
        "    const OUTPUTS: &'static [Self] = &[{}];",
        outputs.join(", ")
    );
    // derivatives and event indicators
    let indicators = description.event_indicator_variables().unwrap_or_default();
    let derivatives: Vec<String> = variables
        .iter()
        .filter(|v| {
            v.derivative.is_some()
                || description
                    .position(&v.name)
                    .is_some_and(|i| indicators.contains(&i))
        })
        .map(|v| format!("{type_name}::{}", variant_name(&v.name)))
        .collect();
    if !derivatives.is_empty() {
        let _ = writeln!(code, "    #[inline]");
        let _ = writeln!(
            code,
            "    fn is_evaluated_on_read(self) -> bool {{ matches!(self, {}) }}",
            derivatives.join(" | ")
        );
    }
    if variables.is_empty() {
        let _ = writeln!(
            code,
            "    fn from_value_reference(_: u32) -> Option<Self> {{ None }}"
        );
    } else {
        // inlined into the setters and getters, where the master's calls pass constant
        // references: the compiler keeps a match of over a hundred arms apart otherwise
        let _ = writeln!(code, "    #[inline]");
        let _ = writeln!(
            code,
            "    fn from_value_reference(vr: u32) -> Option<Self> {{"
        );
        let _ = writeln!(code, "        match vr {{");
        for v in variables {
            let _ = writeln!(
                code,
                "            {} => Some({type_name}::{}),",
                v.value_reference,
                variant_name(&v.name)
            );
        }
        let _ = writeln!(code, "            _ => None,");
        let _ = writeln!(code, "        }}");
        let _ = writeln!(code, "    }}");
    }
    let _ = writeln!(code, "    #[inline]");
    let _ = writeln!(
        code,
        "    fn info(self) -> &'static fmi_cosim::VariableInfo<{value_type}> {{"
    );
    let _ = writeln!(code, "        match self {{");
    for v in variables {
        let position = description
            .position(&v.name)
            .expect("a variable of the description");
        let enumeration = v.kind == Kind::Enumeration;
        let (min, max) = if enumeration {
            (
                bound(v, description.min(v), i64::min),
                bound(v, description.max(v), i64::max),
            )
        } else {
            (
                description.min(v).map(str::to_owned),
                description.max(v).map(str::to_owned),
            )
        };
        let _ = writeln!(
            code,
            "            {type_name}::{} => &fmi_cosim::VariableInfo {{ name: {:?}, description: {:?}, \
             value_reference: {}, causality: fmi_cosim::Causality::{}, \
             variability: fmi_cosim::Variability::{}, start: {}, min: {}, max: {}, \
             affects_outputs: {}, enumeration: {enumeration} }},",
            variant_name(&v.name),
            v.name,
            v.description.as_deref().unwrap_or_default(),
            v.value_reference,
            capitalized(v.causality.text()),
            capitalized(v.variability(FmiVersion::Fmi2).text()),
            option(v.start.clone()),
            option(min),
            option(max),
            affecting.contains(&position),
        );
    }
    let _ = writeln!(code, "        }}");
    let _ = writeln!(code, "    }}");
    let _ = writeln!(code, "}}");
}

fn capitalized(word: &str) -> String {
    let mut chars = word.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}

/// `f_hat` -> `FHat`, `tau_D` -> `TauD`, `N0` -> `N0`, `plant.theta` -> `PlantTheta`,
/// `der(omega)` -> `DerOmega`.
fn variant_name(name: &str) -> String {
    if let Some(state) = name.strip_prefix("der(").and_then(|n| n.strip_suffix(')')) {
        return format!("Der{}", variant_name(state));
    }
    assert!(
        name.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '.'),
        "variable name {name} must be a Rust identifier, <component>.<identifier> or der(<one of those>)"
    );
    name.split(['_', '.'])
        .filter(|part| !part.is_empty())
        .map(capitalized)
        .collect()
}
