//! Reads a `modelDescription.xml` of FMI 2.0 or FMI 3.0 co-simulation into a
//! [`Description`]. Every element and attribute outside the subset of [`crate::model`] is
//! refused by name, so that a description is never read as saying less than it does.

use crate::model::*;
use roxmltree::Node;
use std::collections::HashMap;

/// The description in `xml`, or what in it is not understood or not consistent.
pub fn parse(xml: &str) -> Result<Description, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    if !root.has_tag_name("fmiModelDescription") {
        return Err(format!(
            "the root element is {}, not fmiModelDescription",
            root.tag_name().name()
        ));
    }
    let version = match root.attribute("fmiVersion") {
        Some("2.0") => FmiVersion::Fmi2,
        Some(text) if text.starts_with("3.") => FmiVersion::Fmi3,
        other => return Err(format!("fmiVersion {other:?} is neither 2.0 nor 3.x")),
    };
    let token_name = match version {
        FmiVersion::Fmi2 => "guid",
        FmiVersion::Fmi3 => "instantiationToken",
    };
    let mut allowed = vec![
        "fmiVersion",
        "modelName",
        token_name,
        "description",
        "author",
        "version",
        "copyright",
        "license",
        "generationTool",
        "generationDateAndTime",
        "variableNamingConvention",
    ];
    if version == FmiVersion::Fmi2 {
        allowed.push("numberOfEventIndicators");
    }
    only_attributes(root, &allowed)?;
    let text = |name: &str| root.attribute(name).map(str::to_owned);
    let mut description = Description {
        fmi_version: version,
        model_name: required(root, "modelName")?.to_owned(),
        token: required(root, token_name)?.to_owned(),
        description: text("description"),
        author: text("author"),
        version: text("version"),
        copyright: text("copyright"),
        license: text("license"),
        generation_tool: text("generationTool"),
        generation_date_and_time: text("generationDateAndTime"),
        variable_naming_convention: text("variableNamingConvention"),
        number_of_event_indicators: text("numberOfEventIndicators"),
        model_exchange: None,
        co_simulation: CoSimulation::default(),
        units: Vec::new(),
        types: Vec::new(),
        log_categories: Vec::new(),
        default_experiment: None,
        variables: Vec::new(),
        outputs: Vec::new(),
        derivatives: Vec::new(),
        initial_unknowns: Vec::new(),
        event_indicators: Vec::new(),
    };
    let mut co_simulation = None;
    let mut structure = None;
    for section in root.children().filter(Node::is_element) {
        match section.tag_name().name() {
            "ModelExchange" => {
                description.model_exchange = Some(read_model_exchange(section, version)?)
            }
            "CoSimulation" => co_simulation = Some(read_co_simulation(section, version)?),
            "UnitDefinitions" => description.units = read_units(section)?,
            "TypeDefinitions" => description.types = read_types(section, version)?,
            "LogCategories" => description.log_categories = read_categories(section)?,
            "DefaultExperiment" => description.default_experiment = Some(read_experiment(section)?),
            "ModelVariables" => description.variables = read_variables(section, version)?,
            "ModelStructure" => structure = Some(section),
            other => return Err(format!("{other} is not supported")),
        }
    }
    description.co_simulation = co_simulation.ok_or("no CoSimulation element")?;
    if let Some(structure) = structure {
        read_structure(&mut description, structure)?;
    }
    resolve_derivatives(&mut description, root)?;
    Ok(description)
}

fn required<'a>(node: Node<'a, '_>, name: &str) -> Result<&'a str, String> {
    node.attribute(name)
        .ok_or_else(|| format!("{} has no {name}", node.tag_name().name()))
}

/// Refuses an attribute not in `allowed`.
fn only_attributes(node: Node, allowed: &[&str]) -> Result<(), String> {
    match node.attributes().find(|a| !allowed.contains(&a.name())) {
        Some(attribute) => Err(format!(
            "{} has the attribute {}, which is not supported",
            element_name(node),
            attribute.name()
        )),
        None => Ok(()),
    }
}

/// A child element where none is allowed.
fn no_children(node: Node) -> Result<(), String> {
    match node.children().find(Node::is_element) {
        Some(child) => Err(format!(
            "{}/{} is not supported",
            element_name(node),
            child.tag_name().name()
        )),
        None => Ok(()),
    }
}

/// An element's tag and, for messages, its name attribute.
fn element_name(node: Node) -> String {
    match node.attribute("name") {
        Some(name) => format!("{} {name:?}", node.tag_name().name()),
        None => node.tag_name().name().to_owned(),
    }
}

fn flag(node: Node, name: &str) -> Result<bool, String> {
    match node.attribute(name) {
        None | Some("false") | Some("0") => Ok(false),
        Some("true") | Some("1") => Ok(true),
        Some(other) => Err(format!(
            "{}: {name} = {other:?} is not a Boolean",
            element_name(node)
        )),
    }
}

fn read_model_exchange(node: Node, version: FmiVersion) -> Result<ModelExchange, String> {
    no_children(node)?;
    let (state, serialize, derivatives, integrator_step) = match version {
        FmiVersion::Fmi2 => (
            "canGetAndSetFMUstate",
            "canSerializeFMUstate",
            "providesDirectionalDerivative",
            "completedIntegratorStepNotNeeded",
        ),
        FmiVersion::Fmi3 => (
            "canGetAndSetFMUState",
            "canSerializeFMUState",
            "providesDirectionalDerivatives",
            "needsCompletedIntegratorStep",
        ),
    };
    let mut allowed = vec![
        "modelIdentifier",
        "needsExecutionTool",
        "canBeInstantiatedOnlyOncePerProcess",
        state,
        serialize,
        derivatives,
        integrator_step,
    ];
    allowed.extend(match version {
        FmiVersion::Fmi2 => ["canNotUseMemoryManagementFunctions"].as_slice(),
        FmiVersion::Fmi3 => [
            "providesAdjointDerivatives",
            "providesEvaluateDiscreteStates",
        ]
        .as_slice(),
    });
    only_attributes(node, &allowed)?;
    let step_not_needed = match version {
        FmiVersion::Fmi2 => flag(node, integrator_step)?,
        // the FMI 3.0 schema's default is false: no integrator step is needed unless stated
        FmiVersion::Fmi3 => !flag(node, integrator_step)?,
    };
    Ok(ModelExchange {
        model_identifier: required(node, "modelIdentifier")?.to_owned(),
        needs_execution_tool: flag(node, "needsExecutionTool")?,
        completed_integrator_step_not_needed: step_not_needed,
        can_be_instantiated_only_once_per_process: flag(
            node,
            "canBeInstantiatedOnlyOncePerProcess",
        )?,
        can_get_and_set_fmu_state: flag(node, state)?,
        can_serialize_fmu_state: flag(node, serialize)?,
        provides_directional_derivatives: flag(node, derivatives)?,
        can_not_use_memory_management_functions: flag(node, "canNotUseMemoryManagementFunctions")?,
        provides_adjoint_derivatives: flag(node, "providesAdjointDerivatives")?,
        provides_evaluate_discrete_states: flag(node, "providesEvaluateDiscreteStates")?,
    })
}

fn read_co_simulation(node: Node, version: FmiVersion) -> Result<CoSimulation, String> {
    no_children(node)?;
    let (state, serialize, derivatives) = match version {
        FmiVersion::Fmi2 => (
            "canGetAndSetFMUstate",
            "canSerializeFMUstate",
            "providesDirectionalDerivative",
        ),
        FmiVersion::Fmi3 => (
            "canGetAndSetFMUState",
            "canSerializeFMUState",
            "providesDirectionalDerivatives",
        ),
    };
    let mut allowed = vec![
        "modelIdentifier",
        "needsExecutionTool",
        "canHandleVariableCommunicationStepSize",
        "maxOutputDerivativeOrder",
        "canBeInstantiatedOnlyOncePerProcess",
        state,
        serialize,
        derivatives,
    ];
    allowed.extend(match version {
        FmiVersion::Fmi2 => [
            "canInterpolateInputs",
            "canRunAsynchronuously",
            "canNotUseMemoryManagementFunctions",
        ]
        .as_slice(),
        FmiVersion::Fmi3 => [
            "providesAdjointDerivatives",
            "hasEventMode",
            "mightReturnEarlyFromDoStep",
            "canReturnEarlyAfterIntermediateUpdate",
            "providesIntermediateUpdate",
        ]
        .as_slice(),
    });
    only_attributes(node, &allowed)?;
    let order = node.attribute("maxOutputDerivativeOrder").unwrap_or("0");
    Ok(CoSimulation {
        model_identifier: required(node, "modelIdentifier")?.to_owned(),
        needs_execution_tool: flag(node, "needsExecutionTool")?,
        can_handle_variable_communication_step_size: flag(
            node,
            "canHandleVariableCommunicationStepSize",
        )?,
        max_output_derivative_order: order
            .parse()
            .map_err(|_| format!("maxOutputDerivativeOrder = {order:?}"))?,
        can_be_instantiated_only_once_per_process: flag(
            node,
            "canBeInstantiatedOnlyOncePerProcess",
        )?,
        can_get_and_set_fmu_state: flag(node, state)?,
        can_serialize_fmu_state: flag(node, serialize)?,
        provides_directional_derivatives: flag(node, derivatives)?,
        can_interpolate_inputs: flag(node, "canInterpolateInputs")?,
        can_run_asynchronously: flag(node, "canRunAsynchronuously")?,
        can_not_use_memory_management_functions: flag(node, "canNotUseMemoryManagementFunctions")?,
        provides_adjoint_derivatives: flag(node, "providesAdjointDerivatives")?,
        has_event_mode: flag(node, "hasEventMode")?,
        might_return_early_from_do_step: flag(node, "mightReturnEarlyFromDoStep")?,
        can_return_early_after_intermediate_update: flag(
            node,
            "canReturnEarlyAfterIntermediateUpdate",
        )?,
        provides_intermediate_update: flag(node, "providesIntermediateUpdate")?,
    })
}

const BASE_UNIT: [&str; 10] = [
    "kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset",
];

fn read_units(section: Node) -> Result<Vec<Unit>, String> {
    only_attributes(section, &[])?;
    let mut units = Vec::new();
    for unit in section.children().filter(Node::is_element) {
        if !unit.has_tag_name("Unit") {
            return Err(format!(
                "UnitDefinitions/{} is not supported",
                element_name(unit)
            ));
        }
        only_attributes(unit, &["name"])?;
        let mut base_unit = None;
        let mut display_units = Vec::new();
        for part in unit.children().filter(Node::is_element) {
            match part.tag_name().name() {
                "BaseUnit" => {
                    only_attributes(part, &BASE_UNIT)?;
                    no_children(part)?;
                    base_unit = Some(
                        BASE_UNIT
                            .iter()
                            .filter_map(|&name| {
                                part.attribute(name)
                                    .map(|value| (name.to_owned(), value.to_owned()))
                            })
                            .collect(),
                    );
                }
                "DisplayUnit" => {
                    only_attributes(part, &["name", "factor", "offset"])?;
                    no_children(part)?;
                    display_units.push(DisplayUnit {
                        name: required(part, "name")?.to_owned(),
                        factor: part.attribute("factor").map(str::to_owned),
                        offset: part.attribute("offset").map(str::to_owned),
                    });
                }
                _ => {
                    return Err(format!(
                        "{}/{} is not supported",
                        element_name(unit),
                        element_name(part)
                    ))
                }
            }
        }
        units.push(Unit {
            name: required(unit, "name")?.to_owned(),
            base_unit,
            display_units,
        });
    }
    Ok(units)
}

/// The attributes of a type definition or a variable's type that each kind allows.
fn kind_attributes(kind: Kind) -> &'static [&'static str] {
    match kind {
        Kind::Real => &[
            "quantity",
            "unit",
            "displayUnit",
            "relativeQuantity",
            "min",
            "max",
            "nominal",
            "unbounded",
        ],
        Kind::Integer => &["quantity", "min", "max"],
        Kind::Boolean => &[],
        Kind::Enumeration => &["quantity", "min", "max"],
    }
}

fn fill_attributes(node: Node, kind: Kind) -> Attributes {
    let mut attributes = Attributes::default();
    for &name in kind_attributes(kind) {
        if let (Some(value), Some(slot)) = (node.attribute(name), attributes.slot(name)) {
            *slot = Some(value.to_owned());
        }
    }
    attributes
}

fn read_types(section: Node, version: FmiVersion) -> Result<Vec<SimpleType>, String> {
    only_attributes(section, &[])?;
    let mut types = Vec::new();
    for definition in section.children().filter(Node::is_element) {
        // FMI 2.0 nests the kind in a SimpleType; FMI 3.0 names the element after it
        let (kind_node, kind) = match version {
            FmiVersion::Fmi2 => {
                if !definition.has_tag_name("SimpleType") {
                    return Err(format!(
                        "TypeDefinitions/{} is not supported",
                        element_name(definition)
                    ));
                }
                only_attributes(definition, &["name", "description"])?;
                let mut children = definition.children().filter(Node::is_element);
                let kind_node = match (children.next(), children.next()) {
                    (Some(only), None) => only,
                    _ => {
                        return Err(format!(
                            "{}: one type element is needed",
                            element_name(definition)
                        ))
                    }
                };
                let kind = match kind_node.tag_name().name() {
                    "Real" => Kind::Real,
                    "Integer" => Kind::Integer,
                    "Boolean" => Kind::Boolean,
                    "Enumeration" => Kind::Enumeration,
                    other => {
                        return Err(format!(
                            "{}: {other} types are not supported",
                            element_name(definition)
                        ))
                    }
                };
                only_attributes(kind_node, kind_attributes(kind))?;
                (kind_node, kind)
            }
            FmiVersion::Fmi3 => {
                let kind = match definition.tag_name().name() {
                    "Float64Type" => Kind::Real,
                    "Int32Type" => Kind::Integer,
                    "BooleanType" => Kind::Boolean,
                    "EnumerationType" => Kind::Enumeration,
                    _ => {
                        return Err(format!(
                            "TypeDefinitions/{} is not supported",
                            element_name(definition)
                        ))
                    }
                };
                let mut allowed = vec!["name", "description"];
                allowed.extend_from_slice(kind_attributes(kind));
                only_attributes(definition, &allowed)?;
                (definition, kind)
            }
        };
        let mut items = Vec::new();
        for item in kind_node.children().filter(Node::is_element) {
            if kind != Kind::Enumeration || !item.has_tag_name("Item") {
                return Err(format!(
                    "{}/{} is not supported",
                    element_name(definition),
                    element_name(item)
                ));
            }
            only_attributes(item, &["name", "value", "description"])?;
            no_children(item)?;
            let value = required(item, "value")?;
            items.push(Item {
                name: required(item, "name")?.to_owned(),
                value: value.parse().map_err(|_| {
                    format!(
                        "{}: value {value:?} is not a whole number",
                        element_name(item)
                    )
                })?,
                description: item.attribute("description").map(str::to_owned),
            });
        }
        if kind == Kind::Enumeration && items.is_empty() {
            return Err(format!(
                "{}: an Enumeration without items",
                element_name(definition)
            ));
        }
        types.push(SimpleType {
            name: required(definition, "name")?.to_owned(),
            description: definition.attribute("description").map(str::to_owned),
            kind,
            attributes: fill_attributes(kind_node, kind),
            items,
        });
    }
    Ok(types)
}

fn read_categories(section: Node) -> Result<Vec<LogCategory>, String> {
    only_attributes(section, &[])?;
    section
        .children()
        .filter(Node::is_element)
        .map(|category| {
            if !category.has_tag_name("Category") {
                return Err(format!(
                    "LogCategories/{} is not supported",
                    element_name(category)
                ));
            }
            only_attributes(category, &["name", "description"])?;
            no_children(category)?;
            Ok(LogCategory {
                name: required(category, "name")?.to_owned(),
                description: category.attribute("description").map(str::to_owned),
            })
        })
        .collect()
}

fn read_experiment(node: Node) -> Result<DefaultExperiment, String> {
    only_attributes(node, &["startTime", "stopTime", "tolerance", "stepSize"])?;
    no_children(node)?;
    let text = |name: &str| node.attribute(name).map(str::to_owned);
    Ok(DefaultExperiment {
        start_time: text("startTime"),
        stop_time: text("stopTime"),
        tolerance: text("tolerance"),
        step_size: text("stepSize"),
    })
}

const VARIABLE: [&str; 7] = [
    "name",
    "valueReference",
    "description",
    "causality",
    "variability",
    "initial",
    "canHandleMultipleSetPerTimeInstant",
];

/// The attributes a variable's type element may have beyond the kind's shared ones.
fn own_attributes(kind: Kind) -> &'static [&'static str] {
    match kind {
        Kind::Real => &["declaredType", "start", "derivative", "reinit"],
        _ => &["declaredType", "start"],
    }
}

fn read_variables(section: Node, version: FmiVersion) -> Result<Vec<Variable>, String> {
    only_attributes(section, &[])?;
    let mut variables: Vec<Variable> = Vec::new();
    let mut references = HashMap::new();
    for node in section.children().filter(Node::is_element) {
        // FMI 2.0 keeps the type's attributes on a child of the ScalarVariable; FMI 3.0 has
        // one element with all of them
        let (typed, kind) = match version {
            FmiVersion::Fmi2 => {
                if !node.has_tag_name("ScalarVariable") {
                    return Err(format!(
                        "ModelVariables/{} is not supported",
                        element_name(node)
                    ));
                }
                only_attributes(node, &VARIABLE)?;
                let mut children = node.children().filter(Node::is_element);
                let typed = match (children.next(), children.next()) {
                    (Some(only), None) => only,
                    (None, _) => return Err(format!("{}: no type element", element_name(node))),
                    (Some(_), Some(extra)) => {
                        return Err(format!(
                            "{}/{} is not supported",
                            element_name(node),
                            extra.tag_name().name()
                        ))
                    }
                };
                let kind = match typed.tag_name().name() {
                    "Real" => Kind::Real,
                    "Integer" => Kind::Integer,
                    "Boolean" => Kind::Boolean,
                    "Enumeration" => Kind::Enumeration,
                    other => {
                        return Err(format!(
                            "{}: {other} variables are not supported",
                            element_name(node)
                        ))
                    }
                };
                let mut allowed = own_attributes(kind).to_vec();
                allowed.extend_from_slice(kind_attributes(kind));
                only_attributes(typed, &allowed)?;
                no_children(typed)?;
                (typed, kind)
            }
            FmiVersion::Fmi3 => {
                let kind = match node.tag_name().name() {
                    "Float64" => Kind::Real,
                    "Int32" => Kind::Integer,
                    "Boolean" => Kind::Boolean,
                    "Enumeration" => Kind::Enumeration,
                    _ => {
                        return Err(format!(
                            "ModelVariables/{} is not supported",
                            element_name(node)
                        ))
                    }
                };
                let mut allowed = VARIABLE.to_vec();
                allowed.extend_from_slice(own_attributes(kind));
                allowed.extend_from_slice(kind_attributes(kind));
                only_attributes(node, &allowed)?;
                no_children(node)?;
                (node, kind)
            }
        };
        let name = required(node, "name")?;
        let reference = required(node, "valueReference")?;
        let value_reference: u32 = reference
            .parse()
            .map_err(|_| format!("{name}: valueReference {reference:?}"))?;
        // FMI 2.0 only asks for unique references within a type, but an importer that keys
        // every variable by its reference alone (and FMI 3.0) needs them unique across all
        if let Some(other) = references.insert(value_reference, name) {
            return Err(format!(
                "{other} and {name} share value reference {value_reference}"
            ));
        }
        if variables.iter().any(|v| v.name == name) {
            return Err(format!("the variable {name} is declared twice"));
        }
        let causality = spelled(node, "causality", Causality::from_text)?;
        let variability = spelled(node, "variability", Variability::from_text)?;
        let initial = spelled(node, "initial", Initial::from_text)?;
        let typed_text = |attribute: &str| typed.attribute(attribute).map(str::to_owned);
        variables.push(Variable {
            name: name.to_owned(),
            value_reference,
            description: node.attribute("description").map(str::to_owned),
            causality: causality.unwrap_or(Causality::Local),
            stated_variability: variability,
            initial,
            can_handle_multiple_set_per_time_instant: node
                .attribute("canHandleMultipleSetPerTimeInstant")
                .map(str::to_owned),
            kind,
            declared_type: typed_text("declaredType"),
            attributes: fill_attributes(typed, kind),
            start: typed_text("start"),
            derivative: None,
            reinit: typed_text("reinit"),
        });
    }
    Ok(variables)
}

/// An attribute whose values the standard spells out, read with `parse`.
fn spelled<T>(
    node: Node,
    attribute: &str,
    parse: fn(&str) -> Option<T>,
) -> Result<Option<T>, String> {
    node.attribute(attribute)
        .map(|text| {
            parse(text).ok_or_else(|| format!("{}: {attribute} = {text:?}", element_name(node)))
        })
        .transpose()
}

/// The position of the variable a reference in `version` points to: FMI 2.0's 1-based
/// index, FMI 3.0's value reference.
fn position(description: &Description, text: &str) -> Result<usize, String> {
    let number: u64 = text
        .parse()
        .map_err(|_| format!("{text:?} does not name a variable"))?;
    let found = match description.fmi_version {
        FmiVersion::Fmi2 => number
            .checked_sub(1)
            .filter(|&i| (i as usize) < description.variables.len())
            .map(|i| i as usize),
        FmiVersion::Fmi3 => description
            .variables
            .iter()
            .position(|v| u64::from(v.value_reference) == number),
    };
    found.ok_or_else(|| match description.fmi_version {
        FmiVersion::Fmi2 => format!("no variable has index {text}"),
        FmiVersion::Fmi3 => format!("no variable has value reference {text}"),
    })
}

fn read_structure(description: &mut Description, structure: Node) -> Result<(), String> {
    only_attributes(structure, &[])?;
    let version = description.fmi_version;
    for node in structure.children().filter(Node::is_element) {
        // FMI 2.0 lists Unknowns in three sections, FMI 3.0 names each element
        let lists: Vec<(Node, &str)> = match version {
            FmiVersion::Fmi2 => {
                only_attributes(node, &[])?;
                let list = node.tag_name().name();
                if !matches!(list, "Outputs" | "Derivatives" | "InitialUnknowns") {
                    return Err(format!("ModelStructure/{list} is not supported"));
                }
                let mut unknowns = Vec::new();
                for unknown in node.children().filter(Node::is_element) {
                    if !unknown.has_tag_name("Unknown") {
                        return Err(format!("{list}/{} is not supported", element_name(unknown)));
                    }
                    unknowns.push((unknown, list));
                }
                unknowns
            }
            FmiVersion::Fmi3 => {
                let list = match node.tag_name().name() {
                    "Output" => "Outputs",
                    "ContinuousStateDerivative" => "Derivatives",
                    "InitialUnknown" => "InitialUnknowns",
                    "EventIndicator" => "EventIndicators",
                    other => return Err(format!("ModelStructure/{other} is not supported")),
                };
                vec![(node, list)]
            }
        };
        for (unknown, list) in lists {
            let reference_name = match version {
                FmiVersion::Fmi2 => "index",
                FmiVersion::Fmi3 => "valueReference",
            };
            only_attributes(
                unknown,
                &[reference_name, "dependencies", "dependenciesKind"],
            )?;
            no_children(unknown)?;
            let variable = position(description, required(unknown, reference_name)?)?;
            let dependencies = unknown
                .attribute("dependencies")
                .map(|text| {
                    text.split_whitespace()
                        .map(|d| position(description, d))
                        .collect::<Result<Vec<_>, _>>()
                })
                .transpose()?;
            let dependencies_kind = unknown
                .attribute("dependenciesKind")
                .map(|text| text.split_whitespace().map(str::to_owned).collect());
            let entry = Unknown {
                variable,
                dependencies,
                dependencies_kind,
            };
            match list {
                "Outputs" => description.outputs.push(entry),
                "Derivatives" => description.derivatives.push(entry),
                "EventIndicators" => description.event_indicators.push(entry.variable),
                _ => description.initial_unknowns.push(entry),
            }
        }
    }
    Ok(())
}

/// The `derivative` attributes, which may point to variables declared after them.
fn resolve_derivatives(description: &mut Description, root: Node) -> Result<(), String> {
    let variables = root
        .children()
        .find(|n| n.has_tag_name("ModelVariables"))
        .map(|section| {
            section
                .children()
                .filter(Node::is_element)
                .collect::<Vec<_>>()
        })
        .unwrap_or_default();
    for (index, node) in variables.into_iter().enumerate() {
        let typed = match description.fmi_version {
            FmiVersion::Fmi2 => node.children().find(Node::is_element).unwrap_or(node),
            FmiVersion::Fmi3 => node,
        };
        if let Some(text) = typed.attribute("derivative") {
            let state = position(description, text)?;
            description.variables[index].derivative = Some(state);
        }
    }
    Ok(())
}
