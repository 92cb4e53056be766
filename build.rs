//! Reads each hand-reviewed `modelDescription/<modelIdentifier>.xml` (the contract) and
//! generates the Rust side of it: one enum per variable type whose variants are the model's
//! variables, with their value references, causality, variability, start values and ranges.
//! The model glue matches exhaustively on these enums, so a variable added to the XML and
//! forgotten in Rust does not compile. The build also refuses a description whose GUID is not
//! the one derived from its content.
//!
//! A model with a `modelDescription/<model>.toml` is a composition of other models: for it the
//! build also generates `Parts`, a struct holding its components and its own variables, with
//! the accessors that route each composed variable to the component it belongs to and one
//! `feed_from_<component>` function per component that copies its outputs along the
//! connections.

use std::collections::{BTreeMap, HashSet};
use std::fmt::Write as _;
use std::path::Path;

#[path = "src/interface_guid.rs"]
mod interface_guid;

const MODELS: &[&str] = &["SwitchedManipulator", "SmcDoController", "ClosedLoop"];

#[derive(serde::Deserialize)]
struct Topology {
    connections: Vec<[String; 2]>,
    components: Vec<ComponentSpec>,
}

#[derive(serde::Deserialize)]
struct ComponentSpec {
    name: String,
    model: String,
}

struct Variable {
    name: String,
    variant: String,
    value_reference: u32,
    causality: String,
    variability: String,
    start: Option<String>,
    min: Option<String>,
    max: Option<String>,
    /// Some output's ModelStructure dependencies list it.
    affects_outputs: bool,
}

#[derive(Default)]
struct Variables {
    real: Vec<Variable>,
    integer: Vec<Variable>,
    boolean: Vec<Variable>,
    time_vr: Option<u32>,
}

fn main() {
    let out_dir = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    for model in MODELS {
        let path = format!("modelDescription/{model}.xml");
        println!("cargo:rerun-if-changed={path}");
        let xml = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let (mut code, variables) = generate(model, &path, &xml);
        let topology_path = format!("modelDescription/{model}.toml");
        if let Ok(text) = std::fs::read_to_string(&topology_path) {
            // only for a file that exists: cargo reruns the script whenever a listed path is
            // missing
            println!("cargo:rerun-if-changed={topology_path}");
            let topology: Topology =
                toml::from_str(&text).unwrap_or_else(|e| panic!("{topology_path}: {e}"));
            generate_parts(&mut code, &topology, &variables);
        }
        std::fs::write(Path::new(&out_dir).join(format!("{model}.rs")), code)
            .expect("write generated code");
    }
    println!("cargo:rerun-if-changed=src/interface_guid.rs");
}

fn generate(model: &str, path: &str, xml: &str) -> (String, Variables) {
    let expected_guid =
        interface_guid::interface_guid(xml).unwrap_or_else(|| panic!("{path}: no guid attribute"));
    let stated_guid = interface_guid::stated_guid(xml).unwrap_or_default();
    if stated_guid != expected_guid {
        panic!(
            "{path}: the interface changed and its GUID is stale; set guid=\"{expected_guid}\" \
             (it is the SHA-256 of the description with the guid blanked)"
        );
    }

    let doc = roxmltree::Document::parse(xml).unwrap_or_else(|e| panic!("{path}: {e}"));
    let root = doc.root_element();
    let identifier = root
        .children()
        .find(|n| n.has_tag_name("CoSimulation"))
        .and_then(|n| n.attribute("modelIdentifier"))
        .unwrap_or_else(|| panic!("{path}: no CoSimulation/@modelIdentifier"));
    assert_eq!(
        identifier, model,
        "{path}: file name and modelIdentifier differ"
    );

    let enumerations = enumeration_ranges(&root);
    let categories: Vec<&str> = root
        .descendants()
        .filter(|n| n.has_tag_name("Category"))
        .filter_map(|n| n.attribute("name"))
        .collect();

    // ModelVariables indices (1-based) that some output depends on
    let output_dependencies: HashSet<usize> = root
        .descendants()
        .filter(|n| n.has_tag_name("Outputs"))
        .flat_map(|outputs| outputs.children().filter(|n| n.has_tag_name("Unknown")))
        .flat_map(|unknown| {
            unknown
                .attribute("dependencies")
                .unwrap_or_default()
                .split_whitespace()
                .map(|d| d.parse::<usize>().expect("dependency index"))
                .collect::<Vec<_>>()
        })
        .collect();
    let mut variables = Variables::default();
    let mut value_references = HashSet::new();
    let mut variants = HashSet::new();
    for (index, scalar) in root
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .enumerate()
    {
        let attr = |name: &str| scalar.attribute(name).map(str::to_owned);
        let name = attr("name").expect("ScalarVariable/@name");
        let value_reference: u32 = attr("valueReference")
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("{path}: {name}: valueReference"));
        assert!(
            value_references.insert(value_reference),
            "{path}: value reference {value_reference} used twice"
        );
        let causality = attr("causality").unwrap_or_else(|| "local".into());
        let variability = attr("variability").unwrap_or_else(|| "continuous".into());
        let type_node = scalar
            .children()
            .find(|n| n.is_element())
            .unwrap_or_else(|| panic!("{path}: {name}: no type element"));
        let type_attr = |n: &str| type_node.attribute(n).map(str::to_owned);
        if causality == "independent" {
            variables.time_vr = Some(value_reference);
            continue;
        }
        let variant = variant_name(&name);
        assert!(variants.insert(variant.clone()), "{path}: {variant} twice");
        let mut variable = Variable {
            name: name.clone(),
            variant,
            value_reference,
            causality,
            variability,
            start: type_attr("start"),
            min: type_attr("min"),
            max: type_attr("max"),
            affects_outputs: output_dependencies.contains(&(index + 1)),
        };
        match type_node.tag_name().name() {
            "Real" => variables.real.push(variable),
            "Integer" => variables.integer.push(variable),
            "Enumeration" => {
                let declared = type_attr("declaredType").expect("Enumeration/@declaredType");
                let (low, high) = enumerations[&declared];
                variable.min = variable.min.or(Some(low.to_string()));
                variable.max = variable.max.or(Some(high.to_string()));
                variables.integer.push(variable)
            }
            "Boolean" => variables.boolean.push(variable),
            other => panic!("{path}: {name}: type {other} is not supported"),
        }
    }
    let time_vr = variables
        .time_vr
        .unwrap_or_else(|| panic!("{path}: no independent variable"));

    let mut code = String::new();
    let _ = writeln!(code, "// Generated by build.rs from {path}. Do not edit.");
    let _ = writeln!(code, "pub const MODEL_IDENTIFIER: &str = {identifier:?};");
    let _ = writeln!(code, "pub const GUID: &str = {expected_guid:?};");
    let _ = writeln!(code, "pub const TIME_VR: u32 = {time_vr};");
    let _ = writeln!(code, "pub const LOG_CATEGORIES: &[&str] = &{categories:?};");
    emit_enum(&mut code, "Real", "f64", &variables.real, |v| {
        format!("{}_f64", float_literal(v))
    });
    emit_enum(&mut code, "Integer", "i32", &variables.integer, |v| {
        format!("{}_i32", v.parse::<i32>().expect("integer value"))
    });
    emit_enum(&mut code, "Boolean", "bool", &variables.boolean, |v| {
        match v {
            "true" | "1" => "true",
            "false" | "0" => "false",
            other => panic!("boolean value {other}"),
        }
        .to_owned()
    });
    (code, variables)
}

/// `Parts` of a composition (see the crate comment), from its variables' names: a variable
/// `<component>.<name>` lives in that component, any other in `Parts` itself.
fn generate_parts(code: &mut String, topology: &Topology, variables: &Variables) {
    let model_of = |component: &str| {
        topology
            .components
            .iter()
            .find(|c| c.name == component)
            .map(|c| c.model.as_str())
            .unwrap_or_else(|| panic!("no component {component}"))
    };
    let typed = [
        ("Real", "f64", "real", &variables.real),
        ("Integer", "i32", "integer", &variables.integer),
        ("Boolean", "bool", "boolean", &variables.boolean),
    ];
    let _ = writeln!(
        code,
        "/// The components and the composition's own variables."
    );
    let _ = writeln!(
        code,
        "#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]"
    );
    let _ = writeln!(code, "pub struct Parts {{");
    for (_, value_type, _, list) in typed {
        for v in list.iter().filter(|v| !v.name.contains('.')) {
            let _ = writeln!(code, "    pub {}: {value_type},", v.name);
        }
    }
    for component in &topology.components {
        let _ = writeln!(
            code,
            "    pub {}: crate::models::{},",
            component.name, component.model
        );
    }
    let _ = writeln!(code, "}}");
    let _ = writeln!(code, "impl Parts {{");
    for (type_name, value_type, accessor, list) in typed {
        let _ = writeln!(
            code,
            "    pub fn {accessor}(&mut self, variable: {type_name}) -> &mut {value_type} {{"
        );
        let _ = writeln!(code, "        match variable {{");
        for v in list.iter() {
            let target = match v.name.split_once('.') {
                None => format!("&mut self.{}", v.name),
                Some((component, name)) => format!(
                    "crate::fmi::Model::{accessor}(&mut self.{component},                      crate::models::{}::{type_name}::{})",
                    module_name(model_of(component)),
                    variant_name(name)
                ),
            };
            let _ = writeln!(code, "            {type_name}::{} => {target},", v.variant);
        }
        let _ = writeln!(code, "        }}");
        let _ = writeln!(code, "    }}");
    }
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
            let (type_name, accessor) = typed
                .iter()
                .find(|(_, _, _, list)| list.iter().any(|v| v.name == *output))
                .map(|(type_name, _, accessor, _)| (*type_name, *accessor))
                .unwrap_or_else(|| panic!("{output} is not a variable of the composition"));
            let path = |component: &str, name: &str| {
                format!(
                    "crate::models::{}::{type_name}::{}",
                    module_name(model_of(component)),
                    variant_name(name)
                )
            };
            let _ = writeln!(
                code,
                "        *crate::fmi::Model::{accessor}(&mut self.{target}, {}) =                  *crate::fmi::Model::{accessor}(&mut self.{source}, {});",
                path(target, input_name),
                path(source, output_name)
            );
        }
        let _ = writeln!(code, "    }}");
    }
    let _ = writeln!(code, "}}");
}

/// `SwitchedManipulator` -> `switched_manipulator`, the glue module of a model.
fn module_name(model: &str) -> String {
    let mut name = String::new();
    for (i, c) in model.chars().enumerate() {
        if c.is_ascii_uppercase() && i > 0 {
            name.push('_');
        }
        name.push(c.to_ascii_lowercase());
    }
    name
}

/// The (lowest, highest) item value of every enumeration type in TypeDefinitions.
fn enumeration_ranges(root: &roxmltree::Node) -> BTreeMap<String, (i32, i32)> {
    let mut ranges = BTreeMap::new();
    for simple_type in root.descendants().filter(|n| n.has_tag_name("SimpleType")) {
        let Some(enumeration) = simple_type
            .children()
            .find(|n| n.has_tag_name("Enumeration"))
        else {
            continue;
        };
        let values: Vec<i32> = enumeration
            .children()
            .filter(|n| n.has_tag_name("Item"))
            .map(|n| {
                n.attribute("value")
                    .and_then(|v| v.parse().ok())
                    .expect("Item/@value")
            })
            .collect();
        let name = simple_type.attribute("name").expect("SimpleType/@name");
        let low = *values.iter().min().expect("enumeration items");
        let high = *values.iter().max().expect("enumeration items");
        ranges.insert(name.to_owned(), (low, high));
    }
    ranges
}

fn float_literal(text: &str) -> String {
    let value: f64 = text.parse().expect("real value");
    format!("{value:?}")
}

fn emit_enum(
    code: &mut String,
    type_name: &str,
    value_type: &str,
    variables: &[Variable],
    literal: impl Fn(&str) -> String,
) {
    let option = |v: &Option<String>| match v {
        Some(text) => format!("Some({})", literal(text)),
        None => "None".to_owned(),
    };
    let _ = writeln!(code, "#[derive(Clone, Copy, Debug, PartialEq, Eq)]");
    let _ = writeln!(code, "pub enum {type_name} {{");
    for v in variables {
        let _ = writeln!(code, "    {},", v.variant);
    }
    let _ = writeln!(code, "}}");
    let _ = writeln!(code, "impl crate::fmi::Variable for {type_name} {{");
    let _ = writeln!(code, "    type Value = {value_type};");
    let all: Vec<String> = variables
        .iter()
        .map(|v| format!("{type_name}::{}", v.variant))
        .collect();
    let _ = writeln!(
        code,
        "    const ALL: &'static [Self] = &[{}];",
        all.join(", ")
    );
    let outputs: Vec<String> = variables
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| format!("{type_name}::{}", v.variant))
        .collect();
    let _ = writeln!(
        code,
        "    const OUTPUTS: &'static [Self] = &[{}];",
        outputs.join(", ")
    );
    if variables.is_empty() {
        let _ = writeln!(
            code,
            "    fn from_value_reference(_: u32) -> Option<Self> {{ None }}"
        );
    } else {
        let _ = writeln!(
            code,
            "    fn from_value_reference(vr: u32) -> Option<Self> {{"
        );
        let _ = writeln!(code, "        match vr {{");
        for v in variables {
            let _ = writeln!(
                code,
                "            {} => Some({type_name}::{}),",
                v.value_reference, v.variant
            );
        }
        let _ = writeln!(code, "            _ => None,");
        let _ = writeln!(code, "        }}");
        let _ = writeln!(code, "    }}");
    }
    let _ = writeln!(
        code,
        "    fn info(self) -> &'static crate::fmi::VariableInfo<{value_type}> {{"
    );
    let _ = writeln!(code, "        match self {{");
    for v in variables {
        let _ = writeln!(
            code,
            "            {type_name}::{} => &crate::fmi::VariableInfo {{ name: {:?}, value_reference: {}, \
             causality: crate::fmi::Causality::{}, variability: crate::fmi::Variability::{}, \
             start: {}, min: {}, max: {}, affects_outputs: {} }},",
            v.variant,
            v.name,
            v.value_reference,
            capitalized(&v.causality),
            capitalized(&v.variability),
            option(&v.start),
            option(&v.min),
            option(&v.max),
            v.affects_outputs,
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

/// `f_hat` -> `FHat`, `tau_D` -> `TauD`, `N0` -> `N0`, `plant.theta` -> `PlantTheta`.
fn variant_name(name: &str) -> String {
    assert!(
        name.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '.'),
        "variable name {name} must be a Rust identifier or <component>.<identifier>"
    );
    name.split(['_', '.'])
        .filter(|part| !part.is_empty())
        .map(capitalized)
        .collect()
}
