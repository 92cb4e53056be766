//! The FMI 3.0 co-simulation description of a model, derived from its FMI 2.0 one.
//!
//! - The root keeps its attributes, with `fmiVersion="3.0"` and `instantiationToken` for
//!   `guid`; `numberOfEventIndicators` has no FMI 3.0 counterpart.
//! - `CoSimulation` states every FMI 3.0 capability: those FMI 2.0 has under their FMI 3.0
//!   names, and `false` for the ones FMI 3.0 adds (adjoint derivatives, event mode, early
//!   return, intermediate update). `canInterpolateInputs`, `canRunAsynchronuously` and
//!   `canNotUseMemoryManagementFunctions` name functions and callbacks FMI 3.0 no longer has.
//! - `UnitDefinitions`, `LogCategories` and `DefaultExperiment` mean the same in both versions
//!   and are copied.
//! - A `SimpleType` becomes the FMI 3.0 type of its kind (`Real` -> `Float64Type`, `Integer`
//!   -> `Int32Type`, `Boolean` -> `BooleanType`, `Enumeration` -> `EnumerationType` with the
//!   same items).
//! - A `ScalarVariable` and its type element become one element, `Real` -> `Float64`,
//!   `Integer` -> `Int32` (FMI 2.0's Integer is 32 bits), `Boolean` and `Enumeration` keeping
//!   their names, with the attributes of both, but for the `unit` of a Real: it moves to a
//!   `Float64Type` named after the unit, which the variable declares as its type. Both forms
//!   are FMI 3.0; this one is the Reference FMUs', and the one importers that accept only
//!   the attributes of their own schema read (the `fmi` crate 0.8 refuses a `unit` on a
//!   `Float64` variable).
//! - FMI 2.0 refers to variables by their 1-based index in `ModelVariables`, FMI 3.0 by value
//!   reference: `derivative`, the unknowns of `ModelStructure` and their `dependencies` are
//!   mapped. An absent `dependencies` (depends on every known) stays absent, an empty one
//!   (depends on none) stays empty.
//!
//! Anything else (model exchange, source files, vendor annotations, String variables, an
//! attribute not listed here) is refused rather than dropped, so that the FMI 3.0 archive never
//! silently describes less than the FMI 2.0 one.

use roxmltree::Node;
use std::collections::HashMap;
use std::fmt::Write as _;

const ORIGIN: &str = "<!-- Derived by fmu-package from the FMI 2.0 description of this model: \
                      edit that one, not this. -->";

/// The FMI 3.0 co-simulation `modelDescription.xml` of the model that `fmi2_xml` describes,
/// with its instantiation token filled in (see [`crate::instantiation_token`]). The same input
/// gives the same bytes.
pub fn fmi3_description(fmi2_xml: &str) -> Result<String, String> {
    let doc = roxmltree::Document::parse(fmi2_xml).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    if !root.has_tag_name("fmiModelDescription") || root.attribute("fmiVersion") != Some("2.0") {
        return Err("not an FMI 2.0 model description".into());
    }
    let variables = root
        .children()
        .find(|n| n.has_tag_name("ModelVariables"))
        .ok_or("no ModelVariables")?;
    let references = value_references(variables)?;
    let units = real_units(variables);
    let mut xml = format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{ORIGIN}\n");
    write_root(&mut xml, root)?;
    let mut types_written = false;
    for section in root.children().filter(Node::is_element) {
        let name = section.tag_name().name();
        let after_types = matches!(
            name,
            "LogCategories" | "DefaultExperiment" | "ModelVariables"
        );
        if after_types && !types_written && !units.is_empty() {
            xml.push_str("  <TypeDefinitions>\n");
            write_unit_types(&mut xml, &units);
            xml.push_str("  </TypeDefinitions>\n\n");
            types_written = true;
        }
        match name {
            "CoSimulation" => write_co_simulation(&mut xml, section)?,
            "UnitDefinitions" | "LogCategories" => {
                let name = section.tag_name().name();
                let _ = writeln!(xml, "  <{name}>");
                for entry in section.children().filter(Node::is_element) {
                    let _ = writeln!(xml, "    {}", copied(entry));
                }
                let _ = writeln!(xml, "  </{name}>\n");
            }
            "DefaultExperiment" => {
                let _ = writeln!(xml, "  {}\n", copied(section));
            }
            "TypeDefinitions" => {
                write_types(&mut xml, section, &units)?;
                types_written = true;
            }
            "ModelVariables" => write_variables(&mut xml, section, &references)?,
            "ModelStructure" => write_structure(&mut xml, section, &references)?,
            other => return Err(format!("{other} is not carried over to FMI 3.0")),
        }
    }
    xml.push_str("</fmiModelDescription>\n");
    let token = crate::instantiation_token(&xml).ok_or("no instantiationToken written")?;
    Ok(xml.replacen(
        "instantiationToken=\"\"",
        &format!("instantiationToken=\"{token}\""),
        1,
    ))
}

/// The value reference of each variable, by its 0-based position; FMI 3.0 needs them unique
/// across all types, where FMI 2.0 only needs them unique within one type.
fn value_references(variables: Node) -> Result<Vec<u32>, String> {
    let mut owners: HashMap<u32, &str> = HashMap::new();
    let mut references = Vec::new();
    for variable in variables.children().filter(Node::is_element) {
        if !variable.has_tag_name("ScalarVariable") {
            return Err(format!(
                "ModelVariables: unexpected {:?}",
                variable.tag_name()
            ));
        }
        let name = variable.attribute("name").unwrap_or_default();
        let reference = variable
            .attribute("valueReference")
            .and_then(|r| r.parse::<u32>().ok())
            .ok_or_else(|| format!("{name}: no valid valueReference"))?;
        if let Some(other) = owners.insert(reference, name) {
            return Err(format!(
                "{other} and {name} share value reference {reference}, which FMI 3.0 forbids"
            ));
        }
        references.push(reference);
    }
    Ok(references)
}

/// The value reference of the variable at the 1-based `index`.
fn reference(references: &[u32], index: &str) -> Result<u32, String> {
    index
        .parse::<usize>()
        .ok()
        .and_then(|i| i.checked_sub(1))
        .and_then(|i| references.get(i).copied())
        .ok_or_else(|| format!("no variable has index {index}"))
}

fn unknown_attribute(node: Node, name: &str) -> String {
    format!(
        "{} has the attribute {name}, which is not carried over to FMI 3.0",
        node.tag_name().name()
    )
}

fn write_root(xml: &mut String, root: Node) -> Result<(), String> {
    xml.push_str("<fmiModelDescription");
    for attribute in root.attributes() {
        let (name, value) = match attribute.name() {
            "fmiVersion" => ("fmiVersion", "3.0"),
            // blank until the whole text is known, see instantiation_token
            "guid" => ("instantiationToken", ""),
            "numberOfEventIndicators" => continue,
            name @ ("modelName"
            | "description"
            | "author"
            | "version"
            | "copyright"
            | "license"
            | "generationTool"
            | "generationDateAndTime"
            | "variableNamingConvention") => (name, attribute.value()),
            other => return Err(unknown_attribute(root, other)),
        };
        let _ = write!(xml, "\n  {name}=\"{}\"", escape(value));
    }
    xml.push_str(">\n\n");
    Ok(())
}

fn write_co_simulation(xml: &mut String, co_simulation: Node) -> Result<(), String> {
    const DROPPED: [&str; 3] = [
        "canInterpolateInputs",
        "canRunAsynchronuously",
        "canNotUseMemoryManagementFunctions",
    ];
    // (FMI 3.0 name, FMI 2.0 name, FMI 2.0 default); no FMI 2.0 name: FMI 3.0 only, false
    const CAPABILITIES: [(&str, &str, &str); 13] = [
        ("modelIdentifier", "modelIdentifier", ""),
        ("needsExecutionTool", "needsExecutionTool", "false"),
        (
            "canBeInstantiatedOnlyOncePerProcess",
            "canBeInstantiatedOnlyOncePerProcess",
            "false",
        ),
        ("canGetAndSetFMUState", "canGetAndSetFMUstate", "false"),
        ("canSerializeFMUState", "canSerializeFMUstate", "false"),
        (
            "providesDirectionalDerivatives",
            "providesDirectionalDerivative",
            "false",
        ),
        ("providesAdjointDerivatives", "", "false"),
        (
            "canHandleVariableCommunicationStepSize",
            "canHandleVariableCommunicationStepSize",
            "false",
        ),
        ("maxOutputDerivativeOrder", "maxOutputDerivativeOrder", "0"),
        ("hasEventMode", "", "false"),
        ("mightReturnEarlyFromDoStep", "", "false"),
        ("canReturnEarlyAfterIntermediateUpdate", "", "false"),
        ("providesIntermediateUpdate", "", "false"),
    ];
    for attribute in co_simulation.attributes() {
        let name = attribute.name();
        if !DROPPED.contains(&name) && !CAPABILITIES.iter().any(|c| c.1 == name) {
            return Err(unknown_attribute(co_simulation, name));
        }
    }
    if let Some(child) = co_simulation.children().find(Node::is_element) {
        return Err(format!(
            "CoSimulation/{} is not carried over to FMI 3.0",
            child.tag_name().name()
        ));
    }
    if co_simulation.attribute("modelIdentifier").is_none() {
        return Err("CoSimulation has no modelIdentifier".into());
    }
    xml.push_str("  <CoSimulation");
    for (fmi3, fmi2, default) in CAPABILITIES {
        let value = match fmi2 {
            "" => default,
            _ => co_simulation.attribute(fmi2).unwrap_or(default),
        };
        let _ = write!(xml, "\n    {fmi3}=\"{}\"", escape(value));
    }
    xml.push_str("/>\n\n");
    Ok(())
}

/// The units of the Real variables that state one and no declared type, in name order:
/// each becomes a `Float64Type` of that name.
fn real_units<'a>(variables: Node<'a, '_>) -> Vec<&'a str> {
    let mut units: Vec<&str> = variables
        .children()
        .filter_map(|scalar| scalar.children().find(|n| n.has_tag_name("Real")))
        .filter(|real| real.attribute("declaredType").is_none())
        .filter_map(|real| real.attribute("unit"))
        .collect();
    units.sort_unstable();
    units.dedup();
    units
}

fn write_unit_types(xml: &mut String, units: &[&str]) {
    for unit in units {
        xml.push_str("    <Float64Type");
        write_attribute(xml, "name", unit);
        write_attribute(xml, "unit", unit);
        xml.push_str("/>\n");
    }
}

fn write_types(xml: &mut String, definitions: Node, units: &[&str]) -> Result<(), String> {
    xml.push_str("  <TypeDefinitions>\n");
    write_unit_types(xml, units);
    for simple in definitions.children().filter(Node::is_element) {
        if !simple.has_tag_name("SimpleType") {
            return Err(format!(
                "TypeDefinitions: unexpected {:?}",
                simple.tag_name()
            ));
        }
        let name = simple.attribute("name").unwrap_or_default();
        if units.contains(&name) {
            return Err(format!("the type {name} has the name of a unit"));
        }
        let kind = only_element_child(simple, name)?;
        let (fmi3, allowed): (&str, &[&str]) = match kind.tag_name().name() {
            "Real" => (
                "Float64Type",
                &[
                    "quantity",
                    "unit",
                    "displayUnit",
                    "relativeQuantity",
                    "min",
                    "max",
                    "nominal",
                    "unbounded",
                ],
            ),
            "Integer" => ("Int32Type", &["quantity", "min", "max"]),
            "Boolean" => ("BooleanType", &[]),
            "Enumeration" => ("EnumerationType", &["quantity"]),
            other => return Err(format!("{name}: {other} types are not carried over")),
        };
        let _ = write!(xml, "    <{fmi3}");
        for attribute in simple.attributes() {
            match attribute.name() {
                "name" | "description" => write_attribute(xml, attribute.name(), attribute.value()),
                other => return Err(unknown_attribute(simple, other)),
            }
        }
        for attribute in kind.attributes() {
            if !allowed.contains(&attribute.name()) {
                return Err(unknown_attribute(kind, attribute.name()));
            }
            write_attribute(xml, attribute.name(), attribute.value());
        }
        let items: Vec<Node> = kind.children().filter(Node::is_element).collect();
        if items.is_empty() {
            xml.push_str("/>\n");
            continue;
        }
        xml.push_str(">\n");
        for item in items {
            if !item.has_tag_name("Item") {
                return Err(format!("{name}: unexpected {:?}", item.tag_name()));
            }
            xml.push_str("      <Item");
            for attribute in item.attributes() {
                match attribute.name() {
                    "name" | "value" | "description" => {
                        write_attribute(xml, attribute.name(), attribute.value())
                    }
                    other => return Err(unknown_attribute(item, other)),
                }
            }
            xml.push_str("/>\n");
        }
        let _ = writeln!(xml, "    </{fmi3}>");
    }
    xml.push_str("  </TypeDefinitions>\n\n");
    Ok(())
}

fn write_variables(xml: &mut String, variables: Node, references: &[u32]) -> Result<(), String> {
    xml.push_str("  <ModelVariables>\n");
    for (scalar, value_reference) in variables
        .children()
        .filter(Node::is_element)
        .zip(references)
    {
        let name = scalar.attribute("name").unwrap_or_default();
        let typed = only_element_child(scalar, name)?;
        let fmi3 = match typed.tag_name().name() {
            "Real" => "Float64",
            "Integer" => "Int32",
            "Boolean" => "Boolean",
            "Enumeration" => "Enumeration",
            other => return Err(format!("{name}: {other} variables are not carried over")),
        };
        let _ = write!(xml, "    <{fmi3}");
        for attribute in scalar.attributes() {
            match attribute.name() {
                "valueReference" => {
                    write_attribute(xml, "valueReference", &value_reference.to_string())
                }
                "name"
                | "description"
                | "causality"
                | "variability"
                | "initial"
                | "canHandleMultipleSetPerTimeInstant" => {
                    write_attribute(xml, attribute.name(), attribute.value())
                }
                other => return Err(unknown_attribute(scalar, other)),
            }
        }
        let unit_type = typed.has_tag_name("Real") && typed.attribute("declaredType").is_none();
        for attribute in typed.attributes() {
            match attribute.name() {
                "unit" if unit_type => write_attribute(xml, "declaredType", attribute.value()),
                "derivative" => write_attribute(
                    xml,
                    "derivative",
                    &reference(references, attribute.value())?.to_string(),
                ),
                "declaredType" | "quantity" | "unit" | "displayUnit" | "relativeQuantity"
                | "min" | "max" | "nominal" | "unbounded" | "start" | "reinit" => {
                    write_attribute(xml, attribute.name(), attribute.value())
                }
                other => return Err(unknown_attribute(typed, other)),
            }
        }
        xml.push_str("/>\n");
    }
    xml.push_str("  </ModelVariables>\n\n");
    Ok(())
}

fn write_structure(xml: &mut String, structure: Node, references: &[u32]) -> Result<(), String> {
    xml.push_str("  <ModelStructure>\n");
    for list in structure.children().filter(Node::is_element) {
        let element = match list.tag_name().name() {
            "Outputs" => "Output",
            "Derivatives" => "ContinuousStateDerivative",
            "InitialUnknowns" => "InitialUnknown",
            other => return Err(format!("ModelStructure/{other} is not carried over")),
        };
        for unknown in list.children().filter(Node::is_element) {
            if !unknown.has_tag_name("Unknown") {
                return Err(format!("{element}: unexpected {:?}", unknown.tag_name()));
            }
            let _ = write!(xml, "    <{element}");
            for attribute in unknown.attributes() {
                let value = attribute.value();
                match attribute.name() {
                    "index" => write_attribute(
                        xml,
                        "valueReference",
                        &reference(references, value)?.to_string(),
                    ),
                    "dependencies" => {
                        let mapped = value
                            .split_whitespace()
                            .map(|index| reference(references, index).map(|r| r.to_string()))
                            .collect::<Result<Vec<_>, _>>()?;
                        write_attribute(xml, "dependencies", &mapped.join(" "));
                    }
                    "dependenciesKind" => {
                        let kinds: Vec<&str> = value.split_whitespace().collect();
                        write_attribute(xml, "dependenciesKind", &kinds.join(" "));
                    }
                    other => return Err(unknown_attribute(unknown, other)),
                }
            }
            xml.push_str("/>\n");
        }
    }
    xml.push_str("  </ModelStructure>\n\n");
    Ok(())
}

/// The one element inside `node` (the type of a variable or of a simple type).
fn only_element_child<'a, 'input>(
    node: Node<'a, 'input>,
    name: &str,
) -> Result<Node<'a, 'input>, String> {
    let mut elements = node.children().filter(Node::is_element);
    match (elements.next(), elements.next()) {
        (Some(only), None) => Ok(only),
        (None, _) => Err(format!("{name}: no type element")),
        (Some(_), Some(extra)) => Err(format!(
            "{name}: {} is not carried over to FMI 3.0",
            extra.tag_name().name()
        )),
    }
}

/// An element and its descendants on one line; for the elements that FMI 2.0 and 3.0 define
/// alike (units, log categories, the default experiment).
fn copied(node: Node) -> String {
    let name = node.tag_name().name();
    let mut text = format!("<{name}");
    for attribute in node.attributes() {
        write_attribute(&mut text, attribute.name(), attribute.value());
    }
    let children: Vec<Node> = node.children().filter(Node::is_element).collect();
    if children.is_empty() {
        text.push_str("/>");
    } else {
        text.push('>');
        for child in children {
            text.push_str(&copied(child));
        }
        let _ = write!(text, "</{name}>");
    }
    text
}

fn write_attribute(xml: &mut String, name: &str, value: &str) {
    let _ = write!(xml, " {name}=\"{}\"", escape(value));
}

/// An attribute value as written between double quotes; whitespace other than the space is
/// written as a character reference, which XML's attribute normalization leaves intact.
fn escape(text: &str) -> String {
    let mut escaped = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => escaped.push_str("&amp;"),
            '<' => escaped.push_str("&lt;"),
            '>' => escaped.push_str("&gt;"),
            '"' => escaped.push_str("&quot;"),
            '\n' => escaped.push_str("&#10;"),
            '\r' => escaped.push_str("&#13;"),
            '\t' => escaped.push_str("&#9;"),
            c => escaped.push(c),
        }
    }
    escaped
}
