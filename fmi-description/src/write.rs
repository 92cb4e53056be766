//! A [`Description`] as the `modelDescription.xml` of its FMI version: every attribute in
//! the schema's order, one variable per element, the same input giving the same bytes.

use crate::model::*;
use std::fmt::Write as _;

/// The XML text of `description`; `origin` is a comment written after the XML declaration,
/// saying where the text comes from.
pub fn write(description: &Description, origin: &str) -> String {
    let version = description.fmi_version;
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    if !origin.is_empty() {
        let _ = writeln!(xml, "<!-- {} -->", origin.replace("--", "- -"));
    }
    write_root(&mut xml, description);
    if let Some(model_exchange) = &description.model_exchange {
        write_model_exchange(&mut xml, model_exchange, version);
    }
    write_co_simulation(&mut xml, &description.co_simulation, version);
    write_units(&mut xml, &description.units);
    write_types(&mut xml, &description.types, version);
    if !description.log_categories.is_empty() {
        xml.push_str("  <LogCategories>\n");
        for category in &description.log_categories {
            xml.push_str("    <Category");
            attribute(&mut xml, "name", &category.name);
            optional(&mut xml, "description", &category.description);
            xml.push_str("/>\n");
        }
        xml.push_str("  </LogCategories>\n\n");
    }
    if let Some(experiment) = &description.default_experiment {
        xml.push_str("  <DefaultExperiment");
        for (name, value) in experiment.present() {
            attribute(&mut xml, name, value);
        }
        xml.push_str("/>\n\n");
    }
    write_variables(&mut xml, description);
    write_structure(&mut xml, description);
    xml.push_str("</fmiModelDescription>\n");
    xml
}

fn write_root(xml: &mut String, d: &Description) {
    let token_name = match d.fmi_version {
        FmiVersion::Fmi2 => "guid",
        FmiVersion::Fmi3 => "instantiationToken",
    };
    xml.push_str("<fmiModelDescription");
    let mut line = |name: &str, value: &Option<String>| {
        if let Some(value) = value {
            let _ = write!(xml, "\n  {name}=\"{}\"", escape(value));
        }
    };
    line("fmiVersion", &Some(d.fmi_version.text().to_owned()));
    line("modelName", &Some(d.model_name.clone()));
    line(token_name, &Some(d.token.clone()));
    line("description", &d.description);
    line("author", &d.author);
    line("version", &d.version);
    line("copyright", &d.copyright);
    line("license", &d.license);
    line("generationTool", &d.generation_tool);
    line("generationDateAndTime", &d.generation_date_and_time);
    line("variableNamingConvention", &d.variable_naming_convention);
    if d.fmi_version == FmiVersion::Fmi2 {
        line("numberOfEventIndicators", &d.number_of_event_indicators);
    }
    xml.push_str(">\n\n");
}

fn write_model_exchange(xml: &mut String, m: &ModelExchange, version: FmiVersion) {
    let flag = |value: bool| if value { "true" } else { "false" }.to_owned();
    let attributes: Vec<(&str, String)> = match version {
        FmiVersion::Fmi2 => vec![
            ("modelIdentifier", m.model_identifier.clone()),
            ("needsExecutionTool", flag(m.needs_execution_tool)),
            (
                "completedIntegratorStepNotNeeded",
                flag(m.completed_integrator_step_not_needed),
            ),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                flag(m.can_be_instantiated_only_once_per_process),
            ),
            (
                "canNotUseMemoryManagementFunctions",
                flag(m.can_not_use_memory_management_functions),
            ),
            ("canGetAndSetFMUstate", flag(m.can_get_and_set_fmu_state)),
            ("canSerializeFMUstate", flag(m.can_serialize_fmu_state)),
            (
                "providesDirectionalDerivative",
                flag(m.provides_directional_derivatives),
            ),
        ],
        FmiVersion::Fmi3 => vec![
            ("modelIdentifier", m.model_identifier.clone()),
            ("needsExecutionTool", flag(m.needs_execution_tool)),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                flag(m.can_be_instantiated_only_once_per_process),
            ),
            ("canGetAndSetFMUState", flag(m.can_get_and_set_fmu_state)),
            ("canSerializeFMUState", flag(m.can_serialize_fmu_state)),
            (
                "providesDirectionalDerivatives",
                flag(m.provides_directional_derivatives),
            ),
            (
                "providesAdjointDerivatives",
                flag(m.provides_adjoint_derivatives),
            ),
            (
                "needsCompletedIntegratorStep",
                flag(!m.completed_integrator_step_not_needed),
            ),
            (
                "providesEvaluateDiscreteStates",
                flag(m.provides_evaluate_discrete_states),
            ),
        ],
    };
    xml.push_str("  <ModelExchange");
    for (name, value) in attributes {
        let _ = write!(xml, "\n    {name}=\"{}\"", escape(&value));
    }
    xml.push_str("/>\n\n");
}

fn write_co_simulation(xml: &mut String, c: &CoSimulation, version: FmiVersion) {
    let flag = |value: bool| if value { "true" } else { "false" }.to_owned();
    let order = c.max_output_derivative_order.to_string();
    let attributes: Vec<(&str, String)> = match version {
        FmiVersion::Fmi2 => vec![
            ("modelIdentifier", c.model_identifier.clone()),
            ("needsExecutionTool", flag(c.needs_execution_tool)),
            (
                "canHandleVariableCommunicationStepSize",
                flag(c.can_handle_variable_communication_step_size),
            ),
            ("canInterpolateInputs", flag(c.can_interpolate_inputs)),
            ("maxOutputDerivativeOrder", order),
            ("canRunAsynchronuously", flag(c.can_run_asynchronously)),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                flag(c.can_be_instantiated_only_once_per_process),
            ),
            (
                "canNotUseMemoryManagementFunctions",
                flag(c.can_not_use_memory_management_functions),
            ),
            ("canGetAndSetFMUstate", flag(c.can_get_and_set_fmu_state)),
            ("canSerializeFMUstate", flag(c.can_serialize_fmu_state)),
            (
                "providesDirectionalDerivative",
                flag(c.provides_directional_derivatives),
            ),
        ],
        FmiVersion::Fmi3 => vec![
            ("modelIdentifier", c.model_identifier.clone()),
            ("needsExecutionTool", flag(c.needs_execution_tool)),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                flag(c.can_be_instantiated_only_once_per_process),
            ),
            ("canGetAndSetFMUState", flag(c.can_get_and_set_fmu_state)),
            ("canSerializeFMUState", flag(c.can_serialize_fmu_state)),
            (
                "providesDirectionalDerivatives",
                flag(c.provides_directional_derivatives),
            ),
            (
                "providesAdjointDerivatives",
                flag(c.provides_adjoint_derivatives),
            ),
            (
                "canHandleVariableCommunicationStepSize",
                flag(c.can_handle_variable_communication_step_size),
            ),
            ("maxOutputDerivativeOrder", order),
            ("hasEventMode", flag(c.has_event_mode)),
            (
                "mightReturnEarlyFromDoStep",
                flag(c.might_return_early_from_do_step),
            ),
            (
                "canReturnEarlyAfterIntermediateUpdate",
                flag(c.can_return_early_after_intermediate_update),
            ),
            (
                "providesIntermediateUpdate",
                flag(c.provides_intermediate_update),
            ),
        ],
    };
    xml.push_str("  <CoSimulation");
    for (name, value) in attributes {
        let _ = write!(xml, "\n    {name}=\"{}\"", escape(&value));
    }
    xml.push_str("/>\n\n");
}

fn write_units(xml: &mut String, units: &[Unit]) {
    if units.is_empty() {
        return;
    }
    xml.push_str("  <UnitDefinitions>\n");
    for unit in units {
        xml.push_str("    <Unit");
        attribute(xml, "name", &unit.name);
        if unit.base_unit.is_none() && unit.display_units.is_empty() {
            xml.push_str("/>\n");
            continue;
        }
        xml.push('>');
        if let Some(base) = &unit.base_unit {
            xml.push_str("<BaseUnit");
            for (name, value) in base {
                attribute(xml, name, value);
            }
            xml.push_str("/>");
        }
        for display in &unit.display_units {
            xml.push_str("<DisplayUnit");
            attribute(xml, "name", &display.name);
            optional(xml, "factor", &display.factor);
            optional(xml, "offset", &display.offset);
            xml.push_str("/>");
        }
        xml.push_str("</Unit>\n");
    }
    xml.push_str("  </UnitDefinitions>\n\n");
}

fn write_items(xml: &mut String, items: &[Item], indent: &str) {
    for item in items {
        let _ = write!(xml, "{indent}<Item");
        attribute(xml, "name", &item.name);
        attribute(xml, "value", &item.value.to_string());
        optional(xml, "description", &item.description);
        xml.push_str("/>\n");
    }
}

fn write_types(xml: &mut String, types: &[SimpleType], version: FmiVersion) {
    if types.is_empty() {
        return;
    }
    xml.push_str("  <TypeDefinitions>\n");
    for simple in types {
        match version {
            FmiVersion::Fmi2 => {
                xml.push_str("    <SimpleType");
                attribute(xml, "name", &simple.name);
                optional(xml, "description", &simple.description);
                let _ = write!(xml, ">\n      <{}", simple.kind.name(version));
                for (name, value) in simple.attributes.present() {
                    attribute(xml, name, value);
                }
                if simple.items.is_empty() {
                    xml.push_str("/>\n");
                } else {
                    xml.push_str(">\n");
                    write_items(xml, &simple.items, "        ");
                    let _ = writeln!(xml, "      </{}>", simple.kind.name(version));
                }
                xml.push_str("    </SimpleType>\n");
            }
            FmiVersion::Fmi3 => {
                let element = format!("{}Type", simple.kind.name(version));
                let _ = write!(xml, "    <{element}");
                attribute(xml, "name", &simple.name);
                optional(xml, "description", &simple.description);
                for (name, value) in simple.attributes.present() {
                    attribute(xml, name, value);
                }
                if simple.items.is_empty() {
                    xml.push_str("/>\n");
                } else {
                    xml.push_str(">\n");
                    write_items(xml, &simple.items, "      ");
                    let _ = writeln!(xml, "    </{element}>");
                }
            }
        }
    }
    xml.push_str("  </TypeDefinitions>\n\n");
}

/// How a version refers to the variable at `position`.
fn reference(description: &Description, position: usize) -> String {
    match description.fmi_version {
        FmiVersion::Fmi2 => (position + 1).to_string(),
        FmiVersion::Fmi3 => description.variables[position].value_reference.to_string(),
    }
}

fn write_variables(xml: &mut String, d: &Description) {
    let version = d.fmi_version;
    xml.push_str("  <ModelVariables>\n");
    for (position, v) in d.variables.iter().enumerate() {
        let mut common = String::new();
        attribute(&mut common, "name", &v.name);
        attribute(
            &mut common,
            "valueReference",
            &v.value_reference.to_string(),
        );
        optional(&mut common, "description", &v.description);
        attribute(&mut common, "causality", v.causality.text());
        if let Some(variability) = v.stated_variability {
            attribute(&mut common, "variability", variability.text());
        }
        if let Some(initial) = v.initial {
            attribute(&mut common, "initial", initial.text());
        }
        optional(
            &mut common,
            "canHandleMultipleSetPerTimeInstant",
            &v.can_handle_multiple_set_per_time_instant,
        );
        let mut typed = String::new();
        optional(&mut typed, "declaredType", &v.declared_type);
        for (name, value) in v.attributes.present() {
            attribute(&mut typed, name, value);
        }
        optional(&mut typed, "start", &v.start);
        if let Some(state) = v.derivative {
            attribute(&mut typed, "derivative", &reference(d, state));
        }
        optional(&mut typed, "reinit", &v.reinit);
        let kind = v.kind.name(version);
        match version {
            FmiVersion::Fmi2 => {
                let _ = write!(
                    xml,
                    "    <!-- index {} -->\n    <ScalarVariable{common}>\n      <{kind}{typed}/>\n    \
                     </ScalarVariable>\n",
                    position + 1
                );
            }
            FmiVersion::Fmi3 => {
                let _ = writeln!(xml, "    <{kind}{common}{typed}/>");
            }
        }
    }
    xml.push_str("  </ModelVariables>\n\n");
}

fn write_structure(xml: &mut String, d: &Description) {
    xml.push_str("  <ModelStructure>\n");
    let lists = [
        ("Outputs", "Output", &d.outputs),
        ("Derivatives", "ContinuousStateDerivative", &d.derivatives),
        ("InitialUnknowns", "InitialUnknown", &d.initial_unknowns),
    ];
    for (fmi2_list, fmi3_element, unknowns) in lists {
        let (element, reference_name, indent) = match d.fmi_version {
            FmiVersion::Fmi2 => ("Unknown", "index", "      "),
            FmiVersion::Fmi3 => (fmi3_element, "valueReference", "    "),
        };
        if d.fmi_version == FmiVersion::Fmi2 {
            if unknowns.is_empty() {
                continue;
            }
            let _ = writeln!(xml, "    <{fmi2_list}>");
        }
        for unknown in unknowns {
            let _ = write!(xml, "{indent}<{element}");
            attribute(xml, reference_name, &reference(d, unknown.variable));
            if let Some(dependencies) = &unknown.dependencies {
                let list: Vec<String> = dependencies.iter().map(|&p| reference(d, p)).collect();
                attribute(xml, "dependencies", &list.join(" "));
            }
            if let Some(kinds) = &unknown.dependencies_kind {
                attribute(xml, "dependenciesKind", &kinds.join(" "));
            }
            xml.push_str("/>\n");
        }
        if d.fmi_version == FmiVersion::Fmi2 {
            let _ = writeln!(xml, "    </{fmi2_list}>");
        }
    }
    // FMI 2.0 counts them in the root's numberOfEventIndicators
    if d.fmi_version == FmiVersion::Fmi3 {
        for &indicator in &d.event_indicators {
            xml.push_str("    <EventIndicator");
            attribute(xml, "valueReference", &reference(d, indicator));
            xml.push_str("/>\n");
        }
    }
    xml.push_str("  </ModelStructure>\n\n");
}

fn attribute(xml: &mut String, name: &str, value: &str) {
    let _ = write!(xml, " {name}=\"{}\"", escape(value));
}

fn optional(xml: &mut String, name: &str, value: &Option<String>) {
    if let Some(value) = value {
        attribute(xml, name, value);
    }
}

/// An attribute value as written between double quotes; whitespace other than the space is
/// written as a character reference, which XML's attribute normalization leaves intact.
pub fn escape(text: &str) -> String {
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
